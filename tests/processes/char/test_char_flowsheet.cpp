// End-to-end check of char/oxidation_gasification through the xdem binary: a 6 mm char
// sphere (material `char`) gasified by CO2 at constant density in a uniform stream at
// 1100 K with convection (Ranz-Marshall). The probe table shows the radius shrinking as
// r / r0 = (m / m0)^(1/3) at every row (the char density stays that of the material), the
// conversion probe matches the char mass, and the endothermic gasification cools the
// particle below the gas temperature.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "support/probe_table.hpp"

namespace fs = std::filesystem;

namespace {


// Rate constants for the test only (a conversion of about 10 % in 20 s), not from a source.
const char* kFlowsheet = R"(flowsheet: char_shrinking
description: char sphere gasified by CO2 at constant density
time: {end: 20 s, output_every: 5 s}
components:
  gas:
    type: fluid/uniform_stream
    fluid: flue
    composition: {N2: 0.5, CO2: 0.5}
    temperature: 1100 K
    velocity: [1 m/s, 0, 0]
  char:
    type: particles/single
    shape: sphere
    diameter: 6 mm
    material: char
    temperature: 1100 K
    interior: {cells: 8}
    heat_transfer: {correlation: ranz_marshall}
    processes:
      - type: char/oxidation_gasification
        shrinking: constant_density
        CO2_fraction: 0.5
        co2_pre_exponential: 2.2e8 1/s
        co2_activation_energy: 200 kJ/mol
connections:
  - {from: gas.fluid, to: char.surroundings}
  - {from: char.sources, to: gas.sources}
outputs:
  - {type: probe, quantities: [char.radius, char.char_mass, char.char_conversion, char.T_centre], every: 1 s}
)";

}  // namespace

TEST_CASE("char/oxidation_gasification in a flowsheet: the radius probe shrinks as (m/m0)^(1/3)", "[cli][char]") {
  const fs::path dir = fs::temp_directory_path() / ("xdem_char_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream(dir / "char.yaml") << kFlowsheet;
  }
  const std::string cmd = std::string(XDEM_BINARY) + " run " + (dir / "char.yaml").string() + " -o " +
                          (dir / "out").string() + " > " + (dir / "run.txt").string() + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  auto p = xdem::testing::read_probe_table(dir / "out" / "probes.csv");
  const auto& r = p["char.radius"];
  const auto& m = p["char.char_mass"];
  const auto& x = p["char.char_conversion"];
  const auto& Tc = p["char.T_centre"];
  REQUIRE(r.size() == 21);
  REQUIRE(m.size() == r.size());
  double worst = 0.0, worst_x = 0.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    worst = std::max(worst, std::abs(r[i] / r[0] - std::cbrt(m[i] / m[0])));
    worst_x = std::max(worst_x, std::abs(x[i] - (1.0 - m[i] / m[0])));
  }
  INFO("r/r0 at the end " << r.back() / r[0] << ", conversion " << x.back() << ", centre " << Tc.back()
                          << " K; worst |r/r0 - (m/m0)^(1/3)| " << worst);
  CHECK(r[0] == 3e-3);
  CHECK(x.back() > 0.05);        // the particle did burn
  CHECK(r.back() < 0.99 * r[0]);  // and shrank
  CHECK(worst < 1e-12);
  CHECK(worst_x < 1e-12);
  CHECK(Tc.back() < 1090.0);  // gasification is endothermic
  fs::remove_all(dir);
}

// flowsheets/wood_particle_conversion.yaml: a wet wood sphere in hot air dries, pyrolyses
// and burns the char pyrolysis formed (one solid store): the water goes first, then the
// wood; the char rises to what the wood gives (25 % of it) and falls once the wood is gone;
// the char burning heats the centre above the air.
TEST_CASE("wood_particle_conversion: one particle dries, pyrolyses and burns its own char", "[cli][char][solid_store]") {
  const fs::path dir = fs::temp_directory_path() / ("xdem_wood_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cmd = std::string(XDEM_BINARY) + " run " + XDEM_SOURCE_DIR +
                          "/flowsheets/wood_particle_conversion.yaml -q --set time.end=1800s -o " +
                          (dir / "out").string() + " > " + (dir / "run.txt").string() + " 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  auto p = xdem::testing::read_probe_table(dir / "out" / "probes.csv");
  const auto& t = p["time"];
  const auto& water = p["wood.water_mass"];
  const auto& wood = p["wood.wood_mass"];
  const auto& ch = p["wood.char_mass"];
  const auto& Tc = p["wood.T_centre"];
  REQUIRE(ch.size() == 181);
  std::size_t peak = 0, dry = 0, gone = 0;
  for (std::size_t i = 0; i < ch.size(); ++i) {
    if (ch[i] > ch[peak]) peak = i;
    if (dry == 0 && water[i] == 0.0) dry = i;
    if (gone == 0 && wood[i] < 1e-6 * wood[0]) gone = i;
  }
  INFO("dry at " << t[dry] << " s, wood gone at " << t[gone] << " s, char peak " << ch[peak] << " kg at " << t[peak]
                 << " s, char at the end " << ch.back() << " kg, centre " << Tc.back() << " K");
  CHECK(ch[0] == 0.0);
  REQUIRE(dry > 0);
  REQUIRE(gone > 0);
  CHECK(dry <= gone);
  CHECK(ch[peak] > 0.9 * 0.25 * wood[0]);  // most of the char the wood gives (part burns meanwhile)
  CHECK(ch[peak] <= 0.25 * wood[0]);
  CHECK(ch.back() < 0.6 * ch[peak]);       // and then it burns
  for (std::size_t i = gone + 1; i < ch.size(); ++i) CHECK(ch[i] < ch[i - 1]);
  CHECK(Tc.back() > 1073.0);  // char burning heats the particle above the air
  fs::remove_all(dir);
}
