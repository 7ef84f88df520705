# A continuous rotary drum (particles/bed, the DEM engine; the DEM side of a rotary drier):
# glass beads of 5 mm fed at 150 per second into the upper (inlet) end of a drum of 100 mm
# diameter and 200 mm length, inclined by 10 degrees and turning at 50 rpm (Froude number
# w^2 R / g = 0.14), with six flights of 8 mm and an annular weir of 10 mm at the outlet.
# The flights lift the beads and drop them as a curtain; the tilt moves every fall and
# every avalanche a little towards the outlet, over whose weir the bed spills and leaves.
# The drum is generated as walls that turn as one (walls: [{type: drum, ...}], dem/drum.hpp):
# mantle, a closed inlet plate, the outlet ring and the flights. A bead is discharged once
# it lies wholly past the outlet plane, and its residence time (discharge minus insertion
# time) is recorded: the bed holds about 325 beads from about 5 s on, when the discharge rate
# matches the feed (150 1/s). The 10 s here take about 35 s on one core; for longer:
#   xdem run flowsheets/rotary_drum_continuous.yaml --set time.end=30 --threads 4
# Output: particles.pvd (with insertion_time: colour by it to see the age of the bed) and
# walls.pvd every 0.1 s; probes.csv: held count and mass, fed, discharged, discharge rates
# over the last second, mean residence time; drum_residence_times.csv: one row per
# discharged bead (the residence time distribution), rewritten every second; the
# end-of-run summary gives the balance fed = held + discharged + lost and the
# distribution's moments and histogram.
# A sanity check, not a validation: the mean residence time of bare kilns by Sullivan,
# Maier & Ralston (1927, U.S. Bureau of Mines Tech. Paper 384; correlation),
# tau = 1.77 (L/D) sqrt(beta) / (alpha N) min with beta the angle of repose and alpha the
# inclination in degrees, N in rpm: 2.3 s for beta = 30 degrees; for flighted driers
# without gas flow Friedman & Marshall (1949, Chem. Eng. Prog. 45:482; correlation),
# tau = 0.23 (L/D) / (S N^0.9) min with S = tan(alpha): 4.6 s. This run: the beads fed
# between 4 and 5.5 s (all of them discharged by 10 s) stayed 2.14 s on average (std
# 0.53 s), 8 % below Sullivan's value (with an assumed, not measured, beta of 30 degrees;
# 25 to 35 degrees give 2.1 to 2.5 s); the hold-up over the feed rate (Little's law) is
# 327 / 150 1/s = 2.2 s. See docs/user_guide.md ("Rotary drums").
flowsheet: rotary_drum_continuous
description: glass beads fed into an inclined rotating drum with flights and discharged over its outlet weir (DEM, residence times)
time: {end: 10 s, output_every: 0.1 s}
components:
  drum:
    type: particles/bed
    time_step: 2e-5 s
    gravity: [0, 0, -9.81 m/s2]
    domain: {min: [-15 mm, -55 mm, -100 mm], max: [240 mm, 55 mm, 60 mm]}
    contact: {normal: hertz, tangential: history, rolling: constant_torque}
    materials:
      glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.5, friction: 0.5,
              rolling_friction: 0.05}
    walls:
      - {type: drum, name: drum, point: [0, 0, 0], axis: [1, 0, 0], inclination: 10 degree, radius: 50 mm,
         length: 200 mm, speed: 50 rpm, outlet: {opening: 40 mm},
         lifters: {count: 6, height: 8 mm, thickness: 2 mm}, material: glass}
    insertion:
      - {type: inflow, rate: 150 1/s, every: 250, seed: 3, material: glass, diameter: 5 mm,
         velocity: [0.2 m/s, 0, -0.2 m/s], region: {min: [8 mm, -20 mm, -10 mm], max: [40 mm, 20 mm, 20 mm]}}
    discharge_window: 1 s
outputs:
  - {type: vtk, every: 0.1 s}
  - {type: probe, every: 0.05 s,
     quantities: [drum.count, drum.held_mass, drum.fed, drum.discharged, drum.discharged_mass, drum.discharge_rate,
                  drum.discharge_mass_rate, drum.mean_residence_time, drum.lost, drum.kinetic_energy]}
  - {type: profile, every: 1 s}
  - {type: checkpoint, every: 5 s}
