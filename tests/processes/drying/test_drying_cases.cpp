// The biomass drying cases A (d = 10 mm) and B (12 mm) of the seed paper, run through the
// xdem program with flowsheets/biomass_drying_particle.yaml: the checks that `xdem
// validate` cannot express because they derive a time from a curve or compare two runs.
//   - the core reaches T_sat(2.4 bar) and stays within 1 K of it for most of the run, then
//     leaves the plateau and rises to the steam temperature (170 degC);
//   - it leaves later for B than for A, with t_B / t_A within 15 % of the seed's 27 s / 20 s;
//   - the drying rate of case B shows the seed's periods: warm-up AB (from condensation,
//     rate < 0, up to the maximum), constant rate BC (within 5 % of the maximum for at least
//     100 s while the surface is wet, within 5 K of T_sat), falling rate CD (100 s means
//     decreasing until the particle is dry).
// The leaving times are printed next to the seed's. And a run restarted from a checkpoint in
// the middle of the drying continues bit-for-bit (moisture state, accumulators, probes).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "io/checkpoint.hpp"
#include "thermo/water_saturation.hpp"

#include "support/probe_table.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kSource = XDEM_SOURCE_DIR;
constexpr double kGas = 443.15;  // K, 170 degC

struct Probes {
  std::vector<double> t, T_centre, T_surface, moisture, rate, water;
};

int run_xdem(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(XDEM_BINARY) + " " + args + " > '" + log.string() + "' 2>&1";
  const int raw = std::system(cmd.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Probes run_case(const std::string& name, const std::string& overrides) {
  const fs::path out = fs::temp_directory_path() / ("xdem_drying_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(out);
  const std::string cmd = std::string(XDEM_BINARY) + " run " + kSource + "/flowsheets/biomass_drying_particle.yaml -q -o '" +
                          out.string() + "' " + overrides + " > '" + out.string() + ".log' 2>&1";
  const int status = std::system(cmd.c_str());
  INFO("command: " << cmd);
  REQUIRE(status == 0);
  const auto table = xdem::testing::read_probe_table(out / "probes.csv");
  auto column = [&](const std::string& title) {
    const auto it = table.find(title);
    REQUIRE(it != table.end());
    return it->second;
  };
  Probes p;
  p.t = column("time");
  p.T_centre = column("wood.T_centre");
  p.T_surface = column("wood.T_surface");
  p.moisture = column("wood.moisture");
  p.rate = column("wood.drying_rate");
  p.water = column("wood.water_mass");
  fs::remove_all(out);
  fs::remove(out.string() + ".log");
  return p;
}

struct Plateau {
  std::size_t reach = 0, leave = 0;  // indices: first within 1 K of T_sat; first outside after that
};

// The core plateau: from the first sample within 1 K of T_sat to the first sample after it
// that is not (the probe leaves the band when the last wet cells at the centre dry).
Plateau plateau(const Probes& p, double T_sat) {
  Plateau q;
  const std::size_t n = p.t.size();
  while (q.reach < n && std::abs(p.T_centre[q.reach] - T_sat) > 1.0) ++q.reach;
  q.leave = q.reach;
  while (q.leave < n && std::abs(p.T_centre[q.leave] - T_sat) <= 1.0) ++q.leave;
  return q;
}

void check_case(const Probes& p, const Plateau& q, double T_sat) {
  const std::size_t n = p.t.size();
  REQUIRE(q.reach < n);
  REQUIRE(q.leave < n);
  const double t_reach = p.t[q.reach], t_leave = p.t[q.leave];
  INFO("reach " << t_reach << " s, leave " << t_leave << " s");
  // The plateau is most of the time before the core leaves it.
  CHECK(t_leave - t_reach >= 0.5 * t_leave);
  // The core leaves upwards: within 60 s it is above T_sat + 1 K and it never comes back.
  std::size_t up = q.leave;
  while (up < n && p.T_centre[up] <= T_sat + 1.0) ++up;
  REQUIRE(up < n);
  CHECK(p.t[up] - t_leave <= 60.0);
  bool back = false;
  for (std::size_t i = up; i < n; ++i) back = back || p.T_centre[i] <= T_sat + 1.0;
  CHECK_FALSE(back);
  // The water is gone when the core has left, and both ends are at the steam temperature.
  CHECK(p.water[up] == 0.0);
  CHECK(std::abs(p.T_centre.back() - kGas) < 1.0);
  CHECK(std::abs(p.T_surface.back() - kGas) < 1.0);
}

}  // namespace

TEST_CASE("biomass drying cases A and B: plateau at T_sat, later for B, ratio against the seed", "[drying][cases]") {
  const double T_sat = xdem::thermo::water_saturation_temperature(2.4e5);
  // Catch enters the test case once per section: run the two cases only once.
  static const Probes a = run_case("a", "");
  static const Probes b = run_case("b", "--set components.wood.diameter=12mm");
  const Plateau qa = plateau(a, T_sat), qb = plateau(b, T_sat);
  SECTION("case A") { check_case(a, qa, T_sat); }
  SECTION("case B") { check_case(b, qb, T_sat); }
  SECTION("B leaves the plateau later, in the seed's ratio") {
    REQUIRE(qa.leave < a.t.size());
    REQUIRE(qb.leave < b.t.size());
    const double t_a = a.t[qa.leave], t_b = b.t[qb.leave];
    const double ratio = t_b / t_a, seed = 27.0 / 20.0;
    WARN("core leaves the plateau at t_A = " << t_a << " s (seed: 20 s), t_B = " << t_b
                                             << " s (seed: 27 s); t_B/t_A = " << ratio << " (seed: " << seed << ", "
                                             << 100.0 * (ratio / seed - 1.0) << " %)");
    CHECK(t_b > t_a);
    CHECK(std::abs(ratio / seed - 1.0) <= 0.15);
  }
  SECTION("the drying rate of case B shows warm-up, constant-rate and falling-rate periods") {
    const Probes& p = b;
    const std::size_t n = p.t.size();
    const double peak = *std::max_element(p.rate.begin(), p.rate.end());
    REQUIRE(peak > 0.0);
    // AB: the cold particle first gains water (rate < 0, condensation), then the rate rises.
    CHECK(p.rate[1] < 0.0);
    CHECK(*std::max_element(p.water.begin(), p.water.end()) > p.water[0]);
    // BC: the longest stretch within 5 % of the maximum rate.
    std::size_t bc_start = 0, bc_end = 0;
    for (std::size_t i = 0; i < n;) {
      if (p.rate[i] < 0.95 * peak) {
        ++i;
        continue;
      }
      std::size_t j = i;
      while (j + 1 < n && p.rate[j + 1] >= 0.95 * peak) ++j;
      if (p.t[j] - p.t[i] > p.t[bc_end] - p.t[bc_start]) bc_start = i, bc_end = j;
      i = j + 1;
    }
    const double bc = p.t[bc_end] - p.t[bc_start];
    WARN("case B: constant-rate period BC from " << p.t[bc_start] << " s to " << p.t[bc_end] << " s at "
                                                << 1e3 * 3600.0 * peak << " g/h (maximum)");
    CHECK(bc >= 100.0);
    // ... reached by a rising rate (AB): from the end of condensation the 20 s means increase.
    std::size_t wet = 0;
    while (wet < n && p.rate[wet] < 0.0) ++wet;
    REQUIRE(wet < bc_start);
    double last = -INFINITY;
    bool rising = true;
    for (std::size_t i = wet; i + 20 <= bc_start; i += 20) {
      double mean = 0.0;
      for (std::size_t k = i; k < i + 20; ++k) mean += p.rate[k] / 20.0;
      rising = rising && mean > last;
      last = mean;
    }
    CHECK(rising);
    // ... while the surface is wet: within 5 K of T_sat, all heat goes into evaporation.
    for (std::size_t i = bc_start; i <= bc_end; ++i) CHECK(p.T_surface[i] - T_sat < 5.0);
    // CD: afterwards the 100 s means fall until the particle is dry.
    std::vector<double> means;
    for (std::size_t i = bc_end + 1; i + 100 <= n; i += 100) {
      double mean = 0.0;
      for (std::size_t k = i; k < i + 100; ++k) mean += p.rate[k] / 100.0;
      means.push_back(mean);
      if (mean < 0.01 * peak) break;
    }
    REQUIRE(means.size() >= 3);
    for (std::size_t k = 1; k < means.size(); ++k) CHECK(means[k] < means[k - 1]);
    CHECK(means.back() < 0.01 * peak);
  }
}

TEST_CASE("biomass drying: a restart in the middle of the drying continues bit-for-bit", "[drying][cases][restart]") {
  const std::string flowsheet = kSource + "/flowsheets/biomass_drying_particle.yaml";
  const fs::path base = fs::temp_directory_path() / ("xdem_drying_restart_" + std::to_string(::getpid()));
  const fs::path full = base / "full", restarted = base / "restarted";
  fs::remove_all(base);
  fs::create_directories(base);
  const std::string common = " -q --set time.end=1200s ";
  REQUIRE(run_xdem("run " + flowsheet + common + "-o '" + full.string() + "'", base / "full.log") == 0);
  REQUIRE(fs::exists(full / "checkpoint_600s.h5"));
  fs::copy(full, restarted, fs::copy_options::recursive);
  fs::remove(restarted / "checkpoint_1200s.h5");
  REQUIRE(run_xdem("run " + flowsheet + common + "-o '" + restarted.string() + "' --restart '" +
                       (restarted / "checkpoint_600s.h5").string() + "'",
                   base / "restarted.log") == 0);
  const xdem::io::CheckpointReader a((full / "checkpoint_1200s.h5").string());
  const xdem::io::CheckpointReader b((restarted / "checkpoint_1200s.h5").string());
  for (const std::string name : {"components/wood/interior/heat", "components/wood/interior/state/solid/water",
                                 "components/wood/interior/state/drying/thermal/evaporated", "components/wood/energy"}) {
    INFO(name);
    REQUIRE(a.has(name));
    CHECK(a.read_doubles(name) == b.read_doubles(name));
  }
  // The moisture is mid-way: the restart crossed the drying, not a finished particle.
  const auto moisture = a.read_doubles("components/wood/interior/state/solid/water");
  CHECK(std::any_of(moisture.begin(), moisture.end(), [](double w) { return w > 0.0; }));
  CHECK(read_text(full / "probes.csv") == read_text(restarted / "probes.csv"));
  fs::remove_all(base);
}

TEST_CASE("biomass drying: unphysical moisture is bad input, located at the flowsheet line", "[drying][cases][input]") {
  const std::string flowsheet = kSource + "/flowsheets/biomass_drying_particle.yaml";
  const fs::path log = fs::temp_directory_path() / ("xdem_drying_input_" + std::to_string(::getpid()) + ".log");
  for (const std::string value : {"120%", "-5%"}) {
    INFO("moisture " << value);
    CHECK(run_xdem("check " + flowsheet + " --set components.wood.processes.0.moisture=" + value, log) == 2);
    const std::string out = read_text(log);
    INFO(out);
    CHECK(out.rfind(flowsheet + ":", 0) == 0);
    CHECK(out.find(": error: ") != std::string::npos);
    CHECK(out.find(value == "-5%" ? "negative" : "below 100 %") != std::string::npos);
  }
  fs::remove(log);
}
