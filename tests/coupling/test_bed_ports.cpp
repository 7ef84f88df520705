// particles/bed behind the typed ports: its resolved interiors heated by a uniform stream
// through `surroundings` give back through `sources` exactly the heat they took (energy
// conservation across the port) and follow particles/single step for step; a receiver of
// its `particles` port that writes each particle's weight, upwards, into the force slot
// holds the particles at constant velocity from the next exchange on (Newton: no net
// force); interiors follow particles that arrive with an inflow.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "components/fluid/uniform_stream/uniform_stream.hpp"
#include "components/particles/bed/particles_bed.hpp"
#include "components/particles/single/particles_single.hpp"
#include "flowsheet/component.hpp"
#include "flowsheet/flowsheet.hpp"
#include "flowsheet/simulation.hpp"
#include "particle/process.hpp"
#include "processes/drying/thermal/thermal_drying.hpp"
#include "io/checkpoint.hpp"
#include "support/checkpoint_state.hpp"
#include "support/scratch.hpp"

using namespace xdem;
using namespace xdem::flowsheet;
namespace fs = std::filesystem;

namespace {

constexpr double kDensity = 2500.0, kGravity = 9.81;

// Writes m g upwards for every particle it receives (the weight, cancelled).
class Levitator final : public Component {
 public:
  Levitator(const Parameters&, const BuildContext& ctx) : Component(ctx.name) {}
  void receive(const std::string&, std::shared_ptr<const PortData> data) override {
    const auto& d = static_cast<const ParticlesData&>(*data);
    ++received_;
    for (std::size_t i = 0; i < d.radii.size(); ++i) {
      const double m = kDensity * 4.0 / 3.0 * std::numbers::pi * std::pow(d.radii[i], 3);
      (*d.external_force)[i] = {0.0, 0.0, m * kGravity};
    }
  }
  double preferred_step() const override { return std::numeric_limits<double>::infinity(); }
  void advance(double, double, long) override {}
  void save(io::CheckpointWriter&, const std::string&) const override {}
  void restore(const io::CheckpointReader&, const std::string&) override {}
  int received_ = 0;
};

void register_all_once() {
  static bool done = false;
  if (done) return;
  done = true;
  plugins::register_particles_bed();
  plugins::register_particles_single();
  plugins::register_fluid_uniform_stream();
  if (!particle::process_registry().contains("drying/thermal")) plugins::register_drying_thermal();
  component_registry().add("test/levitator", "writes the weight of each particle, upwards, into the force slot",
                           std::make_shared<Schema>(),
                           [](const Parameters& p, const BuildContext& c) { return std::make_unique<Levitator>(p, c); },
                           ComponentInfo{{{"particles", PortKind::Particles, Direction::In, true, {{"position", "m", false}}, ""}}, {}});
}

struct Run {
  Flowsheet flowsheet;
  fs::path out;
  ~Run() { fs::remove_all(out); }
};

// Runs a flowsheet given as text (from a checkpoint when `restart` is given).
std::unique_ptr<Run> run(const std::string& name, const std::string& yaml, const std::string& restart = "") {
  register_all_once();
  const fs::path file = fs::temp_directory_path() / ("xdem_ports_" + std::to_string(::getpid()) + "_" + name + ".yaml");
  std::ofstream(file) << yaml;
  auto r = std::unique_ptr<Run>(new Run{Flowsheet::load(file.string()), fs::temp_directory_path() / ("xdem_ports_" + name + "_" + std::to_string(::getpid()))});
  fs::remove(file);
  Simulation sim(r->flowsheet, RunOptions{r->out.string(), restart, 1, false});
  sim.run();
  return r;
}

}  // namespace

TEST_CASE("bed interiors in a stream: the heat they take is what the stream gives, as in particles/single", "[coupling][bed]") {
  // Two wood spheres, no gravity, at rest in nitrogen at 800 K flowing at 1 m/s; the same
  // spheres as particles/single with the bed's interior step (100 DEM steps of 1e-5 s).
  auto r = run("stream", R"(flowsheet: ports
time: {end: 2 s, coupling: 0.1 s}
components:
  gas: {type: fluid/uniform_stream, fluid: nitrogen, temperature: 800 K, velocity: [1 m/s, 0, 0]}
  bed:
    type: particles/bed
    time_step: 1e-5 s
    gravity: [0, 0, 0]
    materials: {wood: {density: 500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.3, restitution: 0.5, friction: 0.5,
                       heat_capacity: 1500 J/(kg K), conductivity: 0.2 W/(m K)}}
    insertion: [{type: list, positions: [[0, 0, 0], [10 mm, 0, 0]], diameter: 4 mm, material: wood}]
    thermal: {temperature: 300 K, every: 100, conduction: false, interior: {cells: 8, material: wood},
              heat_transfer: {correlation: ranz_marshall}}
  single: {type: particles/single, diameter: 4 mm, material: wood, temperature: 300 K, count: 2,
           interior: {cells: 8}, time_step: 1 ms, emissivity: 0, heat_transfer: {correlation: ranz_marshall}}
  tally: {type: fluid/uniform_stream, fluid: nitrogen, temperature: 800 K, velocity: [1 m/s, 0, 0]}
connections:
  - {from: gas.fluid, to: bed.surroundings}
  - {from: bed.sources, to: gas.sources}
  - {from: tally.fluid, to: single.surroundings}
  - {from: single.sources, to: tally.sources}
)");
  const auto& fs = r->flowsheet;
  const double T_bed = fs.component("bed").probe("particle0_T"), T_single = fs.component("single").probe("T_surface");
  INFO("bed " << T_bed << " K, single " << T_single << " K");
  CHECK(T_bed > 450.0);  // heated well on the way from 300 to 800 K
  CHECK(T_bed == T_single);  // the same host, surroundings and steps
  const double received = fs.component("gas").probe("heat_received");
  CHECK(received < 0.0);  // the stream gave heat
  CHECK(std::abs(received + fs.component("bed").probe("heat_from_fluid")) <= 1e-12 * std::abs(received));
  CHECK(received == fs.component("tally").probe("heat_received"));
  CHECK(std::abs(received + fs.component("single").probe("heat_in")) <= 1e-12 * std::abs(received));
}

TEST_CASE("bed particles port: forces written into the slot act over the interval after their exchange", "[coupling][bed]") {
  auto r = run("levitate", std::string(R"(flowsheet: levitate
time: {end: 0.1 s, coupling: 0.01 s}
components:
  bed:
    type: particles/bed
    time_step: 1e-5 s
    gravity: [0, 0, -9.81 m/s2]
    materials: {glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.5, friction: 0.5}}
    insertion: [{type: list, positions: [[0, 0, 0], [10 mm, 0, 0]], diameter: 3 mm, material: glass}]
  lift: {type: test/levitator}
connections:
  - {from: bed.particles, to: lift.particles}
)"));
  const auto& bed = r->flowsheet.component("bed");
  // The levitator writes each particle's weight, upwards, at every exchange from t = 0 on,
  // and the bed applies it over the interval that follows: no net force at any time (the
  // particles would fall 49 mm in 0.1 s, and reach 0.1 m/s after one interval, were the
  // force an interval late). Round-off of the two half kicks: 1e-15 m/s.
  CHECK(std::abs(bed.probe("particle0_vz")) < 1e-12);
  CHECK(std::abs(bed.probe("particle0_z")) < 1e-12);
  CHECK(static_cast<const Levitator&>(r->flowsheet.component("lift")).received_ == 11);  // t = 0, 0.01, ..., 0.1 s
}

const char* kInflow = R"(flowsheet: inflow
time: {end: 0.3 s, coupling: 0.01 s}
components:
  gas: {type: fluid/uniform_stream, fluid: nitrogen, temperature: 800 K, velocity: [0, 0, 1 m/s]}
  bed:
    type: particles/bed
    time_step: 1e-5 s
    gravity: [0, 0, -9.81 m/s2]
    domain: {min: [-20 mm, -20 mm, -60 mm], max: [20 mm, 20 mm, 20 mm]}
    materials: {glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.5, friction: 0.5,
                        heat_capacity: 800 J/(kg K), conductivity: 1 W/(m K)}}
    insertion:
      - {type: inflow, region: {min: [-10 mm, -10 mm, 0], max: [10 mm, 10 mm, 10 mm]}, rate: 400 1/s, every: 100,
         diameter: 2 mm, material: glass, velocity: [0, 0, -0.5 m/s], temperature: 300 K, seed: 3}
    thermal: {temperature: 300 K, every: 100, interior: {cells: 4}, heat_transfer: {correlation: ranz_marshall}}
connections:
  - {from: gas.fluid, to: bed.surroundings}
  - {from: bed.sources, to: gas.sources}
)";

TEST_CASE("bed interiors follow particles in and out, the heat stays accounted for", "[coupling][bed]") {
  // Particles flow into a hot stream, fall through an open domain and leave it: every
  // arriving particle gets an interior, every leaving one takes it along, and what the
  // fluid gave them is what the stream tallied.
  auto r = run("inflow", kInflow);
  const auto& bed = r->flowsheet.component("bed");
  INFO("inserted " << bed.probe("inserted") << ", lost " << bed.probe("lost") << ", in the bed " << bed.probe("count"));
  CHECK(bed.probe("inserted") > 50);
  CHECK(bed.probe("lost") > 5);  // some left through the bottom
  CHECK(bed.probe("mean_temperature") > 300.0);
  CHECK(bed.probe("mean_temperature") < 800.0);
  const double received = r->flowsheet.component("gas").probe("heat_received");
  CHECK(received < 0.0);
  CHECK(std::abs(received + bed.probe("heat_from_fluid")) <= 1e-12 * std::abs(received));
}

TEST_CASE("bed interiors with inflow and outflow restart bit for bit", "[coupling][bed]") {
  const std::string yaml = std::string(kInflow) + "outputs:\n  - {type: checkpoint, every: 0.15 s}\n";
  auto full = run("inflow_full", yaml);
  // the restarted run continues from the mid-run checkpoint of the full one (copied away)
  const fs::path saved = fs::temp_directory_path() / ("xdem_ports_mid_" + std::to_string(::getpid()) + ".h5");
  fs::copy_file(full->out / "checkpoint_0.15s.h5", saved, fs::copy_options::overwrite_existing);
  auto again = run("inflow_restarted", yaml, saved.string());
  fs::remove(saved);
  const auto a = testing::checkpoint_state(full->out / "checkpoint_0.3s.h5");
  const auto b = testing::checkpoint_state(again->out / "checkpoint_0.3s.h5");
  REQUIRE(a.count("components/bed/interior/heat") == 1);
  testing::check_identical(a, b);
}

// Wet wood chips fed into hot nitrogen fall through a discharge plane: the bed's statistics
// of a process probe over the particles in it (mean_, std_, min_, max_, sum_) and over the
// product at its discharge (product_...). Every chip starts with the same water W0, so
// water + evaporated = count W0 in the bed and = discharged W0 in the product, to
// round-off; the product has dried; and a restart continues the product's tally bit for bit.
// kInflow with wet wood chips, a discharge plane and a mid-run checkpoint.
std::string wet_chips() {
  std::string y = kInflow;
  auto replace = [&](const std::string& from, const std::string& to) { y = testing::replaced(y, from, to); };
  replace("flowsheet: inflow", "flowsheet: chips");
  replace("    materials: {glass: {density: 2500 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.45, restitution: 0.5, friction: 0.5,\n"
          "                        heat_capacity: 800 J/(kg K), conductivity: 1 W/(m K)}}",
          "    discharge: [{point: [0, 0, -30 mm], normal: [0, 0, -1]}]\n"
          "    materials: {wood: {density: 600 kg/m3, youngs_modulus: 5 MPa, poisson_ratio: 0.3, restitution: 0.3, friction: 0.3,\n"
          "                       conductivity: 0.2 W/(m K), heat_capacity: 1500 J/(kg K)}}");
  replace("diameter: 2 mm, material: glass, velocity: [0, 0, -0.5 m/s], temperature: 300 K",
          "diameter: 2 mm, material: wood, velocity: [0, 0, -0.5 m/s], temperature: 390 K");
  replace("thermal: {temperature: 300 K, every: 100, interior: {cells: 4},",
          "thermal: {temperature: 390 K, every: 100, interior: {cells: 4, processes: [{type: drying/thermal, moisture: 40 %}]},");
  return y + "outputs:\n  - {type: checkpoint, every: 0.15 s}\n";
}

TEST_CASE("bed statistics of the interiors' probes, in the bed and in the discharged product", "[coupling][bed]") {
  auto full = run("chips_full", wet_chips());
  const auto& bed = full->flowsheet.component("bed");
  const double count = bed.probe("count"), discharged = bed.probe("discharged");
  INFO("in the bed " << count << ", discharged " << discharged);
  REQUIRE(count >= 10);  // 120 fed, 20 in the bed and 100 discharged at the end
  REQUIRE(discharged >= 50);
  const double W0 = (bed.probe("sum_water_mass") + bed.probe("sum_evaporated_mass")) / count;
  CHECK(W0 > 0.0);
  CHECK(bed.probe("product_sum_water_mass") + bed.probe("product_sum_evaporated_mass") ==
        Approx(discharged * W0).epsilon(1e-12));
  CHECK(bed.probe("product_mean_water_mass") * discharged == Approx(bed.probe("product_sum_water_mass")).epsilon(1e-12));
  // The chips of different ages have dried by different amounts; the product most.
  CHECK(bed.probe("min_moisture") < bed.probe("mean_moisture"));
  CHECK(bed.probe("mean_moisture") < bed.probe("max_moisture"));
  CHECK(bed.probe("max_moisture") <= 0.4);
  CHECK(bed.probe("std_moisture") > 0.0);
  CHECK(bed.probe("product_max_moisture") < 0.4);
  CHECK(bed.probe("product_min_moisture") <= bed.probe("product_mean_moisture"));
  CHECK(bed.probe("product_mean_moisture") < bed.probe("mean_moisture"));
  // ... and a flowsheet's probe output may name them (the bed offers them by name).
  std::vector<std::string> offered;
  for (const auto& q : bed.extra_probes()) offered.push_back(q.name);
  for (const char* name : {"moisture", "mean_moisture", "std_moisture", "sum_drying_rate", "product_mean_moisture"})
    CHECK(std::find(offered.begin(), offered.end(), name) != offered.end());
  // A restart from the mid-run checkpoint continues the product's tally bit for bit.
  const fs::path saved = fs::temp_directory_path() / ("xdem_ports_chips_" + std::to_string(::getpid()) + ".h5");
  fs::copy_file(full->out / "checkpoint_0.15s.h5", saved, fs::copy_options::overwrite_existing);
  auto again = run("chips_restarted", wet_chips(), saved.string());
  fs::remove(saved);
  CHECK(again->flowsheet.component("bed").probe("product_mean_moisture") == bed.probe("product_mean_moisture"));
  const auto a = testing::checkpoint_state(full->out / "checkpoint_0.3s.h5");
  const auto b = testing::checkpoint_state(again->out / "checkpoint_0.3s.h5");
  REQUIRE(a.count("components/bed/product/moisture") == 1);
  testing::check_identical(a, b);
}
