# expect: char/oxidation_gasification needs the solid species 'coal', which the particle material 'wood' does not have
# expect: the store holds: water (drying/thermal)
# at: 17:105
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
      - {type: drying/thermal, moisture: 20 %}
      - {type: char/oxidation_gasification, O2_fraction: 0.21, oxidation_pre_exponential: 1 1/s, solid: coal,
         oxidation_activation_energy: 50 kJ/mol}
connections:
  - {from: air.fluid, to: wood.surroundings}
