# Example of pyrolysis/single_rate: a dry 4 mm wood sphere put into 800 K nitrogen decomposes into char and volatiles (Di Blasi & Branca 2001 constants).
flowsheet: example_pyrolysis_single_rate
description: 4 mm dry wood sphere, 600 K, in nitrogen at 800 K and 1 m/s; char yield 20 %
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
      - {type: pyrolysis/single_rate, char_yield: 20 %, pre_exponential: 4.3787e9 1/s, activation_energy: 141.2 kJ/mol}
connections:
  - {from: gas.fluid, to: wood.surroundings}
  - {from: wood.sources, to: gas.sources}
outputs:
  - {type: probe, quantities: [wood.T_centre, wood.wood_mass, wood.char_mass, wood.mass_released, gas.mass_received], every: 1 s}
  - {type: checkpoint, every: 10 s}
