# Example of drying/thermal: a wet 5 mm wood sphere in superheated steam at 2.4 bar first gains water by condensation, then dries at T_sat(2.4 bar) = 399 K.
flowsheet: example_drying_thermal
description: 5 mm wood sphere, 50 % moisture (wet basis), 20 degC, in steam at 170 degC, 2.4 bar, 2.7 m/s
time: {end: 20 s, coupling: 1 s, output_every: 1 s}
components:
  steam:
    type: fluid/uniform_stream
    fluid: steam
    temperature: 170 degC
    pressure: 2.4 bar
    velocity: [2.7 m/s, 0, 0]
  wood:
    type: particles/single
    shape: sphere
    diameter: 5 mm
    material: wood
    temperature: 20 degC
    interior: {cells: 8}
    heat_transfer: {correlation: whitaker}
    emissivity: 0.9
    processes:
      - {type: drying/thermal, moisture: 50 %, basis: wet, moisture_conductivity: 0.4064e-3 W m2/(K kg), condensation: film}
connections:
  - {from: steam.fluid, to: wood.surroundings}
  - {from: wood.sources, to: steam.sources}
outputs:
  - {type: probe, quantities: [wood.T_centre, wood.T_surface, wood.moisture, wood.water_mass, wood.evaporated_mass,
                               wood.condensed_mass, wood.mass_released, steam.mass_received], every: 1 s}
  - {type: checkpoint, every: 10 s}
