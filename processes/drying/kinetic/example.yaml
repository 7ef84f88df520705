# Example of drying/kinetic: a wet 5 mm wood sphere drying by the first-order rate of Chan et al. (1985) in 600 K nitrogen, below and above the boiling point.
flowsheet: example_drying_kinetic
description: 5 mm wood sphere, 40 % moisture (wet basis), 300 K, in nitrogen at 600 K and 1 m/s
time: {end: 20 s, coupling: 1 s, output_every: 1 s}
components:
  gas:
    type: fluid/uniform_stream
    fluid: nitrogen
    temperature: 600 K
    velocity: [1 m/s, 0, 0]
  wood:
    type: particles/single
    shape: sphere
    diameter: 5 mm
    material: wood
    temperature: 300 K
    interior: {cells: 8}
    heat_transfer: {correlation: ranz_marshall}
    emissivity: 0.9
    processes:
      - {type: drying/kinetic, moisture: 40 %, pre_exponential: 5.13e10 1/s, activation_energy: 88 kJ/mol}
connections:
  - {from: gas.fluid, to: wood.surroundings}
  - {from: wood.sources, to: gas.sources}
outputs:
  - {type: probe, quantities: [wood.T_centre, wood.moisture, wood.water_mass, wood.evaporated_mass, wood.mass_released,
                               gas.mass_received], every: 1 s}
  - {type: checkpoint, every: 10 s}
