// reactors/rotary_drum: the gas of a rotary drum as a 1D plug flow along its axis, the gas
// half of a drier or a kiln whose bed is a particles/bed with a drum wall (dem/drum.hpp).
// The drum of radius R and length L (the bed's wall: point at the inlet plate, axis towards
// the outlet, inclination against gravity) is cut into `cells` along its axis; the gas
// enters at the feed end (co_current) or the discharge end (counter_current) with a mass
// flow or a superficial velocity. Per coupling interval dt each cell j, in the direction of
// the gas, takes the heat Q_j [J] and the species masses S_kj [kg] the particles whose
// centres lie in it gave over the last interval (the `sources` port), and balances its gas
// quasi-steadily (a tank in series):
//   m_k,out = m_k,in + S_kj / dt,
//   sum_k m_k,out h_k(T_j) = sum_k m_k,in h_k(T_up) + Q_j / dt - G_j (T_j - T*_j) - h_w A_w (T_j - T_amb),
// with absolute enthalpies (formation included) from the NASA-7 data of the thermo module:
// the released vapour brings its enthalpy at the particles' surface temperature in Q (what
// the particles booked). The particles computed Q with the gas at T*; the cell takes the
// exchange implicitly with their conductance G and hands the linearised part back to them
// (coupling/linearised_heat.hpp, as cfd/porous_zone does), so gas and particles book the
// same heat. The particles see (`surroundings`) their cell's T, composition, pressure, and
// the interstitial velocity m / (rho A eps) along the axis, eps the cell's porosity (one
// minus the particles' volume in it, from the `particles` port, over the cell's). Ports and
// connections as cfd/porous_zone's, so a flowsheet swaps one for the other:
//
//   gas:
//     type: reactors/rotary_drum
//     drum: &drum {type: drum, point: [0, 0, 0], axis: [1, 0, 0], inclination: 3 degree, radius: 5 cm,
//                  length: 30 cm, speed: 20 rpm, material: steel}   # the bed's wall, given once
//     cells: 15
//     fluid: {name: humid_air, composition: {N2: 0.78, O2: 0.21, H2O: 0.01}}
//     inlet: {mass_flow: 2 g/s, temperature: 450 K}   # or superficial_velocity: 0.5 m/s; composition: {...}
//     flow: counter_current           # or co_current
//     pressure: 1 atm
//     wall: {heat_transfer_coefficient: 5 W/(m2 K), ambient_temperature: 300 K}   # optional heat loss
//   bed:
//     type: particles/bed
//     walls: [*drum]                  # (keys of the wall the gas does not use are ignored by it)
//   connections:
//     - {from: bed.particles, to: gas.particles}
//     - {from: gas.surroundings, to: bed.surroundings}
//     - {from: bed.sources, to: gas.sources}
#pragma once

namespace xdem::plugins {
void register_reactors_rotary_drum();
}
