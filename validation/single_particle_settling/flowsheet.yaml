# One glass sphere (2500 kg/m3) released at rest in a liquid column (1000 kg/m3) at three
# particle Reynolds numbers: a (1 mm, 0.09 Pa s, Re 0.1), b (2 mm, 0.0195 Pa s, Re 10),
# c (2 mm, 0.0021 Pa s, Re 213). Each column is a cfd/porous_zone one cell across, five
# diameters wide and five high per cell (the fluid cell several particle diameters
# wide, as the unresolved coupling requires), with a particles/bed of one particle: the
# zone gives the particle the drag of Schiller & Naumann at the fluid velocity around it
# and the pressure force (buoyancy) of the shared pressure; the particle gives its drag
# back to the fluid. The particle's volume and forces are spread over the cells by a
# Gaussian kernel as wide as a cell (void_fraction/smoothed, width = cell size), so that
# its porosity and its reaction move smoothly from cell to cell: with the volume split
# only among the cells the sphere overlaps (void_fraction/divided) each crossing of a cell
# face kicks the settling velocity by up to 4 % (README). The coupling interval is below
# a twentieth of each sphere's relaxation time.
flowsheet: single_particle_settling
description: Terminal velocity of single spheres against Schiller-Naumann at Re 0.1, 10 and 200
time: {end: 0.4 s, coupling: 0.05 ms}
components:
  sphere_a:
    type: particles/bed
    time_step: 1e-5 s
    gravity: [0, 0, -9.81 m/s2]
    domain: {min: [0, 0, 0], max: [5 mm, 5 mm, 50 mm]}
    materials:
      glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.3, friction: 0.3}
    walls:
      - {type: box, min: [0, 0, 0], max: [5 mm, 5 mm, 50 mm], material: glass}
    insertion:
      - {type: list, positions: [[2.5 mm, 2.5 mm, 47.5 mm]], diameter: 1 mm, material: glass}
  liquid_a:
    type: cfd/porous_zone
    mesh: {box: {max: [5 mm, 5 mm, 50 mm], cells: [1, 1, 10], names: {zmax: top}}}
    fluid: {density: 1000 kg/m3, viscosity: 0.09 Pa s}
    energy: false
    mode: transient
    time_step: 0.05 ms
    coupling: {void_fraction: {type: void_fraction/smoothed, width: 5 mm}, drag: {type: drag/schiller_naumann}, pressure: shared}
    boundaries:
      top: {type: outlet}
      xmin: {type: wall}
      xmax: {type: wall}
      ymin: {type: wall}
      ymax: {type: wall}
      zmin: {type: wall}
  sphere_b:
    type: particles/bed
    time_step: 1e-5 s
    gravity: [0, 0, -9.81 m/s2]
    domain: {min: [0, 0, 0], max: [10 mm, 10 mm, 100 mm]}
    materials:
      glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.3, friction: 0.3}
    walls:
      - {type: box, min: [0, 0, 0], max: [10 mm, 10 mm, 100 mm], material: glass}
    insertion:
      - {type: list, positions: [[5 mm, 5 mm, 95 mm]], diameter: 2 mm, material: glass}
  liquid_b:
    type: cfd/porous_zone
    mesh: {box: {max: [10 mm, 10 mm, 100 mm], cells: [1, 1, 10], names: {zmax: top}}}
    fluid: {density: 1000 kg/m3, viscosity: 0.0195 Pa s}
    energy: false
    mode: transient
    time_step: 0.5 ms
    coupling: {void_fraction: {type: void_fraction/smoothed, width: 10 mm}, drag: {type: drag/schiller_naumann}, pressure: shared}
    boundaries:
      top: {type: outlet}
      xmin: {type: wall}
      xmax: {type: wall}
      ymin: {type: wall}
      ymax: {type: wall}
      zmin: {type: wall}
  sphere_c:
    type: particles/bed
    time_step: 1e-5 s
    gravity: [0, 0, -9.81 m/s2]
    domain: {min: [0, 0, 0], max: [10 mm, 10 mm, 200 mm]}
    materials:
      glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.3, friction: 0.3}
    walls:
      - {type: box, min: [0, 0, 0], max: [10 mm, 10 mm, 200 mm], material: glass}
    insertion:
      - {type: list, positions: [[5 mm, 5 mm, 195 mm]], diameter: 2 mm, material: glass}
  liquid_c:
    type: cfd/porous_zone
    mesh: {box: {max: [10 mm, 10 mm, 200 mm], cells: [1, 1, 20], names: {zmax: top}}}
    fluid: {density: 1000 kg/m3, viscosity: 0.0021 Pa s}
    energy: false
    mode: transient
    time_step: 0.5 ms
    coupling: {void_fraction: {type: void_fraction/smoothed, width: 10 mm}, drag: {type: drag/schiller_naumann}, pressure: shared}
    boundaries:
      top: {type: outlet}
      xmin: {type: wall}
      xmax: {type: wall}
      ymin: {type: wall}
      ymax: {type: wall}
      zmin: {type: wall}
connections:
  - {from: sphere_a.particles, to: liquid_a.particles, every: 0.05 ms}
  - {from: sphere_b.particles, to: liquid_b.particles, every: 0.5 ms}
  - {from: sphere_c.particles, to: liquid_c.particles, every: 0.5 ms}
outputs:
  - {type: probe, every: 2 ms, quantities: [sphere_a.particle0_vz, sphere_b.particle0_vz, sphere_c.particle0_vz,
                                          sphere_a.particle0_z, sphere_b.particle0_z, sphere_c.particle0_z]}
