# expect: pyrolysis/single_rate declares the solid species 'char' with the material 'char', but char/oxidation_gasification, listed before it, declared it with the material 'wood'
# at: 17:9
flowsheet: bad
time: {end: 1 s}
components:
  air: {type: fluid/uniform_stream, fluid: air, temperature: 1000 K, velocity: [1 m/s, 0, 0]}
  wood:
    type: particles/single
    diameter: 10 mm
    material: wood
    temperature: 300 K
    interior: {cells: 5}
    heat_transfer: {correlation: ranz_marshall}
    processes:
      - {type: char/oxidation_gasification, O2_fraction: 0.21, oxidation_pre_exponential: 1 1/s,
         oxidation_activation_energy: 50 kJ/mol}
      - type: pyrolysis/single_rate
        char_yield: 25 %
connections:
  - {from: air.fluid, to: wood.surroundings}
