# Example of fluid/uniform_stream: a hot nitrogen stream heats two small spheres and tallies the heat they take (heat_received = -(heat into the particles)).
flowsheet: example_uniform_stream
description: Two 4 mm wood spheres in a 700 K nitrogen stream at 1 m/s; the stream closes the energy balance
time: {end: 10 s, coupling: 0.5 s, output_every: 1 s}
components:
  gas:
    type: fluid/uniform_stream
    fluid: nitrogen
    temperature: 700 K
    pressure: 1 atm
    velocity: [1 m/s, 0, 0]
    radiation_temperature: 700 K
  spheres:
    type: particles/single
    shape: sphere
    diameter: 4 mm
    material: wood
    temperature: 300 K
    positions: [[0, 0, 0], [10 mm, 0, 0]]
    interior: {cells: 6}
    heat_transfer: {correlation: ranz_marshall}
    emissivity: 0.9
connections:
  - {from: gas.fluid, to: spheres.surroundings}
  - {from: spheres.sources, to: gas.sources}
outputs:
  - {type: probe, quantities: [gas.heat_received, spheres.heat_in, spheres.T_centre], every: 1 s}
  - {type: checkpoint, every: 5 s}
