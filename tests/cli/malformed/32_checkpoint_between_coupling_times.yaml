# expect: checkpoints are written at coupling times (a restart continues bit for bit from there): every 3 s is not a multiple of time.coupling (2 s)
# at: 11:31
flowsheet: bad
time: {end: 10 s, coupling: 2 s}
components:
  gas: {type: fluid/uniform_stream, fluid: nitrogen, temperature: 800 K}
  wood: {type: particles/single, diameter: 10 mm, material: wood, temperature: 300 K}
connections:
  - {from: gas.fluid, to: wood.surroundings}
outputs:
  - {type: checkpoint, every: 3 s}
