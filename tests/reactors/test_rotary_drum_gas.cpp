// reactors/rotary_drum in process: sources handed to the gas as a bed would, one coupling
// interval at a time. (a) the water vapour the particles release is what the gas gains, to
// 1e-12 relative; (b) energy: the outlet's enthalpy flow (recomputed here from its probes
// and the NASA-7 data) is the inlet's plus the particles' heat, to 1e-10 relative; (c) argon
// (cp = 5/2 R/M exactly in NASA-7) with a fixed heat sink per cell leaves at the analytic
// T_in - Q/(m cp), cell after cell; (d) counter-current mirrors the co-current profile; the
// implicit exchange hands back G (T* - T) dt to each particle; a gas that would flow
// backwards stops the run naming the cell.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "components/reactors/rotary_drum/rotary_drum.hpp"
#include "flowsheet/component.hpp"
#include "flowsheet/flowsheet.hpp"
#include "support/probe_table.hpp"
#include "thermo/constants.hpp"
#include "thermo/species.hpp"

using namespace xdem;
using namespace xdem::flowsheet;
namespace fs = std::filesystem;

namespace {

const thermo::SpeciesDatabase& db() {
  static const thermo::SpeciesDatabase instance =
      thermo::SpeciesDatabase::load(std::string(XDEM_DATA_DIR) + "/thermo/species.yaml");
  return instance;
}

// A drum of 0.2 m along x with 10 cells; the gas replaces `gas` of the text.
std::string flowsheet_text(const std::string& gas, const std::string& flow = "co_current") {
  return "flowsheet: drum_gas\ntime: {end: 1 s, coupling: 1 s}\ncomponents:\n  gas:\n    type: reactors/rotary_drum\n"
         "    drum: {point: [0, 0, 0], axis: [1, 0, 0], radius: 50 mm, length: 200 mm}\n    cells: 10\n" +
         gas + "    flow: " + flow + "\n";
}

Flowsheet load(const std::string& text) {
  static bool registered = false;
  if (!registered) plugins::register_reactors_rotary_drum();
  registered = true;
  const fs::path file = fs::temp_directory_path() / ("xdem_drum_gas_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << text;
  Flowsheet f = Flowsheet::load(file.string());
  fs::remove(file);
  return f;
}

// One particle per cell centre (s = 10, 30, ... mm), with heat [J] and water [kg] each.
std::shared_ptr<SourcesData> per_cell(double heat, double water, std::size_t cells = 10) {
  auto s = std::make_shared<SourcesData>();
  s->reset(cells);
  for (std::size_t j = 0; j < cells; ++j) {
    s->positions.push_back({(static_cast<double>(j) + 0.5) * 0.02, 0.01, -0.02});
    s->heat[j] = heat;
    if (water != 0.0) s->add_mass("H2O", j, water);
  }
  return s;
}

// The temperature column of the profile CSV, by cell.
std::vector<double> profile_T(const Component& c) {
  const fs::path dir = fs::temp_directory_path() / ("xdem_drum_gas_profile_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  c.write_profiles(dir.string(), 1.0);
  auto t = testing::read_probe_table(dir / "gas_profile.csv");
  fs::remove_all(dir);
  return t["T"];
}

}  // namespace

TEST_CASE("reactors/rotary_drum: the particles' water is the gas's, and the energy closes", "[reactors][drum]") {
  Flowsheet f = load(flowsheet_text(
      "    fluid: {name: humid_air, composition: {N2: 0.78, O2: 0.21, H2O: 0.01}}\n"
      "    inlet: {mass_flow: 2 g/s, temperature: 450 K}\n"));
  Component& gas = f.component("gas");
  // Vapour released at a surface temperature of 320 K brings its enthalpy there (as the
  // drying processes book it: heat = m h_H2O(T_s) - the heat the particle took).
  const auto& h2o = db().get("H2O");
  const double dt = 0.5, water = 2e-6, taken = 0.3;  // kg and J per particle and interval
  const double heat = water * h2o.h_mass(320.0) - taken;
  double released = 0.0, Q = 0.0;
  for (int i = 0; i < 4; ++i) {
    gas.receive("sources", per_cell(heat, water));
    gas.advance(i * dt, dt, 1);
    released += 10 * water;
    Q += 10 * heat;
  }
  // (a) water: what the particles released, gained by the gas (out minus in).
  INFO("water released " << gas.probe("water_received") << " kg, into the gas " << gas.probe("water_into_gas") << " kg");
  CHECK(gas.probe("water_received") == Approx(released).epsilon(1e-14));
  CHECK(std::abs(gas.probe("water_into_gas") - released) <= 1e-12 * released);
  CHECK(std::abs(gas.probe("water_balance")) <= 1e-12);
  // The outlet's water flow is the inlet's plus the release rate, to 1e-12 of that rate.
  const double M_H2O = h2o.molar_mass(), M_N2 = db().get("N2").molar_mass(), M_O2 = db().get("O2").molar_mass();
  const double M_in = 0.01 * M_H2O + 0.78 * M_N2 + 0.21 * M_O2;
  const double water_in = 2e-3 * 0.01 * M_H2O / M_in;
  const double m_out = gas.probe("mass_flow_out");
  CHECK(m_out == Approx(2e-3 + 10 * water / dt).epsilon(1e-13));
  CHECK(std::abs(gas.probe("y_out_H2O") * m_out - water_in - 10 * water / dt) <= 1e-12 * 10 * water / dt);
  // Humidity out: water per dry gas.
  const double w_out = gas.probe("y_out_H2O") * m_out;
  CHECK(gas.probe("humidity_out") == Approx(w_out / (m_out - w_out)).epsilon(1e-14));
  // (b) energy, steady: sum_k m_k h_k(T_out) = inlet's + Q/dt, with the outlet recomputed
  // from the probes and the NASA-7 data here (absolute enthalpies, formation included).
  const double T_out = gas.probe("T_out");
  double H_out = 0.0;
  for (const char* sp : {"H2O", "N2", "O2"}) H_out += gas.probe(std::string("y_out_") + sp) * m_out * db().get(sp).h_mass(T_out);
  const double H_in = 2e-3 / M_in * (0.01 * h2o.h_molar(450.0) + 0.78 * db().get("N2").h_molar(450.0) +
                                     0.21 * db().get("O2").h_molar(450.0));
  const double rhs = H_in + 10 * heat / dt;
  INFO("T_out " << T_out << " K; H_out " << H_out << " W, H_in + Q/dt " << rhs << " W");
  CHECK(std::abs(H_out - rhs) <= 1e-10 * std::abs(H_out));
  CHECK(std::abs(gas.probe("energy_balance")) <= 1e-12);
  CHECK(gas.probe("heat_received") == Approx(Q).epsilon(1e-14));
  CHECK(gas.probe("heat_into_gas") == Approx(Q).epsilon(1e-14));  // explicit: no conductances given
  // The particles took heat (0.3 J each, 10 of them, in 0.5 s) from 450 K air: it cools.
  CHECK(T_out < 450.0);
}

TEST_CASE("reactors/rotary_drum: a fixed heat sink per cell against the analytic plug flow, co- and counter-current",
          "[reactors][drum]") {
  // Argon: NASA-7 a1 = 2.5 and nothing else between 200 and 6000 K, so cp = 5/2 R/M exactly.
  const std::string gas_text = "    fluid: {name: argon, composition: {Ar: 1}}\n"
                               "    inlet: {mass_flow: 3 g/s, temperature: 500 K}\n";
  const double m = 3e-3, dt = 2.0, q = -1.5;  // J per cell and interval: a sink of 0.75 W per cell
  const double cp = 2.5 * thermo::kGasConstant / db().get("Ar").molar_mass();
  Flowsheet co = load(flowsheet_text(gas_text, "co_current"));
  Flowsheet counter = load(flowsheet_text(gas_text, "counter_current"));
  Component& a = co.component("gas");
  Component& b = counter.component("gas");
  a.receive("sources", per_cell(q, 0.0));
  b.receive("sources", per_cell(q, 0.0));
  a.advance(0.0, dt, 1);
  b.advance(0.0, dt, 1);
  const auto Ta = profile_T(a), Tb = profile_T(b);
  REQUIRE(Ta.size() == 10);
  REQUIRE(Tb.size() == 10);
  // (c) cell j (in the gas's direction) has lost j + 1 sinks: T = T_in + (j + 1) q/dt / (m cp).
  for (std::size_t j = 0; j < 10; ++j) {
    const double analytic = 500.0 + static_cast<double>(j + 1) * q / dt / (m * cp);
    INFO("cell " << j << ": co-current " << Ta[j] << " K, analytic " << analytic << " K");
    CHECK(Ta[j] == Approx(analytic).epsilon(1e-12));
  }
  CHECK(a.probe("T_out") == Approx(500.0 + 10 * q / dt / (m * cp)).epsilon(1e-12));
  // (d) counter-current: the gas enters at the discharge end, the profile reversed.
  for (std::size_t j = 0; j < 10; ++j) CHECK(Tb[j] == Approx(Ta[9 - j]).epsilon(1e-14));
  CHECK(b.probe("T_out") == Approx(a.probe("T_out")).epsilon(1e-14));
  CHECK(Ta.front() > Ta.back());
  CHECK(Tb.front() < Tb.back());
}

TEST_CASE("reactors/rotary_drum: the exchange at the gas's temperature goes back to the particles", "[reactors][drum]") {
  Flowsheet f = load(flowsheet_text("    fluid: {name: argon, composition: {Ar: 1}}\n"
                                    "    inlet: {mass_flow: 3 g/s, temperature: 500 K}\n"));
  Component& gas = f.component("gas");
  // The particles: G = 0.01 W/K each, their heat computed with the gas at T* = 480 K.
  auto particles = std::make_shared<ParticlesData>();
  auto sources = per_cell(0.0, 0.0);
  for (std::size_t j = 0; j < 10; ++j) {
    particles->positions.push_back(sources->positions[j]);
    particles->radii.push_back(2.5e-3);
    particles->ids.push_back(static_cast<std::int64_t>(j));
    sources->heat[j] = -0.01 * (480.0 - 300.0) * 1.0;  // the particles at 300 K took G (T* - T_p) dt
  }
  particles->external_heat = std::make_shared<std::vector<double>>(10, 0.0);
  sources->conductance.assign(10, 0.01);
  sources->fluid_temperature.assign(10, 480.0);
  gas.receive("particles", particles);
  gas.receive("sources", sources);
  gas.advance(0.0, 1.0, 1);
  const auto T = profile_T(gas);
  // Each particle is handed G (T* - T_cell) dt (with the sign of heat into the particle)...
  double returned = 0.0;
  for (std::size_t j = 0; j < 10; ++j) {
    INFO("cell " << j << ": T " << T[j] << " K, handed back " << (*particles->external_heat)[j] << " J");
    CHECK((*particles->external_heat)[j] == Approx(0.01 * (T[j] - 480.0)).epsilon(1e-9));
    returned += (*particles->external_heat)[j];
  }
  // ... so the gas took what the particles book in the end, and the energy closes with it.
  CHECK(gas.probe("heat_returned") == Approx(returned).epsilon(1e-14));
  CHECK(gas.probe("heat_into_gas") == Approx(gas.probe("heat_received") - returned).epsilon(1e-12));
  CHECK(std::abs(gas.probe("energy_balance")) <= 1e-12);
  // The porosity of each cell: one 2.5 mm sphere in 1/10 of the drum.
  const double V = 3.14159265358979 * 0.05 * 0.05 * 0.02, v = 4.0 / 3.0 * 3.14159265358979 * std::pow(2.5e-3, 3);
  CHECK(gas.probe("min_porosity") == Approx(1.0 - v / V).epsilon(1e-12));
}

TEST_CASE("reactors/rotary_drum: a gas that would flow backwards stops the run at its cell", "[reactors][drum]") {
  Flowsheet f = load(flowsheet_text("    fluid: {name: humid_air, composition: {N2: 0.78, O2: 0.21, H2O: 0.01}}\n"
                                    "    inlet: {mass_flow: 1 g/s, temperature: 450 K}\n"));
  Component& gas = f.component("gas");
  // Particles that take 2 g/s of water (condensing more than the gas holds) in cell 3.
  auto s = per_cell(0.0, 0.0);
  s->add_mass("H2O", 3, -2e-3);
  gas.receive("sources", s);
  try {
    gas.advance(0.0, 1.0, 1);
    FAIL("no error");
  } catch (const SimulationError& e) {
    INFO(e.what());
    CHECK(e.location().find("cell 3") != std::string::npos);
    CHECK(e.component() == "gas");
    CHECK(e.time() == 1.0);
  }
}
