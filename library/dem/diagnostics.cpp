// dem::System: diagnostics: non-finite loads, particles that leave the domain, energies,
// coordination numbers and the time-step report.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"
#include "core/log.hpp"
#include "dem/system.hpp"
#include "dem/system_internal.hpp"

namespace xdem::dem {
using namespace detail;

void System::check_finite() const {
  const auto f = store_.force();
  const auto t = store_.torque();
  for (std::size_t i = 0; i < store_.size(); ++i) {
    const bool force_bad = !std::isfinite(f[i].x + f[i].y + f[i].z);
    if (!force_bad && std::isfinite(t[i].x + t[i].y + t[i].z)) continue;
    std::ostringstream os;
    os << "non-finite " << (force_bad ? "force" : "torque") << " on particle " << store_.id()[i] << " at "
       << format_vec(store_.position()[i]) << ", t = " << time_ << " s (radius " << store_.radius()[i]
       << " m, velocity " << format_vec(store_.velocity()[i], "m/s") << "); check the time step (" << time_step_report().message << ") and the material properties";
    throw SimulationError(settings_.name, force_bad ? "force" : "torque",
                          "particle " + std::to_string(store_.id()[i]) + " at " + format_vec(store_.position()[i]),
                          time_, os.str());
  }
}

void System::remove_lost() {
  if (!settings_.domain && discharge_.empty()) return;
  const auto x = store_.position();
  std::vector<std::uint8_t> flags(store_.size(), 0);
  bool any = false;
  for (std::size_t i = 0; i < store_.size(); ++i) {
    // Through a discharge plane first: the product of a continuous run, not a loss.
    bool out = false;
    for (const auto& d : discharge_) out = out || dot(x[i] - d.point, d.normal) > store_.radius()[i];
    if (out) {
      flags[i] = 1;
      any = true;
      discharged_.push_back({store_.id()[i], store_.field(*insertion_time_)[i], time_, store_.mass()[i],
                             store_.radius()[i], x[i]});
      continue;
    }
    if (!settings_.domain || settings_.domain->contains(x[i])) continue;  // NaN positions are outside too
    flags[i] = 1;
    any = true;
    LostParticle p{store_.id()[i], x[i], store_.velocity()[i], store_.radius()[i], store_.mass()[i], time_};
    ++lost_total_;
    if (lost_.size() < 10000) lost_.push_back(p);
    if (lost_total_ <= 20)
      log::warning(settings_.name + ": particle " + std::to_string(p.id) + " left the domain at " +
                   format_vec(p.position) + ", t = " + format_number(time_) + " s; removed (" +
                   std::to_string(lost_total_) + " lost so far)");
    else if (lost_total_ == 21)
      log::warning(settings_.name + ": more particles leave the domain; further losses are only counted");
  }
  if (any) store_.remove(flags);
}

double System::translational_energy() const {
  const auto v = store_.velocity();
  const auto m = store_.mass();
  double e = 0.0;
  for (std::size_t i = 0; i < store_.size(); ++i) e += 0.5 * m[i] * norm2(v[i]);
  return e;
}

double System::rotational_energy() const {
  const auto w = store_.angular_velocity();
  const auto inertia = store_.inertia();
  double e = 0.0;
  for (std::size_t i = 0; i < store_.size(); ++i) e += 0.5 * inertia[i] * norm2(w[i]);
  return e;
}

double System::potential_energy() const {
  const auto x = store_.position();
  const auto m = store_.mass();
  double e = 0.0;
  for (std::size_t i = 0; i < store_.size(); ++i) e -= m[i] * dot(settings_.gravity, x[i]);
  return e;
}

std::vector<int> System::coordination_numbers() const {
  const std::size_t n = store_.size();
  std::vector<int> c(n, 0);
  const auto off = graph_.pair_offsets(), partner = graph_.partners(), woff = graph_.wall_offsets();
  const auto contacts = graph_.wall_contacts();
  if (graph_.rows() != n || woff.size() != n + 1) return c;
  const auto x = store_.position();
  const auto r = store_.radius();
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = partner[k];
      const double reach = r[i] + r[j];
      if (norm2(x[i] - x[j]) < reach * reach) {
        ++c[i];
        ++c[j];
      }
    }
  WallProximity p;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = woff[i]; k < woff[i + 1]; ++k) {
      const auto& wc = contacts[k];
      if (walls_[wc.wall]->nearest(wc.element, x[i], p) && p.distance < r[i] && p.distance > -r[i]) ++c[i];
    }
  return c;
}

std::size_t System::contact_count() const {
  std::size_t total = 0;
  for (int c : coordination_numbers()) total += static_cast<std::size_t>(c);
  return total;  // pair contacts counted twice, wall contacts once
}

TimeStepReport System::time_step_report() const {
  TimeStepReport rep;
  rep.time_step = settings_.time_step;
  const auto r = store_.radius();
  const auto m = store_.mass();
  const auto mat = store_.material();
  double best = std::numeric_limits<double>::infinity();
  std::size_t which = 0;
  for (std::size_t i = 0; i < store_.size(); ++i) {
    const Material& mt = materials_[static_cast<std::size_t>(mat[i])];
    const double rho = m[i] / (4.0 / 3.0 * std::numbers::pi * r[i] * r[i] * r[i]);
    const double shear = mt.youngs_modulus / (2.0 * (1.0 + mt.poisson_ratio));
    const double tr = std::numbers::pi * r[i] * std::sqrt(rho / shear) / (0.1631 * mt.poisson_ratio + 0.8766);
    if (tr < best) {
      best = tr;
      which = i;
    }
  }
  if (store_.empty()) {
    rep.message = "no particles";
    return rep;
  }
  rep.rayleigh_time = best;
  rep.critical_id = store_.id()[which];
  rep.critical_radius = r[which];
  rep.critical_material = materials_[static_cast<std::size_t>(mat[which])].name;
  std::ostringstream os;
  os.precision(4);
  // Each normal model has its own limit (the constructor refused values outside the enum).
  switch (model_.settings().normal) {
    case NormalModel::Linear: {
      // Velocity Verlet is stable for dt < 2/omega, omega = sqrt(k/m*); the lightest
      // particle against an equal one (m* = m/2) is the stiffest oscillator.
      double mmin = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < store_.size(); ++i)
        if (m[i] < mmin) {
          mmin = m[i];
          which = i;
        }
      const double limit = 2.0 * std::sqrt(0.5 * mmin / model_.settings().stiffness);
      rep.fraction = settings_.time_step / limit;
      os << "time step " << settings_.time_step << " s is " << 100 * rep.fraction
         << " % of the stability limit 2 sqrt(m*/k_n) = " << limit << " s of particle " << store_.id()[which]
         << " (radius " << r[which] << " m)";
      break;
    }
    case NormalModel::Hertz:
      rep.fraction = settings_.time_step / best;
      os << "time step " << settings_.time_step << " s is " << 100 * rep.fraction << " % of the Rayleigh time "
         << best << " s of particle " << rep.critical_id << " (radius " << rep.critical_radius << " m, material '"
         << rep.critical_material << "')";
      break;
  }
  rep.warn = rep.fraction > 0.2;
  rep.unstable = rep.fraction > 1.0;
  if (rep.unstable) os << ": above the stable limit, reduce the time step";
  else if (rep.warn) os << ": above the usual 20 %, contacts are poorly resolved";
  rep.message = os.str();
  return rep;
}

}  // namespace xdem::dem
