# Example of reduction/tungsten_oxide: one 1 mm WO2 particle at 1073 K reduced towards W by a hydrogen stream (H2 and H2O diffuse through its pores; kinetic constants are estimates).
flowsheet: example_reduction_tungsten_oxide
description: 1 mm porous WO2 sphere at 1073.15 K in 99.9 % H2 (rest H2O) at 1073.15 K, 0.1 m/s
time: {end: 20 s, coupling: 2 s, output_every: 2 s}
components:
  gas:
    type: fluid/uniform_stream
    fluid: hydrogen
    composition: {H2: 0.999, H2O: 0.001}
    temperature: 1073.15 K
    velocity: [0.1 m/s, 0, 0]
  oxide:
    type: particles/single
    shape: sphere
    diameter: 1 mm
    material: WO2
    temperature: 1073.15 K
    interior: {cells: 4}
    heat_transfer: {correlation: ranz_marshall}
    time_step: 1 s
    processes:
      - type: reduction/tungsten_oxide
        porosity: 0.3
        tortuosity: 2
        mass_transfer: {correlation: ranz_marshall}
connections:
  - {from: gas.fluid, to: oxide.surroundings}
  - {from: oxide.sources, to: gas.sources}
outputs:
  - {type: probe, quantities: [oxide.T_centre, oxide.water_released, oxide.hydrogen_consumed, oxide.mass_released,
                               gas.mass_received]}
  - {type: checkpoint, every: 10 s}
