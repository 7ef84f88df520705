# expect: hands over extensive quantities (heat, mass) and already feeds the connection at
# at: 12:12
flowsheet: bad
time: {end: 10 s, output_every: 1 s}
components:
  gas: {type: fluid/uniform_stream, fluid: nitrogen, temperature: 800 K}
  tally: {type: fluid/uniform_stream, fluid: nitrogen, temperature: 800 K}
  wood: {type: particles/single, diameter: 10 mm, material: wood, temperature: 300 K}
connections:
  - {from: gas.fluid, to: wood.surroundings}
  - {from: wood.sources, to: gas.sources}
  - {from: wood.sources, to: tally.sources}
