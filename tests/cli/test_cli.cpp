// End-to-end tests of the xdem program: every malformed flowsheet in malformed/ gives exit
// status 2 and one located message (file:line:col) containing the text its first line
// announces ("# expect: ..."), and leaves no output folder; the default flowsheet writes a
// .pvd series, .vtp snapshots, probes.csv and a checkpoint; a run restarted from a
// checkpoint continues bit-for-bit like the uninterrupted run.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>
#include <filesystem>
#include <fstream>
#include <cctype>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "io/pvd_series.hpp"
#include "support/checkpoint_state.hpp"
#include "support/located_error.hpp"
#include "support/xdem_run.hpp"

namespace fs = std::filesystem;

namespace {

using xdem::testing::check_identical;
using xdem::testing::checkpoint_state;
using xdem::testing::is_located;
using xdem::testing::read_file;
using xdem::testing::run_xdem;
using Result = xdem::testing::RunResult;

fs::path scratch(const std::string& name) { return xdem::testing::scratch("xdem_cli", name); }

// The "# expect: text" and "# at: line:col" lines a malformed flowsheet starts with.
std::vector<std::string> header_values(const fs::path& p, const std::string& prefix) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line) && line.rfind("#", 0) == 0;)
    if (line.rfind(prefix, 0) == 0) out.push_back(line.substr(prefix.size()));
  return out;
}

const std::string kSource = XDEM_SOURCE_DIR;

}  // namespace

TEST_CASE("malformed flowsheets exit 2 with one located message", "[cli]") {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(kSource + "/tests/cli/malformed")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 20);
  for (const auto& f : files) {
    INFO("file: " << f.filename().string());
    const auto expected = header_values(f, "# expect: ");
    const auto at = header_values(f, "# at: ");
    REQUIRE_FALSE(expected.empty());
    const Result r = run_xdem("check '" + f.string() + "'");
    INFO("output: " << r.output);
    CHECK(r.status == 2);
    for (const auto& e : expected) CHECK(r.output.find(e) != std::string::npos);
    for (const auto& a : at) CHECK(r.output.find(f.string() + ":" + a + ": error: ") == 0);
    CHECK(is_located(r.output));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);  // one message, nothing else

    const fs::path out = scratch("malformed_out");
    const Result run = run_xdem("run '" + f.string() + "' -q -o '" + out.string() + "'");
    CHECK(run.status == 2);
    CHECK_FALSE(fs::exists(out));  // bad input leaves nothing that looks like a result
  }
}

TEST_CASE("a missing flowsheet file is bad input", "[cli]") {
  const Result r = run_xdem("check /nonexistent/flowsheet.yaml");
  CHECK(r.status == 2);
  CHECK(r.output.find("/nonexistent/flowsheet.yaml: error: file not found") != std::string::npos);
}

TEST_CASE("bad command lines exit 2", "[cli]") {
  CHECK(run_xdem("").status == 2);
  CHECK(run_xdem("frobnicate").status == 2);
  CHECK(run_xdem("run").status == 2);
  const Result r = run_xdem("run " + kSource + "/flowsheets/particle_heatup.yaml --set components.wod.diameter=1mm -q -o /tmp/xdem_never");
  CHECK(r.status == 2);
  CHECK(r.output.find("did you mean 'wood'") != std::string::npos);
  CHECK_FALSE(fs::exists("/tmp/xdem_never"));
}

TEST_CASE("components lists the registry and describes one", "[cli]") {
  const Result all = run_xdem("components");
  CHECK(all.status == 0);
  CHECK(all.output.find("particles/single") != std::string::npos);
  CHECK(all.output.find("fluid/uniform_stream") != std::string::npos);
  const Result one = run_xdem("components particles/single");
  CHECK(one.status == 0);
  CHECK(one.output.find("diameter  (quantity, m)  required") != std::string::npos);
  CHECK(one.output.find("surroundings  (surroundings, in, required)") != std::string::npos);
  const Result miss = run_xdem("components particles/singel");
  CHECK(miss.status == 2);
  CHECK(miss.output.find("did you mean 'particles/single'") != std::string::npos);
}

TEST_CASE("the default flowsheet writes a pvd series, probes and a checkpoint", "[cli]") {
  const fs::path out = scratch("heatup");
  const Result r = run_xdem("run " + kSource + "/flowsheets/particle_heatup.yaml -q --set time.end=60s -o '" + out.string() + "'");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(fs::exists(out / "run.log"));
  CHECK(fs::exists(out / "checkpoint_60s.h5"));
  const auto entries = xdem::io::PvdSeries::read((out / "particles.pvd").string());
  REQUIRE(entries.size() == 7);  // t = 0, 10, ..., 60 s
  CHECK(entries.back().time == 60.0);
  for (const auto& e : entries) CHECK(fs::exists(out / e.file));
  const std::string probes = read_file(out / "probes.csv");
  CHECK(probes.rfind("time [s],wood.T_centre [K],wood.T_surface [K],wood.T_mean [K]\n", 0) == 0);
  CHECK(std::count(probes.begin(), probes.end(), '\n') == 62);  // header + t = 0 ... 60 s
  fs::remove_all(out);
}

TEST_CASE("a restarted run continues bit-for-bit", "[cli]") {
  const std::string flowsheet = kSource + "/flowsheets/particle_heatup.yaml";
  const fs::path full = scratch("full"), restarted = scratch("restarted");
  const std::string common = " -q --set time.end=80s --set outputs.2.every=40s ";
  REQUIRE(run_xdem("run " + flowsheet + common + "-o '" + full.string() + "'").status == 0);
  REQUIRE(fs::exists(full / "checkpoint_40s.h5"));
  REQUIRE(fs::exists(full / "checkpoint_80s.h5"));
  // The restarted run works in a copy of the output folder, as after a crash at 40 s.
  fs::copy(full, restarted, fs::copy_options::recursive);
  fs::remove(restarted / "checkpoint_80s.h5");
  const Result r = run_xdem("run " + flowsheet + common + "-o '" + restarted.string() + "' --restart '" +
                        (restarted / "checkpoint_40s.h5").string() + "'");
  INFO(r.output);
  REQUIRE(r.status == 0);

  const auto a = checkpoint_state(full / "checkpoint_80s.h5", "/");
  REQUIRE(a.count("components/wood/interior/heat") == 1);
  check_identical(a, checkpoint_state(restarted / "checkpoint_80s.h5", "/"));
  CHECK(read_file(full / "probes.csv") == read_file(restarted / "probes.csv"));
  CHECK(read_file(full / "particles.pvd") == read_file(restarted / "particles.pvd"));
  fs::remove_all(full);
  fs::remove_all(restarted);
}

// What a run computes does not depend on what it writes: the same flowsheet with no
// outputs, with sparse outputs, and with dense outputs at times off the coupling grid
// (and a vtk series) ends in the same state, bit for bit.
TEST_CASE("the final state does not depend on the outputs", "[cli]") {
  struct Case {
    std::string flowsheet, common, final_checkpoint;
    std::vector<std::string> settings;
  };
  const std::vector<Case> cases{
      // particles in a uniform stream, heat and mass given back to it (sources)
      {"flowsheets/ice_sphere_melting.yaml", " --set time.end=12s ", "checkpoint_12s.h5",
       {"--set outputs.0.every=100s --set outputs.1.every=100s --set outputs.2.every=100s",
        "--set outputs.0.every=3s --set outputs.1.every=4s",
        "--set outputs.0.every=0.35s --set outputs.1.every=0.0123s --set outputs.2.every=6s"}},
      // a DEM bed (the steps run fused between stops)
      {"flowsheets/rotating_drum.yaml", " --set time.end=0.03s ", "checkpoint_0.03s.h5",
       {"--set outputs.0.every=1s --set outputs.1.every=1s", "--set outputs.0.every=0.01s --set outputs.1.every=0.005s",
        "--set outputs.0.every=0.00123s --set outputs.1.every=0.0007s"}},
  };
  for (const auto& c : cases) {
    INFO(c.flowsheet);
    std::vector<xdem::testing::CheckpointState> states;
    for (std::size_t k = 0; k < c.settings.size(); ++k) {
      const fs::path out = scratch("outputs_" + std::to_string(k));
      const Result r = run_xdem("run " + kSource + "/" + c.flowsheet + " -q" + c.common + c.settings[k] + " -o '" + out.string() + "'");
      INFO(c.settings[k] << "\n" << r.output);
      REQUIRE(r.status == 0);
      states.push_back(checkpoint_state(out / c.final_checkpoint));
      fs::remove_all(out);
    }
    check_identical(states[0], states[1]);
    check_identical(states[0], states[2]);
  }
}

TEST_CASE("a fresh run replaces an earlier run's results in its folder, and nothing else", "[cli]") {
  const std::string flowsheet = kSource + "/flowsheets/particle_heatup.yaml";
  const fs::path out = scratch("rerun");
  const std::string common = " -q --set time.end=80s -o '" + out.string() + "' ";
  REQUIRE(run_xdem("run " + flowsheet + common + "--set outputs.2.every=40s").status == 0);
  REQUIRE(fs::exists(out / "particles_000008.vtp"));
  REQUIRE(fs::exists(out / "checkpoint_40s.h5"));
  const std::string first_log = read_file(out / "run.log");
  const std::string first_final = read_file(out / "checkpoint_80s.h5");
  {
    std::ofstream notes(out / "my_notes.txt");
    notes << "keep me\n";
  }
  // The same folder, another diameter, snapshots every 20 s and no periodic checkpoint:
  // only the final checkpoint_80s.h5 is written, where the first run left one too.
  const Result r = run_xdem("run " + flowsheet + common +
                            "--set outputs.0.every=20s --set outputs.2.every=1000s --set components.wood.diameter=12mm");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(fs::exists(out / "particles_000004.vtp"));
  CHECK_FALSE(fs::exists(out / "particles_000005.vtp"));  // beyond the new series
  CHECK_FALSE(fs::exists(out / "checkpoint_40s.h5"));
  CHECK(fs::exists(out / "my_notes.txt"));
  const std::string log = read_file(out / "run.log");
  CHECK(log.find("replaced the results of an earlier run") != std::string::npos);
  CHECK(log.find(first_log.substr(0, 40)) == 0);  // starts anew (the first line names the flowsheet)
  CHECK(log.size() < first_log.size() + 2000);
  // the final checkpoint is the new run's (the 12 mm particle), not the first run's
  REQUIRE(fs::exists(out / "checkpoint_80s.h5"));
  CHECK(read_file(out / "checkpoint_80s.h5") != first_final);
  fs::remove_all(out);
}

TEST_CASE("validate passes the analytic heat-up case and writes a report with a plot", "[cli][validate]") {
  const fs::path report = scratch("report");
  const Result r = run_xdem("validate particle_heatup_analytic --root " + kSource + "/validation --report '" + report.string() + "'");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK(r.output.find("particle_heatup_analytic: pass") != std::string::npos);
  const std::string md = read_file(report / "index.md");
  CHECK(md.find("| [particle_heatup_analytic](#particle_heatup_analytic) | analytic | pass |") != std::string::npos);
  CHECK(md.find("max_error_of_span") != std::string::npos);
  const fs::path png = report / "particle_heatup_analytic_temperatures.png";
  REQUIRE(fs::exists(png));
  CHECK(fs::file_size(png) > 5000);
  CHECK(md.find("particle_heatup_analytic_temperatures.png") != std::string::npos);
  fs::remove_all(report);
}

TEST_CASE("validate fails a case whose tolerance is not met", "[cli][validate]") {
  // A copy of the analytic case with 2 cells and a 1 s step cannot meet 0.5 % of the span.
  const fs::path root = scratch("coarse_root");
  fs::create_directories(root);
  fs::copy(kSource + "/validation/particle_heatup_analytic", root / "particle_heatup_analytic", fs::copy_options::recursive);
  std::ofstream(root / "particle_heatup_analytic" / "case.yaml", std::ios::app)
      << "set: [\"components.sphere.interior.cells=2\", \"components.sphere.time_step=5 s\"]\n";
  const fs::path report = scratch("coarse_report");
  const Result r = run_xdem("validate --root '" + root.string() + "' --report '" + report.string() + "'");
  INFO(r.output);
  CHECK(r.status == 1);
  CHECK(r.output.find("particle_heatup_analytic: FAIL") != std::string::npos);
  fs::remove_all(root);
  fs::remove_all(report);
}

TEST_CASE("docs/components.md is the registry's current reference", "[cli][docs]") {
  const Result r = run_xdem("components --markdown");
  REQUIRE(r.status == 0);
  // Regenerate with: build/xdem components --markdown > docs/components.md
  CHECK(r.output == read_file(kSource + "/docs/components.md"));
}
