// drying/thermal: drying limited by the heat supply (the "thermal" or heat-sink model used
// by XDEM for biomass above about 100 degC: Peters & Bruch, J. Anal. Appl. Pyrolysis 70
// (2003) 233; Mohseni 2017, seed ref. Mohseni2017). Water evaporates at the LOCAL
// saturation temperature T_sat(p) of the particle's surroundings pressure p (IAPWS-IF97
// region 4, thermo/water_saturation.hpp: 373.12 K at 1 atm, 399.22 K = 126.1 degC at
// 2.4 bar). After each implicit heat step a cell with moisture w > 0 above T_sat gives its
// excess sensible enthalpy to evaporation, m/V = [rho_s (h_s(T) - h_s(T_sat)) +
// w (h_l(T) - h_l(T_sat))] / L(T_sat), and is set back to T_sat (if its water runs out first,
// the rest heats the dry cell); this is the seed's source Q' of eq:energyyy as an exact
// enthalpy update, so a wet region plateaus at T_sat while a front recedes from the
// surface. The vapour leaves as species "H2O" with its enthalpy h_v(T_sat) (ReleasedSources).
// Condensation: in surroundings that contain water vapour (partial pressure p_v = x_H2O p
// with x_H2O each particle's own, from the composition of its surroundings,
// dew point T_dew = T_sat(p_v); pure steam: T_dew = T_sat(p)), a surface cell below T_dew
// condenses vapour. The latent heat reaches the cell centre through the condensate film and
// the outer half cell in series, q = U (T_dew - T_N), 1/U = 1/h_c + dr_half/k; h_c is the
// laminar film-condensation coefficient of Nusselt theory (sphere: Dhir & Lienhard, J. Heat
// Transfer 93 (1971) 97, h = 0.815 [g rho_l (rho_l - rho_v) k_l^3 h'_fg / (mu_l dT D)]^(1/4)
// with h'_fg = h_fg + 0.68 cp_l dT (Rohsenow 1956); horizontal cylinder 0.729; a plate is
// taken as a vertical wall as high as it is thick, 0.943), or a given constant. With
// non-condensable gas the flux is also capped by vapour diffusion to the surface,
// m'' <= (alpha/cp_g) ln((1 - y_s)/(1 - y_inf)) (Spalding's film model with Le = 1). The
// convective heat flux alpha (T_inf - T_s) of the host acts in parallel; the condensation
// update is implicit in the cell temperature (never past T_dew), and the condensed water
// (mass taken from the fluid as negative "H2O" with enthalpy h_v(T_N)) joins the cell's
// moisture, so a particle colder than T_sat in superheated steam first GAINS water, heats
// to T_sat within seconds, and then dries. Use one drying process per particle. YAML:
//
//   processes:
//     - type: drying/thermal
//       moisture: 60 %                     # basis: wet (default) | dry
//       moisture_conductivity: 0.4064e-3 W m2/(K kg)   # wood (Wood Handbook); default 0
//       condensation: film                 # film (default) | none
//       condensation_coefficient: 1e4 W/(m2 K)   # optional, replaces the film correlation
//       pressure: 2.4 bar                  # optional; default: the surroundings' pressure
#pragma once

namespace xdem::plugins {
void register_drying_thermal();
}
