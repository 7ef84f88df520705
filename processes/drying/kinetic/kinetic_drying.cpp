#include "processes/drying/kinetic/kinetic_drying.hpp"

#include <algorithm>
#include <cmath>

#include "particle/process.hpp"
#include "processes/drying/moisture.hpp"
#include "thermo/condensed_phase.hpp"
#include "thermo/constants.hpp"

namespace xdem::processes::drying {
namespace {

constexpr const char* kType = "drying/kinetic";

class KineticDrying final : public MoistureProcess {
 public:
  KineticDrying(const Parameters& p, const particle::ProcessBuildContext& ctx)
      : MoistureProcess(p, ctx, kType), A_(p.quantity("pre_exponential")), E_(p.quantity("activation_energy")) {}

  double rate_constant(double T) const { return A_ * std::exp(-E_ / (thermo::kGasConstant * T)); }

  void after_heat_step(particle::ProcessContext& ctx, double dt) override {
    begin_update(ctx, dt);
    auto T = ctx.heat.temperature();
    bool changed = false;
    for (std::size_t p = 0; p < ctx.heat.size(); ++p)
      for (std::size_t i = 0; i < cells_; ++i) {
        const std::size_t j = p * cells_ + i;
        const double w = now_.w[j];
        if (w <= 0.0) continue;
        const double Tj = T[j];
        const double L = water_.latent_heat(Tj);
        const double cooling = w * L / heat_capacity(j, Tj, w);  // K per unit fraction evaporated
        const double x = evaporated_fraction(Tj, cooling, dt);
        if (!(x > 0.0)) continue;
        const double w_after = w * (1.0 - x);
        now_.w[j] = w_after;
        T[j] = temperature_after(j, Tj, w_after, -x * w * L);
        record_vapour(ctx, p, x * w * cell_volume(p, i), Tj);
        changed = true;
      }
    end_update(ctx, dt, changed);
  }

 private:
  // Root x in [0, 1] of g(x) = x - (1 - exp(-k(T - x c) dt)), c = cooling per unit x:
  // g increases strictly (dg/dx = 1 + dt c k' exp(-k dt) > 0), g(0) <= 0 < g(1), so a
  // Newton iteration kept inside the bracket converges.
  double evaporated_fraction(double T, double c, double dt) const {
    auto temperature = [&](double x) { return std::max(T - x * c, 1.0); };
    auto g = [&](double x) { return x + std::expm1(-rate_constant(temperature(x)) * dt); };
    double lo = 0.0, hi = 1.0;
    double x = -std::expm1(-rate_constant(T) * dt);  // explicit value, an upper estimate
    if (x == 0.0) return 0.0;
    for (int it = 0; it < 100; ++it) {
      const double gx = g(x);
      if (gx > 0) hi = x;
      else lo = x;
      const double Tx = temperature(x);
      const double k = rate_constant(Tx);
      const double dg = 1.0 + dt * c * k * E_ / (thermo::kGasConstant * Tx * Tx) * std::exp(-k * dt);
      double next = x - gx / dg;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (std::abs(next - x) <= 1e-15 * std::max(x, 1e-300) || hi - lo <= 1e-16 * hi) return next;
      x = next;
    }
    return x;
  }

  double A_, E_;
};

}  // namespace
}  // namespace xdem::processes::drying

namespace xdem::plugins {

void register_drying_kinetic() {
  using processes::drying::MoistureProcess;
  auto s = std::make_shared<Schema>();
  MoistureProcess::declare_parameters(*s);
  s->quantity("pre_exponential", "1/s", "Arrhenius pre-exponential factor A (Chan et al. 1985)")
      .defaults("5.13e10 1/s")
      .positive();
  s->quantity("activation_energy", "J/mol", "activation energy E (Chan et al. 1985)").defaults("88 kJ/mol").min(0.0);
  particle::process_registry().add(
      "drying/kinetic",
      "Drying as a first-order Arrhenius reaction of the moisture, dw/dt = -A exp(-E/(R T)) w (Chan, Kelbon & "
      "Krieger 1985: A = 5.13e10 1/s, E = 88 kJ/mol); latent heat from the thermo data drawn from the cell, "
      "vapour leaves as H2O with its enthalpy.",
      s,
      [](const Parameters& p, const particle::ProcessBuildContext& ctx) -> std::unique_ptr<particle::Process> {
        return std::make_unique<processes::drying::KineticDrying>(p, ctx);
      },
      particle::ProcessInfo{MoistureProcess::common_probes()});
}

}  // namespace xdem::plugins
