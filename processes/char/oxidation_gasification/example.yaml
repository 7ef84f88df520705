# Example of char/oxidation_gasification: a 6 mm char sphere gasified by CO2 at 1100 K shrinks at constant char density (rate constants for the example only, not from a source).
flowsheet: example_char_oxidation_gasification
description: 6 mm char sphere at 1100 K in N2/CO2 (50/50) at 1 m/s, C + CO2 -> 2 CO, shrinking at constant density
time: {end: 10 s, coupling: 1 s, output_every: 1 s}
components:
  gas:
    type: fluid/uniform_stream
    fluid: flue
    composition: {N2: 0.5, CO2: 0.5}
    temperature: 1100 K
    velocity: [1 m/s, 0, 0]
  char:
    type: particles/single
    shape: sphere
    diameter: 6 mm
    material: char
    temperature: 1100 K
    interior: {cells: 6}
    heat_transfer: {correlation: ranz_marshall}
    processes:
      - type: char/oxidation_gasification
        shrinking: constant_density
        CO2_fraction: 0.5
        co2_pre_exponential: 2.2e8 1/s
        co2_activation_energy: 200 kJ/mol
connections:
  - {from: gas.fluid, to: char.surroundings}
  - {from: char.sources, to: gas.sources}
outputs:
  - {type: probe, quantities: [char.radius, char.char_mass, char.char_conversion, char.T_centre, char.mass_released,
                               gas.mass_received], every: 1 s}
  - {type: checkpoint, every: 5 s}
