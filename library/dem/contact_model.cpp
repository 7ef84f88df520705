#include "dem/contact_model.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dem/contact_submodels.hpp"

namespace xdem::dem {
namespace {

// C of g = C sqrt(S m*) for damping ratio b.
double damping_coefficient(DampingModel d, double beta) {
  switch (d) {
    case DampingModel::Tsuji: return 2.0 * std::sqrt(5.0 / 6.0) * beta;
    case DampingModel::LinearDashpot: return 2.0 * beta;
  }
  throw std::logic_error("invalid damping model " + std::to_string(static_cast<int>(d)));
}

}  // namespace

double damping_ratio(double restitution) {
  if (restitution >= 1.0) return 0.0;
  const double l = std::log(restitution);
  return -l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

ContactModel::ContactModel(const ContactSettings& settings, const MaterialTable& materials)
    : settings_(settings), n_(materials.size()) {
  if (!settings_.damping) settings_.damping = default_damping(settings_.normal);
  // Every choice must be a registered sub-model; together they keep this much history.
  for (const auto* e : chosen_submodels(settings_)) history_size_ += e->extra.history_size;
  if (settings_.normal == NormalModel::Linear && !(settings_.stiffness > 0.0))
    throw std::invalid_argument("the linear normal model needs a positive stiffness");
  if (!(settings_.tangential_stiffness_ratio > 0.0))
    throw std::invalid_argument("tangential_stiffness_ratio must be positive");
  if (!(settings_.rolling_damping >= 0.0)) throw std::invalid_argument("rolling_damping must not be negative");
  table_.resize(n_ * n_);
  for (std::size_t a = 0; a < n_; ++a)
    for (std::size_t b = 0; b < n_; ++b) {
      const int ia = static_cast<int>(a), ib = static_cast<int>(b);
      const PairProperties p = materials.pair(ia, ib);
      PairCoefficients& c = table_[a * n_ + b];
      c.youngs = materials.effective_youngs_modulus(ia, ib);
      c.shear = materials.effective_shear_modulus(ia, ib);
      c.restitution = p.restitution;
      c.beta = damping_ratio(p.restitution);
      c.damping = damping_coefficient(*settings_.damping, c.beta);
      c.tangential_damping_ratio = std::sqrt(4.0 * c.shear / c.youngs);
      c.kn = settings_.stiffness;
      c.kt = settings_.tangential_stiffness_ratio * settings_.stiffness;
      c.friction = p.friction;
      c.rolling_friction = p.rolling_friction;
    }
}


std::string ContactModel::describe() const {
  std::string out;
  for (const auto* e : chosen_submodels(settings_)) out += (out.empty() ? "" : " + ") + e->name;
  return out + (settings_.limit_force ? " (normal force limited to repulsion)" : "");
}

}  // namespace xdem::dem
