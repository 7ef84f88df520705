// The flow solver as the coupling will drive it: transient PISO to the steady cavity and
// a restart that continues bit for bit; a porous zone (Darcy-Forchheimer) and a per-cell
// drag coefficient against their analytic pressure drops in plug flow; the energy
// equation carried by the mass fluxes, with a density that follows the temperature
// (ideal gas), against the energy and mass balances of heated plug flow; released mass
// (continuity, momentum and a species with a source) against the analytic plug flow.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/error.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/mesh_generators.hpp"
#include "fluid/pressure_velocity.hpp"
#include "fluid/scalar_transport.hpp"
#include "fv_test_meshes.hpp"

using namespace xdem::fluid;
using xdem::Vec3;
using xdem::fluid::testing::clustered_square;
using xdem::fluid::testing::slab;

namespace {

// A channel 0 < x < 1 of nx cells with slip walls: plug flow from a fixed inlet velocity to
// an outlet at p = 0; the cells with 0.4 < x < 0.6 form the zone "bed".
Mesh plug_channel(long nx) {
  MeshData d = box_mesh(slab({1, 0.1, 0.1}, nx, 2)).data();
  CellZone bed{"bed", {}};
  for (long j = 0; j < 2; ++j)
    for (long i = 0; i < nx; ++i) {
      const double x = (static_cast<double>(i) + 0.5) / static_cast<double>(nx);
      if (x > 0.4 && x < 0.6) bed.cells.push_back(i + nx * j);
    }
  d.zones.push_back(bed);
  return Mesh(std::move(d), "plug channel");
}

FlowSettings plug_settings(double rho, double mu) {
  FlowSettings s;
  s.density = rho;
  s.viscosity = mu;
  s.tolerance_u = s.tolerance_p = 1e-9;
  return s;
}

void plug_conditions(VectorField& U, ScalarField& p, double u_in) {
  U.set_bc("xmin", std::make_unique<FixedValue<Vec3>>(Vec3{u_in, 0, 0}));
  U.set_bc("ymin", std::make_unique<Symmetry<Vec3>>());
  U.set_bc("ymax", std::make_unique<Symmetry<Vec3>>());
  p.set_bc("xmax", std::make_unique<FixedValue<double>>(0.0));
}

// The mean pressure on the inlet (zero gradient there: the first cells' values).
double inlet_pressure(const Mesh& m, const ScalarField& p) {
  const Patch& in = *m.find_patch("xmin");
  double s = 0.0;
  for (long k = 0; k < in.size; ++k) s += p.boundary_value(in.start + k);
  return s / static_cast<double>(in.size);
}

}  // namespace

TEST_CASE("porous zone and drag: the analytic pressure drops of plug flow", "[fluid][simple][porous]") {
  const Mesh mesh = plug_channel(50);
  const double rho = 1.2, mu = 1.8e-5, u_in = 0.5;
  SECTION("Darcy-Forchheimer zone: dp = (mu D + rho |u| F / 2) u L") {
    VectorField U(mesh, "U", "m/s", Vec3{u_in, 0, 0});
    ScalarField p(mesh, "p", "Pa");
    plug_conditions(U, p, u_in);
    FlowSolver flow(mesh, U, p, plug_settings(rho, mu));
    const double d = 5e7, f = 2e3;  // 1/m2, 1/m
    flow.add_porous_zone("bed", d, f);
    const FlowResiduals r = flow.solve_steady();
    REQUIRE(r.converged);
    // Inside the zone, away from its edges: the gradient of the resistance law and the
    // inlet velocity. Cells 20..29 of a row form the zone; 22..27 are its interior.
    const double gradient = (mu * d + 0.5 * rho * u_in * f) * u_in;
    const auto& xc = mesh.cell_centres();
    const double measured = (p.cells()[22] - p.cells()[27]) / (xc[27].x - xc[22].x);
    double max_u_dev = 0.0;
    for (std::size_t c = 23; c <= 26; ++c) max_u_dev = std::max(max_u_dev, std::abs(U.cells()[c].x - u_in) / u_in);
    const double dp = inlet_pressure(mesh, p);
    std::printf("porous zone: -dp/dx inside %.6g Pa/m, expected %.6g; max |u/u_in - 1| there %.1e; whole drop %.6g Pa "
                "against %.6g (%ld iterations)\n",
                measured, gradient, max_u_dev, dp, gradient * 0.2, r.iteration);
    CHECK(measured == Approx(gradient).epsilon(1e-3));
    CHECK(max_u_dev < 1e-3);
    // The whole drop: measured 149.67 Pa of 150 (-0.22 %), with the face coefficients and
    // face pressures weighted by the momentum coefficients at the zone's edges.
    CHECK(dp == Approx(gradient * 0.2).epsilon(5e-3));
    CHECK_THROWS_AS(flow.add_porous_zone("column", d, f), xdem::InputError);
  }
  SECTION("Darcy-Forchheimer zone, linear Rhie-Chow coefficients: the edges lose a cell's share") {
    // What the weighting avoids: H/A and V/A interpolated linearly, the face at the zone's
    // edge takes the clear cell's conductance and the edge cells' velocities sag (0.31 of
    // 0.5 here); the drop falls short by about one cell's share (measured 9.7 % on 50 cells).
    VectorField U(mesh, "U", "m/s", Vec3{u_in, 0, 0});
    ScalarField p(mesh, "p", "Pa");
    plug_conditions(U, p, u_in);
    FlowSettings s = plug_settings(rho, mu);
    s.momentum_weighted_pressure = false;
    FlowSolver flow(mesh, U, p, s);
    flow.add_porous_zone("bed", 5e7, 2e3);
    REQUIRE(flow.solve_steady().converged);
    const double expected = (mu * 5e7 + 0.5 * rho * u_in * 2e3) * u_in * 0.2;
    std::printf("porous zone, linear coefficients: whole drop %.6g Pa against %.6g\n", inlet_pressure(mesh, p), expected);
    CHECK(inlet_pressure(mesh, p) < 0.95 * expected);
  }
  SECTION("drag beta (u_p - u) in every cell: dp = beta (u - u_p) L") {
    VectorField U(mesh, "U", "m/s", Vec3{u_in, 0, 0});
    ScalarField p(mesh, "p", "Pa");
    plug_conditions(U, p, u_in);
    FlowSolver flow(mesh, U, p, plug_settings(rho, mu));
    const double beta = 300.0;
    std::fill(flow.drag_coefficient().begin(), flow.drag_coefficient().end(), beta);
    std::fill(flow.drag_velocity().begin(), flow.drag_velocity().end(), Vec3{0.1, 0, 0});
    const FlowResiduals r = flow.solve_steady();
    REQUIRE(r.converged);
    // Between cell centres away from the inlet and outlet.
    const auto& xc = mesh.cell_centres();
    const double expected = beta * (u_in - 0.1) * (xc[45].x - xc[5].x);
    const double dp = p.cells()[5] - p.cells()[45];
    std::printf("drag: dp %.6g Pa, expected %.6g Pa (%ld iterations)\n", dp, expected, r.iteration);
    CHECK(dp == Approx(expected).epsilon(1e-4));
  }
}

TEST_CASE("porosity: the volume-averaged equations carry eps rho u and the force -eps grad p", "[fluid][simple][porous]") {
  // Plug flow through eps = 0.4 with drag beta u: the inlet's velocity is the superficial
  // one of the fluid coming in (mass flux rho u_in per area), so inside the interstitial
  // velocity is u = u_in / eps and eps dp/dx = -beta u.
  const Mesh mesh = plug_channel(40);
  const double rho = 1.2, u_in = 0.5, eps = 0.4, beta = 300.0;
  VectorField U(mesh, "U", "m/s", Vec3{u_in, 0, 0});
  ScalarField p(mesh, "p", "Pa");
  plug_conditions(U, p, u_in);
  FlowSolver flow(mesh, U, p, plug_settings(rho, 1.8e-5));
  std::fill(flow.porosity().begin(), flow.porosity().end(), eps);
  std::fill(flow.drag_coefficient().begin(), flow.drag_coefficient().end(), beta);
  const FlowResiduals r = flow.solve_steady();
  REQUIRE(r.converged);
  const auto& xc = mesh.cell_centres();
  const double dpdx = (p.cells()[35] - p.cells()[5]) / (xc[35].x - xc[5].x);
  const Patch& out = *mesh.find_patch("xmax");
  double m_out = 0.0;
  for (long k = 0; k < out.size; ++k) m_out += flow.mass_flux()[static_cast<std::size_t>(out.start + k)];
  const double u = u_in / eps;
  std::printf("porosity 0.4: dp/dx %.6g (expected %.6g), outlet mass flow %.6g kg/s (expected %.6g)\n", dpdx,
              -beta * u / eps, m_out, rho * u_in * 0.1 * 0.1);
  CHECK(dpdx == Approx(-beta * u / eps).epsilon(1e-4));
  CHECK(m_out == Approx(rho * u_in * 0.1 * 0.1).epsilon(1e-8));
  CHECK(U.cells()[20].x == Approx(u).epsilon(1e-4));
}

TEST_CASE("heated plug flow with an ideal-gas density: energy and mass balances", "[fluid][simple][energy]") {
  // Gas enters at 300 K, a uniform heat source q heats it; with no conduction the
  // temperature rises linearly, T(x) = T_in + q x / (G cp), G = rho_in u_in the mass flux
  // per area, and the gas accelerates as its density p0 / (R T) falls: u = G / rho.
  const long nx = 40;
  const Mesh mesh = plug_channel(nx);
  const double p0 = 101325.0, r_gas = 287.0, cp = 1005.0, t_in = 300.0, u_in = 0.2, q = 5e4;
  const double rho_in = p0 / (r_gas * t_in), g_flux = rho_in * u_in;
  VectorField U(mesh, "U", "m/s", Vec3{u_in, 0, 0});
  ScalarField p(mesh, "p", "Pa");
  ScalarField T(mesh, "T", "K", t_in);
  plug_conditions(U, p, u_in);
  T.set_bc("xmin", std::make_unique<FixedValue<double>>(t_in));
  FlowSettings s;
  s.density = rho_in;
  s.viscosity = 1.8e-5;
  s.tolerance_u = s.tolerance_p = 1e-8;
  FlowSolver flow(mesh, U, p, s);
  ScalarTransport energy(flow.geometry(), T, "van_leer");
  std::fill(energy.flux_factor().begin(), energy.flux_factor().end(), cp);
  std::fill(energy.source().begin(), energy.source().end(), q);
  FlowResiduals r;
  for (int it = 0; it < 2000; ++it) {
    r = flow.simple_iteration();
    energy.solve_steady(flow.mass_flux(), 1e-12, 3);
    for (std::size_t c = 0; c < T.cells().size(); ++c) flow.density()[c] = p0 / (r_gas * T.cells()[c]);
    if (r.converged && it > 5) break;
  }
  REQUIRE(r.converged);
  double max_t_err = 0.0, max_u_err = 0.0;
  for (std::size_t c = 0; c < T.cells().size(); ++c) {
    const double x = mesh.cell_centres()[c].x;
    const double t_exact = t_in + q * x / (g_flux * cp);
    // Away from the outlet, whose face carries the last cell's value (zero gradient), so
    // that the last cells are warmer than the exact profile by up to half a cell's rise.
    if (x < 0.8) max_t_err = std::max(max_t_err, std::abs(T.cells()[c] - t_exact));
    max_u_err = std::max(max_u_err, std::abs(U.cells()[c].x - g_flux * r_gas * T.cells()[c] / p0) / u_in);
  }
  // The mass flux leaving equals the one entering; the enthalpy gained equals the heat.
  const Patch& out = *mesh.find_patch("xmax");
  const Patch& in = *mesh.find_patch("xmin");
  double m_out = 0.0, m_in = 0.0, heat_out = 0.0;
  for (long k = 0; k < out.size; ++k) {
    m_out += flow.mass_flux()[static_cast<std::size_t>(out.start + k)];
    heat_out += flow.mass_flux()[static_cast<std::size_t>(out.start + k)] * cp * (T.boundary_value(out.start + k) - t_in);
  }
  for (long k = 0; k < in.size; ++k) m_in -= flow.mass_flux()[static_cast<std::size_t>(in.start + k)];
  const double t_rise = q * 1.0 / (g_flux * cp);
  std::printf("heated plug flow: %ld iterations; T rise %.4f K, max |T - exact| %.2e K, max |u - G/rho| %.2e of u_in, "
              "mass out/in - 1 = %.1e, enthalpy gained / heat - 1 = %.1e\n",
              r.iteration, t_rise, max_t_err, max_u_err, m_out / m_in - 1.0, heat_out / (q * mesh.total_volume()) - 1.0);
  CHECK(max_t_err < 1e-6 * t_rise);
  CHECK(max_u_err < 5e-3);  // measured 4.7e-3, in the first cell; 1e-4 in the middle
  CHECK(heat_out == Approx(q * mesh.total_volume()).epsilon(1e-8));
  CHECK(m_out == Approx(m_in).epsilon(1e-8));
}

TEST_CASE("released mass: continuity, momentum and the released species in plug flow", "[fluid][simple][species]") {
  // Gas of constant density rho enters at the mass flux G0 = rho u_in per area; a uniform
  // source s [kg/(m3 s)] of a species A, released at rest, adds to it, so that
  //   G(x) = G0 + s x                        (continuity with the source),
  //   Y_A(x) = s x / (G0 + s x)              (A's balance d(G Y)/dx = s, no diffusion),
  //   p(x) = (G(L)^2 - G(x)^2) / rho         (d(G u)/dx = -dp/dx, u = G / rho: the gas
  //                                           released at rest is accelerated by the pressure).
  const long nx = 40;
  const Mesh mesh = plug_channel(nx);
  const double rho = 1.2, u_in = 0.2, s_m = 0.1, G0 = rho * u_in;
  VectorField U(mesh, "U", "m/s", Vec3{u_in, 0, 0});
  ScalarField p(mesh, "p", "Pa");
  ScalarField Y(mesh, "Y_A", "1", 0.0);
  plug_conditions(U, p, u_in);
  Y.set_bc("xmin", std::make_unique<FixedValue<double>>(0.0));
  Y.correct_boundary();
  FlowSolver flow(mesh, U, p, plug_settings(rho, 1.8e-5));
  std::fill(flow.mass_source().begin(), flow.mass_source().end(), s_m);
  ScalarTransport species(flow.geometry(), Y, "van_leer");
  std::fill(species.capacity().begin(), species.capacity().end(), rho);
  std::fill(species.source().begin(), species.source().end(), s_m);
  species.mass_source().assign(mesh.cell_volumes().size(), s_m);
  FlowResiduals r;
  for (int it = 0; it < 3000; ++it) {
    r = flow.simple_iteration();
    species.solve_steady(flow.mass_flux(), 1e-12, 3);
    if (r.converged && it > 5) break;
  }
  REQUIRE(r.converged);
  const Patch& out = *mesh.find_patch("xmax");
  double m_out = 0.0, a_out = 0.0;
  for (long k = 0; k < out.size; ++k) {
    const auto f = static_cast<std::size_t>(out.start + k);
    m_out += flow.mass_flux()[f];
    a_out += flow.mass_flux()[f] * Y.boundary_value(out.start + k);
  }
  const double area = 0.1 * 0.1, L = 1.0, GL = G0 + s_m * L;
  // Away from the first and last cells, where the inlet's fixed value and the outlet's zero
  // gradient meet a profile that is not flat (there Y is off by up to 2.6e-3 and u by 1.1e-3
  // m/s, but what crosses the patches is exact).
  double y_err = 0.0, p_err = 0.0, u_err = 0.0;
  for (std::size_t c = 0; c < Y.cells().size(); ++c) {
    const double x = mesh.cell_centres()[c].x, G = G0 + s_m * x;
    if (x < 0.1 || x > 0.9) continue;
    y_err = std::max(y_err, std::abs(Y.cells()[c] - s_m * x / G));
    p_err = std::max(p_err, std::abs(p.cells()[c] - (GL * GL - G * G) / rho));
    u_err = std::max(u_err, std::abs(U.cells()[c].x - G / rho));
  }
  std::printf("released mass in plug flow: %ld iterations; out %.10g kg/s (G(L) A %.10g), A out %.10g kg/s (s V %.10g); "
              "max |Y - exact| %.2e, max |p - exact| %.2e Pa of %.4g, max |u - G/rho| %.2e m/s\n",
              r.iteration, m_out, GL * area, a_out, s_m * mesh.total_volume(), y_err, p_err, (GL * GL - G0 * G0) / rho,
              u_err);
  CHECK(m_out == Approx(GL * area).epsilon(1e-8));
  CHECK(a_out == Approx(s_m * mesh.total_volume()).epsilon(1e-8));
  CHECK(y_err < 5e-5);                                  // measured 2.4e-5 (of Y up to 0.29)
  CHECK(p_err < 5e-3 * (GL * GL - G0 * G0) / rho);      // measured 2.9e-3 of the drop
  CHECK(u_err < 5e-4 * u_in);                           // measured 2.6e-4
}

TEST_CASE("PISO: the transient cavity reaches Ghia's Re = 100 profile, a restart continues bit for bit",
          "[fluid][piso]") {
  const long n = 24;
  const Mesh mesh = clustered_square(n, 0.5);
  auto setup = [&](VectorField& U) {
    for (const char* w : {"xmin", "xmax", "ymin"}) U.set_bc(w, std::make_unique<NoSlip>());
    U.set_bc("ymax", std::make_unique<FixedValue<Vec3>>(Vec3{1, 0, 0}));
  };
  FlowSettings s;
  s.viscosity = 0.01;
  s.convection = "linear";
  s.time_scheme = "backward";
  s.piso_correctors = 2;
  VectorField U(mesh, "U", "m/s");
  ScalarField p(mesh, "p", "Pa");
  setup(U);
  FlowSolver flow(mesh, U, p, s);
  const double dt = 0.02;
  flow.advance_to(1.0, dt);
  const std::vector<double> saved = flow.save_state();
  flow.advance_to(1.2, dt);
  const std::vector<Vec3> u_continued = U.cells();

  // Restart from the saved state in a fresh solver and fields: the same numbers.
  {
    VectorField U2(mesh, "U", "m/s");
    ScalarField p2(mesh, "p", "Pa");
    setup(U2);
    FlowSolver again(mesh, U2, p2, s);
    again.restore_state(saved);
    CHECK(again.time() == Approx(1.0));
    again.advance_to(1.2, dt);
    CHECK(std::memcmp(U2.cells().data(), u_continued.data(), u_continued.size() * sizeof(Vec3)) == 0);
  }

  // On to a steady state, then the centre line u against Ghia et al. (Table I, Re = 100).
  flow.advance_to(12.0, 0.05);
  const FlowResiduals last = flow.advance(0.05);
  std::vector<std::pair<double, double>> line{{0.0, 0.0}};
  for (long j = 0; j < n; ++j) {
    const auto c0 = static_cast<std::size_t>(n / 2 - 1 + n * j), c1 = c0 + 1;
    line.emplace_back(0.5 * (mesh.cell_centres()[c0].y + mesh.cell_centres()[c1].y),
                      0.5 * (U.cells()[c0].x + U.cells()[c1].x));
  }
  line.emplace_back(1.0, 1.0);
  const double ghia_y[] = {0.9766, 0.9531, 0.8516, 0.7344, 0.6172, 0.5, 0.4531, 0.2813, 0.1719, 0.1016, 0.0625};
  const double ghia_u[] = {0.84123, 0.68717, 0.23151, 0.00332, -0.13641, -0.20581, -0.21090, -0.15662, -0.10150, -0.06434, -0.04192};
  double max_err = 0.0;
  for (int k = 0; k < 11; ++k) {
    double u = 0.0;
    for (std::size_t i = 1; i < line.size(); ++i)
      if (ghia_y[k] <= line[i].first) {
        const double t = (ghia_y[k] - line[i - 1].first) / (line[i].first - line[i - 1].first);
        u = line[i - 1].second + t * (line[i].second - line[i - 1].second);
        break;
      }
    max_err = std::max(max_err, std::abs(u - ghia_u[k]));
  }
  std::printf("PISO cavity Re 100, %ld x %ld, t = %.2f: momentum residual %.2e, max |u - Ghia| %.4f\n", n, n,
              flow.time(), last.momentum, max_err);
  CHECK(max_err < 0.02);
}

TEST_CASE("a diverging solve stops with the quantity, the cell and the iteration", "[fluid][errors]") {
  const Mesh mesh = plug_channel(10);
  VectorField U(mesh, "U", "m/s", Vec3{1, 0, 0});
  ScalarField p(mesh, "p", "Pa");
  plug_conditions(U, p, 1.0);
  FlowSolver flow(mesh, U, p, plug_settings(1.0, 1e-3));
  flow.simple_iteration();
  flow.density()[7] = std::nan("");  // as a failing thermo update would leave it
  try {
    flow.simple_iteration();
    FAIL("no error");
  } catch (const xdem::SimulationError& e) {
    CHECK(e.quantity().rfind("U", 0) == 0);
    CHECK(e.location().find("cell 7 ") == 0);
    CHECK(std::string(e.what()).find("iteration 2") != std::string::npos);
  }
}

TEST_CASE("the amg pressure solver with relative tolerances converges to the solution of tight dic solves",
          "[fluid][simple][porous]") {
  // A channel with no-slip walls and a porous block across it: developing flow, and the
  // momentum coefficient jumping at the block's edges. The linear solvers only change the
  // path, not where SIMPLE converges to.
  MeshData d = box_mesh(slab({1, 0.1, 0.1}, 40, 8)).data();
  CellZone bed{"bed", {}};
  for (long j = 0; j < 8; ++j)
    for (long i = 0; i < 40; ++i)
      if (i >= 16 && i < 24) bed.cells.push_back(i + 40 * j);
  d.zones.push_back(bed);
  const Mesh mesh(std::move(d), "walled channel");
  auto run = [&](bool loose, std::vector<double>& p_out, std::vector<Vec3>& u_out) {
    VectorField U(mesh, "U", "m/s", Vec3{0.05, 0, 0});
    ScalarField p(mesh, "p", "Pa");
    plug_conditions(U, p, 0.05);
    U.set_bc("ymin", std::make_unique<NoSlip>());
    U.set_bc("ymax", std::make_unique<NoSlip>());
    FlowSettings s = plug_settings(1.2, 1.8e-5);
    s.tolerance_u = s.tolerance_p = 1e-10;
    if (loose) {
      s.pressure_solver = {"pcg", "amg", 1e-12, 2000, 0.05};
      s.momentum_solver.relative_tolerance = 0.1;
    } else {
      s.pressure_solver.tolerance = 1e-12;
      s.momentum_solver.tolerance = 1e-12;
    }
    FlowSolver flow(mesh, U, p, s);
    flow.add_porous_zone("bed", 5e6, 1e3);
    const FlowResiduals r = flow.solve_steady();
    p_out = p.cells();
    u_out = U.cells();
    std::printf("%s: %ld iterations, inlet p %.8g Pa\n", loose ? "amg, relTol 0.05 / 0.1" : "dic / ilu to 1e-12",
                r.iteration, inlet_pressure(mesh, p));
    return r.converged;
  };
  std::vector<double> p1, p2;
  std::vector<Vec3> u1, u2;
  REQUIRE(run(false, p1, u1));
  REQUIRE(run(true, p2, u2));
  double dp = 0.0, du = 0.0, pmax = 0.0;
  for (std::size_t c = 0; c < p1.size(); ++c) {
    dp = std::max(dp, std::abs(p1[c] - p2[c]));
    du = std::max(du, norm(u1[c] - u2[c]));
    pmax = std::max(pmax, std::abs(p1[c]));
  }
  std::printf("tight against loose solves: max |dp| %.2e of %.2e Pa, max |du| %.2e m/s\n", dp, pmax, du);
  CHECK(dp < 1e-6 * pmax);
  CHECK(du < 1e-6 * 0.05);
}

TEST_CASE("a uniform temperature stays uniform while the porosity changes under a transient flow", "[fluid][piso][energy]") {
  // Particles moving through cells change their porosity every step; the pressure solve
  // meets continuity only to its tolerance. Gas at 300 K entering gas at 300 K must stay
  // at 300 K in every cell whatever the porosity does: the energy equation takes out the
  // temperature times the continuity error (what was measured before: 1e-4 ... 1e-3 K in
  // a bed settling in a column).
  const Mesh mesh = plug_channel(20);
  VectorField U(mesh, "U", "m/s", Vec3{0.1, 0, 0});
  ScalarField p(mesh, "p", "Pa");
  ScalarField T(mesh, "T", "K", 300.0);
  plug_conditions(U, p, 0.1);
  T.set_bc("xmin", std::make_unique<FixedValue<double>>(300.0));
  FlowSettings s = plug_settings(1.2, 1.8e-5);
  // Loose (a few sweeps of the pressure solver), so that continuity errors are there.
  s.pressure_solver.relative_tolerance = 0.5;
  s.pressure_solver.max_iterations = 2;
  FlowSolver flow(mesh, U, p, s);
  ScalarTransport energy(flow.geometry(), T, "van_leer");
  std::fill(energy.flux_factor().begin(), energy.flux_factor().end(), 1005.0);
  std::fill(energy.diffusivity().begin(), energy.diffusivity().end(), 0.026);
  const double dt = 1e-3;
  double worst = 0.0;
  for (int step = 0; step < 50; ++step) {
    for (std::size_t c = 0; c < T.cells().size(); ++c)
      flow.porosity()[c] = 0.6 + 0.3 * std::sin(0.7 * static_cast<double>(step) + 0.37 * static_cast<double>(c));
    flow.advance(dt);
    for (std::size_t c = 0; c < T.cells().size(); ++c) energy.capacity()[c] = flow.porosity()[c] * 1.2 * 1005.0;
    energy.advance(flow.mass_flux(), dt);
    for (double t : T.cells()) worst = std::max(worst, std::abs(t - 300.0));
  }
  INFO("largest departure from 300 K: " << worst << " K");
  CHECK(worst < 1e-9);
}

TEST_CASE("under gravity a column of jittering porosity and drag is hydrostatic at rest and frictional in flow",
          "[fluid][piso][gravity]") {
  // The channel stood upright (gravity along -x), the porosity and the drag coefficient
  // jumping from cell to cell as a packed bed's do, the inlet's pressure fixed_flux_pressure.
  // At rest the discrete weight and pressure force must cancel in every cell and on every
  // face: what was measured before they were made consistent was a checkerboard of cell
  // velocities of 1 ... 20 mm/s and a frictional gradient off by 1 % of rho g in a packed
  // bed's flow; here it is 1e-11 m/s. In flow, the pressure less its hydrostatic part must
  // be that of the same column without gravity, to the linear solvers' tolerance.
  const Mesh mesh = plug_channel(30);
  const double rho = 1.2, g = 9.81;
  auto run = [&](double u_in, double gravity, std::vector<double>& p_out, std::vector<Vec3>& grad_out,
                 std::vector<Vec3>& u_out, double& flux_out) {
    VectorField U(mesh, "U", "m/s", Vec3{u_in, 0, 0});
    ScalarField p(mesh, "p", "Pa");
    plug_conditions(U, p, u_in);
    for (const char* patch : {"xmin", "ymin", "ymax"}) p.set_bc(patch, std::make_unique<FixedFluxPressure>());
    FlowSettings s = plug_settings(rho, 1.8e-5);
    s.gravity = Vec3{-gravity, 0, 0};
    FlowSolver flow(mesh, U, p, s);
    for (std::size_t c = 0; c < mesh.cell_volumes().size(); ++c) {
      const double jitter = std::sin(1.7 * static_cast<double>(c));
      flow.porosity()[c] = 0.43 + 0.05 * jitter;
      flow.drag_coefficient()[c] = 60.0 * (1.0 + 0.5 * jitter);
    }
    for (int step = 0; step < 40; ++step) flow.advance(1e-3);
    p_out = p.cells();
    grad_out = flow.pressure_gradient();
    u_out = U.cells();
    flux_out = 0.0;
    for (long f = 0; f < mesh.n_internal_faces(); ++f)
      flux_out = std::max(flux_out, std::abs(flow.mass_flux()[static_cast<std::size_t>(f)]));
  };
  std::vector<double> p;
  std::vector<Vec3> grad, u;
  double flux = 0.0;
  SECTION("at rest") {
    run(0.0, g, p, grad, u, flux);
    double u_max = 0.0, grad_err = 0.0;
    for (std::size_t c = 0; c < u.size(); ++c) {
      u_max = std::max(u_max, norm(u[c]));
      grad_err = std::max(grad_err, norm(grad[c] - Vec3{-rho * g, 0, 0}));
    }
    std::printf("hydrostatic column: max |u| %.2e m/s, max |mass flux| %.2e kg/s, max |grad p - rho g| %.2e Pa/m\n",
                u_max, flux, grad_err);
    // To the pressure solver's tolerance (1e-8 on the normalised residual).
    CHECK(u_max < 1e-9);
    CHECK(flux < 1e-12);
    CHECK(grad_err < 1e-8 * rho * g);
  }
  SECTION("in flow") {
    std::vector<double> p0;
    std::vector<Vec3> grad0, u0;
    double flux0 = 0.0;
    run(0.005, g, p, grad, u, flux);
    run(0.005, 0.0, p0, grad0, u0, flux0);
    double dg = 0.0, gmax = 0.0, du = 0.0;
    for (std::size_t c = 0; c < u.size(); ++c) {
      dg = std::max(dg, std::abs((grad[c].x + rho * g) - grad0[c].x));
      gmax = std::max(gmax, std::abs(grad0[c].x));
      du = std::max(du, norm(u[c] - u0[c]));
    }
    std::printf("column in flow: frictional gradient with and without gravity differ by %.2e of %.2e Pa/m; "
                "velocities by %.2e m/s\n", dg, gmax, du);
    CHECK(gmax > 0.1);  // the friction is there to compare
    CHECK(dg < 1e-6 * gmax);
    CHECK(du < 1e-9);
  }
}
