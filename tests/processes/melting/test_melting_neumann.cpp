// Verification of melting/enthalpy against the Neumann solution of the two-phase Stefan
// problem (Carslaw & Jaeger, Conduction of Heat in Solids, 2nd ed. 1959, sec. 11.2;
// Alexiades & Solomon, Mathematical Modeling of Melting and Freezing Processes, 1993,
// sec. 2.2): a semi-infinite solid at T_S < T_m whose face x = 0 is held at T_L > T_m from
// t = 0 melts with the front X(t) = 2 lambda sqrt(alpha_L t), lambda the root of
//   St_L / (exp(lambda^2) erf lambda) - St_S / (nu exp(nu^2 lambda^2) erfc(nu lambda)) = lambda sqrt(pi),
//   St_L = c_L (T_L - T_m)/L, St_S = c_S (T_m - T_S)/L, nu = sqrt(alpha_L/alpha_S) (equal densities);
// the solid ahead of the front is T = T_S + (T_m - T_S) erfc(x / (2 sqrt(alpha_S t))) / erfc(nu lambda).
// The process removes its melt, so the particle is the solid region alone: a thick plate
// (n = 0, two symmetric faces, semi-infinite over the run) whose faces receive the heat
// flux the liquid layer of the Neumann solution delivers to the front,
//   q_L(t) = k_L (T_L - T_m) exp(-lambda^2) / (erf(lambda) sqrt(pi alpha_L t)),
// as an extra surface flux (its exact mean over each step). Started at t0 from the exact
// solid profile, the plate's lost half-thickness must follow X(t) - X(t0) + X(t0); we
// require the melt-front position X(t) within 2 % (the criterion) and report the
// error of the front's travel X(t) - X(t0) too.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <algorithm>

#include "melting_driver.hpp"

using namespace xdem;
using particle::Shape;

namespace {

struct Neumann {
  double rho, c_s, k_s, c_l, k_l, L, T_m, T_s, T_l;
  double alpha_s() const { return k_s / (rho * c_s); }
  double alpha_l() const { return k_l / (rho * c_l); }
  double nu() const { return std::sqrt(alpha_l() / alpha_s()); }
  double lambda() const {
    const double st_l = c_l * (T_l - T_m) / L, st_s = c_s * (T_m - T_s) / L, v = nu();
    auto f = [&](double x) {
      return st_l / (std::exp(x * x) * std::erf(x)) - st_s / (v * std::exp(v * v * x * x) * std::erfc(v * x)) -
             x * std::sqrt(std::numbers::pi);
    };
    double lo = 1e-8, hi = 5.0;  // f(lo) > 0 > f(hi)
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (f(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  double front(double t) const { return 2.0 * lambda() * std::sqrt(alpha_l() * t); }
  double solid_temperature(double x, double t) const {
    return T_s + (T_m - T_s) * std::erfc(x / (2.0 * std::sqrt(alpha_s() * t))) / std::erfc(nu() * lambda());
  }
  // integral of q_L over [t0, t1] divided by (t1 - t0)
  double mean_flux(double t0, double t1) const {
    const double lam = lambda();
    const double C = k_l * (T_l - T_m) * std::exp(-lam * lam) / (std::erf(lam) * std::sqrt(std::numbers::pi * alpha_l()));
    return 2.0 * C * (std::sqrt(t1) - std::sqrt(t0)) / (t1 - t0);
  }
};

struct FrontErrors {
  double position = 0.0, travel = 0.0;
};

// Plate of half-thickness `half` measured from its centre at x = half + X(t0) (x from the
// original liquid face); cells uniform; steps of dt from t0 to t_end.
FrontErrors run(const Neumann& nm, double half, std::size_t cells, double t0, double t_end, double dt) {
  const double X0 = nm.front(t0);
  const double centre = half + X0;  // x of the plate's mid-plane
  const auto material = thermo::CondensedPhase::constant("neumann_solid", nm.rho, nm.c_s, nm.k_s);
  test::MeltingRig rig(Shape::Plate, cells, 1, material);
  auto& heat = rig.heat;
  heat.set_radius(half);
  heat.set_properties(nm.rho * nm.c_s, nm.k_s);
  auto T = heat.temperature();
  const double dr = half / static_cast<double>(cells);
  for (std::size_t i = 0; i < cells; ++i) {  // cell averages, 3-point Gauss
    const double r0 = static_cast<double>(i) * dr;
    double sum = 0.0;
    for (auto [g, w] : {std::pair{-std::sqrt(0.6), 5.0 / 9}, {0.0, 8.0 / 9}, {std::sqrt(0.6), 5.0 / 9}}) {
      const double r = r0 + 0.5 * dr * (1.0 + g);
      sum += 0.5 * w * nm.solid_temperature(centre - r, t0);
    }
    T[i] = sum;
  }
  heat.set_time(t0);
  std::ostringstream yaml;
  yaml.precision(17);
  yaml << "melting_temperature: " << nm.T_m << " K, latent_heat: " << nm.L << " J/kg";
  rig.build(yaml.str());
  FrontErrors err;
  const auto steps = static_cast<long>(std::llround((t_end - t0) / dt));
  for (long s = 1; s <= steps; ++s) {
    const double ta = t0 + static_cast<double>(s - 1) * dt, tb = t0 + static_cast<double>(s) * dt;
    heat.extra_heat_flux()[0] = -nm.mean_flux(ta, tb);
    rig.step(dt);
    if (tb >= 4 * t0) {
      const double X_num = centre - heat.radius()[0], X = nm.front(tb);
      err.position = std::max(err.position, std::abs(X_num - X) / X);
      err.travel = std::max(err.travel, std::abs((X_num - X0) - (X - X0)) / (X - X0));
    }
  }
  // The front must have travelled far compared with where it started.
  REQUIRE(nm.front(t_end) > 4 * X0);
  // The far end of the plate is still at T_S (semi-infinite over the run).
  CHECK(heat.temperature()[0] == Approx(nm.T_s).margin(1e-3));
  return err;
}

}  // namespace

TEST_CASE("plate melting follows the Neumann solution (equal diffusivities, St_L = 1, St_S = 0.2)", "[melting][neumann]") {
  // rho = 1000 kg/m3, c = 1000 J/(kg K), k = 1 W/(m K) in both phases: alpha = 1e-6 m2/s.
  const Neumann nm{1000, 1000, 1, 1000, 1, 1e5, 273.15, 253.15, 373.15};
  INFO("lambda = " << nm.lambda());
  // t = 25 ... 1000 s: the front goes from 6 mm to 39 mm, the solid's thermal layer
  // 2 sqrt(alpha_S t) stays below 65 mm; the plate is 250 mm thick per half.
  const FrontErrors e = run(nm, 0.25, 250, 25.0, 1000.0, 0.25);
  INFO("max relative error of the front position " << e.position << ", of its travel " << e.travel);
  CHECK(e.position <= 0.02);
  CHECK(e.travel <= 0.02);
  // The error is first order in the cell size (the melting cell is at T_m as a whole):
  // halving the cells must roughly halve it.
  const FrontErrors fine = run(nm, 0.25, 500, 25.0, 1000.0, 0.25);
  const double order = std::log2(e.position / fine.position);
  INFO("500 cells: " << fine.position << "; observed order " << order);
  CHECK(order >= 0.8);
}

TEST_CASE("plate melting follows the Neumann solution (ice in 10 K water)", "[melting][neumann]") {
  // Ice and water with the ice's density in both phases (the Neumann solution's
  // assumption): c_S 2100, k_S 2.2; c_L 4200, k_L 0.6; L 334 kJ/kg; 10 K subcooling, 10 K
  // superheat. The front moves slowly against the solid's diffusion (nu = 0.37).
  const Neumann nm{917, 2100, 2.2, 4200, 0.6, 334e3, 273.15, 263.15, 283.15};
  INFO("lambda = " << nm.lambda());
  const FrontErrors e = run(nm, 0.5, 1000, 100.0, 3600.0, 1.0);
  INFO("max relative error of the front position " << e.position << ", of its travel " << e.travel);
  CHECK(e.position <= 0.02);
  CHECK(e.travel <= 0.02);
}
