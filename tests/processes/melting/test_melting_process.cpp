// melting/enthalpy contract battery: bad parameters rejected with a located message; no
// melting (bit-for-bit no change) below T_m; a closed melting particle (adiabatic, heated
// inside) conserves energy and mass to round-off for plate, cylinder and sphere, through
// interior melting and melting out; the melt's enthalpy handed to the fluid on the
// liquid's scale; save/restore continues bit-for-bit; particles re-sorted, removed and
// added mid-run continue bit for bit.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/error.hpp"
#include "melting_driver.hpp"
#include "support/follow_particles.hpp"

using namespace xdem;
using particle::Shape;

namespace {

const thermo::CondensedPhaseDatabase& database() {
  static const auto db = thermo::CondensedPhaseDatabase::load(std::string(XDEM_DATA_DIR) + "/thermo/condensed.yaml");
  return db;
}

// The located message of the InputError that building the process with `yaml` throws.
std::string build_error(const std::string& yaml, const thermo::CondensedPhase& material, double T0 = 260.0) {
  test::MeltingRig rig(Shape::Sphere, 10, 1, material);
  rig.heat.set_radius(0.01);
  rig.heat.set_temperature(T0);
  try {
    rig.build(yaml, &database());
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const Shape kShapes[] = {Shape::Plate, Shape::Cylinder, Shape::Sphere};

}  // namespace

TEST_CASE("melting/enthalpy rejects bad parameters with a located message", "[melting][input]") {
  const auto& ice = database().get("ice");
  const auto wood = database().get("wood");
  CHECK_THAT(build_error("latent_heat: -334 kJ/kg", ice),
             Catch::Contains("process.yaml:1:39: error:") && Catch::Contains("latent_heat must be positive"));
  CHECK_THAT(build_error("latent_heat: 0 J/kg", ice), Catch::Contains("latent_heat must be positive"));
  CHECK_THAT(build_error("", wood), Catch::Contains("process.yaml:1:1: error:") &&
                                        Catch::Contains("'wood' has no melting data") &&
                                        Catch::Contains("melting_temperature and latent_heat"));
  CHECK_THAT(build_error("melting_temperature: 600 K", wood), Catch::Contains("latent_heat"));
  CHECK_THAT(build_error("liquid: watr", ice), Catch::Contains("unknown liquid material 'watr'") &&
                                                    Catch::Contains("did you mean 'water'"));
  CHECK_THAT(build_error("latent_heat: 334 kJ/kg", ice, 280.0), Catch::Contains("above the melting temperature"));
  CHECK_THAT(build_error("latent_heats: 334 kJ/kg", ice), Catch::Contains("latent_heat"));
  CHECK_THAT(build_error("latent_heat: 334 K", ice), Catch::Contains("process.yaml:1:39: error:"));
  CHECK(build_error("melting_temperature: 273.15 K, latent_heat: 334 kJ/kg, liquid: water", ice) == "no error");
  CHECK(build_error("", ice) == "no error");  // the material's melting data
}

TEST_CASE("no melting below the melting temperature: bit-for-bit the plain heat step", "[melting]") {
  const auto& ice = database().get("ice");
  for (Shape shape : kShapes) {
    INFO(particle::shape_name(shape));
    auto setup = [&](particle::HeatConductionBatch& b) {
      b.set_radius(0.01);
      b.set_temperature(250.0);
      b.set_convection(500.0, 272.0);  // surroundings below T_m: the ice warms towards 272 K
      b.set_radiation(0.9, 273.0);
    };
    // the same host, without the process
    test::MeltingRig plain(shape, 12, 2, ice), melting(shape, 12, 2, ice);
    setup(plain.heat);
    setup(melting.heat);
    melting.build("latent_heat: 334 kJ/kg");
    for (int s = 0; s < 2000; ++s) {
      plain.step(0.5);
      melting.step(0.5);
    }
    CHECK(plain.heat.temperature()[0] > 271.9);  // close to the surroundings, still solid
    for (std::size_t j = 0; j < plain.heat.temperature().size(); ++j)
      REQUIRE(melting.heat.temperature()[j] == plain.heat.temperature()[j]);
    CHECK(melting.heat.radius()[0] == 0.01);
    CHECK(melting.probe("melted_mass", 0) == 0.0);
    CHECK(melting.probe("melting_rate", 1) == 0.0);
    CHECK(melting.books.released_mass == 0.0);
    CHECK(melting.books.released_heat == 0.0);
  }
}

TEST_CASE("no mass melts while every cell is below the melting temperature", "[melting]") {
  // Warm water around cold ice: the surface is held at T_m once it gets there, but mass
  // melts only when the outer cell has been heated to T_m.
  const auto& ice = database().get("ice");
  test::MeltingRig rig(Shape::Sphere, 20, 1, ice);
  auto& heat = rig.heat;
  heat.set_radius(0.018);
  heat.set_temperature(257.15);
  heat.set_convection(900.0, 299.15);
  rig.build("latent_heat: 334 kJ/kg");
  bool melted = false;
  for (int s = 0; s < 4000 && !melted; ++s) {
    const auto T = heat.temperature();
    const double hottest = *std::max_element(T.begin(), T.end());
    rig.step(0.005);
    melted = rig.probe("melted_mass", 0) > 0.0;
    if (hottest < 273.15 - 1.0) {  // far from T_m at the start of the step: nothing can melt in it
      REQUIRE_FALSE(melted);
      REQUIRE(heat.radius()[0] == 0.018);
    }
  }
  CHECK(melted);  // and it does melt once there
}

TEST_CASE("a melting particle conserves energy and mass to round-off", "[melting][conservation]") {
  // First closed (adiabatic surface) with heat released inside the inner half only: the
  // inner cells melt first (their melt leaves, the outer shell closes in through the
  // Lagrangian remap). Then heated through the surface until it melts out. Books on the
  // solid's scale: solid enthalpy change = surface heat + sources - enthalpy released
  // with the melt; melted + solid = initial.
  const auto constant = thermo::CondensedPhase::constant("solid", 900.0, 2000.0, 2.0);
  const auto& ice = database().get("ice");  // rho cp linear in T: the step integrates h exactly
  for (const thermo::CondensedPhase* material : {&constant, &ice}) {
    for (Shape shape : kShapes) {
      INFO(material->name() << ", " << particle::shape_name(shape));
      test::MeltingRig rig(shape, 16, 2, *material);
      auto& heat = rig.heat;
      auto& books = rig.books;
      heat.set_radius(0.005);
      heat.set_temperature(265.0);
      heat.radius()[1] = 0.004;
      const auto* process = &rig.build("melting_temperature: 273.15 K, latent_heat: 334 kJ/kg");
      auto sum = [&](const char* q) { return process->probe(q, 0) + process->probe(q, 1); };
      const double E0 = sum("solid_enthalpy"), M0 = sum("solid_mass");
      double worst_energy = 0.0, worst_mass = 0.0;
      auto check_books = [&] {
        const double in = books.source_heat + books.surface_heat;
        worst_energy = std::max(worst_energy, std::abs(sum("solid_enthalpy") - E0 - in + books.released_heat) / in);
        worst_mass = std::max(worst_mass, std::abs(sum("solid_mass") + sum("melted_mass") - M0) / M0);
        REQUIRE(std::abs(books.released_mass - sum("melted_mass")) <= 1e-14 * M0);
      };
      rig.sources = [&heat](std::span<double> Q) {
        for (std::size_t p = 0; p < heat.size(); ++p)
          for (std::size_t i = 0; i < heat.cells() / 2; ++i) Q[heat.index(p, i)] = 2e8;  // W/m3
      };
      bool interior_melting_seen = false;
      for (int s = 0; s < 600; ++s) {
        rig.step(0.01);
        if (process->probe("melted_mass", 0) > 0 && heat.temperature()[heat.index(0, 15)] < 273.0)
          interior_melting_seen = true;
        // adiabatic: what crosses the surface is the round-off of the solve
        REQUIRE(std::abs(books.surface_heat) <= 1e-12 * books.source_heat);
        check_books();
      }
      CHECK(interior_melting_seen);
      CHECK(sum("melted_fraction") > 0.5);
      rig.sources = nullptr;
      heat.set_convection(2000.0, 300.0);
      // melted out but for the ghost of 1e-6 of the radius
      const double ghost = std::pow(1e-6, particle::exponent(shape) + 1);
      int steps = 0;
      while (process->probe("melted_fraction", 0) < 1.0 - 2 * ghost || process->probe("melted_fraction", 1) < 1.0 - 2 * ghost) {
        REQUIRE(++steps < 20000);
        rig.step(0.01);
        check_books();
      }
      for (int s = 0; s < 100; ++s) {  // melted out: nothing more crosses the surface
        const double before = books.surface_heat;
        rig.step(0.01);
        REQUIRE(books.surface_heat == before);
        check_books();
      }
      INFO("worst relative energy residual " << worst_energy << ", mass residual " << worst_mass);
      // round-off accumulated over some 2000 steps (measured: energy <= 1.5e-12, mass <= 8e-13)
      CHECK(worst_energy <= 1e-11);
      CHECK(worst_mass <= 1e-11);
      CHECK(process->probe("solid_mass", 0) <= 2 * ghost * M0);
      CHECK(heat.radius()[0] == 0.005 * 1e-6);
    }
  }
}

TEST_CASE("the melt's enthalpy goes to the fluid on the liquid's scale", "[melting][conservation]") {
  // Convective melting with the real ice data and `liquid: water`: the fluid receives
  // m h_water(T_m); on the solid's scale the melt carried m (h_ice(T_m) + L_f); the
  // particle's books close to round-off with the latter.
  const auto& ice = database().get("ice");
  const auto& water = database().get("water");
  test::MeltingRig rig(Shape::Sphere, 20, 1, ice);
  auto& heat = rig.heat;
  const auto& books = rig.books;
  heat.set_radius(0.01);
  heat.set_temperature(260.0);
  heat.set_convection(1000.0, 300.0);
  const auto* process = &rig.build("latent_heat: 334 kJ/kg, liquid: water", &database());
  const double E0 = process->probe("solid_enthalpy", 0);
  for (int s = 0; s < 4000; ++s) rig.step(0.01);
  const double m = process->probe("melted_mass", 0);
  REQUIRE(m > 0.5 * process->probe("solid_mass", 0));
  CHECK(books.released_mass == Approx(m).epsilon(1e-14));
  CHECK(books.released_heat == Approx(m * water.enthalpy(273.15)).epsilon(1e-12));
  const double carried = m * (ice.enthalpy(273.15) + 334e3);
  const double residual = process->probe("solid_enthalpy", 0) - E0 - books.surface_heat + carried;
  INFO("residual " << residual << " J of " << books.surface_heat << " J in");
  CHECK(std::abs(residual) <= 1e-11 * books.surface_heat);
  // While melting, the surface is reported at T_m (not the half-cell extrapolation).
  CHECK(heat.surface_temperature()[0] == 273.15);
}

TEST_CASE("melting/enthalpy restarts bit-for-bit from its saved state", "[melting][restart]") {
  const auto& ice = database().get("ice");
  auto make_rig = [&ice] {
    auto rig = std::make_unique<test::MeltingRig>(Shape::Sphere, 15, 3, ice);
    rig->heat.set_radius(0.01);
    rig->heat.set_temperature(262.0);
    rig->heat.set_convection(800.0, 295.0);
    rig->build("latent_heat: 334 kJ/kg");
    return rig;
  };
  auto a = make_rig();
  for (int s = 0; s < 3000; ++s) a->step(0.01);
  REQUIRE(a->probe("melted_mass", 0) > 0.0);
  const auto state = a->interior.save();

  auto b = make_rig();
  b->interior.restore(state);
  for (int s = 0; s < 3000; ++s) {
    a->step(0.01);
    b->step(0.01);
  }
  for (std::size_t j = 0; j < a->heat.temperature().size(); ++j) REQUIRE(a->heat.temperature()[j] == b->heat.temperature()[j]);
  for (std::size_t p = 0; p < 3; ++p) {
    CHECK(a->heat.radius()[p] == b->heat.radius()[p]);
    CHECK(a->probe("melted_mass", p) == b->probe("melted_mass", p));
  }
  CHECK(a->interior.save() == b->interior.save());
  // a checkpoint without the process's state is refused
  auto partial = state;
  std::erase_if(partial, [](const auto& entry) { return entry.first == "state/melting/enthalpy/melted"; });
  REQUIRE(partial.size() + 1 == state.size());
  CHECK_THROWS_AS(b->interior.restore(partial), std::invalid_argument);
}

TEST_CASE("melting/enthalpy: particles re-sorted, removed and added mid-run continue bit for bit",
          "[melting][host]") {
  // Particles of different sizes and temperatures in a warm gas: each melts at its own
  // pace, the smallest melts out (its ghost stays). A solid of constant properties: with
  // temperature-dependent ones the heat step's Picard iteration, converged over the whole
  // batch, would take as many iterations as the slowest particle of the batch needs, so a
  // particle alone would differ in the last bits.
  const auto solid = thermo::CondensedPhase::constant("solid", 900.0, 2000.0, 2.0);
  const auto make = [&](const std::vector<double>& radii, const std::vector<double>& temperatures) {
    test::register_melting();
    auto rig = std::make_unique<test::InteriorRig>(solid, thermo::CondensedPhaseDatabase{}, Shape::Sphere, 8,
                                                   radii.size());
    rig->surroundings("N2", 400.0, 1e5, 300.0);
    rig->build("{type: melting/enthalpy, melting_temperature: 273.15 K, latent_heat: 334 kJ/kg}", radii, temperatures);
    return rig;
  };
  // (particle 2 leaves mid-run, particle 1 melts out and stays as a ghost)
  const std::vector<double> radii{4e-3, 1e-3, 3e-3, 3.5e-3}, temperatures{265.0, 270.0, 260.0, 255.0};
  test::check_follows_particles(make, radii, temperatures, 40, 0.2);
  // what the run goes through: every particle melts, the smallest melts out before the
  // re-sorting and is carried on as a ghost, the others are still melting at the end
  auto rig = make(radii, temperatures);
  for (int k = 0; k < 40; ++k) rig->step(0.2);
  CHECK(rig->heat.radius()[1] == 1e-3 * 1e-6);
  for (int k = 0; k < 40; ++k) rig->step(0.2);
  for (std::size_t p : {0, 2, 3}) {
    CHECK(rig->probe("melted_fraction", p) > 0.05);
    CHECK(rig->probe("melted_fraction", p) < 0.99);  // still melting
  }
}
