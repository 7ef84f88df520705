# Validation flowsheet packed_bed_regenerator (see README.md): three packed beds, each a
# particles/bed settled under gravity and then held in place (hold_after), in a column of
# one cfd/porous_zone cell across (plug flow: symmetry sides) through which gas at 0.3 m/s
# superficial flows up from t = 0; at t = 0.5 s the inlet gas turns hot (300 -> 400 K,
# temperature_start). Constant gas properties, no contact conduction between the particles
# (Schumann's model has no axial conduction); the gas conducts (k = 0.026 W/(m K), axial
# Peclet numbers about 700 and 3400, see README). The beds:
#   bed_small            1200 alumina spheres of 2 mm (Bi = 0.006) in a 20 x 20 mm column;
#   bed_large_lumped     700 spheres of 6 mm with k = 100 W/(m K) (Bi = 0.003: lumped);
#   bed_large_resolved   the same 700 spheres (same packing) with k = 0.3 W/(m K) (Bi = 0.95),
#                        10 radial cells.
flowsheet: packed_bed_regenerator
description: Hot gas into cold packed beds against Schumann (1929)
time: {end: 500 s, coupling: 0.05 s}
components:
  bed_small:
    type: particles/bed
    time_step: 1e-5 s
    gravity: [0, 0, -9.81 m/s2]
    domain: {min: [0, 0, 0], max: [20 mm, 20 mm, 60 mm]}
    contact: {normal: hertz, tangential: history}
    materials:
      alumina: {density: 3900 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.3, friction: 0.3,
                conductivity: 30 W/(m K), heat_capacity: 880 J/(kg K)}
    walls:
      - {type: box, min: [0, 0, 0], max: [20 mm, 20 mm, 60 mm], material: alumina}
    insertion:
      - {type: random, count: 1200, region: {min: [0, 0, 0], max: [20 mm, 20 mm, 55 mm]},
         diameter: 2 mm, material: alumina, seed: 1}
    packing_region: {min: [0, 0, 0], max: [20 mm, 20 mm, 18 mm]}
    hold_after: 0.45 s
    thermal: {temperature: 300 K, conduction: false, interior: {cells: 3},
              heat_transfer: {correlation: gunn, void_fraction: 0.4342}}
  gas_small:
    type: cfd/porous_zone
    mesh: {box: {max: [20 mm, 20 mm, 60 mm], cells: [1, 1, 120], names: {zmin: inlet, zmax: outlet}}}
    fluid: {density: 1.2 kg/m3, viscosity: 1.8e-5 Pa s, heat_capacity: 1005 J/(kg K), conductivity: 0.026 W/(m K)}
    temperature: 300 K
    mode: transient
    time_step: 0.05 s
    boundaries:
      inlet: {type: inlet, velocity: [0, 0, 0.3 m/s], temperature: 400 K, temperature_start: 0.5 s}
      outlet: {type: outlet}
      xmin: {type: symmetry}
      xmax: {type: symmetry}
      ymin: {type: symmetry}
      ymax: {type: symmetry}
  bed_large_lumped:
    type: particles/bed
    time_step: 2e-5 s
    gravity: [0, 0, -9.81 m/s2]
    domain: {min: [0, 0, 0], max: [36 mm, 36 mm, 320 mm]}
    contact: {normal: hertz, tangential: history}
    materials:
      ceramic_conducting: {density: 2000 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.3, friction: 0.3,
                conductivity: 100 W/(m K), heat_capacity: 700 J/(kg K)}
    walls:
      - {type: box, min: [0, 0, 0], max: [36 mm, 36 mm, 320 mm], material: ceramic_conducting}
    insertion:
      - {type: random, count: 700, region: {min: [0, 0, 0], max: [36 mm, 36 mm, 310 mm]},
         diameter: 6 mm, material: ceramic_conducting, seed: 2}
    packing_region: {min: [0, 0, 0], max: [36 mm, 36 mm, 100 mm]}
    hold_after: 0.45 s
    thermal: {temperature: 300 K, conduction: false, interior: {cells: 3},
              heat_transfer: {correlation: gunn, void_fraction: 0.4442}}
  gas_large_lumped:
    type: cfd/porous_zone
    mesh: {box: {max: [36 mm, 36 mm, 320 mm], cells: [1, 1, 160], names: {zmin: inlet, zmax: outlet}}}
    fluid: {density: 1.2 kg/m3, viscosity: 1.8e-5 Pa s, heat_capacity: 1005 J/(kg K), conductivity: 0.026 W/(m K)}
    temperature: 300 K
    mode: transient
    time_step: 0.05 s
    boundaries:
      inlet: {type: inlet, velocity: [0, 0, 0.3 m/s], temperature: 400 K, temperature_start: 0.5 s}
      outlet: {type: outlet}
      xmin: {type: symmetry}
      xmax: {type: symmetry}
      ymin: {type: symmetry}
      ymax: {type: symmetry}
  bed_large_resolved:
    type: particles/bed
    time_step: 2e-5 s
    gravity: [0, 0, -9.81 m/s2]
    domain: {min: [0, 0, 0], max: [36 mm, 36 mm, 320 mm]}
    contact: {normal: hertz, tangential: history}
    materials:
      ceramic: {density: 2000 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.3, friction: 0.3,
                conductivity: 0.3 W/(m K), heat_capacity: 700 J/(kg K)}
    walls:
      - {type: box, min: [0, 0, 0], max: [36 mm, 36 mm, 320 mm], material: ceramic}
    insertion:
      - {type: random, count: 700, region: {min: [0, 0, 0], max: [36 mm, 36 mm, 310 mm]},
         diameter: 6 mm, material: ceramic, seed: 2}
    packing_region: {min: [0, 0, 0], max: [36 mm, 36 mm, 100 mm]}
    hold_after: 0.45 s
    thermal: {temperature: 300 K, conduction: false, interior: {cells: 10},
              heat_transfer: {correlation: gunn, void_fraction: 0.4442}}
  gas_large_resolved:
    type: cfd/porous_zone
    mesh: {box: {max: [36 mm, 36 mm, 320 mm], cells: [1, 1, 160], names: {zmin: inlet, zmax: outlet}}}
    fluid: {density: 1.2 kg/m3, viscosity: 1.8e-5 Pa s, heat_capacity: 1005 J/(kg K), conductivity: 0.026 W/(m K)}
    temperature: 300 K
    mode: transient
    time_step: 0.05 s
    boundaries:
      inlet: {type: inlet, velocity: [0, 0, 0.3 m/s], temperature: 400 K, temperature_start: 0.5 s}
      outlet: {type: outlet}
      xmin: {type: symmetry}
      xmax: {type: symmetry}
      ymin: {type: symmetry}
      ymax: {type: symmetry}
connections:
  - {from: bed_small.particles, to: gas_small.particles}
  - {from: gas_small.surroundings, to: bed_small.surroundings}
  - {from: bed_small.sources, to: gas_small.sources}
  - {from: bed_large_lumped.particles, to: gas_large_lumped.particles}
  - {from: gas_large_lumped.surroundings, to: bed_large_lumped.surroundings}
  - {from: bed_large_lumped.sources, to: gas_large_lumped.sources}
  - {from: bed_large_resolved.particles, to: gas_large_resolved.particles}
  - {from: gas_large_resolved.surroundings, to: bed_large_resolved.surroundings}
  - {from: bed_large_resolved.sources, to: gas_large_resolved.sources}
outputs:
  - {type: probe, every: 1 s, quantities: [gas_small.T_outlet, bed_small.packing_fraction, bed_small.mean_temperature, gas_large_lumped.T_outlet, bed_large_lumped.packing_fraction, bed_large_lumped.mean_temperature, gas_large_resolved.T_outlet, bed_large_resolved.packing_fraction, bed_large_resolved.mean_temperature]}
