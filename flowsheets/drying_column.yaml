# A column of wet beads drying in warm humid air, both halves of XDEM with species: 200
# wood beads of 3 mm with 20 % moisture (particles/bed, resolved interiors with
# drying/kinetic) settle in a 20 x 20 mm column and are held there, while air at 420 K with
# 1 % water vapour by mole flows up through them at 0.3 m/s (cfd/porous_zone on a
# generated box mesh, carrying N2, O2 and H2O). The beads' vapour enters the cells where
# they are (with the weights of the porosity), the gas grows wetter along the bed and
# carries it out: probes y_outlet_H2O and x_outlet_H2O, and the run log's mass balance
# (released, into the cells, out through the outlet). The beads see their cell's water
# vapour. Open fluid.pvd (cell data Y_H2O) and particles.pvd together in ParaView.
#   xdem run flowsheets/drying_column.yaml
flowsheet: drying_column
time: {end: 2 s, coupling: 0.05 s}
components:
  bed:
    type: particles/bed
    time_step: 1e-5 s
    gravity: [0, 0, -9.81 m/s2]
    hold_after: 0.15 s          # settled: from then on the beads stay where they are
    domain: {min: [0, 0, 0], max: [20 mm, 20 mm, 60 mm]}
    contact: {normal: hertz, tangential: history}
    materials:
      wood: {density: 600 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.3, restitution: 0.3, friction: 0.3,
             conductivity: 0.2 W/(m K), heat_capacity: 1500 J/(kg K)}
    walls:
      - {type: box, min: [0, 0, 0], max: [20 mm, 20 mm, 60 mm], material: wood}
    insertion:
      - {type: random, count: 200, region: {min: [0, 0, 0], max: [20 mm, 20 mm, 45 mm]},
         diameter: 3 mm, material: wood, seed: 3}
    thermal: {temperature: 420 K, interior: {cells: 4, processes: [{type: drying/kinetic, moisture: 20 %}]},
              heat_transfer: {correlation: gunn, void_fraction: 0.4}}
  gas:
    type: cfd/porous_zone
    mesh: {box: {max: [20 mm, 20 mm, 60 mm], cells: [4, 4, 12], names: {zmin: inlet, zmax: outlet}}}
    fluid: {name: humid_air, composition: {N2: 0.78, O2: 0.21, H2O: 0.01}}   # mole fractions
    temperature: 420 K
    coupling: {void_fraction: {type: void_fraction/smoothed, width: 3 mm}, drag: {type: drag/beetstra}}
    boundaries:
      inlet: {type: inlet, velocity: [0, 0, 0.3 m/s], temperature: 420 K, composition: {N2: 0.78, O2: 0.21, H2O: 0.01}}
      outlet: {type: outlet}
      xmin: {type: wall}
      xmax: {type: wall}
      ymin: {type: wall}
      ymax: {type: wall}
connections:
  - {from: bed.particles, to: gas.particles}
  - {from: gas.surroundings, to: bed.surroundings}
  - {from: bed.sources, to: gas.sources}
outputs:
  - {type: vtk, every: 0.25 s}
  - {type: probe, every: 0.05 s, quantities: [gas.y_outlet_H2O, gas.x_outlet_H2O, gas.T_outlet, gas.pressure_drop,
                                              gas.mass_released_H2O, gas.mass_out_H2O, bed.mean_temperature]}
  - {type: checkpoint, every: 1 s}
