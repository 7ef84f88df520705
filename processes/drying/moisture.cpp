#include "processes/drying/moisture.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/log.hpp"
#include "thermo/condensed_phase.hpp"
#include "thermo/species.hpp"

namespace xdem::processes::drying {
namespace {

constexpr double kStateMagic = 4.7301e7;  // tags a drying state vector
constexpr double kStateVersion = 1.0;
constexpr std::size_t kStateHeader = 5;

std::string format(double v, int digits = 4) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

}  // namespace

WaterData::WaterData(const thermo::CondensedPhase& liquid, const thermo::Species& vapour)
    : liquid_(&liquid), vapour_(&vapour), molar_mass_(vapour.molar_mass()) {
  h_formation_ = *liquid.formation_enthalpy() / molar_mass_;
}

double WaterData::h_liquid(double T) const { return h_formation_ + liquid_->enthalpy(T); }
double WaterData::h_vapour(double T) const { return vapour_->h_mass(T); }
double WaterData::cp_liquid(double T) const { return liquid_->cp(T); }
double WaterData::density_liquid(double T) const { return liquid_->density(T); }
double WaterData::conductivity_liquid(double T) const { return liquid_->conductivity(T); }

void check_moisture(const Parameters& p, double fraction, MoistureBasis basis) {
  if (!std::isfinite(fraction)) p.fail("moisture", "moisture must be a finite fraction");
  if (fraction < 0.0)
    p.fail("moisture", "moisture " + format(100 * fraction) + " % is negative; give 0 % or more");
  if (basis == MoistureBasis::Wet && fraction >= 1.0)
    p.fail("moisture", "moisture " + format(100 * fraction) +
                           " % on a wet basis (water / (water + dry solid)) must stay below 100 % (100 % is water "
                           "without solid); for water per dry solid give basis: dry");
}

void MoistureProcess::declare_parameters(Schema& s) {
  s.quantity("moisture", "1",
             "initial moisture, a mass fraction (60 % or 0.6) on the basis of `basis`; uniform in the particle")
      .required();
  s.choice("basis", {"wet", "dry"},
           "wet: water / (water + dry solid), below 100 %; dry: water / dry solid (may exceed 100 %)")
      .defaults("wet");
  s.quantity("moisture_conductivity", "W m2/(K kg)",
             "rise of the conductivity per kg/m3 of moisture, k = k_solid + c w (wood: 0.4064e-3, Wood Handbook "
             "2010 eq. 4-7)")
      .defaults("0")
      .min(0.0);
}

std::vector<particle::ProcessProbe> MoistureProcess::common_probes() {
  return {{"moisture", "1", "mass-mean moisture on the input basis (wet: water/(water + dry solid))"},
          {"water_mass", "kg", "liquid water in the particle"},
          {"drying_rate", "kg/s", "net water leaving as vapour over the last step (negative while steam condenses)"},
          {"evaporated_mass", "kg", "water evaporated since the start"}};
}

MoistureProcess::MoistureProcess(const Parameters& p, const particle::ProcessBuildContext& ctx, std::string type)
    : type_(std::move(type)), component_(ctx.component), solid_(ctx.material), heat_(ctx.heat),
      particles_(ctx.particles), cells_(ctx.cells) {
  if (!ctx.material || !ctx.heat || !ctx.condensed || !ctx.species)
    throw std::logic_error(type_ + ": build context lacks material, heat batch or thermo data");
  const thermo::CondensedPhase* liquid = ctx.condensed->find("water");
  if (!liquid)
    p.node().fail(type_ + " needs the condensed phase 'water' in " + ctx.condensed->file() + " for liquid water");
  if (!liquid->formation_enthalpy())
    p.node().fail(type_ + ": the condensed phase 'water' in " + ctx.condensed->file() +
                  " has no formation_enthalpy; it is needed for the latent heat h_H2O(g) - h_H2O(l)");
  const thermo::Species* vapour = ctx.species->find("H2O");
  if (!vapour) p.node().fail(type_ + " needs the species 'H2O' in " + ctx.species->file() + " for water vapour");
  water_ = WaterData(*liquid, *vapour);

  basis_ = p.string("basis") == "dry" ? MoistureBasis::Dry : MoistureBasis::Wet;
  input_fraction_ = p.quantity("moisture");
  check_moisture(p, input_fraction_, basis_);
  k_per_moisture_ = p.quantity("moisture_conductivity");

  // Water per particle volume from the dry solid's apparent density at the initial state.
  const auto T = heat_->temperature();
  const double rho_s = solid_->density(T.empty() ? 298.15 : T[0]);
  w0_ = basis_ == MoistureBasis::Wet ? rho_s * input_fraction_ / (1.0 - input_fraction_) : rho_s * input_fraction_;
  w_.assign(particles_ * cells_, w0_);
  evaporated_.assign(particles_, 0.0);
  condensed_.assign(particles_, 0.0);
  step_net_.assign(particles_, 0.0);
  rate_.assign(particles_, 0.0);

  // Water that does not fit into the pores is not rejected (a swelling solid, or a material
  // entry whose apparent density is that of another species), but it is worth a warning.
  if (solid_->porosity() && w0_ > 0.0) {
    const double fill = w0_ / water_.density_liquid(T.empty() ? 298.15 : T[0]);
    if (fill > *solid_->porosity() * (1.0 + 1e-9))
      log::warning(p.location("moisture").str() + ": moisture " + format(100 * input_fraction_) + " % (" +
                   (basis_ == MoistureBasis::Wet ? "wet" : "dry") + " basis) is " + format(w0_) +
                   " kg/m3 of water, " + format(fill, 3) + " of the particle volume, more than the porosity " +
                   format(*solid_->porosity(), 3) + " of '" + solid_->name() + "' (" + format(solid_->density(T[0])) +
                   " kg/m3): the particle is taken not to swell");
  }
  enthalpy_start_ = particle_enthalpy();
}

double MoistureProcess::cell_volume(std::size_t particle, std::size_t cell) const {
  return particle::angle_factor(heat_->shape()) * heat_->grid().cell_volume(cell, heat_->radius()[particle]);
}

double MoistureProcess::heat_capacity(double T, double w) const {
  return solid_->density(T) * solid_->cp(T) + w * water_.cp_liquid(T);
}

double MoistureProcess::temperature_after(double T, double w_after, double dE) const {
  if (dE == 0.0) return T;
  const double rho_s = solid_->density(T);
  const double hs0 = solid_->enthalpy(T), hl0 = water_.liquid().enthalpy(T);
  double x = T + dE / heat_capacity(T, w_after);
  if (!(x > 1.0)) x = 1.0;
  // Newton on a strictly increasing function (cp > 0): converges from the linear estimate.
  for (int it = 0; it < 60; ++it) {
    const double f = rho_s * (solid_->enthalpy(x) - hs0) + w_after * (water_.liquid().enthalpy(x) - hl0) - dE;
    const double df = rho_s * solid_->cp(x) + w_after * water_.cp_liquid(x);
    double step = f / df;
    if (x - step < 1.0) step = 0.5 * (x - 1.0);
    x -= step;
    if (std::abs(step) <= 1e-13 * x) break;
  }
  return x;
}

void MoistureProcess::adjust_properties(const double* T, std::size_t count, double* rho_cp, double* k) const {
  const double ck = k_per_moisture_;
  cp_water_.resize(count);
  water_.liquid().cp_curve().evaluate(T, count, cp_water_.data());
  for (std::size_t j = 0; j < count; ++j) {
    const double w = w_[j];
    rho_cp[j] += w * cp_water_[j];
    k[j] += ck * w;
  }
}

void MoistureProcess::begin_update(const particle::ProcessContext& ctx, double) {
  for (double q : ctx.heat.surface_heat()) heat_in_ += q;
  std::fill(step_net_.begin(), step_net_.end(), 0.0);
}

void MoistureProcess::record_vapour(particle::ProcessContext& ctx, std::size_t particle, double mass, double T) {
  if (mass == 0.0) return;
  const double h = water_.h_vapour(T);
  ctx.released.add_mass("H2O", particle, mass);
  ctx.released.add_heat(particle, mass * h);
  vapour_enthalpy_ += mass * (h - water_.formation_enthalpy_liquid());
  step_net_[particle] += mass;
  if (mass > 0) evaporated_[particle] += mass;
  else condensed_[particle] -= mass;
}

void MoistureProcess::end_update(particle::ProcessContext& ctx, double dt, bool changed) {
  for (std::size_t p = 0; p < particles_; ++p) rate_[p] = step_net_[p] / dt;
  if (changed) ctx.heat.update_outputs();
}

void MoistureProcess::fail(const particle::ProcessContext& ctx, const std::string& quantity, std::size_t particle,
                           const std::string& message) const {
  throw SimulationError(component_, quantity, "particle " + std::to_string(particle) + " (" + type_ + ")", ctx.time,
                        message);
}

double MoistureProcess::water_mass(std::size_t particle) const {
  double m = 0.0;
  for (std::size_t i = 0; i < cells_; ++i) m += w_[particle * cells_ + i] * cell_volume(particle, i);
  return m;
}

double MoistureProcess::dry_mass(std::size_t particle) const {
  const auto T = heat_->temperature();
  double m = 0.0;
  for (std::size_t i = 0; i < cells_; ++i) m += solid_->density(T[particle * cells_ + i]) * cell_volume(particle, i);
  return m;
}

double MoistureProcess::moisture_fraction(std::size_t particle) const {
  const double mw = water_mass(particle), md = dry_mass(particle);
  if (basis_ == MoistureBasis::Dry) return md > 0 ? mw / md : 0.0;
  return mw + md > 0 ? mw / (mw + md) : 0.0;
}

double MoistureProcess::particle_enthalpy() const {
  const auto T = heat_->temperature();
  double H = 0.0;
  for (std::size_t p = 0; p < particles_; ++p)
    for (std::size_t i = 0; i < cells_; ++i) {
      const std::size_t j = p * cells_ + i;
      H += cell_volume(p, i) * (solid_->density(T[j]) * solid_->enthalpy(T[j]) + w_[j] * water_.liquid().enthalpy(T[j]));
    }
  return H;
}

EnergyBalance MoistureProcess::energy_balance() const {
  EnergyBalance b;
  b.heat_in = heat_in_;
  b.enthalpy_start = enthalpy_start_;
  b.enthalpy_now = particle_enthalpy();
  b.vapour_enthalpy = vapour_enthalpy_;
  return b;
}

double MoistureProcess::probe(const std::string& quantity, std::size_t particle) const {
  if (quantity == "moisture") return moisture_fraction(particle);
  if (quantity == "water_mass") return water_mass(particle);
  if (quantity == "drying_rate") return rate_.at(particle);
  if (quantity == "evaporated_mass") return evaporated_.at(particle);
  if (quantity == "condensed_mass") return condensed_.at(particle);
  return Process::probe(quantity, particle);
}

std::vector<std::pair<std::string, std::vector<double>>> MoistureProcess::particle_fields() const {
  std::vector<double> m(particles_);
  for (std::size_t p = 0; p < particles_; ++p) m[p] = moisture_fraction(p);
  return {{"moisture", std::move(m)}, {"drying_rate", rate_}};
}

std::vector<double> MoistureProcess::save_state() const {
  std::vector<double> s{kStateMagic, kStateVersion, static_cast<double>(particles_), static_cast<double>(cells_),
                        static_cast<double>(type_.size())};
  s.insert(s.end(), w_.begin(), w_.end());
  for (const auto* v : {&evaporated_, &condensed_, &step_net_, &rate_}) s.insert(s.end(), v->begin(), v->end());
  s.push_back(heat_in_);
  s.push_back(enthalpy_start_);
  s.push_back(vapour_enthalpy_);
  return s;
}

void MoistureProcess::restore_state(const std::vector<double>& s) {
  const std::size_t expected = kStateHeader + particles_ * cells_ + 4 * particles_ + 3;
  if (s.size() != expected || s[0] != kStateMagic || s[1] != kStateVersion ||
      s[2] != static_cast<double>(particles_) || s[3] != static_cast<double>(cells_) ||
      s[4] != static_cast<double>(type_.size()))
    throw std::invalid_argument(type_ + ": checkpoint state does not fit " + std::to_string(particles_) +
                                " particles x " + std::to_string(cells_) + " cells of this process");
  auto it = s.begin() + static_cast<std::ptrdiff_t>(kStateHeader);
  auto take = [&it](std::vector<double>& v) {
    std::copy(it, it + static_cast<std::ptrdiff_t>(v.size()), v.begin());
    it += static_cast<std::ptrdiff_t>(v.size());
  };
  take(w_);
  take(evaporated_);
  take(condensed_);
  take(step_net_);
  take(rate_);
  heat_in_ = *it++;
  enthalpy_start_ = *it++;
  vapour_enthalpy_ = *it++;
}

std::vector<std::string> MoistureProcess::summary() const {
  double water = 0, evaporated = 0, condensed = 0, water0 = 0;
  for (std::size_t p = 0; p < particles_; ++p) {
    water += water_mass(p);
    evaporated += evaporated_[p];
    condensed += condensed_[p];
    for (std::size_t i = 0; i < cells_; ++i) water0 += w0_ * cell_volume(p, i);
  }
  const EnergyBalance b = energy_balance();
  const double scale = std::abs(b.heat_in) + std::abs(b.vapour_enthalpy) + std::abs(b.enthalpy_now - b.enthalpy_start);
  std::ostringstream os;
  os.precision(6);
  os << type_ << ": water " << water0 << " kg at the start, " << water << " kg now (moisture "
     << 100 * moisture_fraction(0) << " % " << (basis_ == MoistureBasis::Wet ? "wet" : "dry")
     << " basis, particle 0); evaporated " << evaporated << " kg, condensed " << condensed << " kg";
  std::ostringstream eb;
  eb.precision(6);
  eb << type_ << ": energy balance: heat in through surfaces " << b.heat_in << " J = particle enthalpy change "
     << (b.enthalpy_now - b.enthalpy_start) << " J + vapour enthalpy out " << b.vapour_enthalpy
     << " J; residual " << b.residual() << " J (" << (scale > 0 ? b.residual() / scale : 0.0)
     << " relative; drying as the only process)";
  return {os.str(), eb.str()};
}

}  // namespace xdem::processes::drying
