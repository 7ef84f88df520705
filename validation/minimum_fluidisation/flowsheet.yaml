# Minimum fluidisation of a DEM bed: 2000 glass spheres of 3 mm (2500 kg/m3) poured into a
# 30 x 30 mm column settle (0 ... 0.3 s); then air (1.2 kg/m3, 1.8e-5 Pa s) flows up
# through them, its superficial velocity ramped linearly from 0 to 1.8 m/s (0.3 ... 1.65 s,
# 1.33 m/s per s: 2.7 mm/s per coupling interval), then held at 1.8 m/s (1.27 U_mf of Wen &
# Yu) to 2.4 s. The pressure drop rises along Ergun while the bed is fixed, and levels at
# the bed's weight per area once it is fluidised; the hold gives its mean level. The
# zone's probes over the cell zone `bed` (6 ... 42 mm: two diameters above the floor, the
# fixed bed's core) give Ergun's friction factor in the fixed bed.
flowsheet: minimum_fluidisation
description: Pressure drop against superficial velocity through the minimum fluidisation of a DEM bed
time: {end: 2.4 s, coupling: 2 ms}
components:
  bed:
    type: particles/bed
    time_step: 1e-5 s
    gravity: [0, 0, -9.81 m/s2]
    domain: {min: [0, 0, 0], max: [30 mm, 30 mm, 150 mm]}
    contact: {normal: hertz, tangential: history}
    materials:
      glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.3, friction: 0.3}
      wall: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.3, friction: 0}
    # Frictionless walls: Wen & Yu's correlation is for beds wide enough that the walls
    # carry none of the weight; ten diameters across, walls with friction 0.3 hold part of
    # it (Janssen) and push the knee up.
    interactions:
      - {materials: [glass, wall], friction: 0}
    walls:
      - {type: box, min: [0, 0, 0], max: [30 mm, 30 mm, 150 mm], material: wall}
    insertion:
      - {type: random, count: 2000, region: {min: [0, 0, 0], max: [30 mm, 30 mm, 145 mm]},
         diameter: 3 mm, material: glass, seed: 11}
    neighbour: {skin: 0.6 mm}
  air:
    type: cfd/porous_zone
    mesh:
      box: {max: [30 mm, 30 mm, 150 mm], cells: [2, 2, 25], names: {zmin: inlet, zmax: outlet}}
      zones: {bed: {min: [0, 0, 6 mm], max: [30 mm, 30 mm, 42 mm]}}
    fluid: {density: 1.2 kg/m3, viscosity: 1.8e-5 Pa s}
    energy: false
    mode: transient
    time_step: 1 ms
    coupling: {void_fraction: {type: void_fraction/divided}, drag: {type: drag/gidaspow}}
    boundaries:
      inlet: {type: inlet, velocity: [0, 0, 1.8 m/s], velocity_schedule: [[0.3 s, 0], [1.65 s, 1]]}
      outlet: {type: outlet}
      xmin: {type: symmetry}
      xmax: {type: symmetry}
      ymin: {type: symmetry}
      ymax: {type: symmetry}
connections:
  - {from: bed.particles, to: air.particles}
outputs:
  - {type: vtk, every: 0.1 s}
  - {type: probe, every: 0.004 s,
     quantities: [air.pressure_drop, air.mass_flow_inlet, air.porosity_bed, air.superficial_velocity_bed,
                  air.pressure_gradient_bed, air.density_bed, air.viscosity, bed.sauter_diameter, bed.mean_height,
                  bed.kinetic_energy, bed.count, bed.fluid_force_z]}
