# Example of reactors/packed_bed: a 10 g WO2 powder bed reduced by hydrogen at 800 degC for two minutes, with the element balances of W, O and H as probes.
flowsheet: example_packed_bed
description: 10 g of 35 um WO2 powder in a 2 mm x 60 mm bed, 99.9 % H2 at 2 NL/min, 1073.15 K
time: {end: 120 s, coupling: 10 s, output_every: 10 s}
components:
  bed:
    type: reactors/packed_bed
    height: 2 mm
    diameter: 60 mm
    cells: 3
    powder_mass: 10 g
    particle: {diameter: 35 um, material: WO2, temperature: 1073.15 K, interior: {cells: 3}}
    processes:
      - type: reduction/tungsten_oxide
        solids: {WO2: 0.98, WO2.72: 0.02}
        porosity: 0.3
        tortuosity: 2
        gases: [N2]
        mass_transfer: {correlation: wakao_kaguei}
    inlet: {composition: {H2: 0.999, N2: 0.001}, normal_flow: 2 L/min, temperature: 1073.15 K, pressure: 1 atm}
    wall: {temperature: 1073.15 K}
    time_step: 5 s
outputs:
  - {type: probe, quantities: [bed.conversion, bed.water_out, bed.balance_W, bed.balance_O, bed.balance_H,
                               bed.pressure_drop]}
  - {type: checkpoint, every: 60 s}
