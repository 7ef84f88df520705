// The DEM engine as a whole: resting contacts against Hertz statics, walls (plane,
// cylinder, mesh, moving and rotating), contact history across rebuilds and re-sorting,
// bit-for-bit restart from a checkpoint, a held bed, run-to-run determinism with threads,
// particles leaving the domain, a non-finite force, the time-step check, insertion and the store.
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "core/error.hpp"
#include "dem/insertion.hpp"
#include "dem/system.hpp"
#include "impact.hpp"
#include "io/checkpoint.hpp"

using namespace xdem::dem;
using xdem::Vec3;
using xdem::dem::testing::material;

namespace {

MaterialTable one_material(double e = 0.3, double mu = 0.5, double mu_r = 0.0) {
  MaterialTable mats;
  Material m = material("glass", 5e6, 0.45, 2500, e, mu);
  m.rolling_friction = mu_r;
  mats.add(m);
  return mats;
}

// A small settling bed in a box: `n` spheres of 3 mm, random, under gravity.
std::unique_ptr<System> bed(std::size_t n, ContactSettings c = {}, int sort_every = 20, double mu_r = 0.0,
                            std::uint64_t seed = 5) {
  SystemSettings ss;
  ss.time_step = 1e-5;
  ss.skin = 0.4e-3;
  ss.sort_every = sort_every;
  ss.domain = Box{{0, 0, 0}, {0.03, 0.03, 0.2}};
  auto s = std::make_unique<System>(one_material(0.3, 0.5, mu_r), c, ss);
  for (auto& w : box_walls({0, 0, 0}, {0.03, 0.03, 0.2})) s->add_wall(std::move(w));
  Region region;
  region.lo = {0.0, 0.0, 0.0};
  region.hi = {0.03, 0.03, 0.03 + 0.0005 * static_cast<double>(n) / 10};
  InsertionSpec spec;
  spec.diameter.value = 3e-3;
  Rng rng(seed);
  REQUIRE(insert_random(*s, region, n, spec, rng) == n);
  return s;
}

bool same_bits(std::span<const Vec3> a, std::span<const Vec3> b) {
  if (a.size() != b.size()) return false;
  return std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("xdem_test_dem_" + name)).string();
}

}  // namespace

TEST_CASE("a sphere resting on a plane and in a cylinder: Hertz statics", "[dem][walls]") {
  const double r = 2e-3, g = 9.81;
  const MaterialTable mats = one_material(0.2, 0.5);
  const double m = sphere_mass(r, 2500);
  const double estar = mats.effective_youngs_modulus(0, 0);
  // Against a wall of the same material: E* as for two spheres, R* = r.
  const double expect = std::pow(3 * m * g / (4 * estar * std::sqrt(r)), 2.0 / 3.0);
  for (int geometry = 0; geometry < 3; ++geometry) {
    INFO("geometry " << geometry);
    SystemSettings ss;
    ss.gravity = {0, 0, -g};
    ss.time_step = 2e-6;
    System s(mats, ContactSettings{}, ss);
    if (geometry == 0) s.add_wall(std::make_unique<PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
    if (geometry == 1) s.add_wall(std::make_unique<CylinderWall>(Vec3{0, 0, 0.05}, Vec3{1, 0, 0}, 0.05, CylinderSide::Inside));
    if (geometry == 2) {
      // Two triangles forming the square [-1, 1]^2 at z = 0.
      SurfaceMesh sq;
      sq.points = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
      sq.triangles = {{0, 1, 2}, {0, 2, 3}};
      s.add_wall(std::make_unique<MeshWall>(sq));
    }
    s.add_particle({{0.001, 0.0, r + 1e-4}, {}, {}, r, 2500, 0});
    s.run(30000);
    const double z = s.particles().position()[0].z;
    CHECK(r - z == Approx(expect).epsilon(2e-3));
    CHECK(norm(s.particles().velocity()[0]) < 1e-4);
  }
}

TEST_CASE("moving and rotating walls drive the particles", "[dem][walls]") {
  const double r = 2e-3;
  SECTION("a piston pushes a sphere") {
    SystemSettings ss;
    ss.gravity = {};
    ss.time_step = 2e-6;
    System s(one_material(), ContactSettings{}, ss);
    auto piston = std::make_unique<PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1});
    piston->set_motion(WallMotion{{0, 0, 0.2}, {}, {}});
    s.add_wall(std::move(piston));
    s.add_particle({{0, 0, r + 5e-4}, {}, {}, r, 2500, 0});
    s.run(20000);  // 40 ms: the piston travels 8 mm
    CHECK(s.particles().velocity()[0].z >= 0.2 * 0.999);
    CHECK(s.particles().position()[0].z > 0.2 * s.time());
  }
  SECTION("a moving mesh pushes a sphere like the plane") {
    SystemSettings ss;
    ss.gravity = {};
    ss.time_step = 2e-6;
    System s(one_material(), ContactSettings{}, ss);
    SurfaceMesh sq;
    sq.points = {{-0.05, -0.05, 0}, {0.05, -0.05, 0}, {0.05, 0.05, 0}, {-0.05, 0.05, 0}};
    sq.triangles = {{0, 1, 2}, {0, 2, 3}};
    auto piston = std::make_unique<MeshWall>(sq);
    piston->set_motion(WallMotion{{0, 0, 0.2}, {}, {}});
    s.add_wall(std::move(piston));
    s.add_particle({{0.001, 0.002, r + 5e-4}, {}, {}, r, 2500, 0});
    s.run(20000);
    CHECK(s.particles().velocity()[0].z >= 0.2 * 0.999);
    CHECK(s.particles().position()[0].z > 0.2 * s.time());
  }
  SECTION("a rotating drum drags a sphere along its surface") {
    SystemSettings ss;
    ss.gravity = {0, 0, -9.81};
    ss.time_step = 2e-6;
    System s(one_material(0.3, 0.8), ContactSettings{}, ss);
    const double R = 0.05, w = 2.0;  // rad/s about +x
    auto drum = std::make_unique<CylinderWall>(Vec3{0, 0, 0}, Vec3{1, 0, 0}, R, CylinderSide::Inside);
    drum->set_motion(WallMotion{{}, {w, 0, 0}, {0, 0, 0}});
    s.add_wall(std::move(drum));
    s.add_particle({{0, 0, -R + r}, {}, {}, r, 2500, 0});
    s.run(25000);
    // w x (bottom point (0, 0, -R)) = w R e_y: the sphere is carried towards +y and up.
    const Vec3 x = s.particles().position()[0];
    CHECK(x.y > 1e-3);
    CHECK(x.z > -R + r);
    CHECK(std::abs(x.x) < 1e-9);
    // It stays on the mantle (the rotation is a symmetry of the cylinder).
    CHECK(std::hypot(x.y, x.z) == Approx(R - r).epsilon(1e-3));
  }
}

TEST_CASE("closest point on a triangle and STL input", "[dem][walls]") {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  const Vec3 inside = closest_point_on_triangle({0.2, 0.2, 1}, a, b, c);
  CHECK(inside.x == Approx(0.2));
  CHECK(inside.y == Approx(0.2));
  CHECK(inside.z == 0.0);
  CHECK(closest_point_on_triangle({-1, -1, 0.5}, a, b, c) == a);
  CHECK(closest_point_on_triangle({2, -1, 0}, a, b, c) == b);
  const Vec3 e = closest_point_on_triangle({1, 1, 0}, a, b, c);  // onto the hypotenuse
  CHECK(e.x == Approx(0.5));
  CHECK(e.y == Approx(0.5));
  const Vec3 f = closest_point_on_triangle({0.5, -2, 3}, a, b, c);
  CHECK(f == Vec3(0.5, 0, 0));
  const std::string path = temp_path("square.stl");
  {
    std::ofstream out(path);
    out << "solid sq\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1000 0 0\n   vertex 1000 1000 0\n"
           "  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1000 1000 0\n"
           "   vertex 0 1000 0\n  endloop\n endfacet\nendsolid sq\n";
  }
  const SurfaceMesh m = read_stl(path, 1e-3);
  CHECK(m.triangles.size() == 2);
  CHECK(m.points[1].x == Approx(1.0));
  std::remove(path.c_str());
  CHECK_THROWS_AS(read_stl(temp_path("missing.stl")), std::runtime_error);
}

TEST_CASE("contact history survives neighbour rebuilds and re-sorting", "[dem][history]") {
  // Two spheres pressed together and sheared against a plane: run once with a wide skin
  // and no sorting, once rebuilding and re-sorting at every step. The tangential springs
  // must carry over, so both runs agree (up to the order of summation).
  auto make = [](double skin, int sort_every) {
    SystemSettings ss;
    ss.time_step = 2e-6;
    ss.skin = skin;
    ss.sort_every = sort_every;
    auto s = std::make_unique<System>(one_material(0.5, 0.3), ContactSettings{}, ss);
    s->add_wall(std::make_unique<PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}));
    // Near their resting overlaps, so that they stay in touch.
    s->add_particle({{0.0, 0, 1.4984e-3}, {0.05, 0, 0}, {}, 1.5e-3, 2500, 0});
    s->add_particle({{-2.9995e-3, 0, 1.4984e-3}, {0.0, 0, 0}, {0, 3, 0}, 1.5e-3, 2500, 0});
    return s;
  };
  auto a = make(1e-3, 0), b = make(1e-9, 1);
  for (int k = 0; k < 3000; ++k) {
    a->step();
    b->step();
  }
  CHECK(b->stage_times().builds > 1000);
  CHECK(b->stage_times().sorts > 1000);
  const auto ha = a->wall_history(0, 0), hb = b->wall_history(0, 0);
  REQUIRE(ha.size() == 3);
  REQUIRE(hb.size() == 3);
  CHECK(ha[0] != 0.0);
  CHECK(hb[0] == Approx(ha[0]).epsilon(1e-9));
  for (std::int64_t id = 0; id < 2; ++id) {
    const std::size_t ia = *a->particles().find(id), ib = *b->particles().find(id);
    const Vec3 va = a->particles().velocity()[ia], vb = b->particles().velocity()[ib];
    CHECK(vb.x == Approx(va.x).epsilon(1e-9));
    CHECK(vb.z == Approx(va.z).margin(1e-12));
    CHECK(b->particles().angular_velocity()[ib].y == Approx(a->particles().angular_velocity()[ia].y).epsilon(1e-9));
  }
}

TEST_CASE("a contact's history is cleared when it opens", "[dem][history]") {
  SystemSettings ss;
  ss.gravity = {};
  ss.time_step = 1e-6;
  System s(one_material(1.0, 0.5), ContactSettings{}, ss);
  // Glancing impact: the spheres touch, shear and separate.
  s.add_particle({{0, 0, 0}, {0.5, 0.2, 0}, {}, 1.5e-3, 2500, 0});
  s.add_particle({{4e-3, 2.0e-3, 0}, {-0.5, -0.2, 0}, {}, 1.5e-3, 2500, 0});
  bool sheared = false;
  for (int k = 0; k < 20000; ++k) {
    s.step();
    const auto h = s.pair_history(0, 1);
    if (!h.empty() && h[0] != 0.0) sheared = true;
  }
  CHECK(sheared);
  const auto h = s.pair_history(0, 1);
  if (!h.empty()) CHECK((h[0] == 0.0 && h[1] == 0.0 && h[2] == 0.0));
  CHECK(s.coordination_numbers()[0] == 0);
}

namespace {
// A value only the pair (a, b) has, whichever of the two comes first in the list.
double pair_tag(std::int64_t a, std::int64_t b) { return 1.0 + static_cast<double>(std::min(a, b) * 100000 + std::max(a, b)); }

// Tags every pair of the list with pair_tag in component 0 and 2 * pair_tag in component 1.
void tag_pairs(System& s, System::ContactFieldId f) {
  const auto& list = s.pair_list();
  const auto id = s.particles().id();
  auto v = s.contact_field(f);
  REQUIRE(v.size() == 2 * list.pairs());
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      v[2 * k] = pair_tag(id[i], id[list.partners[k]]);
      v[2 * k + 1] = 2.0 * v[2 * k];
    }
}

// Every entry holds its own pair's tag or, for a pair that entered the list since, zero.
std::size_t count_tags(const System& s, System::ContactFieldId f) {
  const auto& list = s.pair_list();
  const auto id = s.particles().id();
  const auto v = s.contact_field(f);
  std::size_t tagged = 0, wrong = 0;
  for (std::size_t i = 0; i < list.rows(); ++i)
    for (std::uint32_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const double tag = pair_tag(id[i], id[list.partners[k]]);
      if (v[2 * k] == tag && v[2 * k + 1] == 2.0 * tag) ++tagged;
      else if (v[2 * k] != 0.0 || v[2 * k + 1] != 0.0) ++wrong;
    }
  CHECK(wrong == 0);
  return tagged;
}
}  // namespace

TEST_CASE("named contact fields stay with their pair through rebuilds, re-sorting and restarts", "[dem][history]") {
  const std::string path = temp_path("contact_fields.h5");
  auto a = bed(300, {}, 1);
  const auto f = a->add_contact_field("bridge", 2);
  CHECK(a->add_contact_field("bridge", 2).index == f.index);  // shared by name
  CHECK_THROWS_AS(a->add_contact_field("bridge", 3), std::invalid_argument);
  a->run(200);  // settling: lists rebuilt and particles re-sorted along the way
  tag_pairs(*a, f);
  const std::size_t tagged0 = count_tags(*a, f);
  const long builds0 = a->stage_times().builds, sorts0 = a->stage_times().sorts;
  a->run(8000);  // falls about 3 cm and packs: pairs come and go
  CHECK(a->stage_times().builds > builds0 + 3);
  CHECK(a->stage_times().sorts > sorts0 + 3);
  const std::size_t kept = count_tags(*a, f);
  INFO("tagged " << tagged0 << " pairs, " << kept << " still in the list with their tag");
  CHECK(kept > 0);
  CHECK(kept <= tagged0);
  CHECK(a->pair_list().pairs() > kept + 20);  // pairs that entered since start at zero
  {
    xdem::io::CheckpointWriter w(path);
    a->save(w, "bed");
    w.close();
  }
  auto b = bed(300, {}, 1, 0.0, 99);
  const auto fb = b->add_contact_field("bridge", 2);
  b->restore(xdem::io::CheckpointReader(path), "bed");
  CHECK(count_tags(*b, fb) == kept);
  a->run(300);
  b->run(300);
  CHECK(count_tags(*b, fb) == count_tags(*a, f));
  CHECK(same_bits(a->particles().position(), b->particles().position()));
  // a flowsheet whose modules do not use the field, or use one the checkpoint lacks
  auto c = bed(300, {}, 1);
  CHECK_THROWS_AS(c->restore(xdem::io::CheckpointReader(path), "bed"), xdem::InputError);
  auto d = bed(300, {}, 1);
  d->add_contact_field("bridge", 2);
  d->add_contact_field("heat_flow", 1);
  CHECK_THROWS_AS(d->restore(xdem::io::CheckpointReader(path), "bed"), xdem::InputError);
  std::remove(path.c_str());
}

TEST_CASE("restart from a checkpoint continues bit-for-bit", "[dem][restart]") {
  ContactSettings c;
  c.rolling = RollingModel::Epsd;
  c.rolling_damping = 0.3;
  const std::string path = temp_path("restart.h5");
  auto a = bed(400, c, 3, 0.1);
  a->run(700);
  {
    xdem::io::CheckpointWriter w(path);
    a->save(w, "bed");
    w.close();
  }
  a->run(800);
  auto b = bed(400, c, 3, 0.1, 99);  // a different packing, replaced by the checkpoint
  {
    const xdem::io::CheckpointReader r(path);
    b->restore(r, "bed");
  }
  CHECK(b->time() == Approx(700 * 1e-5));
  b->run(800);
  CHECK(b->step_count() == a->step_count());
  CHECK(b->time() == a->time());
  CHECK(same_bits(a->particles().position(), b->particles().position()));
  CHECK(same_bits(a->particles().velocity(), b->particles().velocity()));
  CHECK(same_bits(a->particles().angular_velocity(), b->particles().angular_velocity()));
  CHECK(same_bits(a->particles().force(), b->particles().force()));
  CHECK(a->stage_times().builds == b->stage_times().builds);
  std::remove(path.c_str());
}

TEST_CASE("a held bed keeps its particles in place while its clock runs on", "[dem][hold]") {
  auto s = bed(200);
  s->run(3000);  // falling: the particles move
  const std::vector<Vec3> x(s->particles().position().begin(), s->particles().position().end());
  REQUIRE(s->translational_energy() > 0.0);
  const double t = s->time();
  const long steps = s->step_count();
  s->hold(500);
  CHECK(same_bits(s->particles().position(), x));
  CHECK(s->kinetic_energy() == 0.0);
  CHECK(s->step_count() == steps + 500);
  // The clock as 500 steps of run() would advance it.
  double expected = t;
  for (int k = 0; k < 500; ++k) expected += 1e-5;
  CHECK(s->time() == expected);
  // Released again, the particles fall on from rest.
  s->run(10);
  CHECK(!same_bits(s->particles().position(), x));
}

TEST_CASE("threaded runs are identical run to run", "[dem][threads]") {
  const int before = omp_get_max_threads();
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    auto s = bed(2600, ContactSettings{}, 5);
    s->run(300);
    return s;
  };
  auto a = run(2), b = run(2), one = run(1);
  omp_set_num_threads(before);
  CHECK(same_bits(a->particles().position(), b->particles().position()));
  CHECK(same_bits(a->particles().velocity(), b->particles().velocity()));
  CHECK(same_bits(a->particles().torque(), b->particles().torque()));
  // One thread sums in another order: the same up to round-off.
  double worst = 0.0;
  for (std::size_t i = 0; i < a->particles().size(); ++i)
    worst = std::max(worst, norm(a->particles().position()[i] - one->particles().position()[i]));
  CHECK(worst < 1e-9);
}

TEST_CASE("particles leaving the domain are counted and reported", "[dem][bad input]") {
  SystemSettings ss;
  ss.gravity = {};
  ss.time_step = 1e-5;
  ss.domain = Box{{0, 0, 0}, {0.01, 0.01, 0.01}};
  System s(one_material(), ContactSettings{}, ss);
  s.add_particle({{0.005, 0.005, 0.005}, {0, 0, 2.0}, {}, 1e-3, 2500, 0});
  s.add_particle({{0.002, 0.002, 0.002}, {}, {}, 1e-3, 2500, 0});
  s.run(1000);  // 10 ms at 2 m/s: 20 mm, out through the top
  CHECK(s.particles().size() == 1);
  REQUIRE(s.lost_count() == 1);
  CHECK(s.lost_particles()[0].id == 0);
  CHECK(s.lost_particles()[0].position.z > 0.01);
  CHECK(s.particles().id()[0] == 1);
}

TEST_CASE("a non-finite force names the particle, its position and the time", "[dem][bad input]") {
  SystemSettings ss;
  ss.time_step = 1e-5;
  System s(one_material(), ContactSettings{}, ss);
  s.add_particle({{0, 0, 0}, {}, {}, 1e-3, 2500, 0});
  s.add_particle({{0.01, 0, 0}, {}, {}, 1e-3, 2500, 0});
  s.run(3);
  s.particles().external_force()[1] = {0, NAN, 0};
  try {
    s.step();
    FAIL("no error");
  } catch (const xdem::SimulationError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("particle 1") != std::string::npos);
    CHECK(msg.find("(0.01, 0,") != std::string::npos);
    CHECK(msg.find("t = 4e-05 s") != std::string::npos);
    CHECK(e.quantity() == "force");
  }
}

TEST_CASE("time step against the Rayleigh time", "[dem][bad input]") {
  SystemSettings ss;
  ss.time_step = 1e-5;
  System s(one_material(), ContactSettings{}, ss);
  s.add_particle({{0, 0, 0}, {}, {}, 1.5e-3, 2500, 0});
  s.add_particle({{0.01, 0, 0}, {}, {}, 0.5e-3, 2500, 0});
  TimeStepReport rep = s.time_step_report();
  // T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766), G = E/(2(1+nu)), smallest particle.
  const double G = 5e6 / (2 * 1.45);
  CHECK(rep.rayleigh_time == Approx(std::numbers::pi * 0.5e-3 * std::sqrt(2500 / G) / (0.1631 * 0.45 + 0.8766)));
  CHECK(rep.critical_id == 1);
  CHECK_FALSE(rep.warn);
  s.set_time_step(1e-4);
  rep = s.time_step_report();
  CHECK(rep.unstable);
  CHECK(rep.message.find("particle 1") != std::string::npos);
}

TEST_CASE("random and lattice insertion", "[dem][insertion]") {
  SystemSettings ss;
  System s(one_material(), ContactSettings{}, ss);
  Region box;
  box.lo = {0, 0, 0};
  box.hi = {0.02, 0.02, 0.02};
  InsertionSpec spec;
  spec.diameter.kind = SizeDistributionKind::Uniform;
  spec.diameter.min = 1e-3;
  spec.diameter.max = 2e-3;
  Rng rng(3);
  CHECK(insert_random(s, box, 300, spec, rng) == 300);
  const auto x = s.particles().position();
  const auto r = s.particles().radius();
  for (std::size_t i = 0; i < s.particles().size(); ++i) {
    REQUIRE(box.holds(x[i], r[i]));
    for (std::size_t j = i + 1; j < s.particles().size(); ++j) REQUIRE(norm(x[i] - x[j]) >= r[i] + r[j]);
  }
  // The same seed gives the same packing.
  System s2(one_material(), ContactSettings{}, ss);
  Rng rng2(3);
  insert_random(s2, box, 300, spec, rng2);
  CHECK(same_bits(s.particles().position(), s2.particles().position()));
  // A region that cannot hold them all: a shortfall, not an endless loop.
  System s3(one_material(), ContactSettings{}, ss);
  Region small;
  small.hi = {0.004, 0.004, 0.004};
  spec.diameter = SizeDistribution{};
  spec.diameter.value = 2e-3;
  CHECK(insert_random(s3, small, 100, spec, rng, 200) < 100);
  // Lattice: 5 x 5 x 5 centres 4 mm apart in a 20 mm cube.
  System s4(one_material(), ContactSettings{}, ss);
  CHECK(insert_lattice(s4, box, 4e-3, 0, spec, rng) == 125);
  CHECK_THROWS_AS(insert_lattice(s4, box, 1e-3, 0, spec, rng), std::invalid_argument);
  // Cylinder region.
  Region cyl;
  cyl.shape = Region::Shape::Cylinder;
  cyl.point = {0, 0, 0};
  cyl.axis = {0, 0, 1};
  cyl.radius = 0.01;
  cyl.s0 = 0;
  cyl.s1 = 0.01;
  System s5(one_material(), ContactSettings{}, ss);
  CHECK(insert_random(s5, cyl, 50, spec, rng) == 50);
  for (const auto& p : s5.particles().position()) CHECK(std::hypot(p.x, p.y) <= 0.009 + 1e-12);
}

TEST_CASE("size distributions", "[dem][insertion]") {
  Rng rng(11);
  auto stats = [&](const SizeDistribution& d, double& mean, double& sd, double& lo, double& hi) {
    const int n = 20000;
    double s = 0, s2 = 0;
    lo = INFINITY;
    hi = 0;
    for (int k = 0; k < n; ++k) {
      const double v = d.sample(rng);
      s += v;
      s2 += v * v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    mean = s / n;
    sd = std::sqrt(s2 / n - mean * mean);
  };
  double mean, sd, lo, hi;
  SizeDistribution normal;
  normal.kind = SizeDistributionKind::Normal;
  normal.mean = 3e-3;
  normal.std = 0.2e-3;
  stats(normal, mean, sd, lo, hi);
  CHECK(mean == Approx(3e-3).epsilon(0.005));
  CHECK(sd == Approx(0.2e-3).epsilon(0.03));
  SizeDistribution logn = normal;
  logn.kind = SizeDistributionKind::LogNormal;
  logn.std = 0.6e-3;
  logn.min = 1e-3;
  logn.max = 8e-3;
  stats(logn, mean, sd, lo, hi);
  CHECK(mean == Approx(3e-3).epsilon(0.02));
  CHECK(lo >= 1e-3);
  CHECK(hi <= 8e-3);
  SizeDistribution disc;
  disc.kind = SizeDistributionKind::Discrete;
  disc.diameters = {1e-3, 2e-3};
  disc.fractions = {3, 1};
  stats(disc, mean, sd, lo, hi);
  CHECK(mean == Approx(1.25e-3).epsilon(0.01));
  disc.fractions = {1};
  CHECK_THROWS_AS(disc.check(), std::invalid_argument);
  normal.std = 1e-3;  // std > mean/4 without truncation
  CHECK_THROWS_AS(normal.check(), std::invalid_argument);
}

TEST_CASE("particle store: fields follow permutation and removal, checkpoint round trip", "[dem][store]") {
  ParticleStore s;
  const FieldId temp = s.add_field("T_surface", 1, 300.0);
  for (int k = 0; k < 5; ++k) s.add({{double(k), 0, 0}, {}, {}, 1e-3 * (k + 1), 1000, 0});
  const FieldId flux = s.add_field("flux", 3, 0.0);
  CHECK(s.add_field("T_surface", 1).index == temp.index);
  CHECK_THROWS_AS(s.add_field("T_surface", 2), std::invalid_argument);
  for (std::size_t i = 0; i < 5; ++i) {
    s.field(temp)[i] = 300.0 + static_cast<double>(i);
    s.field(flux)[3 * i + 2] = static_cast<double>(i);
  }
  CHECK(s.mass()[1] == Approx(4.0 / 3.0 * std::numbers::pi * 1000 * 8e-9));
  CHECK(s.inertia()[1] == Approx(0.4 * s.mass()[1] * 4e-6));
  s.permute({4, 3, 2, 1, 0});
  CHECK(s.id()[0] == 4);
  CHECK(s.field(temp)[0] == 304.0);
  CHECK(s.field(flux)[2] == 4.0);
  s.remove({0, 1, 0, 0, 1});
  CHECK(s.size() == 3);
  CHECK(s.id()[1] == 2);
  CHECK(s.field(temp)[1] == 302.0);
  CHECK(s.position()[2].x == 1.0);
  const std::string path = temp_path("store.h5");
  {
    xdem::io::CheckpointWriter w(path);
    s.save(w, "p");
    w.close();
  }
  ParticleStore t;
  t.add_field("T_surface", 1);
  t.add_field("flux", 3);
  t.restore(xdem::io::CheckpointReader(path), "p");
  CHECK(t.size() == 3);
  CHECK(t.next_id() == 5);
  CHECK(t.field(*t.find_field("T_surface"))[2] == s.field(temp)[2]);
  CHECK(t.inverse_mass()[0] == s.inverse_mass()[0]);
  ParticleStore u;  // requests no fields: the file's fields are unexpected
  CHECK_THROWS_AS(u.restore(xdem::io::CheckpointReader(path), "p"), xdem::InputError);
  std::remove(path.c_str());
}
