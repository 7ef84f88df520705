#include "processes/drying/thermal/thermal_drying.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/log.hpp"
#include "particle/process.hpp"
#include "processes/drying/moisture.hpp"
#include "thermo/condensed_phase.hpp"
#include "thermo/constants.hpp"
#include "thermo/gas_mixture.hpp"
#include "thermo/liquid_water.hpp"
#include "thermo/species.hpp"
#include "thermo/water_saturation.hpp"

namespace xdem::processes::drying {
namespace {

constexpr double kGravity = 9.80665;  // m/s2, standard gravity
constexpr const char* kType = "drying/thermal";

// Prefactor of the laminar film-condensation coefficient, h = C [g rho_l (rho_l - rho_v)
// k_l^3 h'_fg / (mu_l dT D)]^(1/4): sphere 0.815 (Dhir & Lienhard 1971), horizontal
// cylinder 0.729 (Nusselt 1916), vertical plate 0.943 (Nusselt 1916, with D the height).
double film_prefactor(particle::Shape s) {
  switch (s) {
    case particle::Shape::Sphere: return 0.815;
    case particle::Shape::Cylinder: return 0.729;
    case particle::Shape::Plate: return 0.943;
  }
  return 0.815;
}

class ThermalDrying final : public MoistureProcess {
 public:
  ThermalDrying(const Parameters& p, const particle::ProcessBuildContext& ctx) : MoistureProcess(p, ctx, kType) {
    condensation_ = p.string("condensation") == "film";
    if (p.given("condensation_coefficient")) {
      if (!condensation_) p.fail("condensation_coefficient", "condensation_coefficient needs condensation: film");
      fixed_coefficient_ = p.quantity("condensation_coefficient");
    }
    if (p.given("pressure")) {
      pressure_ = p.quantity("pressure");
      if (pressure_ < thermo::kWaterSaturationPMin || pressure_ > thermo::kWaterCriticalPressure)
        p.fail("pressure", "pressure " + std::to_string(pressure_) + " Pa is outside the saturation line of water [" +
                               std::to_string(thermo::kWaterSaturationPMin) + ", " +
                               std::to_string(thermo::kWaterCriticalPressure) + "] Pa");
    }
    shape_ = ctx.shape;
    species_db_ = ctx.species;
  }

  std::vector<particle::ProcessProbe> probes() const override { return all_probes(); }
  static std::vector<particle::ProcessProbe> all_probes() {
    auto list = common_probes();
    list.push_back({"condensed_mass", "kg", "steam condensed on the particle since the start"});
    return list;
  }

  void after_heat_step(particle::ProcessContext& ctx, double dt) override {
    begin_update(ctx, dt);
    auto T = ctx.heat.temperature();
    const auto k = ctx.heat.conductivity();
    const std::size_t N = cells_;
    locate_vapour(ctx);
    bool changed = false;
    for (std::size_t p = 0; p < ctx.heat.size(); ++p) {
      const double pressure = pressure_of(ctx, p);
      const double T_sat = saturation_temperature(ctx, p, pressure);
      const std::size_t o = p * N;

      // Condensation on the outer cell from a vapour-laden surroundings.
      const double x_vapour = condensation_ ? vapour_mole_fraction(ctx.environment, p) : 0.0;
      if (x_vapour > 0.0) {
        const std::size_t j = o + N - 1;
        const double p_v = x_vapour * pressure;
        const double T_dew = p_v >= thermo::kWaterSaturationPMin ? (x_vapour >= 1.0 ? T_sat : thermo::water_saturation_temperature(p_v))
                                                                 : -std::numeric_limits<double>::infinity();
        if (T[j] < T_dew) {
          condense(ctx, p, j, T_dew, pressure, dt, k[j], x_vapour);
          changed = true;
        }
      }

      // Evaporation of every wet cell above the saturation temperature.
      for (std::size_t i = 0; i < N; ++i) {
        const std::size_t j = o + i;
        if (now_.w[j] <= 0.0 || T[j] <= T_sat) continue;
        const double V = cell_volume(p, i);
        const double Tj = T[j];
        // the frame's sensible enthalpy above T_sat (rho_s at Tj)
        const double excess = -solids_->frame_enthalpy_change(j, Tj, T_sat) +
                              now_.w[j] * (water_.liquid().enthalpy(Tj) - water_.liquid().enthalpy(T_sat));
        const double L = water_.latent_heat(T_sat);
        const double evaporable = excess / L;  // kg/m3
        double evaporated;
        if (evaporable < now_.w[j]) {
          evaporated = evaporable;
          now_.w[j] -= evaporable;
          T[j] = T_sat;
        } else {
          // The water runs out: what it did not take heats the now dry cell from Tj.
          evaporated = now_.w[j];
          const double dE = now_.w[j] * (water_.h_liquid(Tj) - water_.h_vapour(T_sat));
          now_.w[j] = 0.0;
          T[j] = temperature_after(j, Tj, 0.0, dE);
        }
        record_vapour(ctx, p, evaporated * V, T_sat);
        changed = true;
      }
    }
    end_update(ctx, dt, changed);
  }

 private:
  double pressure_of(const particle::ProcessContext& ctx, std::size_t p) const {
    if (pressure_ > 0.0) return pressure_;
    if (p < ctx.environment.pressure.size()) return ctx.environment.pressure[p];
    fail(ctx, "pressure", p,
         "no surroundings pressure for the saturation temperature: connect the particles' surroundings or give "
         "the process a `pressure`");
  }

  double saturation_temperature(const particle::ProcessContext& ctx, std::size_t p, double pressure) {
    if (pressure == last_pressure_) return last_T_sat_;
    double T_sat = 0.0;
    try {
      T_sat = thermo::water_saturation_temperature(pressure);
    } catch (const std::domain_error& e) {
      fail(ctx, "pressure", p, e.what());
    }
    if (!reported_) {
      std::ostringstream os;
      os.precision(6);
      os << component_ << ": " << kType << ": water evaporates at the saturation temperature " << T_sat << " K ("
         << T_sat - 273.15 << " degC) of " << pressure << " Pa (IAPWS-IF97)";
      log::info(os.str());
      reported_ = true;
    }
    last_pressure_ = pressure;
    last_T_sat_ = T_sat;
    return T_sat;
  }

  // Where the vapour around the particles is read this step: the environment's composition
  // per particle (a CFD zone gives every particle its own), or, from a host that gives a
  // fluid but no composition (reactors/packed_bed), the fluid's own fixed one, so that such
  // hosts condense as they did before compositions were carried per particle.
  void locate_vapour(const particle::ProcessContext& ctx) {
    const particle::ParticleEnvironment& env = ctx.environment;
    h2o_ = kNoVapour;
    fallback_ = {};
    if (env.species.empty()) {
      if (const auto* mixture = dynamic_cast<const thermo::GasMixture*>(env.fluid)) {
        const auto names = mixture->species_names();
        for (std::size_t s = 0; s < names.size(); ++s)
          if (names[s] == "H2O") fallback_ = {mixture->mole_fractions()[s], mixture->mass_fractions()[s], mixture->molar_mass()};
      }
      return;
    }
    if (env.species != species_seen_) {  // molar masses of a new species list, looked up once
      species_seen_ = env.species;
      molar_masses_.assign(env.species.size(), 0.0);
      for (std::size_t s = 0; s < env.species.size(); ++s)
        if (const thermo::Species* sp = species_db_->find(env.species[s])) molar_masses_[s] = sp->molar_mass();
    }
    for (std::size_t s = 0; s < env.species.size(); ++s)
      if (env.species[s] == "H2O") h2o_ = s;
    if (h2o_ == kNoVapour) return;
    for (std::size_t s = 0; s < env.species.size(); ++s)
      if (!(molar_masses_[s] > 0.0))
        fail(ctx, "surroundings", 0,
             "the gas around the particles holds '" + env.species[s] + "', which " + species_db_->file() +
                 " does not know: its molar mass is needed for the vapour's mass fraction");
  }

  // Mole fraction of H2O around particle p (0 without a gas around it); pure steam is 1.
  double vapour_mole_fraction(const particle::ParticleEnvironment& env, std::size_t p) const {
    const double x = h2o_ != kNoVapour ? env.mole_fraction[p * env.species.size() + h2o_] : fallback_.x;
    return x > 1.0 - 1e-12 ? 1.0 : x;
  }

  // Mass fraction of H2O and molar mass of the gas around particle p whose vapour mole
  // fraction is x_vapour (as GasMixture::mole_to_mass computes them); pure steam is 1.
  std::pair<double, double> vapour_mass_fraction(const particle::ParticleEnvironment& env, std::size_t p,
                                                 double x_vapour) const {
    if (h2o_ == kNoVapour) return {x_vapour >= 1.0 ? 1.0 : fallback_.y, fallback_.M};
    const std::size_t S = env.species.size();
    double M = 0.0;
    for (std::size_t s = 0; s < S; ++s) M += env.mole_fraction[p * S + s] * molar_masses_[s];
    const double y = env.mole_fraction[p * S + h2o_] * molar_masses_[h2o_] / M;
    return {x_vapour >= 1.0 ? 1.0 : y, M};
  }

  // Film-condensation coefficient h_c [W/(m2 K)] on particle p at wall temperature T_w.
  double film_coefficient(std::size_t p, double T_dew, double T_w, double pressure, double x_vapour) const {
    if (fixed_coefficient_ > 0.0) return fixed_coefficient_;
    const double dT = T_dew - T_w;
    const double T_film = std::clamp(0.5 * (T_dew + T_w), thermo::LiquidWater::kTMin, 647.0);
    const double rho_l = water_.density_liquid(T_film);
    const double k_l = water_.conductivity_liquid(std::min(T_film, thermo::LiquidWater::kTMax));
    const double mu_l = thermo::LiquidWater::viscosity(T_film);
    const double rho_v = x_vapour * pressure * water_.molar_mass() / (thermo::kGasConstant * T_dew);
    const double h_fg = water_.latent_heat(T_dew) + 0.68 * water_.cp_liquid(T_film) * dT;
    const double D = 2.0 * heat_->radius()[p];
    const double group = kGravity * rho_l * (rho_l - rho_v) * k_l * k_l * k_l * h_fg / (mu_l * dT * D);
    return film_prefactor(shape_) * std::sqrt(std::sqrt(group));
  }

  void condense(particle::ProcessContext& ctx, std::size_t p, std::size_t j, double T_dew, double pressure, double dt,
                double k_cell, double x_vapour) {
    auto T = ctx.heat.temperature();
    const std::size_t i = cells_ - 1;
    const double R = heat_->radius()[p];
    const double V = cell_volume(p, i);
    const double A = particle::particle_surface_area(heat_->shape(), R);
    const double dr = R / static_cast<double>(cells_);
    const double G = k_cell * heat_->grid().surface_conductance_factor() / dr;  // half cell, W/(m2 K)
    const double Tj = T[j];
    const double h_c = film_coefficient(p, T_dew, Tj, pressure, x_vapour);
    const double U = 1.0 / (1.0 / h_c + 1.0 / G);
    const double C = heat_capacity(j, Tj, now_.w[j]) * V;  // J/K
    // Implicit in the cell temperature: E = U A dt (T_dew - T_new), T_new = Tj + E/C.
    const double UAdt = U * A * dt;
    double E = UAdt * (T_dew - Tj) / (1.0 + UAdt / C);
    const double L = water_.latent_heat(Tj);
    const auto [y_vapour, M] = vapour_mass_fraction(ctx.environment, p, x_vapour);
    if (y_vapour < 1.0) {
      // Diffusion of vapour through the non-condensable gas caps the flux (Le = 1).
      const double alpha = p < ctx.environment.alpha.size() ? ctx.environment.alpha[p] : 0.0;
      const double T_inf = p < ctx.environment.temperature.size() ? ctx.environment.temperature[p] : Tj;
      // The gas's cp from the fluid (the environment carries compositions, not properties).
      if (!ctx.environment.fluid) fail(ctx, "surroundings", p, "a gas composition without a fluid for its heat capacity");
      const double cp_g = ctx.environment.fluid->properties(T_inf, pressure).cp;
      const double x_s = thermo::water_saturation_pressure(std::max(Tj, thermo::kWaterSaturationTMin)) / pressure;
      const double M_w = water_.molar_mass();
      const double M_rest = (M - x_vapour * M_w) / (1.0 - x_vapour);
      const double y_s = x_s * M_w / (x_s * M_w + (1.0 - x_s) * M_rest);
      const double m_max = std::max(0.0, A * dt * alpha / cp_g * std::log((1.0 - y_s) / (1.0 - y_vapour)));
      E = std::min(E, m_max * L);
    }
    if (!(E > 0.0)) return;
    const double m = E / L;  // kg condensed
    now_.w[j] += m / V;
    T[j] = temperature_after(j, Tj, now_.w[j], E / V);
    record_vapour(ctx, p, -m, Tj);
  }

  particle::Shape shape_ = particle::Shape::Sphere;
  bool condensation_ = true;
  double fixed_coefficient_ = 0.0;
  double pressure_ = 0.0;  // 0: from the surroundings
  double last_pressure_ = -1.0, last_T_sat_ = 0.0;
  bool reported_ = false;
  // The vapour of this step (locate_vapour()): the position of H2O in the environment's
  // species and their molar masses, or the fluid to read it from when there are none.
  static constexpr std::size_t kNoVapour = static_cast<std::size_t>(-1);
  const thermo::SpeciesDatabase* species_db_ = nullptr;
  std::vector<std::string> species_seen_;
  std::vector<double> molar_masses_;
  std::size_t h2o_ = kNoVapour;
  struct {
    double x = 0.0, y = 0.0, M = 0.0;  // H2O's mole and mass fraction, the gas's molar mass
  } fallback_;
};

}  // namespace
}  // namespace xdem::processes::drying

namespace xdem::plugins {

void register_drying_thermal() {
  using processes::drying::MoistureProcess;
  auto s = std::make_shared<Schema>();
  MoistureProcess::declare_parameters(*s);
  s->choice("condensation", {"film", "none"},
            "film: steam condenses on a surface below its dew point (Nusselt film theory, Dhir & Lienhard 1971); "
            "none: no condensation")
      .defaults("film");
  s->quantity("condensation_coefficient", "W/(m2 K)", "constant condensation coefficient instead of the film theory")
      .positive();
  s->quantity("pressure", "Pa", "pressure that sets the boiling temperature (default: the surroundings' pressure)")
      .positive();
  auto probes = MoistureProcess::common_probes();
  probes.push_back({"condensed_mass", "kg", "steam condensed on the particle since the start"});
  particle::process_registry().add(
      "drying/thermal",
      "Drying limited by heat supply: wet cells above the saturation temperature of water at the surroundings' "
      "pressure (IAPWS-IF97) evaporate their excess enthalpy and stay at T_sat; vapour leaves as H2O with its "
      "enthalpy. Steam condenses on a surface below its dew point (film condensation), so a cold particle in "
      "superheated steam first gains water. Moisture adds water's heat capacity (and optionally conductivity).",
      s,
      [](const Parameters& p, const particle::ProcessBuildContext& ctx) -> std::unique_ptr<particle::Process> {
        return std::make_unique<processes::drying::ThermalDrying>(p, ctx);
      },
      particle::ProcessInfo{probes});
}

}  // namespace xdem::plugins
