// cfd/porous_zone's surroundings with species, in process: dry air entering a duct of humid
// air (transient, the front a third of the way along); the particles' batched sample gives
// the species of the zone and, at each position, the mole fractions of the cell there: dry
// behind the front, the initial humid gas ahead of it, summing to 1 everywhere; a sphere
// across two cells sees them with the zone's void-fraction weights.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "components/cfd/porous_zone/porous_zone.hpp"
#include "flowsheet/component.hpp"
#include "flowsheet/flowsheet.hpp"
#include "flowsheet/simulation.hpp"

using namespace xdem;
using namespace xdem::flowsheet;
namespace fs = std::filesystem;

namespace {

// Dry air entering a duct of humid air for 0.5 s, with the zone's scalar_convection scheme;
// the loaded flowsheet after its run.
Flowsheet run_front(const std::string& scheme) {
  if (!component_registry().contains("cfd/porous_zone")) plugins::register_cfd_porous_zone();
  const std::string id = std::to_string(::getpid()) + "_" + scheme;
  const fs::path file = fs::temp_directory_path() / ("xdem_zone_surroundings_" + id + ".yaml");
  const fs::path out = fs::temp_directory_path() / ("xdem_zone_surroundings_" + id);
  std::ofstream(file) << std::string(R"(flowsheet: front
time: {end: 0.5 s, coupling: 0.5 s}
components:
  duct:
    type: cfd/porous_zone
    mesh: {box: {max: [0.3 m, 0.05 m, 0.05 m], cells: [30, 1, 1], names: {xmin: inlet, xmax: outlet}}}
    fluid: {name: humid_air, composition: {N2: 0.75, O2: 0.20, H2O: 0.05}}
    temperature: 350 K
    gravity: [0, 0, 0]
    mode: transient
    time_step: 10 ms
    boundaries:
      inlet: {type: inlet, velocity: [0.2 m/s, 0, 0], temperature: 350 K, composition: {N2: 0.79, O2: 0.21}}
      outlet: {type: outlet}
      ymin: {type: symmetry}
      ymax: {type: symmetry}
      zmin: {type: symmetry}
      zmax: {type: symmetry}
)") + "    scalar_convection: " + scheme + "\n";
  Flowsheet flowsheet = Flowsheet::load(file.string());
  fs::remove(file);
  {
    Simulation sim(flowsheet, RunOptions{out.string(), "", 1, false});
    sim.run();
  }
  fs::remove_all(out);
  return flowsheet;
}

}  // namespace

TEST_CASE("cfd/porous_zone species: the particles' surroundings carry their cell's mole fractions", "[cfd][species]") {
  Flowsheet flowsheet = run_front("van_leer");
  Component& zone = flowsheet.component("duct");
  const auto data = std::dynamic_pointer_cast<const SurroundingsData>(zone.publish("surroundings"));
  REQUIRE(data);
  REQUIRE(data->species() == std::vector<std::string>{"H2O", "N2", "O2"});
  // 0.1 m behind the inlet at 0.5 s: the positions 2 cm (dry) and 28 cm (humid) from it.
  const std::vector<Position> at{{0.02, 0.025, 0.025}, {0.28, 0.025, 0.025}};
  std::vector<FluidSample> samples(at.size());
  std::vector<double> x(at.size() * 3);
  data->sample(at, {}, samples, x);
  INFO("x_H2O " << x[0] << " near the inlet, " << x[3] << " near the outlet; x_O2 " << x[2] << ", " << x[5]);
  CHECK(x[0] < 1e-4);  // the inlet's dry air (measured 3.7e-6: the front smeared by diffusion and the scheme)
  CHECK(x[2] == Approx(0.21).epsilon(1e-5));
  CHECK(x[3] == Approx(0.05).epsilon(1e-5));            // the initial humid gas, not yet reached
  CHECK(x[5] == Approx(0.20).epsilon(1e-5));
  for (std::size_t i = 0; i < at.size(); ++i) CHECK(x[3 * i] + x[3 * i + 1] + x[3 * i + 2] == Approx(1.0).epsilon(1e-12));
  // The mean composition is the fluid's as given.
  const auto mean = data->composition();
  REQUIRE(mean.size() == 3);
  CHECK(mean[0] == Approx(0.05).epsilon(1e-12));
  // The humid cell's density is the ideal gas's of its own composition (lighter).
  CHECK(samples[1].density < samples[0].density);

  // A particle sees the cells its sphere overlaps, with the weights of the zone's void
  // fraction (void_fraction/divided): a sphere of 4 mm radius inside one 10 mm cell sees
  // that cell exactly, one centred on the face between the cells either side of the front
  // (x = 0.10 m: cells 9 and 10) sees their mean, to the resolution of the divided
  // scheme's pieces.
  const std::vector<Position> cell9{{0.095, 0.025, 0.025}}, cell10{{0.105, 0.025, 0.025}}, face{{0.10, 0.025, 0.025}};
  const std::vector<double> radius{0.004};
  std::vector<FluidSample> a(1), b(1), mid(1), inside(1);
  std::vector<double> xa(3), xb(3), xmid(3), xinside(3);
  data->sample(cell9, {}, a, xa);
  data->sample(cell10, {}, b, xb);
  data->sample(face, radius, mid, xmid);
  data->sample(cell9, radius, inside, xinside);
  INFO("x_H2O cell 9 " << xa[0] << ", cell 10 " << xb[0] << ", sphere on their face " << xmid[0]);
  REQUIRE(std::abs(xb[0] - xa[0]) > 1e-4);  // the front lies there: the cells differ
  // One piece of the 60 (3 shells x 20 directions) is the scheme's resolution: the pieces
  // on the face plane go to one side (measured: 31/60 and 29/60).
  const double piece = 1.0 / 60.0 + 1e-9;
  CHECK(std::abs(xmid[0] - 0.5 * (xa[0] + xb[0])) <= piece * std::abs(xb[0] - xa[0]));
  CHECK(std::abs(mid[0].density - 0.5 * (a[0].density + b[0].density)) <= piece * std::abs(b[0].density - a[0].density));
  CHECK(xmid[0] + xmid[1] + xmid[2] == Approx(1.0).epsilon(1e-12));
  for (int k = 0; k < 3; ++k) CHECK(xinside[k] == Approx(xa[k]).epsilon(1e-12));
  CHECK(inside[0].density == Approx(a[0].density).epsilon(1e-12));
  CHECK(inside[0].porosity == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("cfd/porous_zone: the species front is sharper with a TVD limiter than upwind", "[cfd][species]") {
  // The cells (of 1 cm) in which the front stands half-way, 0.1 < theta < 0.9 with theta
  // the dry share (x_H2O from 0.05 to 0): van Leer keeps it within fewer cells than upwind
  // (measured: 4 against 9).
  auto width = [](Flowsheet flowsheet) {
    const auto data = std::dynamic_pointer_cast<const SurroundingsData>(flowsheet.component("duct").publish("surroundings"));
    std::vector<Position> at;
    for (int i = 0; i < 30; ++i) at.push_back({0.005 + 0.01 * i, 0.025, 0.025});
    std::vector<FluidSample> samples(at.size());
    std::vector<double> x(at.size() * 3);
    data->sample(at, {}, samples, x);
    int cells = 0;
    for (std::size_t i = 0; i < at.size(); ++i) {
      const double theta = 1.0 - x[3 * i] / 0.05;
      cells += theta > 0.1 && theta < 0.9;
    }
    return cells;
  };
  const int tvd = width(run_front("van_leer")), upwind = width(run_front("upwind"));
  INFO("front over " << tvd << " cells (van Leer), " << upwind << " (upwind)");
  CHECK(tvd >= 1);
  CHECK(tvd < upwind);
}
