# Example of particles/bed: 20 glass beads settling in a small box (DEM, Hertz with tangential history), and two touching spheres exchanging heat by contact conduction (thermal, lumped).
flowsheet: example_particles_bed
description: 20 beads of 3 mm settling in a 15 mm box; two 10 mm spheres on a plane conducting heat from 400 K to 300 K
time: {end: 0.04 s, coupling: 0.01 s, output_every: 0.01 s}
components:
  beads:
    type: particles/bed
    time_step: 1e-5 s
    gravity: [0, 0, -9.81 m/s2]
    domain: {min: [0, 0, 0], max: [15 mm, 15 mm, 40 mm]}
    contact: {normal: hertz, tangential: history}
    materials:
      glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.3, friction: 0.3}
    walls:
      - {type: box, min: [0, 0, 0], max: [15 mm, 15 mm, 40 mm], material: glass}
    insertion:
      - {type: random, count: 20, region: {min: [0, 0, 0], max: [15 mm, 15 mm, 30 mm]},
         diameter: 3 mm, material: glass, seed: 1}
    neighbour: {skin: 0.6 mm}
  pair:
    type: particles/bed
    time_step: 2e-5 s
    gravity: [0, 0, -9.81 m/s2]
    materials:
      solid: {density: 2500 kg/m3, youngs_modulus: 10 MPa, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5,
              conductivity: 100 W/(m K), heat_capacity: 1 J/(kg K)}
    walls: [{type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: solid, name: floor}]
    insertion:
      # resting positions (Hertz overlaps under the weights, validation/dem_thermal_two_spheres)
      - {type: list, positions: [[0, 0, 0.00498650446242]], diameter: 10 mm, material: solid, temperature: 400 K}
      - {type: list, positions: [[0, 0, 0.0149757930471]], diameter: 10 mm, material: solid, temperature: 300 K}
    max_initial_overlap: 0.01
    thermal: {temperature: 300 K, conduction: true, every: 10}
outputs:
  - {type: vtk, every: 0.02 s}
  - {type: probe, quantities: [beads.count, beads.lost, beads.kinetic_energy, pair.particle0_T, pair.particle1_T,
                               pair.heat_from_walls]}
  - {type: checkpoint, every: 0.02 s}
