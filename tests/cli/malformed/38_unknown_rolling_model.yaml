# expect: unknown rolling 'espd'; did you mean 'epsd'? valid:
# at: 8:24
flowsheet: bad
time: {end: 1 ms}
components:
  bed:
    type: particles/bed
    contact: {rolling: espd}
    materials: {glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45}}
    insertion: [{type: list, positions: [[0, 0, 0]], diameter: 3 mm, material: glass}]
