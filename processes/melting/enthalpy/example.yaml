# Example of melting/enthalpy: a 10 mm ice sphere at 263 K melting in a 299 K water stream; the melt and its enthalpy go back to the stream.
flowsheet: example_melting_enthalpy
description: 10 mm ice sphere melting in water at 299.15 K flowing at 6 cm/s (the ice_sphere_melting setup, shrunk)
time: {end: 10 s, coupling: 0.5 s, output_every: 1 s}
components:
  water:
    type: fluid/uniform_stream
    fluid: water
    temperature: 299.15 K
    velocity: [6 cm/s, 0, 0]
  ice:
    type: particles/single
    shape: sphere
    diameter: 10 mm
    material: ice
    temperature: 263.15 K
    interior: {cells: 8}
    time_step: 0.05 s
    emissivity: 0
    heat_transfer: {correlation: whitaker}
    processes:
      - {type: melting/enthalpy, melting_temperature: 273.15 K, latent_heat: 334 kJ/kg, liquid: water}
connections:
  - {from: water.fluid, to: ice.surroundings}
  - {from: ice.sources, to: water.sources}
outputs:
  - {type: probe, quantities: [ice.radius, ice.melted_mass, ice.solid_mass, ice.mass_released, water.mass_received], every: 1 s}
  - {type: checkpoint, every: 5 s}
