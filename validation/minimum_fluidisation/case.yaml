case: minimum_fluidisation
title: "Pressure drop against superficial velocity through the minimum fluidisation of a DEM bed of 2000 spheres"
reference:
  kind: analytic
  source: "force balance: the weight of the particles less their buoyancy over the column's cross-section (make_reference.py)"
  file: data/weight_per_area.csv
flowsheet: flowsheet.yaml
# The superficial velocity from the inlet's mass flow, the bed's frictional pressure drop
# (inlet less outlet pressure less the weight of the air in the column, 0.15 m of it), and
# Ergun's friction factor and modified Reynolds number from the probes of the fixed bed's
# core, as in ergun_packed_bed.
derived:
  - {name: U_inlet, unit: m/s, value: "-air.mass_flow_inlet / (air.density_bed * 9e-4)"}
  - {name: pressure_drop, unit: Pa, value: "air.pressure_drop - air.density_bed * 9.81 * 0.15"}
  - {name: Re_modified, unit: "1",
     value: "air.density_bed * air.superficial_velocity_bed * bed.sauter_diameter / (air.viscosity * (1 - air.porosity_bed))"}
  - {name: friction_factor, unit: "1",
     value: "air.pressure_gradient_bed * bed.sauter_diameter * air.porosity_bed^3 / (air.density_bed * air.superficial_velocity_bed^2 * (1 - air.porosity_bed))"}
comparisons:
  # Fixed bed: 0.1 ... 0.8 U_mf (Re' 40 ... 390), the issue's "rises along Ergun" at
  # ergun_packed_bed's tolerance.
  - {name: "fixed bed: friction factor (Ergun)", simulated: friction_factor, reference: friction_factor,
     reference_file: ../ergun_packed_bed/data/ergun.csv, kind: correlation, x: Re_modified, after: 0.35 s,
     from: 40, to: 390, points: simulated, metric: max_rel_error, tolerance: 0.05, scale: loglog, figure: ergun}
  # Fluidised, 1.15 U_mf ... 2 m/s: the mean level of the fluctuating drop against the
  # weight per area, the issue's 3 %.
  - {name: "fluidised: pressure drop against weight / area", simulated: pressure_drop, reference: pressure_drop,
     x: U_inlet, after: 0.3 s, from: 1.64 m/s, points: simulated, metric: mean_rel_error, tolerance: 0.03,
     figure: pressure_drop}
  # The knee: the velocity at which the drop first reaches the weight per area, against
  # Wen & Yu's U_mf, the issue's 10 %.
  - {name: "knee against U_mf of Wen & Yu", simulated: pressure_drop, reference: pressure_drop,
     reference_file: data/minimum_fluidisation.csv, kind: correlation, x: U_inlet, after: 0.3 s,
     metric: x_at_reference_y, tolerance: 0.1, figure: pressure_drop}
