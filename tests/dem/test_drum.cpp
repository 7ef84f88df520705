// The rotary drum of the DEM engine (dem/drum.hpp): its walls (mantle, end plates with
// openings, lifters as slabs or from an STL mesh) turn rigidly, so that the closest point of every wall to a
// point carried along by the rotation is the rotated closest point, at the same distance,
// moving at w x r; a particle held in the corner between a lifter and the shell is carried
// at w x r; tilting the axis moves a bed towards the outlet; geometry that cannot be built
// is refused with the key it concerns; a discharge plane takes particles out with their
// residence times, and a restarted run continues bit for bit with them.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numbers>

#include "dem/drum.hpp"
#include "dem/insertion.hpp"
#include "dem/system.hpp"
#include "impact.hpp"
#include "io/checkpoint.hpp"

using namespace xdem::dem;
using xdem::Vec3;
using xdem::dem::testing::material;

namespace {

MaterialTable glass(double e = 0.3, double mu = 0.5) {
  MaterialTable mats;
  mats.add(material("glass", 5e6, 0.45, 2500, e, mu));
  return mats;
}

// Rotation of x about the line (c, unit a) by angle phi (Rodrigues).
Vec3 rotate(const Vec3& x, const Vec3& c, const Vec3& a, double phi) {
  const Vec3 w = x - c;
  return c + std::cos(phi) * w + std::sin(phi) * cross(a, w) + ((1.0 - std::cos(phi)) * dot(a, w)) * a;
}

DrumSpec small_drum() {
  DrumSpec d;
  d.point = {0.01, -0.02, 0.03};
  d.axis = normalized(Vec3{1.0, 0.2, -0.1});
  d.radius = 0.05;
  d.length = 0.2;
  d.speed = 2.5;
  d.outlet_opening = 0.02;
  d.lifters.count = 5;
  d.lifters.height = 0.01;
  d.lifters.thickness = 0.002;
  d.lifters.phase = 0.3;
  return d;
}

// A bed of n spheres of diameter d in the lower half of a drum (axial range [s0, s1]).
void fill(System& s, const DrumSpec& d, double s0, double s1, std::size_t n, double dia, std::uint64_t seed) {
  Region r;
  r.shape = Region::Shape::Cylinder;
  r.point = d.point;
  r.axis = d.axis;
  r.radius = d.radius - d.lifters.height - 1e-3;
  r.s0 = s0;
  r.s1 = s1;
  InsertionSpec spec;
  spec.diameter.value = dia;
  Rng rng(seed);
  REQUIRE(insert_random(s, r, n, spec, rng) == n);
}

double mean_axial(const System& s, const DrumSpec& d) {
  double sum = 0.0;
  for (const Vec3& x : s.particles().position()) sum += dot(x - d.point, normalized(d.axis));
  return sum / static_cast<double>(s.particles().size());
}

}  // namespace

TEST_CASE("a drum's mantle, end plates and lifters turn rigidly about its axis", "[dem][drum][walls]") {
  const DrumSpec d = small_drum();
  auto walls = drum_walls(d);
  // Mantle, inlet disc, outlet ring, five lifters.
  REQUIRE(walls.size() == 8);
  CHECK(walls[0]->kind() == "cylinder");
  CHECK(walls[1]->kind() == "annulus");
  CHECK(walls[2]->kind() == "annulus");
  for (std::size_t k = 3; k < 8; ++k) CHECK(walls[k]->kind() == "rectangle");
  const Vec3 a = normalized(d.axis);
  // Lifters from an STL file instead: two triangles of a flight inside the shell, turning too.
  DrumSpec with_mesh = d;
  with_mesh.lifters.count = 0;
  {
    const Vec3 u = normalized(cross(a, Vec3{0, 0, 1})), base = d.point + 0.04 * u;
    const Vec3 tip = d.point + 0.03 * u;
    with_mesh.lifters.mesh = SurfaceMesh{{base + 0.01 * a, base + 0.19 * a, tip + 0.19 * a, tip + 0.01 * a},
                                         {{0, 1, 2}, {0, 2, 3}}};
  }
  for (auto& w : drum_walls(with_mesh)) walls.push_back(std::move(w));
  REQUIRE(walls.size() == 12);  // and its own mantle and plates
  CHECK(walls.back()->kind() == "mesh");
  Rng rng(3);
  for (double t : {0.0, 0.37, 1.9}) {
    for (auto& w : walls) w->move_to(t);
    const double phi = d.speed * t;
    for (int sample = 0; sample < 200; ++sample) {
      // A point inside the drum at t = 0, and where the rotation has carried it by t.
      const double s = rng.uniform(-0.01, 0.21), rho = rng.uniform(0.0, 0.05), angle = rng.uniform(0.0, 6.3);
      const Vec3 u = normalized(cross(a, Vec3{0, 0, 1})), v = cross(a, u);
      const Vec3 x0 = d.point + s * a + (rho * std::cos(angle)) * u + (rho * std::sin(angle)) * v;
      const Vec3 xt = rotate(x0, d.point, a, phi);
      for (auto& w : walls)
        for (std::size_t e = 0; e < w->elements(); ++e) {
          WallProximity p0, pt;
          const bool hit0 = w->nearest_local(e, x0, p0);  // the frame at t = 0
          REQUIRE(w->nearest(e, xt, pt) == hit0);
          if (!hit0) continue;
          CHECK(pt.distance == Approx(p0.distance).margin(1e-12));
          CHECK(norm(pt.point - rotate(p0.point, d.point, a, phi)) < 1e-12);
          // Its surface moves at w x r about the axis.
          const Vec3 expect = cross(d.speed * a, pt.point - d.point);
          CHECK(norm(w->velocity_at(pt.point) - expect) < 1e-12);
        }
    }
  }
  // The lifters stand on the shell, reach height h inwards and are t thick: at t = 0 the
  // first one's tip lies at R - h along its angle, its faces t/2 either side.
  const Vec3 u = normalized(cross(a, std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0})), v = cross(a, u);
  const Vec3 er = std::cos(d.lifters.phase) * u + std::sin(d.lifters.phase) * v, ephi = cross(a, er);
  for (auto& w : walls) w->move_to(0.0);
  WallProximity p;
  const Vec3 mid = d.point + 0.1 * a;
  REQUIRE(walls[3]->nearest(0, mid + (d.radius - d.lifters.height - 0.004) * er, p));
  CHECK(p.distance == Approx(0.004).epsilon(1e-12));
  REQUIRE(walls[3]->nearest(0, mid + (d.radius - 0.005) * er + 0.003 * ephi, p));
  CHECK(p.distance == Approx(0.003 - 0.5 * d.lifters.thickness).epsilon(1e-12));
}

TEST_CASE("a particle in the corner of a lifter and the shell is carried at w x r", "[dem][drum]") {
  // Axis +x, w > 0: the lifter at -y starts horizontal and descends, its outer end lower,
  // so gravity presses the sphere both onto it and into the shell.
  SystemSettings ss;
  ss.gravity = {0, 0, -9.81};
  ss.time_step = 5e-6;
  System s(glass(0.3, 0.8), ContactSettings{}, ss);
  DrumSpec d;
  d.point = {0, 0, 0};
  d.axis = {1, 0, 0};
  d.radius = 0.05;
  d.length = 0.04;
  d.speed = 2.0;
  d.lifters.count = 1;
  d.lifters.height = 0.012;
  d.lifters.thickness = 0.002;
  // The lifters' angle counts from u = a x e_y = +z towards v = a x u = -y: -y is pi/2.
  d.lifters.phase = std::numbers::pi / 2;
  for (auto& w : drum_walls(d)) s.add_wall(std::move(w));
  REQUIRE(s.wall_count() == 4);  // mantle, two closed end plates, the lifter
  WallProximity p;
  REQUIRE(s.wall(3).nearest(0, {0.02, -0.045, 0.004}, p));
  REQUIRE(p.distance == Approx(0.004 - 0.5 * d.lifters.thickness).epsilon(1e-12));  // above its face at -y
  // It starts turning with the drum (a sphere at rest would first be spun by the shell
  // sliding past it and roll off the lifter): from then on only gravity loads it.
  const double r = 3e-3;
  const double z0 = 0.5 * d.lifters.thickness + r;  // on the lifter's face, a radius from the shell
  const Vec3 w{d.speed, 0, 0}, x0{0.02, -std::sqrt((d.radius - r) * (d.radius - r) - z0 * z0), z0};
  s.add_particle({x0, cross(w, x0), w, r, 2500, 0});
  double worst = 0.0;
  int samples = 0;
  while (s.time() < 0.5) {  // a turn of 57 degrees
    s.run(1000);
    if (s.time() < 0.05) continue;  // the contacts settle first
    const Vec3 x = s.particles().position()[0], v = s.particles().velocity()[0];
    const Vec3 rigid = cross(w, x);
    worst = std::max(worst, norm(v - rigid) / norm(rigid));
    ++samples;
    // Still in the corner: a radius from the shell and from the lifter's face.
    CHECK(std::hypot(x.y, x.z) == Approx(d.radius - r).epsilon(2e-3));
  }
  INFO("largest |v - w x r| / |w x r| = " << worst);
  CHECK(samples > 80);
  CHECK(worst < 1e-3);
  // And it has turned with the drum: its angle about the axis advanced by w t.
  const Vec3 x = s.particles().position()[0];
  const double turned = std::atan2(x.z, x.y) - std::atan2(x0.z, x0.y);
  CHECK(std::remainder(turned - d.speed * s.time(), 2 * std::numbers::pi) == Approx(0.0).margin(1e-3));
}

TEST_CASE("an inclined drum moves its bed towards the outlet, a level one does not", "[dem][drum]") {
  double velocity[2] = {0, 0};
  for (int inclined = 0; inclined < 2; ++inclined) {
    SystemSettings ss;
    ss.gravity = {0, 0, -9.81};
    ss.time_step = 2e-5;
    System s(glass(0.3, 0.5), ContactSettings{}, ss);
    DrumSpec d;
    d.point = {0, 0, 0};
    const double alpha = inclined ? 10.0 * std::numbers::pi / 180 : 0.0;
    d.axis = {std::cos(alpha), 0, -std::sin(alpha)};
    d.radius = 0.04;
    d.length = 0.2;
    d.speed = 4.0;
    d.lifters.count = 6;
    d.lifters.height = 0.006;
    for (auto& w : drum_walls(d)) s.add_wall(std::move(w));
    fill(s, d, 0.07, 0.13, 300, 4e-3, 11);
    s.run(10000);  // 0.2 s: the bed lands
    const double s0 = mean_axial(s, d), t0 = s.time();
    s.run(40000);  // 0.8 s
    velocity[inclined] = (mean_axial(s, d) - s0) / (s.time() - t0);
  }
  INFO("mean axial velocity, level: " << velocity[0] << " m/s, inclined by 10 degrees: " << velocity[1] << " m/s");
  CHECK(velocity[1] > 0.02);
  CHECK(std::abs(velocity[0]) < 0.05 * velocity[1]);
}

TEST_CASE("a drum that cannot be built names the key at fault", "[dem][drum][bad input]") {
  auto key_of = [](DrumSpec d) {
    try {
      drum_walls(d);
    } catch (const DrumError& e) {
      return e.key();
    }
    return std::string("none");
  };
  DrumSpec d = small_drum();
  CHECK(key_of(d) == "none");
  DrumSpec tall = d;
  tall.lifters.height = 0.05;
  CHECK(key_of(tall) == "lifters.height");
  DrumSpec crowded = d;
  crowded.lifters.count = 200;
  CHECK(key_of(crowded) == "lifters.count");
  DrumSpec thick = d;
  thick.lifters.thickness = 0.03;
  CHECK(key_of(thick) == "lifters.thickness");
  DrumSpec wide = d;
  wide.outlet_opening = 0.06;
  CHECK(key_of(wide) == "outlet.opening");
  DrumSpec mesh = d;
  mesh.lifters.count = 0;
  mesh.lifters.mesh = SurfaceMesh{{d.point + Vec3{0, 0, 0.01}, d.point + Vec3{0.05, 0, 0.01}, d.point + Vec3{0.05, 0, 0.06}},
                                  {{0, 1, 2}}};
  CHECK(key_of(mesh) == "lifters.file");  // its third corner pokes through the shell
  // Against the particles: the outlet opening and the gap between the lifters' tips.
  CHECK_THROWS_AS(check_drum_particles(d, 0.041), DrumError);
  CHECK_NOTHROW(check_drum_particles(d, 0.01));
  DrumSpec many = d;
  many.lifters.count = 40;  // tips 2 (R - h) sin(pi/40) - t = 4.3 mm apart
  CHECK_NOTHROW(drum_walls(many));
  try {
    check_drum_particles(many, 0.005);
    FAIL("particles larger than the lifters' gap were accepted");
  } catch (const DrumError& e) {
    CHECK(e.key() == "lifters.count");
  }
}

TEST_CASE("discharged particles leave with their residence times, a restart continues bit for bit",
          "[dem][drum][restart]") {
  // A steep drum fed at its inlet: the balance fed = held + discharged + lost holds at
  // every moment, every residence time is the discharge time minus the insertion time.
  auto make = [](std::uint64_t seed) {
    SystemSettings ss;
    ss.gravity = {0, 0, -9.81};
    ss.time_step = 2e-5;
    ss.domain = Box{{-0.05, -0.05, -0.1}, {0.15, 0.05, 0.05}};
    auto s = std::make_unique<System>(glass(0.3, 0.5), ContactSettings{}, ss);
    DrumSpec d;
    d.axis = {std::cos(0.3), 0, -std::sin(0.3)};
    d.radius = 0.03;
    d.length = 0.08;
    d.speed = 5.0;
    d.outlet_opening = 0.02;
    d.lifters.count = 4;
    d.lifters.height = 0.005;
    for (auto& w : drum_walls(d)) s->add_wall(std::move(w));
    s->add_discharge({d.point + d.length * d.axis, d.axis});
    fill(*s, d, 0.0, 0.08, 120, 4e-3, seed);
    return std::make_pair(std::move(s), d);
  };
  auto [a, d] = make(1);
  REQUIRE(a->insertion_time_field());
  a->set_time(0.0);
  Region inlet;
  inlet.shape = Region::Shape::Cylinder;
  inlet.point = d.point;
  inlet.axis = d.axis;
  inlet.radius = 0.015;
  inlet.s0 = 0.002;
  inlet.s1 = 0.02;
  InsertionSpec spec;
  spec.diameter.value = 4e-3;
  Rng feed(7);
  auto run = [&](System& s, Rng& rng, int rounds) {
    for (int k = 0; k < rounds; ++k) {
      s.run(500);
      if (insert_random(s, inlet, 2, spec, rng, 200) > 0) s.refresh();
      const std::size_t fed = static_cast<std::size_t>(s.particles().next_id());
      REQUIRE(fed == s.particles().size() + s.discharged().size() + s.lost_count());
    }
  };
  run(*a, feed, 60);  // 0.6 s
  const std::string path = (std::filesystem::temp_directory_path() / "xdem_test_drum_restart.h5").string();
  {
    xdem::io::CheckpointWriter w(path);
    a->save(w, "drum");
    w.close();
  }
  const auto feed_state = feed.state();
  run(*a, feed, 60);
  REQUIRE(a->discharged().size() > 20);
  CHECK(a->lost_count() == 0);
  for (const auto& p : a->discharged()) {
    CHECK(p.inserted >= 0.0);
    CHECK(p.time > p.inserted);
    CHECK(p.time <= a->time());
  }
  // The restarted run: same particles, insertion times, discharges.
  auto [b, d2] = make(99);
  {
    const xdem::io::CheckpointReader r(path);
    b->restore(r, "drum");
  }
  Rng feed_b(1);
  feed_b.set_state(feed_state);
  run(*b, feed_b, 60);
  REQUIRE(b->particles().size() == a->particles().size());
  CHECK(std::memcmp(a->particles().position().data(), b->particles().position().data(),
                    a->particles().size() * sizeof(Vec3)) == 0);
  const auto ta = a->particles().field(*a->insertion_time_field());
  const auto tb = b->particles().field(*b->insertion_time_field());
  CHECK(std::equal(ta.begin(), ta.end(), tb.begin(), tb.end()));
  REQUIRE(b->discharged().size() == a->discharged().size());
  for (std::size_t k = 0; k < a->discharged().size(); ++k) {
    CHECK(a->discharged()[k].id == b->discharged()[k].id);
    CHECK(a->discharged()[k].time == b->discharged()[k].time);
    CHECK(a->discharged()[k].inserted == b->discharged()[k].inserted);
  }
  std::remove(path.c_str());
}
