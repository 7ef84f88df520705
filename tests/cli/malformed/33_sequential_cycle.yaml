# expect: sequential connections form a cycle (gas.fluid -> wood.surroundings, wood.sources -> gas.sources)
# at: 10:5
flowsheet: bad
time: {end: 10 s, coupling: 1 s}
components:
  gas: {type: fluid/uniform_stream, fluid: nitrogen, temperature: 800 K}
  wood: {type: particles/single, diameter: 10 mm, material: wood, temperature: 300 K}
connections:
  - {from: gas.fluid, to: wood.surroundings, order: sequential}
  - {from: wood.sources, to: gas.sources, order: sequential}
