# Example of pyrolysis/competing_rates: a dry 4 mm wood sphere in 800 K nitrogen decomposes into gas, tar and char by three competing reactions (Thurner & Mann 1981).
flowsheet: example_pyrolysis_competing_rates
description: 4 mm dry wood sphere, 600 K, in nitrogen at 800 K and 1 m/s (Shafizadeh & Chin scheme)
time: {end: 20 s, coupling: 1 s, output_every: 1 s}
components:
  gas:
    type: fluid/uniform_stream
    fluid: nitrogen
    temperature: 800 K
    velocity: [1 m/s, 0, 0]
  wood:
    type: particles/single
    shape: sphere
    diameter: 4 mm
    material: wood
    temperature: 600 K
    interior: {cells: 6}
    heat_transfer: {correlation: ranz_marshall}
    emissivity: 0.9
    processes:
      - {type: pyrolysis/competing_rates, gas_pre_exponential: 1.44e4 1/s, gas_activation_energy: 88.6 kJ/mol,
         reaction_heat: 0 J/kg}
connections:
  - {from: gas.fluid, to: wood.surroundings}
  - {from: wood.sources, to: gas.sources}
outputs:
  - {type: probe, quantities: [wood.T_centre, wood.wood_mass, wood.char_mass, wood.pyrolysis_gas_mass, wood.tar_mass,
                               wood.mass_released, gas.mass_received], every: 1 s}
  - {type: checkpoint, every: 10 s}
