case: single_particle_settling
title: "One sphere settling in a liquid column reaches the terminal velocity of Schiller-Naumann at Re_p 0.1, 10 and 213"
reference:
  kind: correlation
  source: "Schiller & Naumann, Z. Ver. Dtsch. Ing. 77 (1933) 318-320: C_D = 24/Re (1 + 0.15 Re^0.687); Newton's law of the sphere with buoyancy and that drag, no added mass, integrated by RK4 (make_reference.py)"
  file: data/settling_a.csv
flowsheet: flowsheet.yaml
# From the time the reference is within 0.1 % of its terminal velocity on (the transient
# depends on the added mass and history forces, which neither model has): the issue's 2 %.
comparisons:
  - {name: "a: 1 mm, Re 0.1", simulated: sphere_a.particle0_vz, reference: vz, metric: max_rel_error, tolerance: 0.02, figure: velocity}
  - {name: "b: 2 mm, Re 10", simulated: sphere_b.particle0_vz, reference: vz, reference_file: data/settling_b.csv, metric: max_rel_error, tolerance: 0.02, figure: velocity}
  - {name: "c: 2 mm, Re 213", simulated: sphere_c.particle0_vz, reference: vz, reference_file: data/settling_c.csv, metric: max_rel_error, tolerance: 0.02, figure: velocity}
