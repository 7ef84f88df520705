# expect: unknown twisting 'marshall'; valid: 'none'
# at: 8:25
flowsheet: bad
time: {end: 1 ms}
components:
  bed:
    type: particles/bed
    contact: {twisting: marshall}
    materials: {glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45}}
    insertion: [{type: list, positions: [[0, 0, 0]], diameter: 3 mm, material: glass}]
