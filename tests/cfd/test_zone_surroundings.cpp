// cfd/porous_zone's surroundings with species, in process: dry air entering a duct of humid
// air (transient, the front a third of the way along); the particles' batched sample gives
// the species of the zone and, at each position, the mole fractions of the cell there: dry
// behind the front, the initial humid gas ahead of it, summing to 1 everywhere.
#include <catch2/catch.hpp>

#include <unistd.h>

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

TEST_CASE("cfd/porous_zone species: the particles' surroundings carry their cell's mole fractions", "[cfd][species]") {
  plugins::register_cfd_porous_zone();
  const std::string id = std::to_string(::getpid());
  const fs::path file = fs::temp_directory_path() / ("xdem_zone_surroundings_" + id + ".yaml");
  const fs::path out = fs::temp_directory_path() / ("xdem_zone_surroundings_" + id);
  std::ofstream(file) << R"(flowsheet: front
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
)";
  Flowsheet flowsheet = Flowsheet::load(file.string());
  fs::remove(file);
  {
    Simulation sim(flowsheet, RunOptions{out.string(), "", 1, false});
    sim.run();
  }
  fs::remove_all(out);
  Component& zone = flowsheet.component("duct");
  const auto data = std::dynamic_pointer_cast<const SurroundingsData>(zone.publish("surroundings"));
  REQUIRE(data);
  REQUIRE(data->species() == std::vector<std::string>{"H2O", "N2", "O2"});
  // 0.1 m behind the inlet at 0.5 s: the positions 2 cm (dry) and 28 cm (humid) from it.
  const std::vector<Position> at{{0.02, 0.025, 0.025}, {0.28, 0.025, 0.025}};
  std::vector<FluidSample> samples(at.size());
  std::vector<double> x(at.size() * 3);
  data->sample(at, samples, x);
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
}
