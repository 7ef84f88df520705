// particles/bed: a bed of soft spheres simulated with the DEM engine (library/dem): Newton's
// and Euler's equations for every particle (seed paper, "Governing Equations for the
// Particle"), contact forces from composed sub-models (Hertz or linear normal force with
// damping from the restitution, Mindlin tangential spring with history and Coulomb limit,
// constant-torque or elastic-plastic rolling resistance), rigid walls that may translate
// and rotate (a rotating drum), and insertion by random packing, lattice or explicit list
// with size distributions, or during the run by a rate-based inflow into a region. A
// rotary drum (walls: [{type: drum, ...}], dem/drum.hpp: mantle, end plates with openings,
// lifters, inclined, all turning as one) runs continuously: particles past its outlet (or a
// `discharge` plane) are discharged with their residence times (bed_discharge.hpp).
// Particles leaving the domain box are removed, counted and reported with id, position
// and time; a non-finite force stops the run with the particle's id, position and time.
// Optionally (`thermal`) the particles carry
// temperatures, lumped or with each particle's interior resolved by the 1D energy
// equation of library/particle, that exchange heat by contact conduction (seed eq.
// nconduction), radiation with view factors (seed eq. nradiation) and with walls of
// fixed temperature, as surface fluxes of each particle (seed boundary condition Tbc).
// Resolved interiors are hosted by particle::InteriorBatch with the processes of
// thermal.interior (drying, melting, ...), follow particles that arrive and leave, and
// see the fluid of the `surroundings` port (one batched sample at the particles'
// positions, convection by thermal.heat_transfer relative to each particle's velocity);
// what they give the fluid leaves through `sources`, per particle with its position (a
// particle that leaves the domain hands over its last share where it left). The interior
// radius is the DEM radius: a particle whose interior shrinks shrinks in the DEM. The
// `particles` port publishes positions, velocities, radii and ids at each exchange with a
// slot for external forces (drag) that the bed applies from the next exchange on.
// Output: particles_*.vtp with id, material, radius, velocity, angular velocity, force,
// coordination number and, with `thermal`, T_surface and T_centre (lumped: equal; with
// `interior`: the surface and centre temperatures of each particle's interior model);
// walls_*.vtp in the series walls.pvd, at the same times: every wall at its pose as
// polygons (planes clipped to the domain box, or else to the box the finite walls, the
// particles and the inflow regions span; cylinders triangulated; STL meshes as read) with
// cell data wall, name_id (into the field data wall_names), material and, with
// wall_temperatures, temperature (NaN: adiabatic); probes of energies, contact extremes,
// the packing fraction, temperatures and particle 0's motion (the impact benchmarks);
// `profiles`: the radial porosity in a cylinder (dem/analysis.hpp), OUTDIR/<bed>_<name>.csv.
//
//   bed:
//     type: particles/bed
//     time_step: 1e-5 s                  # default: 10 % of the Rayleigh time
//     gravity: [0, 0, -9.81 m/s2]
//     domain: {min: [0, 0, 0], max: [0.1 m, 0.1 m, 0.2 m]}
//     contact: {normal: hertz, tangential: history, rolling: none}
//     materials:
//       glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.3, friction: 0.5}
//     interactions: [{materials: [glass, steel], restitution: 0.5, friction: 0.3}]
//     walls:
//       - {type: box, min: [0, 0, 0], max: [0.1 m, 0.1 m, 0.2 m], material: glass}
//       - {type: cylinder, point: [0, 0, 0], axis: [1, 0, 0], radius: 5 cm, side: inside,
//          angular_velocity: [2 rad/s, 0, 0], material: glass}
//       - {type: mesh, file: funnel.stl, scale: 0.001, material: glass}
//       - {type: drum, point: [0, 0, 0], axis: [1, 0, 0], inclination: 5 degree, radius: 5 cm, length: 25 cm,
//          speed: 40 rpm, outlet: {opening: 3 cm}, lifters: {count: 6, height: 8 mm, thickness: 2 mm}}
//     discharge: [{point: [0.3, 0, 0], normal: [1, 0, 0]}]   # a plane the product leaves through
//     discharge_window: 1 s              # probes discharge_rate, discharge_mass_rate
//     insertion:
//       - {type: random, count: 2000, region: {min: [...], max: [...]}, material: glass, seed: 1,
//          diameter: {distribution: normal, mean: 3 mm, std: 0.3 mm, min: 2 mm, max: 4 mm}}
//       - {type: list, positions: [[0, 0, 0.01]], velocities: [[0, 0, -1 m/s]], diameter: 3 mm, material: glass}
//       - {type: inflow, region: {min: [...], max: [...]}, rate: 2000 1/s, start: 0 s, end: 1 s, every: 100,
//          diameter: 3 mm, material: glass, velocity: [0, 0, -0.5 m/s]}   # during the run
//     neighbour: {skin: 0.3 mm, sort_every: 1}
//     packing_region: {min: [...], max: [...]}      # for the probe packing_fraction
//     profiles: {wall: {type: radial_porosity, point: [0, 0, 0], axis: [0, 0, 1], radius: 5 cm,   # exact porosity
//                       length: [1 cm, 8 cm], bins: 200, diameter: 3 mm}}   # in annuli: output {type: profile}
//     max_initial_overlap: 0                       # fraction of the smaller radius allowed at the start
//     hold_after: 0.3 s                  # settled: particles held in place from then on (heat goes on)
//     thermal: {temperature: 300 K, conduction: true, radiation: false, every: 100,
//               wall_temperatures: {floor: 400 K},  # materials then need conductivity, heat_capacity (emissivity)
//               interior: {cells: 10, material: wood,          # optional: each particle's interior (seed energy equation)
//                          processes: [{type: drying/thermal, moisture: 40 %}]},
//               heat_transfer: {correlation: ranz_marshall}}   # with a connected surroundings port
//   connections: [{from: gas.fluid, to: bed.surroundings}, {from: bed.sources, to: gas.sources}]
#pragma once

namespace xdem::plugins {
void register_particles_bed();
}
