// The finite-volume operators: a manufactured solution of steady convection-diffusion on
// three graded and on three graded-and-distorted (non-orthogonal) 2D meshes, with the
// observed order of the L2 error; discrete conservation on a closed, distorted box (the
// divergence of any flux sums to zero, a transient diffusion with a source gains exactly
// what the source gives); TVD boundedness of a convected step; boundary conditions chosen
// by name.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/config.hpp"
#include "core/error.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/fvm_operators.hpp"
#include "fluid/mesh_generators.hpp"

using namespace xdem::fluid;
using xdem::Vec3;

namespace {

// A unit square of n x n cells, one cell thick with empty front and back, graded, and
// optionally distorted by a smooth map that leaves the boundary in place (so the cells
// are non-orthogonal and skewed, by an amount that stays fixed as the mesh is refined).
Mesh square(long n, std::array<double, 3> grading, double distortion) {
  BoxSpec s;
  s.min = {0, 0, 0};
  s.max = {1, 1, 0.1};
  s.cells = {n, n, 1};
  s.grading = grading;
  s.patch_types[4] = s.patch_types[5] = "empty";
  MeshData d = box_mesh(s).data();
  const double pi = std::acos(-1.0);
  for (Vec3& p : d.points) {
    const double dx = distortion * std::sin(pi * p.x) * std::sin(2 * pi * p.y) / (2 * pi);
    const double dy = distortion * std::sin(2 * pi * p.x) * std::sin(pi * p.y) / (2 * pi);
    p.x += dx;
    p.y += dy;
  }
  return Mesh(std::move(d), "distorted square");
}

// The manufactured solution and its derivatives.
double exact(const Vec3& x) { return std::sin(2 * x.x + 0.5) * std::cos(1.5 * x.y) + x.x * x.y; }
Vec3 exact_grad(const Vec3& x) {
  return {2 * std::cos(2 * x.x + 0.5) * std::cos(1.5 * x.y) + x.y,
          -1.5 * std::sin(2 * x.x + 0.5) * std::sin(1.5 * x.y) + x.x, 0.0};
}
double exact_laplacian(const Vec3& x) { return -6.25 * std::sin(2 * x.x + 0.5) * std::cos(1.5 * x.y); }

// Steady div(u phi) = div(Gamma grad phi) + S with the exact values on the four sides;
// returns the volume-weighted L2 error of the cell values.
double mms_error(const Mesh& mesh, ConvectionScheme scheme, GradientScheme gs) {
  const Vec3 u{1.0, 0.6, 0.0};
  const double gamma = 0.05;
  const FvGeometry g(mesh);
  ScalarField phi(mesh, "phi", "");
  for (const char* name : {"xmin", "xmax", "ymin", "ymax"}) {
    auto bc = std::make_unique<FixedValue<double>>();
    FixedValue<double>* raw = bc.get();
    phi.set_bc(name, std::move(bc));
    const Patch& p = *mesh.find_patch(name);
    for (long k = 0; k < p.size; ++k) raw->values()[static_cast<std::size_t>(k)] = exact(mesh.face_centres()[static_cast<std::size_t>(p.start + k)]);
  }
  phi.correct_boundary();
  const auto nf = static_cast<std::size_t>(mesh.n_faces());
  const auto nc = static_cast<std::size_t>(mesh.n_cells());
  std::vector<double> flux(nf), gam(nf, gamma), s(nc);
  for (std::size_t f = 0; f < nf; ++f) flux[f] = xdem::dot(u, mesh.face_areas()[f]);
  for (std::size_t c = 0; c < nc; ++c) {
    const Vec3& x = mesh.cell_centres()[c];
    s[c] = xdem::dot(u, exact_grad(x)) - gamma * exact_laplacian(x);
  }
  FvMatrix<double> m(mesh);
  std::vector<Vec3> grad(nc);
  auto solver = make_linear_solver({"bicgstab", "ilu", 1e-12, 1000});
  for (int it = 0; it < 200; ++it) {
    fvc::grad(g, phi, grad, gs);
    m.reset();
    fvm::div(m, g, flux, phi, grad, scheme);
    fvm::laplacian(m, g, gam, phi, &grad);
    fvm::source(m, g, s);
    const auto r = m.solve(phi, *solver, it);
    if (r.initial_residual < 1e-11) break;
  }
  double e2 = 0.0, v = 0.0;
  for (std::size_t c = 0; c < nc; ++c) {
    const double e = phi.cells()[c] - exact(mesh.cell_centres()[c]);
    e2 += mesh.cell_volumes()[c] * e * e;
    v += mesh.cell_volumes()[c];
  }
  return std::sqrt(e2 / v);
}

std::array<double, 2> observed_orders(ConvectionScheme scheme, double distortion,
                                      GradientScheme gs = GradientScheme::gauss_linear) {
  double e[3];
  const long n[3] = {16, 32, 64};
  for (int i = 0; i < 3; ++i) e[i] = mms_error(square(n[i], {2.0, 0.5, 1.0}, distortion), scheme, gs);
  std::printf("  MMS errors %.3e %.3e %.3e\n", e[0], e[1], e[2]);
  return {std::log2(e[0] / e[1]), std::log2(e[1] / e[2])};
}

}  // namespace

TEST_CASE("manufactured convection-diffusion: second order on graded and distorted meshes", "[fluid][fvm]") {
  // Measured orders (16 -> 32 -> 64 cells a side, grading 2 in x and 1/2 in y, cell Peclet
  // number 1.25 on the coarsest; distortion 0.3 of the smooth map): linear 2.00 / 2.00
  // graded, 2.03 / 2.01 distorted; van Leer 2.48 / 2.06 distorted; linear_upwind with
  // least-squares gradients 2.16 / 1.79 distorted; upwind 0.84 / 0.87.
  SECTION("linear (central), graded") {
    const auto p = observed_orders(ConvectionScheme::linear, 0.0);
    std::printf("linear, graded: orders %.3f %.3f\n", p[0], p[1]);
    CHECK(p[1] > 1.9);
    CHECK(p[1] < 2.2);
  }
  SECTION("linear (central), graded and distorted (non-orthogonal, skewed)") {
    const auto p = observed_orders(ConvectionScheme::linear, 0.3);
    std::printf("linear, distorted: orders %.3f %.3f\n", p[0], p[1]);
    CHECK(p[1] > 1.8);
  }
  SECTION("van Leer, graded and distorted") {
    const auto p = observed_orders(ConvectionScheme::van_leer, 0.3);
    std::printf("van_leer, distorted: orders %.3f %.3f\n", p[0], p[1]);
    CHECK(p[1] > 1.8);
  }
  SECTION("linear_upwind, distorted, least-squares gradients") {
    const auto p = observed_orders(ConvectionScheme::linear_upwind, 0.3, GradientScheme::least_squares);
    std::printf("linear_upwind, distorted, least squares: orders %.3f %.3f\n", p[0], p[1]);
    CHECK(p[0] > 1.8);
    CHECK(p[1] > 1.7);
  }
  SECTION("upwind is first order (the test can tell)") {
    const auto p = observed_orders(ConvectionScheme::upwind, 0.0);
    std::printf("upwind, graded: orders %.3f %.3f\n", p[0], p[1]);
    CHECK(p[1] < 1.3);
  }
}

TEST_CASE("conservation on a closed distorted box: divergence sums to zero, sources are all gained", "[fluid][fvm]") {
  const Mesh mesh = square(12, {3.0, 1.0, 1.0}, 0.3);  // every patch zero_gradient (closed), but the empty ones
  const FvGeometry g(mesh);
  const auto nf = static_cast<std::size_t>(mesh.n_faces());
  const auto nc = static_cast<std::size_t>(mesh.n_cells());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);

  // Any internal face flux, no flux through the boundary: the cells' divergences cancel.
  std::vector<double> flux(nf, 0.0), div(nc);
  double scale = 0.0;
  for (long f = 0; f < mesh.n_internal_faces(); ++f) flux[static_cast<std::size_t>(f)] = uni(rng);
  fvc::div(g, flux, div);
  double sum = 0.0;
  for (double d : div) {
    sum += d;
    scale = std::max(scale, std::abs(d));
  }
  CHECK(std::abs(sum) <= 1e-14 * scale * static_cast<double>(nc));

  // Transient diffusion with a source and the deferred non-orthogonal correction: the
  // content sum(V phi) grows by sum(V S) dt per step, to the linear solver's tolerance.
  ScalarField phi(mesh, "phi", "");
  for (std::size_t c = 0; c < nc; ++c) phi.cells()[c] = uni(rng);
  phi.correct_boundary();
  std::vector<double> one(nc, 1.0), gamma(nf, 0.7), s(nc), grad_dummy;
  for (std::size_t c = 0; c < nc; ++c) s[c] = 3.0 + uni(rng);
  std::vector<Vec3> grad(nc);
  FvMatrix<double> m(mesh);
  auto solver = make_linear_solver({"bicgstab", "ilu", 1e-14, 1000});
  const double dt = 0.01;
  auto content = [&] {
    double q = 0.0;
    for (std::size_t c = 0; c < nc; ++c) q += mesh.cell_volumes()[c] * phi.cells()[c];
    return q;
  };
  double gained = 0.0;
  for (std::size_t c = 0; c < nc; ++c) gained += mesh.cell_volumes()[c] * s[c] * dt;
  for (int step = 0; step < 5; ++step) {
    const double before = content();
    phi.store_old();
    fvc::grad(g, phi, grad);
    m.reset();
    fvm::ddt(m, g, one, one, phi, dt);
    fvm::laplacian(m, g, gamma, phi, &grad);
    fvm::source(m, g, s);
    m.solve(phi, *solver);
    CHECK(content() - before == Approx(gained).epsilon(1e-11));
  }
}

TEST_CASE("convection of a step: the TVD schemes stay within the initial bounds, central does not", "[fluid][fvm]") {
  const Mesh mesh = square(30, {1.0, 1.0, 1.0}, 0.0);
  const FvGeometry g(mesh);
  const auto nf = static_cast<std::size_t>(mesh.n_faces());
  const auto nc = static_cast<std::size_t>(mesh.n_cells());
  const Vec3 u{1.0, 0.5, 0.0};
  std::vector<double> flux(nf), one(nc, 1.0);
  for (std::size_t f = 0; f < nf; ++f) flux[f] = xdem::dot(u, mesh.face_areas()[f]);
  const double dt = 0.4 / 30.0;  // Courant number 0.4 in x

  auto run = [&](ConvectionScheme scheme) {
    ScalarField phi(mesh, "phi", "");
    auto inlet = std::make_unique<FixedValue<double>>();
    auto* raw = inlet.get();
    phi.set_bc("xmin", std::move(inlet));
    const Patch& p = *mesh.find_patch("xmin");
    for (long k = 0; k < p.size; ++k)
      raw->values()[static_cast<std::size_t>(k)] = mesh.face_centres()[static_cast<std::size_t>(p.start + k)].y > 0.3 ? 1.0 : 0.0;
    phi.set_bc("ymin", std::make_unique<FixedValue<double>>(0.0));
    std::vector<Vec3> grad(nc);
    FvMatrix<double> m(mesh);
    auto solver = make_linear_solver({"bicgstab", "ilu", 1e-12, 1000});
    double lo = 0.0, hi = 0.0;
    for (int step = 0; step < 45; ++step) {
      phi.store_old();
      for (int corr = 0; corr < 30; ++corr) {
        fvc::grad(g, phi, grad);
        m.reset();
        fvm::ddt(m, g, one, one, phi, dt);
        fvm::div(m, g, flux, phi, grad, scheme);
        // The deferred correction iterated to convergence within the step: the bound
        // holds for the converged implicit TVD scheme, not for a partial correction.
        if (m.solve(phi, *solver).initial_residual < 1e-9) break;
      }
      for (double v : phi.cells()) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    return std::array<double, 2>{lo, hi};
  };
  for (ConvectionScheme s : {ConvectionScheme::upwind, ConvectionScheme::van_leer, ConvectionScheme::minmod}) {
    const auto b = run(s);
    std::printf("step convection: scheme %d bounds [%.3e, 1 + %.3e]\n", static_cast<int>(s), b[0], b[1] - 1.0);
    CHECK(b[0] >= -1e-7);
    CHECK(b[1] <= 1.0 + 1e-7);
  }
  const auto c = run(ConvectionScheme::linear);
  std::printf("step convection: central bounds [%.3e, 1 + %.3e]\n", c[0], c[1] - 1.0);
  CHECK((c[0] < -0.01 || c[1] > 1.01));
}

TEST_CASE("boundary conditions by name from the registry, a wrong name or patch is refused", "[fluid][bc]") {
  const Mesh mesh = square(4, {1.0, 1.0, 1.0}, 0.0);
  VectorField u(mesh, "U", "m/s");
  u.set_bc("ymax", make_vector_bc(xdem::Config::parse_string("{type: fixed_value, value: [2 cm/s, 0, 0]}"), "m/s"));
  u.set_bc("ymin", make_vector_bc(xdem::Config::parse_string("{type: no_slip}"), "m/s"));
  u.set_bc("xmin", make_vector_bc(xdem::Config::parse_string("{type: symmetry}"), "m/s"));
  CHECK(u.bc(mesh.patch_of_face(mesh.find_patch("ymax")->start)).type() == "fixed_value");
  CHECK(u.boundary_value(mesh.find_patch("ymax")->start).x == Approx(0.02));
  // Symmetry: the normal component of the boundary value vanishes, the tangential is the cell's.
  u.cells()[0] = {0.3, 0.4, 0.0};
  u.correct_boundary();
  const long f = mesh.find_patch("xmin")->start;
  CHECK(u.boundary_value(f).x == Approx(0.0).margin(1e-15));
  CHECK(u.boundary_value(f).y == Approx(0.4));

  ScalarField t(mesh, "T", "K");
  t.set_bc("xmax", make_scalar_bc(xdem::Config::parse_string("{type: fixed_value, value: 300 K}"), "K"));
  CHECK(t.boundary_value(mesh.find_patch("xmax")->start) == Approx(300.0));
  CHECK_THROWS_AS(make_scalar_bc(xdem::Config::parse_string("{type: fixed_valeu, value: 1}"), ""), xdem::InputError);
  CHECK_THROWS_WITH(make_scalar_bc(xdem::Config::parse_string("{type: zero_gradiant}"), ""),
                    Catch::Contains("zero_gradient"));
  CHECK_THROWS_WITH(t.set_bc("inlet", std::make_unique<ZeroGradient<double>>()), Catch::Contains("xmin"));
  CHECK_THROWS_AS(t.set_bc("zmin", std::make_unique<ZeroGradient<double>>()), xdem::InputError);
  CHECK_THROWS_AS(t.set_bc("xmin", std::make_unique<Empty<double>>()), xdem::InputError);
  CHECK_THROWS_WITH(convection_scheme("vanleer"), Catch::Contains("van_leer"));
  CHECK_THROWS_WITH(make_linear_solver({"gmres", "ilu", 1e-8, 10}), Catch::Contains("bicgstab"));
}

TEST_CASE("transient terms: Euler is first order in time, backward second", "[fluid][fvm]") {
  // A diffusing sine mode on 0 < x < 1 with phi = 0 at both ends: phi = sin(pi x) exp(-pi^2 t).
  BoxSpec b;
  b.max = {1, 0.1, 0.1};
  b.cells = {400, 1, 1};
  for (int k = 2; k < 6; ++k) b.patch_types[static_cast<std::size_t>(k)] = "empty";
  const Mesh mesh = box_mesh(b);
  const FvGeometry g(mesh);
  const double pi = std::acos(-1.0), t_end = 0.1;
  const auto nc = static_cast<std::size_t>(mesh.n_cells());
  auto run = [&](double dt, bool backward) {
    ScalarField phi(mesh, "phi", "");
    phi.set_bc("xmin", std::make_unique<FixedValue<double>>(0.0));
    phi.set_bc("xmax", std::make_unique<FixedValue<double>>(0.0));
    for (std::size_t c = 0; c < nc; ++c) phi.cells()[c] = std::sin(pi * mesh.cell_centres()[c].x);
    phi.correct_boundary();
    std::vector<double> one(nc, 1.0), gamma(static_cast<std::size_t>(mesh.n_faces()), 1.0);
    FvMatrix<double> m(mesh);
    auto solver = make_linear_solver({"pcg", "dic", 1e-13, 2000});
    const int steps = static_cast<int>(std::lround(t_end / dt));
    for (int n = 0; n < steps; ++n) {
      phi.store_old();
      m.reset();
      if (backward)
        fvm::ddt_backward(m, g, one, one, one, phi, dt);
      else
        fvm::ddt(m, g, one, one, phi, dt);
      fvm::laplacian(m, g, gamma, phi, nullptr);
      m.solve(phi, *solver);
    }
    double e = 0.0;
    for (std::size_t c = 0; c < nc; ++c)
      e = std::max(e, std::abs(phi.cells()[c] - std::sin(pi * mesh.cell_centres()[c].x) * std::exp(-pi * pi * t_end)));
    return e;
  };
  const double e1 = run(0.01, false), e2 = run(0.005, false);
  const double b1 = run(0.01, true), b2 = run(0.005, true);
  const double order_euler = std::log2(e1 / e2), order_backward = std::log2(b1 / b2);
  // Measured: Euler 0.97, backward 2.07 (its first step is Euler's).
  std::printf("time order: Euler %.3f (errors %.2e %.2e), backward %.3f (errors %.2e %.2e)\n", order_euler, e1, e2,
              order_backward, b1, b2);
  CHECK(order_euler == Approx(1.0).margin(0.1));
  CHECK(order_backward > 1.8);
}

TEST_CASE("a linear field is reproduced exactly on a randomly distorted 3D mesh (least-squares gradients)",
          "[fluid][fvm]") {
  // The patch test of the diffusion operator: with gradients exact for linear fields, the
  // over-relaxed non-orthogonal and the boundary corrections make every face flux exact,
  // so the converged solution of div(Gamma grad phi) = 0 with linear boundary values is the
  // linear field itself, however skewed and non-orthogonal the cells.
  BoxSpec b;
  b.cells = {6, 6, 6};
  MeshData d = box_mesh(b).data();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(-0.25 / 6, 0.25 / 6);
  for (Vec3& p : d.points) {
    auto inside = [](double v) { return v > 1e-9 && v < 1 - 1e-9; };
    if (inside(p.x) && inside(p.y) && inside(p.z)) p += Vec3{uni(rng), uni(rng), uni(rng)};
  }
  const Mesh mesh(std::move(d), "distorted cube");
  const FvGeometry g(mesh);
  auto exact_linear = [](const Vec3& x) { return 1.0 + x.x + 2.0 * x.y - 3.0 * x.z; };
  ScalarField phi(mesh, "phi", "");
  for (const Patch& p : mesh.patches()) {
    auto bc = std::make_unique<FixedValue<double>>();
    FixedValue<double>* raw = bc.get();
    phi.set_bc(p.name, std::move(bc));
    for (long k = 0; k < p.size; ++k)
      raw->values()[static_cast<std::size_t>(k)] = exact_linear(mesh.face_centres()[static_cast<std::size_t>(p.start + k)]);
  }
  phi.correct_boundary();
  const auto nc = static_cast<std::size_t>(mesh.n_cells());
  std::vector<double> gamma(static_cast<std::size_t>(mesh.n_faces()), 2.0);
  std::vector<Vec3> grad(nc);
  FvMatrix<double> m(mesh);
  auto solver = make_linear_solver({"pcg", "dic", 1e-14, 1000});
  int it = 0;
  for (; it < 200; ++it) {
    fvc::grad(g, phi, grad, GradientScheme::least_squares);
    m.reset();
    fvm::laplacian(m, g, gamma, phi, &grad);
    if (m.solve(phi, *solver).initial_residual < 1e-13) break;
  }
  double err = 0.0;
  for (std::size_t c = 0; c < nc; ++c) err = std::max(err, std::abs(phi.cells()[c] - exact_linear(mesh.cell_centres()[c])));
  std::printf("linear patch test, distorted cube: %d correction passes, max error %.2e\n", it, err);
  CHECK(err < 1e-10);
}

TEST_CASE("pcg with the aggregation multigrid: the solution of dic in a third of the iterations, relTol",
          "[fluid][solver]") {
  // A graded 3D box with a conductance that jumps by 1e4 in a slab (a porous zone's
  // pressure equation), the value fixed on one side: an SPD (negative definite) system.
  BoxSpec b;
  b.cells = {40, 12, 12};
  b.max = {0.3, 0.05, 0.05};
  b.grading = {1.0, 2.0, 1.0};
  const Mesh mesh = box_mesh(b);
  const FvGeometry g(mesh);
  ScalarField p(mesh, "p", "Pa");
  p.set_bc("xmax", std::make_unique<FixedValue<double>>(0.0));
  p.correct_boundary();
  std::vector<double> gamma(static_cast<std::size_t>(mesh.n_faces()), 1.0);
  for (long f = 0; f < mesh.n_faces(); ++f) {
    const double x = mesh.face_centres()[static_cast<std::size_t>(f)].x;
    if (x > 0.1 && x < 0.2) gamma[static_cast<std::size_t>(f)] = 1e-4;
  }
  FvMatrix<double> m(mesh);
  fvm::laplacian(m, g, gamma, p, nullptr);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (double& s : m.source()) s = uni(rng);
  ScalarField p_dic(mesh, "p", "Pa");
  p_dic.set_bc("xmax", std::make_unique<FixedValue<double>>(0.0));
  auto dic = make_linear_solver({"pcg", "dic", 1e-12, 5000});
  auto amg = make_linear_solver({"pcg", "amg", 1e-12, 5000});
  const int it_dic = m.solve(p_dic, *dic).iterations;
  const int it_amg = m.solve(p, *amg).iterations;
  double diff = 0.0, scale = 0.0;
  for (std::size_t c = 0; c < p.cells().size(); ++c) {
    diff = std::max(diff, std::abs(p.cells()[c] - p_dic.cells()[c]));
    scale = std::max(scale, std::abs(p_dic.cells()[c]));
  }
  std::printf("pcg to 1e-12: dic %d iterations, amg %d; max difference %.2e of %.2e\n", it_dic, it_amg, diff, scale);
  CHECK(diff < 1e-9 * scale);
  CHECK(it_amg * 3 < it_dic);  // measured 28 against 94
  // relTol: from zero, the residual 0.05 down, no further.
  LinearSolverSettings rel{"pcg", "amg", 1e-12, 5000, 0.05};
  auto amg_rel = make_linear_solver(rel);
  std::fill(p.cells().begin(), p.cells().end(), 0.0);
  const int it_rel = m.solve(p, *amg_rel).iterations;
  CHECK(it_rel < it_amg / 2);
  CHECK(m.residual(p.cells()) < 0.05);
}

TEST_CASE("gauss_seidel sweeps solve a diagonally dominant convection-diffusion system, bad names are refused",
          "[fluid][solver]") {
  const Mesh mesh = square(16, {1.0, 1.0, 1.0}, 0.0);
  const FvGeometry g(mesh);
  ScalarField phi(mesh, "phi", "");
  phi.set_bc("xmin", std::make_unique<FixedValue<double>>(1.0));
  phi.correct_boundary();
  std::vector<double> gamma(static_cast<std::size_t>(mesh.n_faces()), 0.1);
  FvMatrix<double> m(mesh);
  fvm::laplacian(m, g, gamma, phi, nullptr);
  m.relax(0.7, phi.cells());
  auto gs = make_linear_solver({"gauss_seidel", "symmetric", 1e-10, 5000});
  const SolveReport<double> r = m.solve(phi, *gs);
  std::printf("gauss_seidel: %d symmetric sweeps\n", r.iterations);
  CHECK(m.residual(phi.cells()) < 1e-8);
  CHECK_THROWS_WITH(make_linear_solver({"gauss_seidel", "ilu", 1e-8, 10}), Catch::Contains("symmetric"));
}

TEST_CASE("reconstruct: the cell vectors of face fluxes, exact for a uniform field", "[fluid][fvc]") {
  // A uniform velocity's fluxes u . S on a distorted 2D box (empty front and back) and on a
  // graded 3D box come back as u in every cell; no flux anywhere comes back as zero (what
  // crosses no face of a closed column is no velocity, whatever forces act in it).
  BoxSpec graded;
  graded.max = {1.0, 0.5, 2.0};
  graded.cells = {4, 3, 7};
  graded.grading = {2.0, 0.5, 3.0};
  const Mesh distorted = square(10, {2.0, 1.0, 1.0}, 0.3), box = box_mesh(graded);
  const std::pair<const Mesh*, Vec3> cases[] = {{&distorted, Vec3{0.7, -0.3, 0.0}}, {&box, Vec3{0.7, -0.3, 0.25}}};
  for (const auto& [mesh, v] : cases) {
    const FvGeometry g(*mesh);
    std::vector<double> flux(static_cast<std::size_t>(mesh->n_faces()));
    for (long f = 0; f < mesh->n_faces(); ++f)
      flux[static_cast<std::size_t>(f)] = dot(v, mesh->face_areas()[static_cast<std::size_t>(f)]);
    std::vector<Vec3> out;
    fvc::reconstruct(g, flux, out);
    REQUIRE(out.size() == static_cast<std::size_t>(mesh->n_cells()));
    for (const Vec3& w : out) {
      CHECK(std::abs(w.x - v.x) < 1e-12);
      CHECK(std::abs(w.y - v.y) < 1e-12);
      CHECK(std::abs(w.z - v.z) < 1e-12);
    }
    std::fill(flux.begin(), flux.end(), 0.0);
    fvc::reconstruct(g, flux, out);
    for (const Vec3& w : out) CHECK(norm(w) == 0.0);
  }
}
