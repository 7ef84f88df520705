#include "components/reactors/rotary_drum/rotary_drum.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/log.hpp"
#include "dem/drum.hpp"
#include "core/strings.hpp"
#include "core/vec3.hpp"
#include "coupling/linearised_heat.hpp"
#include "coupling/void_fraction.hpp"
#include "dem/input_schema.hpp"
#include "flowsheet/component.hpp"
#include "flowsheet/gas_composition.hpp"
#include "flowsheet/port.hpp"
#include "io/checkpoint.hpp"
#include "io/text_files.hpp"
#include "thermo/constants.hpp"
#include "thermo/gas_mixture.hpp"
#include "thermo/species.hpp"

namespace xdem::plugins {
namespace {

using namespace xdem::flowsheet;
using thermo::kGasConstant;

Vec3 vec3(const std::vector<double>& v) { return {v.at(0), v.at(1), v.at(2)}; }

// The gas state of every cell, as the particles see it: a particle takes the cell holding
// its centre (by its coordinate along the axis; beyond an end, the end cell).
struct DrumSurroundings final : SurroundingsData {
  Vec3 point, axis;
  double dz = 1.0;
  std::vector<FluidSample> cells;
  std::vector<std::string> gas_species;
  std::vector<double> mole_fractions;  // cell j's at [j * S, (j + 1) * S)
  std::vector<double> mean_composition;
  const thermo::Fluid* model = nullptr;

  std::size_t cell_of(const Position& x) const {
    const double s = dot(Vec3{x[0], x[1], x[2]} - point, axis);
    const double j = std::floor(s / dz);
    return static_cast<std::size_t>(std::clamp(j, 0.0, static_cast<double>(cells.size() - 1)));
  }
  FluidSample at(const Position& x) const override { return cells[cell_of(x)]; }
  void sample(std::span<const Position> positions, std::span<const double> /*radii*/, std::span<FluidSample> out,
              std::span<double> x) const override {
    const std::size_t S = gas_species.size();
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const std::size_t c = cell_of(positions[i]);
      out[i] = cells[c];
      if (!x.empty())
        for (std::size_t k = 0; k < S; ++k) x[i * S + k] = mole_fractions[c * S + k];
    }
  }
  const std::vector<std::string>& species() const override { return gas_species; }
  std::vector<double> composition() const override { return mean_composition; }
  const thermo::Fluid& fluid() const override { return *model; }
};

class RotaryDrumGas final : public Component {
 public:
  RotaryDrumGas(const Parameters& p, const BuildContext& ctx) : Component(ctx.name) {
    // The drum's axis as the bed's wall has it (particles/bed, bed_discharge.cpp): with an
    // inclination the axis given is horizontal and tilts down against gravity.
    const Parameters d = p.nested("drum");
    point_ = vec3(d.vector("point"));
    Vec3 axis = vec3(d.vector("axis"));
    if (!(norm(axis) > 0.0)) d.fail("axis", "the drum's axis needs a direction (not [0, 0, 0])");
    axis = normalized(axis);
    if (d.given("inclination")) {
      try {
        axis = dem::inclined_axis(axis, d.quantity("inclination"), vec3(p.vector("gravity")));
      } catch (const dem::DrumError& e) {
        if (e.key() == "inclination") p.fail("gravity", std::string(e.what()) + ": give the bed's gravity");
        d.fail(e.key(), e.what());
      }
    }
    axis_ = axis;
    radius_ = d.quantity("radius");
    length_ = d.quantity("length");
    cells_ = static_cast<std::size_t>(p.integer("cells"));
    dz_ = length_ / static_cast<double>(cells_);
    area_ = std::numbers::pi * radius_ * radius_;
    counter_ = p.string("flow") == "counter_current";
    pressure_ = p.quantity("pressure");

    // The gas: a mixture with species (the particles release some of them).
    const Parameters fp = p.nested("fluid");
    if (!fp.given("composition"))
      p.fail("fluid", "the drum's gas needs its species: fluid: {name: humid_air, composition: {N2: 0.78, O2: 0.21, "
                      "H2O: 0.01}}");
    const auto composition = read_mole_fractions(fp.node("composition"), nullptr, "the drum's gas");
    gas_ = std::make_unique<thermo::GasMixture>(*ctx.species, composition, thermo::FractionBasis::Mole,
                                                fp.string("name"), fp.location("composition"));
    species_ = gas_->species_names();
    const std::size_t S = species_.size();
    water_ = std::find(species_.begin(), species_.end(), "H2O") == species_.end()
                 ? S
                 : static_cast<std::size_t>(std::find(species_.begin(), species_.end(), "H2O") - species_.begin());

    // The inlet: its composition (the gas's by default), temperature and flow.
    const Parameters in = p.nested("inlet");
    T_in_ = in.quantity("temperature");
    std::vector<double> x_in = gas_->mole_fractions();
    if (in.given("composition")) {
      const auto x = read_mole_fractions(in.node("composition"), &species_, "the drum's gas");
      for (std::size_t k = 0; k < S; ++k) x_in[k] = x.count(species_[k]) ? x.at(species_[k]) : 0.0;
      double sum = 0.0;
      for (double v : x_in) sum += v;
      for (double& v : x_in) v /= sum;
    }
    std::vector<double> y_in(S);
    gas_->mole_to_mass(x_in, y_in);
    double mass_flow = 0.0;
    constexpr const char* kOneFlow =
        "the inlet takes a 'mass_flow' or a 'superficial_velocity' (at its temperature, over the drum's cross-section), "
        "one of them";
    if (in.given("mass_flow") && in.given("superficial_velocity")) in.fail("superficial_velocity", kOneFlow);
    if (!in.given("mass_flow") && !in.given("superficial_velocity")) p.fail("inlet", kOneFlow);
    if (in.given("mass_flow")) {
      mass_flow = in.quantity("mass_flow");
    } else {
      const double rho = pressure_ * gas_->molar_mass(x_in) / (kGasConstant * T_in_);
      mass_flow = rho * in.quantity("superficial_velocity") * area_;
    }
    inflow_.resize(S);
    for (std::size_t k = 0; k < S; ++k) inflow_[k] = mass_flow * y_in[k];

    const Parameters w = p.nested("wall");
    h_wall_ = w.quantity("heat_transfer_coefficient");
    T_ambient_ = w.given("ambient_temperature") ? w.quantity("ambient_temperature") : T_in_;
    if (h_wall_ > 0.0 && !w.given("ambient_temperature"))
      w.fail("heat_transfer_coefficient", "a wall heat loss needs the 'ambient_temperature' it goes to");

    // Cell states before the particles give anything: the inlet gas through the empty drum.
    T_.assign(cells_, T_in_);
    x_.assign(cells_ * S, 0.0);
    flow_.assign(cells_ * S, 0.0);
    porosity_.assign(cells_, 1.0);
    pending_heat_.assign(cells_, 0.0);
    pending_mass_.assign(S, std::vector<double>(cells_, 0.0));
    released_.assign(S, 0.0);
    into_gas_.assign(S, 0.0);
    solve(1.0, false);

    log::info(name() + ": plug flow of " + std::to_string(cells_) + " cells along a drum of " +
              io::format_double(length_) + " m by " + io::format_double(2 * radius_) + " m, " +
              io::format_double(mass_flow) + " kg/s of " + fp.string("name") + " at " + io::format_double(T_in_) +
              " K entering at the " + (counter_ ? "discharge end (counter-current)" : "feed end (co-current)"));
  }

  // ---- ports ---------------------------------------------------------------------------
  std::shared_ptr<const PortData> publish(const std::string& port) override {
    if (port != "surroundings") return Component::publish(port);
    auto s = std::make_shared<DrumSurroundings>();
    s->point = point_;
    s->axis = axis_;
    s->dz = dz_;
    s->model = gas_.get();
    s->gas_species = species_;
    s->mole_fractions = x_;
    s->mean_composition = gas_->mole_fractions();
    s->cells.resize(cells_);
    for (std::size_t j = 0; j < cells_; ++j) s->cells[j] = cell_sample(j);
    return s;
  }

  void receive(const std::string& port, std::shared_ptr<const PortData> data) override {
    if (port == "particles") {
      const auto& d = static_cast<const ParticlesData&>(*data);
      linearised_.set_slot(d.external_heat);
      std::vector<double> solid(cells_, 0.0);
      for (std::size_t i = 0; i < d.positions.size(); ++i)
        solid[cell_of(d.positions[i])] += 4.0 / 3.0 * std::numbers::pi * std::pow(d.radii[i], 3);
      const double V = area_ * dz_;
      for (std::size_t j = 0; j < cells_; ++j) {
        porosity_[j] = 1.0 - solid[j] / V;
        if (!(porosity_[j] > 0.0))
          throw SimulationError(name(), "porosity", cell_name(j), time_,
                                "the particles fill the cell (" + io::format_double(solid[j]) + " m3 of " +
                                    io::format_double(V) + " m3): no room for the gas");
      }
      return;
    }
    if (port == "sources") {
      const auto& s = static_cast<const SourcesData&>(*data);
      // Each particle's heat and mass into the cell holding its centre; extensive, so what
      // arrives adds to what is pending (a restart repeats the exchange with nothing more).
      coupling::ParticleCellWeights w;
      for (const auto& x : s.positions) {
        w.cells.push_back(static_cast<long>(cell_of(x)));
        w.weights.push_back(1.0);
        w.offsets.push_back(static_cast<long>(w.cells.size()));
      }
      coupling::deposit(w, s.heat, pending_heat_);
      heat_received_ += s.total_heat();
      for (const auto& [sp, m] : s.mass) {
        const auto it = std::find(species_.begin(), species_.end(), sp);
        if (it == species_.end()) {
          if (s.total_mass(sp) == 0.0) continue;
          throw SimulationError(name(), "mass source", "species " + sp, time_,
                                "the particles release '" + sp + "', which the drum's gas does not carry: add it to the "
                                "fluid's composition (" + sp + ": 0); the gas carries " + join(species_, ", "));
        }
        const auto k = static_cast<std::size_t>(it - species_.begin());
        coupling::deposit(w, m, pending_mass_[k]);
        released_[k] += s.total_mass(sp);
      }
      // The implicit exchange at the gas's temperature (a message without conductances,
      // the repeat after a restart, leaves the last ones).
      if (s.conductance.size() == s.heat.size() && s.fluid_temperature.size() == s.heat.size())
        linearised_.receive(w, s.conductance, s.fluid_temperature, cells_);
      return;
    }
    Component::receive(port, std::move(data));
  }

  // ---- stepping ------------------------------------------------------------------------
  double preferred_step() const override { return std::numeric_limits<double>::infinity(); }

  void advance(double t, double dt, long steps) override {
    const double interval = dt * static_cast<double>(steps);
    time_ = t + interval;
    solve(interval, true);
    for (auto& m : pending_mass_) std::fill(m.begin(), m.end(), 0.0);
    std::fill(pending_heat_.begin(), pending_heat_.end(), 0.0);
    linearised_.clear_pending();
  }

  // ---- probes --------------------------------------------------------------------------
  std::vector<ProbeQuantity> extra_probes() const override {
    std::vector<ProbeQuantity> out;
    for (const auto& sp : species_) {
      out.push_back({"y_out_" + sp, "1", "mass fraction of " + sp + " in the gas leaving the drum"});
      out.push_back({"x_out_" + sp, "1", "mole fraction of " + sp + " in the gas leaving the drum"});
      out.push_back({"mass_released_" + sp, "kg", "mass of " + sp + " the particles released since the start"});
    }
    return out;
  }

  double probe(const std::string& q) const override {
    const std::size_t S = species_.size();
    const std::size_t last = outlet_cell();
    for (std::size_t k = 0; k < S; ++k) {
      if (q == "y_out_" + species_[k]) return flow_[last * S + k] / cell_flow(last);
      if (q == "x_out_" + species_[k]) return x_[last * S + k];
      if (q == "mass_released_" + species_[k]) return released_[k];
    }
    if (q == "T_out") return T_[last];
    if (q == "mass_flow_out") return cell_flow(last);
    if (q == "mass_flow_in") {
      double m = 0.0;
      for (double v : inflow_) m += v;
      return m;
    }
    if (q == "humidity_out") {
      if (water_ == S) return 0.0;
      const double w = flow_[last * S + water_];
      return w / (cell_flow(last) - w);
    }
    if (q == "heat_received") return heat_received_;
    if (q == "heat_into_gas") return heat_into_gas_;
    if (q == "heat_returned") return linearised_.returned();
    if (q == "wall_heat_loss") return wall_loss_;
    if (q == "enthalpy_in") return enthalpy_in_;
    if (q == "enthalpy_out") return enthalpy_out_;
    if (q == "water_received") return water_ == S ? 0.0 : released_[water_];
    if (q == "water_into_gas") return water_ == S ? 0.0 : into_gas_[water_];
    if (q == "water_balance") {
      if (water_ == S || released_[water_] == 0.0) return 0.0;
      double pending = 0.0;
      for (double m : pending_mass_[water_]) pending += m;
      return (into_gas_[water_] + pending - released_[water_]) / std::abs(released_[water_]);
    }
    if (q == "energy_balance") return energy_balance();
    if (q == "min_porosity") return *std::min_element(porosity_.begin(), porosity_.end());
    return Component::probe(q);
  }

  // The axial profile: one row per cell, in order along the axis from the feed end.
  std::vector<std::string> profile_files() const override { return {name() + "_profile.csv"}; }
  void write_profiles(const std::string& outdir, double t) const override {
    const std::string file = (std::filesystem::path(outdir) / (name() + "_profile.csv")).string();
    std::ofstream os(file);
    if (!os) throw std::runtime_error("cannot write " + file);
    const std::size_t S = species_.size();
    os << "# axial profile of the gas of reactors/rotary_drum '" << name() << "' at t = " << io::format_double(t)
       << " s (" << (counter_ ? "counter" : "co") << "-current; s from the feed end, cell centres)\n";
    os << "cell,s [m],T [K],mass_flow [kg/s],velocity [m/s],porosity [1]";
    for (const auto& sp : species_) os << ",x_" << sp << " [1]";
    if (water_ < S) os << ",humidity [kg/kg]";
    os << "\n";
    for (std::size_t j = 0; j < cells_; ++j) {
      const auto v = cell_sample(j).velocity;
      os << j << "," << io::format_double((static_cast<double>(j) + 0.5) * dz_) << "," << io::format_double(T_[j]) << ","
         << io::format_double(cell_flow(j)) << "," << io::format_double(dot(Vec3{v[0], v[1], v[2]}, axis_)) << ","
         << io::format_double(porosity_[j]);
      for (std::size_t k = 0; k < S; ++k) os << "," << io::format_double(x_[j * S + k]);
      if (water_ < S) os << "," << io::format_double(flow_[j * S + water_] / (cell_flow(j) - flow_[j * S + water_]));
      os << "\n";
    }
  }

  // ---- checkpoints ---------------------------------------------------------------------
  void save(io::CheckpointWriter& out, const std::string& group) const override {
    out.write(group + "/temperature", T_);
    out.write(group + "/mole_fractions", x_);
    out.write(group + "/flow", flow_);
    out.write(group + "/porosity", porosity_);
    out.write(group + "/pending_heat", pending_heat_);
    std::vector<double> pending;
    for (const auto& m : pending_mass_) pending.insert(pending.end(), m.begin(), m.end());
    out.write(group + "/pending_mass", pending);
    linearised_.save(out, group);
    std::vector<double> totals{time_, heat_received_, heat_into_gas_, wall_loss_, enthalpy_in_, enthalpy_out_};
    totals.insert(totals.end(), released_.begin(), released_.end());
    totals.insert(totals.end(), into_gas_.begin(), into_gas_.end());
    out.write(group + "/totals", totals);
  }

  void restore(const io::CheckpointReader& in, const std::string& group) override {
    const std::size_t S = species_.size();
    const SourceLocation where{in.path(), 0, 0};
    auto read = [&](const std::string& key, std::size_t size) {
      auto v = in.read_doubles(group + "/" + key);
      if (v.size() != size)
        throw InputError(where, "'" + group + "/" + key + "' does not fit the drum's " + std::to_string(cells_) +
                                    " cells and " + std::to_string(S) + " species");
      return v;
    };
    T_ = read("temperature", cells_);
    x_ = read("mole_fractions", cells_ * S);
    flow_ = read("flow", cells_ * S);
    porosity_ = read("porosity", cells_);
    pending_heat_ = read("pending_heat", cells_);
    const auto pending = read("pending_mass", cells_ * S);
    for (std::size_t k = 0; k < S; ++k)
      std::copy(pending.begin() + static_cast<std::ptrdiff_t>(k * cells_),
                pending.begin() + static_cast<std::ptrdiff_t>((k + 1) * cells_), pending_mass_[k].begin());
    const auto totals = read("totals", 6 + 2 * S);
    time_ = totals[0];
    heat_received_ = totals[1];
    heat_into_gas_ = totals[2];
    wall_loss_ = totals[3];
    enthalpy_in_ = totals[4];
    enthalpy_out_ = totals[5];
    for (std::size_t k = 0; k < S; ++k) {
      released_[k] = totals[6 + k];
      into_gas_[k] = totals[6 + S + k];
    }
    linearised_.restore(in, group);
  }

  std::vector<std::string> summary() const override {
    std::ostringstream os;
    os.precision(6);
    os << "rotary drum gas: out at " << T_[outlet_cell()] << " K, " << cell_flow(outlet_cell()) << " kg/s";
    if (water_ < species_.size())
      os << ", humidity " << probe("humidity_out") << " kg/kg; water released by the particles " << released_[water_]
         << " kg, into the gas " << into_gas_[water_] << " kg (balance " << probe("water_balance") << ", the rest pending)";
    os << "; heat from the particles " << heat_received_ << " J as they computed it, " << heat_into_gas_
       << " J at the gas's temperature (" << linearised_.returned() << " J handed back), wall loss " << wall_loss_
       << " J; energy balance " << energy_balance() << " (relative)";
    return {os.str()};
  }

 private:
  // The gas of cell j as a particle in it sees it.
  FluidSample cell_sample(std::size_t j) const {
    const std::size_t S = species_.size();
    const std::span<const double> x(x_.data() + j * S, S);
    const double T = T_[j], M = gas_->molar_mass(x);
    FluidSample f;
    f.temperature = T;
    f.pressure = pressure_;
    f.density = pressure_ * M / (kGasConstant * T);
    f.cp = gas_->cp_molar(T, x) / M;
    f.viscosity = gas_->viscosity(T, x);
    f.conductivity = gas_->conductivity(T, x);
    f.radiation_temperature = T;
    f.porosity = porosity_[j];
    const double u = cell_flow(j) / (f.density * area_ * porosity_[j]);  // interstitial
    const Vec3 v = ((counter_ ? -1.0 : 1.0) * u) * axis_;
    f.velocity = {v.x, v.y, v.z};
    return f;
  }
  std::size_t cell_of(const Position& x) const {
    const double s = dot(Vec3{x[0], x[1], x[2]} - point_, axis_);
    return static_cast<std::size_t>(std::clamp(std::floor(s / dz_), 0.0, static_cast<double>(cells_ - 1)));
  }
  std::string cell_name(std::size_t j) const {
    return "cell " + std::to_string(j) + " (s = " + io::format_double((static_cast<double>(j) + 0.5) * dz_) + " m)";
  }
  std::size_t outlet_cell() const { return counter_ ? 0 : cells_ - 1; }
  double cell_flow(std::size_t j) const {
    const std::size_t S = species_.size();
    double m = 0.0;
    for (std::size_t k = 0; k < S; ++k) m += flow_[j * S + k];
    return m;
  }
  double enthalpy_flow(std::span<const double> flow, double T) const {
    double H = 0.0;
    for (std::size_t k = 0; k < flow.size(); ++k) H += flow[k] * gas_->species(k).h_mass(T);
    return H;
  }
  double energy_balance() const {
    // in + from the particles - wall loss = out, relative to the largest of the terms
    const double scale = std::max({std::abs(enthalpy_in_), std::abs(enthalpy_out_), std::abs(heat_into_gas_),
                                   std::abs(wall_loss_)});
    return scale > 0.0 ? (enthalpy_out_ - enthalpy_in_ - heat_into_gas_ + wall_loss_) / scale : 0.0;
  }

  // The cells in the direction of the gas, each with the pending sources as rates over the
  // interval; `book`: tally the interval (not for the initial state).
  void solve(double interval, bool book) {
    const std::size_t S = species_.size();
    const bool implicit = linearised_.pending();
    const double wall_area = 2.0 * std::numbers::pi * radius_ * dz_;
    const double hA = h_wall_ * wall_area;
    std::vector<double> m(inflow_), out(S);
    double T_up = T_in_;
    double H_up = enthalpy_flow(m, T_up);
    const double H_inlet = H_up;
    double wall = 0.0;
    for (std::size_t n = 0; n < cells_; ++n) {
      const std::size_t j = counter_ ? cells_ - 1 - n : n;
      double total = 0.0;
      for (std::size_t k = 0; k < S; ++k) {
        out[k] = m[k] + pending_mass_[k][j] / interval;
        if (out[k] < 0.0)
          throw SimulationError(name(), "mass flow of " + species_[k], cell_name(j), time_,
                                "the particles take more " + species_[k] + " (" + io::format_double(-pending_mass_[k][j] / interval) +
                                    " kg/s) than the gas brings (" + io::format_double(m[k]) + " kg/s)");
        total += out[k];
      }
      if (!(total > 0.0))
        throw SimulationError(name(), "mass flow", cell_name(j), time_,
                              "the gas would flow backwards (net mass flow " + io::format_double(total) +
                                  " kg/s): the particles take more than the inlet gives");
      // sum_k out_k h_k(T) + (G + hA) T = H_up + Q/dt + G T* + hA T_amb, by Newton's method
      // (h_k rises monotonically with T: one root).
      const double G = implicit ? linearised_.conductance()[j] : 0.0;
      const double GT = implicit ? linearised_.gt()[j] : 0.0;
      const double rhs = H_up + pending_heat_[j] / interval + GT + hA * T_ambient_;
      double T = T_[j] > 0.0 ? T_[j] : T_up;
      bool converged = false;
      for (int it = 0; it < 100; ++it) {
        double H = 0.0, C = 0.0;
        for (std::size_t k = 0; k < S; ++k) {
          H += out[k] * gas_->species(k).h_mass(T);
          C += out[k] * gas_->species(k).cp_mass(T);
        }
        const double f = H + (G + hA) * T - rhs;
        const double step = f / (C + G + hA);
        T -= step;
        if (std::abs(step) <= 1e-13 * T) {
          converged = true;
          break;
        }
      }
      if (!converged || !(T > 0.0) || !std::isfinite(T))
        throw SimulationError(name(), "temperature", cell_name(j), time_,
                              "the gas energy balance has no physical solution (T = " + io::format_double(T) +
                                  " K): the particles take more heat than the gas carries");
      if (T < gas_->t_min() || T > gas_->t_max())
        throw SimulationError(name(), "temperature", cell_name(j), time_,
                              "the gas reaches " + io::format_double(T) + " K, outside the thermo data (" +
                                  io::format_double(gas_->t_min()) + " to " + io::format_double(gas_->t_max()) + " K)");
      T_[j] = T;
      for (std::size_t k = 0; k < S; ++k) flow_[j * S + k] = out[k];
      double moles = 0.0;
      for (std::size_t k = 0; k < S; ++k) moles += out[k] / gas_->species(k).molar_mass();
      for (std::size_t k = 0; k < S; ++k) x_[j * S + k] = out[k] / gas_->species(k).molar_mass() / moles;
      wall += hA * (T - T_ambient_);
      H_up = enthalpy_flow(out, T);
      T_up = T;
      m = out;
    }
    if (!book) return;
    linearised_.book(T_, interval);
    double q = 0.0;
    for (double v : pending_heat_) q += v;
    heat_into_gas_ += q + linearised_.booked_total();
    linearised_.give_back();
    wall_loss_ += wall * interval;
    enthalpy_in_ += H_inlet * interval;
    enthalpy_out_ += H_up * interval;
    for (std::size_t k = 0; k < S; ++k) into_gas_[k] += (m[k] - inflow_[k]) * interval;
  }

  std::unique_ptr<thermo::GasMixture> gas_;
  std::vector<std::string> species_;
  std::size_t water_ = 0;  // index of H2O among species_ (species_.size(): none)
  Vec3 point_{}, axis_{1, 0, 0};
  double radius_ = 0.0, length_ = 0.0, dz_ = 0.0, area_ = 0.0, pressure_ = 101325.0;
  std::size_t cells_ = 1;
  bool counter_ = false;
  double T_in_ = 300.0, h_wall_ = 0.0, T_ambient_ = 300.0;
  std::vector<double> inflow_;  // kg/s per species at the inlet
  // Per cell (along the axis from the feed end): temperature, mole fractions and species
  // mass flows [kg/s] of the gas leaving it, porosity.
  std::vector<double> T_, x_, flow_, porosity_;
  std::vector<double> pending_heat_;               // J per cell, for the coming interval
  std::vector<std::vector<double>> pending_mass_;  // kg per species per cell
  coupling::LinearisedHeat linearised_;
  double time_ = 0.0;
  // Totals since the start: J (heat, wall loss, enthalpy in and out), kg per species.
  double heat_received_ = 0.0, heat_into_gas_ = 0.0, wall_loss_ = 0.0, enthalpy_in_ = 0.0, enthalpy_out_ = 0.0;
  std::vector<double> released_, into_gas_;
};

}  // namespace

void register_reactors_rotary_drum() {
  auto drum = std::make_shared<Schema>();
  drum->vector("point", "m", "the axis at the inlet (feed) end plate").required().size(3);
  drum->vector("axis", "1", "direction from the feed end to the discharge end").required().size(3);
  drum->quantity("inclination", "rad", "tilt of the axis downwards against gravity (then 'axis' is horizontal)");
  drum->quantity("radius", "m", "inner radius of the drum").required().positive();
  drum->quantity("length", "m", "length of the drum").required().positive();
  // The bed's drum wall may be given whole (a YAML alias of it): its other keys are the bed's.
  const auto wall_keys = dem::wall_schema("drum");
  for (const auto& spec : wall_keys->params())
    if (!drum->find(spec.name)) drum->allow(spec.name);
  drum->allow("type");
  drum->allow("name");

  auto fluid = std::make_shared<Schema>();
  fluid->string("name", "label of the gas (humid_air, flue_gas, ...)").required();
  fluid->map("composition", "mole fractions of the gas's species, e.g. {N2: 0.78, O2: 0.21, H2O: 0.01} (the species "
                            "the particles release must be among them)")
      .required();

  auto in = std::make_shared<Schema>();
  in->quantity("mass_flow", "kg/s", "mass flow of the gas fed").positive();
  in->quantity("superficial_velocity", "m/s", "or its velocity over the drum's cross-section at the inlet state").positive();
  in->quantity("temperature", "K", "inlet temperature").required().positive();
  in->map("composition", "mole fractions of the inlet gas (default: the fluid's)");

  auto wall = std::make_shared<Schema>();
  wall->quantity("heat_transfer_coefficient", "W/(m2 K)", "gas-to-ambient coefficient over the drum's mantle")
      .defaults("0 W/(m2 K)")
      .min(0.0);
  wall->quantity("ambient_temperature", "K", "temperature the wall loses heat to").positive();

  auto s = std::make_shared<Schema>();
  s->map("drum", "the drum's axis: {point, axis, inclination, radius, length}, the numbers of the bed's drum wall "
                 "(or the wall itself, by a YAML alias)")
      .required()
      .with(drum);
  s->vector("gravity", "m/s2", "the bed's gravity (for the inclination)").defaults("[0, 0, -9.81]").size(3);
  s->integer("cells", "cells along the axis").defaults("10").min(1);
  s->map("fluid", "the gas: {name, composition}").required().with(fluid);
  s->quantity("pressure", "Pa", "pressure of the gas").defaults("1 atm").positive();
  s->map("inlet", "the gas fed: {mass_flow | superficial_velocity, temperature, composition}").required().with(in);
  s->choice("flow", {"co_current", "counter_current"},
            "co_current: the gas enters at the feed end (the drum's point); counter_current: at the discharge end")
      .defaults("co_current");
  s->map("wall", "heat loss of the gas through the mantle: {heat_transfer_coefficient, ambient_temperature}")
      .defaults("{}")
      .with(wall);

  std::vector<PortSpec> ports{
      {"surroundings", PortKind::Surroundings, Direction::Out, false,
       {{"temperature", "K", false}, {"pressure", "Pa", false}, {"velocity", "m/s", false}},
       "the gas of the cell around each position: T, mole fractions, pressure, interstitial velocity along the axis, "
       "porosity"},
      {"particles", PortKind::Particles, Direction::In, false, {{"position", "m", false}},
       "the particles of a bed: their volume per cell (porosity); the linearised heat written back"},
      {"sources", PortKind::Sources, Direction::In, false, {{"heat", "J", true}, {"mass", "kg", true}},
       "heat and each species' mass of the particles, into the cell holding each particle's centre"}};
  component_registry().add(
      "reactors/rotary_drum",
      "The gas of a rotary drum as a 1D plug flow along its axis (co- or counter-current): per cell quasi-steady "
      "species and energy balances (NASA-7 enthalpies) with the heat and released mass of a coupled particles/bed "
      "taken implicitly, an optional wall heat loss; the particles see their cell's gas.",
      s, [](const Parameters& p, const BuildContext& ctx) { return std::make_unique<RotaryDrumGas>(p, ctx); },
      ComponentInfo{ports,
                    {{"T_out", "K", "temperature of the gas leaving the drum"},
                     {"mass_flow_out", "kg/s", "mass flow of the gas leaving the drum"},
                     {"mass_flow_in", "kg/s", "mass flow of the gas fed"},
                     {"humidity_out", "kg/kg", "water per dry gas leaving the drum"},
                     {"heat_received", "J", "heat the particles gave since the start, as they computed it"},
                     {"heat_into_gas", "J", "heat the gas took from the particles since the start, at its own temperature"},
                     {"heat_returned", "J", "of heat_into_gas, the part beyond heat_received handed back to the particles"},
                     {"wall_heat_loss", "J", "heat the gas lost through the mantle since the start"},
                     {"enthalpy_in", "J", "absolute enthalpy (formation included) the inlet gas brought since the start"},
                     {"enthalpy_out", "J", "absolute enthalpy the outlet gas carried out since the start"},
                     {"water_received", "kg", "water vapour the particles released since the start"},
                     {"water_into_gas", "kg", "water vapour the gas gained (out minus in) since the start"},
                     {"water_balance", "1",
                      "(water_into_gas + pending for the next interval - water_received) / water_received"},
                     {"energy_balance", "1",
                      "(enthalpy_out - enthalpy_in - heat_into_gas + wall_heat_loss) relative to the largest term"},
                     {"min_porosity", "1", "smallest porosity of the cells"},
                     {"y_out_<species>", "1", "mass fraction of a species leaving the drum"},
                     {"x_out_<species>", "1", "mole fraction of a species leaving the drum"},
                     {"mass_released_<species>", "kg", "mass of a species the particles released since the start"}}});
}

}  // namespace xdem::plugins
