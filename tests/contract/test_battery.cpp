// The contract battery (DESIGN.md sections 5 and 8; IDAES style: the same tests for every
// unit): for EVERY registered component type and process type, through the xdem program,
//   (a) its example flowsheet exists beside its code, components/<kind>/<name>/example.yaml
//       or processes/<family>/<name>/example.yaml (a missing one fails, naming the type);
//   (b) `xdem check` accepts it;
//   (c) `xdem run` of it succeeds and writes the final checkpoint;
//   (d) the run conserves what the type must conserve, from its probes or the run.log
//       summary (kBalances below: one entry per type, the check or why none applies);
//   (e) a run restarted from the example's mid-run checkpoint ends in a final checkpoint
//       whose every dataset under components/ is bit-identical to the uninterrupted run's;
//   (f) bad parameters, injected with --set into the type's own parameters in the example,
//       exit with status 2 and a message located at file:line:col: an unknown key, and a
//       value beyond the bound of every bounded parameter the example gives (the bounds
//       come from the type's schema, so a new parameter is covered without editing this).
// The names come from the registries themselves (the test links the same generated
// register_all() as the program): no output format to parse, and the schemas are at hand
// for (f). A new type fails here until it has an example and an entry in kBalances.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "core/config.hpp"
#include "core/schema.hpp"
#include "flowsheet/component.hpp"
#include "particle/process.hpp"
#include "support/checkpoint_state.hpp"
#include "support/located_error.hpp"
#include "support/probe_table.hpp"
#include "support/xdem_run.hpp"

namespace fs = std::filesystem;
using xdem::testing::RunResult;
using xdem::testing::run_xdem;

namespace {

const std::string kSource = XDEM_SOURCE_DIR;

// One registered type under test.
struct Subject {
  std::string type;    // registered name, "particles/single"
  std::string folder;  // "components" | "processes"
  std::shared_ptr<const xdem::Schema> schema;
  fs::path example() const { return fs::path(kSource) / folder / type / "example.yaml"; }
};

std::vector<Subject> subjects(const std::string& folder) {
  xdem::app::register_all();
  std::vector<Subject> out;
  if (folder == "components")
    for (const auto& [name, e] : xdem::flowsheet::component_registry().entries()) out.push_back({name, folder, e.schema});
  else
    for (const auto& [name, e] : xdem::particle::process_registry().entries()) out.push_back({name, folder, e.schema});
  return out;
}

// What one run left behind, for the balances.
struct Run {
  fs::path outdir;
  std::string host;  // the component of the type (a process: the particle component hosting it)
  std::map<std::string, std::vector<double>> probes;
  std::string log;
  const std::vector<double>& probe(const std::string& quantity) const {
    const auto it = probes.find(host + "." + quantity);
    if (it == probes.end()) FAIL("the example does not probe " << host << "." << quantity);
    return it->second;
  }
  const std::vector<double>& probe_of(const std::string& component, const std::string& quantity) const {
    const auto it = probes.find(component + "." + quantity);
    if (it == probes.end()) FAIL("the example does not probe " << component << "." << quantity);
    return it->second;
  }
  // The number right after `marker` in the run.log summary ("... residual <x> J").
  double summary(const std::string& marker) const {
    const auto at = log.find(marker);
    if (at == std::string::npos) FAIL("run.log has no '" << marker << "'");
    return std::stod(log.substr(at + marker.size()));
  }
};

// |a - b| relative to the larger magnitude (0 when both are 0).
double relative(double a, double b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale > 0 ? std::abs(a - b) / scale : 0.0;
}

// Two probe series equal at every row to `tol` of the largest magnitude either reaches
// (a series that starts at 0 is compared on its own scale, not row by row).
void rows_agree(const std::vector<double>& a, const std::vector<double>& b, double tol) {
  REQUIRE(a.size() == b.size());
  REQUIRE(a.size() > 1);
  double scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) scale = std::max({scale, std::abs(a[i]), std::abs(b[i])});
  REQUIRE(scale > 0);  // something was exchanged
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("row " << i << ": " << a[i] << " vs " << b[i]);
    CHECK(std::abs(a[i] - b[i]) <= tol * scale);
  }
}

std::vector<double> combine(const std::vector<double>& a, double sign, const std::vector<double>& b) {
  std::vector<double> out(a);
  for (std::size_t i = 0; i < out.size() && i < b.size(); ++i) out[i] += sign * b[i];
  return out;
}

std::vector<double> negated(std::vector<double> a) {
  for (double& v : a) v = -v;
  return a;
}

// The stream of a process example (fluid/uniform_stream) received, at every probe row,
// exactly the mass the hosting particle component released (the sources port is extensive).
void stream_mass_balance(const Run& r, const std::string& stream) {
  rows_agree(r.probe_of(stream, "mass_received"), r.probe("mass_released"), 1e-12);
}

// The relative residual the process prints after "<marker>... residual <J> J (<relative>".
double summary_residual(const Run& r, const std::string& marker) {
  const auto at = r.log.find(marker);
  if (at == std::string::npos) FAIL("run.log has no '" << marker << "'");
  Run tail = r;
  tail.log = r.log.substr(at);
  tail.log = tail.log.substr(tail.log.find("residual "));
  return tail.summary(" J (");
}

struct Balance {
  std::string what;                       // the check, or why none applies
  std::function<void(const Run&)> check;  // empty: none applies
};

// Energy balances of the drying processes are not at round-off: they close to 1.8e-7
// (drying/thermal, with condensation) and 1.1e-8 (drying/kinetic) of the heat exchanged in
// their examples, so they are held to the IDAES bound of 1e-6; melting closes to 1e-13.
constexpr double kDryingEnergyTolerance = 1e-6;

// A series held at its first value: what a conserved total must stay at.
std::vector<double> initial(const std::vector<double>& a) { return std::vector<double>(a.size(), a.at(0)); }

// Both drying processes: the energy balance they print, the water in the particle
// (initial - evaporated + condensed) and the vapour the stream received, every row.
void drying_balance(const Run& r, const std::string& type, const std::string& stream) {
  CHECK(std::abs(summary_residual(r, type + ": energy balance")) < kDryingEnergyTolerance);
  const auto& w = r.probe("water_mass");
  CHECK(r.probe("evaporated_mass").back() > 0);
  const bool condenses = r.probes.count(r.host + ".condensed_mass") > 0;  // drying/kinetic: no condensation
  const auto condensed = condenses ? r.probe("condensed_mass") : std::vector<double>(w.size(), 0.0);
  rows_agree(combine(combine(w, 1, r.probe("evaporated_mass")), -1, condensed), initial(w), 1e-12);
  stream_mass_balance(r, stream);
}

// Both pyrolysis schemes: wood + char + what was released = the initial wood, every row.
void wood_balance(const Run& r) {
  const auto& wood = r.probe("wood_mass");
  rows_agree(combine(combine(wood, 1, r.probe("char_mass")), 1, r.probe("mass_released")), initial(wood), 1e-12);
  stream_mass_balance(r, "gas");
}

// One entry per registered type (a type missing here fails the battery).
const std::map<std::string, Balance> kBalances{
    {"cfd/porous_zone",
     {"mass: what flows out through the outlet is what flows in through the inlet, to SIMPLE's tolerance (1e-6 "
      "relative), at every solved row",
      [](const Run& r) {
        const auto& in = r.probe("mass_flow_inlet");
        const auto& out = r.probe("mass_flow_outlet");
        REQUIRE(in.size() > 1);
        for (std::size_t i = 1; i < in.size(); ++i) {
          CHECK(in[i] < 0.0);
          CHECK(relative(out[i], -in[i]) < 1e-6);
        }
        CHECK(r.probe("pressure_drop").back() > 0.0);
      }}},
    {"fluid/uniform_stream",
     {"energy: heat received by the stream = -(heat into the particles through their surfaces), every probe row "
      "(no processes: nothing else is exchanged)",
      [](const Run& r) { rows_agree(r.probe("heat_received"), negated(r.probe_of("spheres", "heat_in")), 1e-12); }}},
    {"particles/single",
     {"energy: heat into the particle through its surface = -(heat received by the stream), every probe row",
      [](const Run& r) { rows_agree(r.probe("heat_in"), negated(r.probe_of("air", "heat_received")), 1e-12); }}},
    {"particles/bed",
     {"mass: every inserted bead stays in the box (count 20, none lost); energy: the two spheres on an adiabatic "
      "plane exchange heat only with each other, so T0 + T1 (equal mass and heat capacity) is constant to "
      "round-off. The settling beads dissipate kinetic energy by design: no energy balance for them",
      [](const Run& r) {
        for (double n : r.probe_of("beads", "count")) CHECK(n == 20);
        for (double n : r.probe_of("beads", "lost")) CHECK(n == 0);
        const auto& T0 = r.probe_of("pair", "particle0_T");
        const auto& T1 = r.probe_of("pair", "particle1_T");
        REQUIRE(T0.back() < T0.front());  // heat did flow
        for (std::size_t i = 0; i < T0.size(); ++i) CHECK(relative(T0[i] + T1[i], T0[0] + T1[0]) < 1e-12);
        for (double q : r.probe_of("pair", "heat_from_walls")) CHECK(q == 0);
      }}},
    {"reactors/packed_bed",
     {"elements: the bed's W, O and H balances (in - out - accumulated, relative) below 1e-9 at every probe row",
      [](const Run& r) {
        REQUIRE(r.probe("conversion").back() > 0);
        for (const char* e : {"balance_W", "balance_O", "balance_H"})
          for (double b : r.probe(e)) CHECK(std::abs(b) < 1e-9);
      }}},
    {"reactors/rotary_drum",
     {"water and energy: the vapour the gas gained (with what waits for the next interval) is what the particles "
      "released, to 1e-12 relative, and outlet enthalpy = inlet + particles' heat - wall loss, to 1e-10, at every row",
      [](const Run& r) {
        REQUIRE(r.probe("water_received").back() > 0);
        for (double b : r.probe("water_balance")) CHECK(std::abs(b) < 1e-12);
        for (double b : r.probe("energy_balance")) CHECK(std::abs(b) < 1e-10);
      }}},
    {"melting/enthalpy",
     {"energy: the process's balance in run.log (solid enthalpy change = heat in + sources - melt enthalpy out) "
      "below 1e-9 relative; mass: solid left + melted = initial solid, and the stream received the melt, every row",
      [](const Run& r) {
        CHECK(std::abs(summary_residual(r, "melting/enthalpy energy balance")) < 1e-9);
        const auto& melted = r.probe("melted_mass");
        const auto& solid = r.probe("solid_mass");
        rows_agree(combine(solid, 1, melted), initial(solid), 1e-12);
        stream_mass_balance(r, "water");
      }}},
    {"drying/thermal",
     {"energy: the drying balance in run.log (heat in = enthalpy change + vapour enthalpy out) below 1e-6 "
      "relative; water: in the particle = initial - evaporated + condensed, and the stream received the net vapour, every row",
      [](const Run& r) {
        CHECK(r.probe("condensed_mass").back() > 0);  // the example does condense steam
        drying_balance(r, "drying/thermal", "steam");
      }}},
    {"drying/kinetic",
     {"energy: the drying balance in run.log (heat in = enthalpy change + vapour enthalpy out) below 1e-6 "
      "relative; water: in the particle = initial - evaporated (it has no condensation), and the stream received the vapour, every row",
      [](const Run& r) {
        drying_balance(r, "drying/kinetic", "gas");
      }}},
    {"pyrolysis/single_rate",
     {"mass: wood + char + volatiles released = initial wood, and the stream received the volatiles, every row",
      [](const Run& r) { wood_balance(r); }}},
    {"pyrolysis/competing_rates",
     {"mass: wood + char + gas + tar released = initial wood, and the stream received gas and tar, every row",
      [](const Run& r) {
        wood_balance(r);
        rows_agree(combine(r.probe("pyrolysis_gas_mass"), 1, r.probe("tar_mass")), r.probe("mass_released"), 1e-12);
      }}},
    {"char/oxidation_gasification",
     {"mass: the net gas released (CO2 taken, CO given) = char burnt, and the stream received it, every row",
      [](const Run& r) {
        const auto& c = r.probe("char_mass");
        rows_agree(r.probe("mass_released"), combine(initial(c), -1, c), 1e-9);
        stream_mass_balance(r, "gas");
      }}},
    {"reduction/tungsten_oxide",
     {"mass: the net mass released = water released - hydrogen taken up, and the stream received it, every row. "
      "No element balance here: particles/single does not probe the solids' oxygen; reactors/packed_bed's "
      "example checks the W, O, H balances of the same process",
      [](const Run& r) {
        rows_agree(r.probe("mass_released"), combine(r.probe("water_released"), -1, r.probe("hydrogen_consumed")), 1e-12);
        stream_mass_balance(r, "gas");
      }}},
};

// The YAML path (for --set) of the map holding the type's parameters in its example, and
// the component that holds them; empty when the example does not use the type.
std::pair<std::string, std::string> parameters_in(const Subject& s, const xdem::Config& root) {
  const xdem::Config comps = root["components"];
  for (const auto& name : comps.keys()) {
    const xdem::Config c = comps[name];
    if (s.folder == "components" && c["type"].scalar() == s.type) return {"components." + name, name};
    if (s.folder == "processes" && c.has("processes"))
      for (std::size_t i = 0; i < c["processes"].size(); ++i)
        if (c["processes"][i]["type"].scalar() == s.type)
          return {"components." + name + ".processes." + std::to_string(i), name};
  }
  return {};
}

std::string label(double t) {  // as the program names checkpoints: checkpoint_<t>s.h5
  std::ostringstream os;
  os << std::setprecision(10) << t;
  return os.str();
}

// Checkpoint files of a run folder by time.
std::map<double, fs::path> checkpoints(const fs::path& dir) {
  std::map<double, fs::path> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    if (f.rfind("checkpoint_", 0) == 0 && f.size() > 15 && f.compare(f.size() - 4, 4, "s.h5") == 0 &&
        f.find("failed") == std::string::npos)
      out[std::stod(f.substr(11, f.size() - 15))] = e.path();
  }
  return out;
}

// (f) `xdem check` of the example with `assignment` exits 2 with one message that contains
// `text`, located at `at` ("line:col") of the example, or at the --set itself when `at` is
// empty (a key that --set adds is in no line of the file).
void check_rejected(const Subject& s, const std::string& assignment, const std::string& text, const std::string& at) {
  const RunResult r = run_xdem("check '" + s.example().string() + "' --set '" + assignment + "'");
  INFO("--set " << assignment << "\n" << r.output);
  CHECK(r.status == 2);
  CHECK(r.output.find(text) != std::string::npos);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);  // one message, nothing else
  if (at.empty()) {
    CHECK(r.output.rfind("--set " + assignment + ": error: ", 0) == 0);
  } else {
    CHECK(xdem::testing::is_located(r.output));
    CHECK(r.output.rfind(s.example().string() + ":" + at + ": error: ", 0) == 0);
  }
}

// A value strictly beyond the lower bound, in SI (a number without a unit is SI).
std::string below(const xdem::ParamSpec& p) {
  const double lo = *p.lower;
  if (p.kind == xdem::ParamKind::Integer) return std::to_string(static_cast<long>(std::floor(lo)) - 1);
  std::ostringstream os;
  os << std::setprecision(17) << (lo == 0 ? -1.0 : lo - std::max(1.0, std::abs(lo)));
  return os.str();
}

// Every bounded scalar parameter the example gives (nested maps included), rejected when
// set beyond its bound; returns how many were tried.
int reject_out_of_bounds(const Subject& s, const xdem::Schema& schema, const xdem::Config& node, const std::string& path) {
  int tried = 0;
  for (const auto& p : schema.params()) {
    if (!node.has(p.name)) continue;
    const xdem::Config value = node[p.name];
    if (p.kind == xdem::ParamKind::Map && p.nested && value.is_map()) {
      tried += reject_out_of_bounds(s, *p.nested, value, path + "." + p.name);
    } else if ((p.kind == xdem::ParamKind::Quantity || p.kind == xdem::ParamKind::Integer) && p.lower && value.is_scalar()) {
      const auto where = value.location();
      check_rejected(s, path + "." + p.name + "=" + below(p), p.name, std::to_string(where.line) + ":" + std::to_string(where.column));
      ++tried;
    }
  }
  return tried;
}

// The node at a --set path ("components.wood.processes.0").
xdem::Config at_path(xdem::Config node, const std::string& path) {
  std::stringstream ss(path);
  for (std::string key; std::getline(ss, key, '.');) node = node.is_sequence() ? node[std::stoul(key)] : node[key];
  return node;
}

void battery(const Subject& s) {
  INFO("type " << s.type << ", example " << s.example().string());
  // (a)
  if (!fs::exists(s.example())) {
    FAIL_CHECK("registered type '" << s.type << "' has no example: write " << s.example().string());
    return;
  }
  const xdem::Config root = xdem::Config::load_file(s.example().string());
  const auto [where, host] = parameters_in(s, root);
  if (where.empty()) {
    FAIL_CHECK("the example of '" << s.type << "' does not use it");
    return;
  }
  const auto balance = kBalances.find(s.type);
  CHECK_FALSE(balance == kBalances.end());  // say which conservation check applies, or why none
  const std::string first_line = xdem::testing::read_file(s.example()).substr(0, 2);
  CHECK(first_line == "# ");  // the one-line comment on top saying what it shows

  // (b)
  const RunResult checked = run_xdem("check '" + s.example().string() + "'");
  INFO(checked.output);
  REQUIRE(checked.status == 0);

  // (c)
  const double end = root["time"]["end"].quantity("s");
  const std::string tag = s.type.substr(0, s.type.find('/')) + "_" + s.type.substr(s.type.find('/') + 1);
  const fs::path full = xdem::testing::scratch("xdem_battery", tag + "_full");
  const RunResult ran = run_xdem("run '" + s.example().string() + "' -q -o '" + full.string() + "'");
  INFO(ran.output);
  REQUIRE(ran.status == 0);
  const fs::path final_checkpoint = full / ("checkpoint_" + label(end) + "s.h5");
  REQUIRE(fs::exists(final_checkpoint));

  // (d)
  if (balance != kBalances.end() && balance->second.check) {
    Run r{full, host, xdem::testing::read_probe_table(full / "probes.csv"), xdem::testing::read_file(full / "run.log")};
    INFO("balance: " << balance->second.what);
    balance->second.check(r);
  }

  // (e)
  auto saved = checkpoints(full);
  saved.erase(end);
  REQUIRE_FALSE(saved.empty());  // the example writes a checkpoint before its end
  const auto& [mid, mid_file] = *saved.begin();
  const fs::path restarted = xdem::testing::scratch("xdem_battery", tag + "_restarted");
  fs::copy(full, restarted, fs::copy_options::recursive);  // as after a crash at `mid`
  for (const auto& [t, f] : checkpoints(restarted))
    if (t > mid) fs::remove(f);
  const RunResult again = run_xdem("run '" + s.example().string() + "' -q -o '" + restarted.string() +
                                   "' --restart '" + (restarted / mid_file.filename()).string() + "'");
  INFO("restarted at " << mid << " s\n" << again.output);
  REQUIRE(again.status == 0);
  xdem::testing::check_identical(xdem::testing::checkpoint_state(final_checkpoint),
                                 xdem::testing::checkpoint_state(restarted / final_checkpoint.filename()));
  fs::remove_all(full);
  fs::remove_all(restarted);

  // (f)
  // The loader reports a key that only --set wrote at the --set (it has no line in the
  // file); the out-of-bound values below, which replace values of the file, are located at
  // line:col.
  check_rejected(s, where + ".no_such_parameter=1", "unknown key 'no_such_parameter' in '" + where + "'", "");
  const int bounded = reject_out_of_bounds(s, *s.schema, at_path(root, where), where);
  CHECK(bounded > 0);  // the example gives at least one parameter with a bound to violate
}

}  // namespace

TEST_CASE("every registered component type passes the contract battery", "[cli][contract]") {
  const auto all = subjects("components");
  REQUIRE_FALSE(all.empty());
  for (const auto& s : all) battery(s);
}

TEST_CASE("every registered process type passes the contract battery", "[cli][contract]") {
  const auto all = subjects("processes");
  REQUIRE_FALSE(all.empty());
  for (const auto& s : all) battery(s);
}

TEST_CASE("the conservation table names only registered types", "[contract]") {
  xdem::app::register_all();
  for (const auto& [type, _] : kBalances) {
    INFO(type);
    CHECK((xdem::flowsheet::component_registry().contains(type) || xdem::particle::process_registry().contains(type)));
  }
}
