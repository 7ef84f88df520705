# expect: 'rolling_damping' is a parameter of the rolling model 'epsd', but this contact uses rolling: constant_torque
# at: 8:41
flowsheet: bad
time: {end: 1 ms}
components:
  bed:
    type: particles/bed
    contact: {rolling: constant_torque, rolling_damping: 0.3}
    materials: {glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45}}
    insertion: [{type: list, positions: [[0, 0, 0]], diameter: 3 mm, material: glass}]
