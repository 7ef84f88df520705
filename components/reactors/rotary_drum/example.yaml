# Example of reactors/rotary_drum: 40 wet wood beads (5 mm, 30 % moisture) tumbling in an inclined drum of
# 100 mm by 200 mm at 30 rpm, dried by 450 K air flowing counter-current along the axis; the drum wall is
# given once (an anchor, &drum) and the bed takes it by its alias (*drum).
flowsheet: example_rotary_drum
description: wet beads in a rotating drum, hot air as a 1D plug flow along its axis (counter-current)
time: {end: 0.2 s, coupling: 0.02 s, output_every: 0.1 s}
components:
  gas:
    type: reactors/rotary_drum
    # the drum wall, given once: the bed below takes it whole (*drum), the gas its axis and size
    drum: &drum {type: drum, point: [0, 0, 0], axis: [1, 0, 0], inclination: 5 degree, radius: 50 mm,
                 length: 200 mm, speed: 30 rpm, material: wood}
    cells: 10
    fluid: {name: humid_air, composition: {N2: 0.78, O2: 0.21, H2O: 0.01}}
    inlet: {mass_flow: 1 g/s, temperature: 450 K}
    flow: counter_current
    wall: {heat_transfer_coefficient: 5 W/(m2 K), ambient_temperature: 300 K}
  bed:
    type: particles/bed
    time_step: 2e-5 s
    gravity: [0, 0, -9.81 m/s2]
    domain: {min: [-15 mm, -55 mm, -80 mm], max: [230 mm, 55 mm, 60 mm]}
    contact: {normal: hertz, tangential: history}
    materials:
      wood: {density: 600 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.3, restitution: 0.3, friction: 0.3,
             conductivity: 0.2 W/(m K), heat_capacity: 1500 J/(kg K)}
    walls: [*drum]
    insertion:
      - {type: random, count: 40, region: {min: [20 mm, -25 mm, -33 mm], max: [180 mm, 25 mm, -5 mm]},
         diameter: 5 mm, material: wood, seed: 2}
    thermal: {temperature: 300 K, interior: {cells: 4, processes: [{type: drying/kinetic, moisture: 30 %}]},
              heat_transfer: {correlation: ranz_marshall}}
connections:
  - {from: bed.particles, to: gas.particles}
  - {from: gas.surroundings, to: bed.surroundings}
  - {from: bed.sources, to: gas.sources}
outputs:
  - {type: probe, quantities: [gas.T_out, gas.humidity_out, gas.y_out_H2O, gas.water_received, gas.water_into_gas,
                               gas.water_balance, gas.heat_received, gas.heat_into_gas, gas.energy_balance]}
  - {type: profile, every: 0.1 s}
  - {type: checkpoint, every: 0.1 s}
