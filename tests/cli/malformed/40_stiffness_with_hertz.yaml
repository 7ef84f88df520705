# expect: 'stiffness' is a parameter of the normal model 'linear', but this contact uses normal: hertz
# at: 8:30
flowsheet: bad
time: {end: 1 ms}
components:
  bed:
    type: particles/bed
    contact: {normal: hertz, stiffness: 1e5 N/m}
    materials: {glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45}}
    insertion: [{type: list, positions: [[0, 0, 0]], diameter: 3 mm, material: glass}]
