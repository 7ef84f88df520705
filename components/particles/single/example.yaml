# Example of particles/single: a 6 mm wood cylinder heated in air by convection (constant alpha) and radiation; the interior resolves centre and surface temperatures.
flowsheet: example_particles_single
description: A 6 mm wood cylinder at 300 K in 600 K air with alpha = 30 W/(m2 K) and radiation
time: {end: 20 s, coupling: 1 s, output_every: 2 s}
components:
  air:
    type: fluid/uniform_stream
    fluid: air
    temperature: 600 K
    velocity: [0.5 m/s, 0, 0]
  rod:
    type: particles/single
    shape: cylinder
    diameter: 6 mm
    material: wood
    temperature: 300 K
    interior: {cells: 8}
    heat_transfer: {correlation: constant, alpha: 30 W/(m2 K)}
    emissivity: 0.9
    time_step: 0.25 s
connections:
  - {from: air.fluid, to: rod.surroundings}
  - {from: rod.sources, to: air.sources}
outputs:
  - {type: vtk, every: 10 s}
  - {type: probe, quantities: [rod.T_centre, rod.T_surface, rod.heat_in, air.heat_received], every: 1 s}
  - {type: checkpoint, every: 10 s}
