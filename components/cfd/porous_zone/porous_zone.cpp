#include "components/cfd/porous_zone/porous_zone.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "core/log.hpp"
#include "core/strings.hpp"
#include "coupling/particle_fluid_exchange.hpp"
#include "flowsheet/component.hpp"
#include "fluid/boundary_conditions.hpp"
#include "fluid/mesh_input.hpp"
#include "fluid/polymesh_io.hpp"
#include "fluid/pressure_velocity.hpp"
#include "fluid/scalar_transport.hpp"
#include "io/checkpoint.hpp"
#include "io/text_files.hpp"
#include "io/volume_vtk_writer.hpp"
#include "thermo/fluid.hpp"
#include "thermo/property_curve.hpp"
#include "thermo/species.hpp"

namespace xdem::plugins {
namespace {

using namespace xdem::flowsheet;
using fluid::ScalarField;
using fluid::VectorField;

enum class BoundaryKind { Inlet, Outlet, Wall, Symmetry, Empty };

struct BoundarySetting {
  BoundaryKind kind = BoundaryKind::Wall;
  Vec3 velocity{};
  std::optional<thermo::PropertyCurve> schedule;  // factor on the inlet velocity against time
  double pressure = 0.0;                  // Pa relative to the operating pressure (outlet)
  std::optional<double> temperature;      // K (inlet: required with energy; wall: fixed T)
  double temperature_start = 0.0;         // s: an inlet's temperature holds from then on
};

std::shared_ptr<Schema> boundary_schema() {
  auto s = std::make_shared<Schema>();
  s->choice("type", {"inlet", "outlet", "wall", "symmetry", "empty"},
            "inlet (fixed velocity and temperature), outlet (fixed pressure), wall (no slip; adiabatic or a "
            "fixed temperature), symmetry (slip plane), empty (front and back of a 2D mesh)")
      .required();
  s->vector("velocity", "m/s", "inlet velocity (superficial: the flow that enters, whatever the porosity behind)").size(3);
  s->list("velocity_schedule", "inlet: a factor on the velocity against time, [[time, factor], ...], linear between the "
                               "points and held beyond them (a flow ramped up: [[0 s, 0], [1 s, 0], [5 s, 2]])");
  s->quantity("pressure", "Pa", "outlet pressure, relative to the zone's operating pressure").defaults("0 Pa");
  s->quantity("temperature", "K", "inlet temperature, or the fixed temperature of a wall").positive();
  s->quantity("temperature_start", "s",
              "inlet: the time from which the gas comes in at 'temperature'; before it, at the zone's initial "
              "temperature (hot gas switched on once a bed has settled)")
      .defaults("0 s")
      .min(0.0);
  return s;
}

std::shared_ptr<Schema> fluid_schema() {
  auto s = std::make_shared<Schema>();
  s->string("name", "a fluid of the thermo module (air, nitrogen, steam, a species, water): properties at each "
                    "cell's temperature (density per cell; viscosity at the initial temperature)");
  s->quantity("density", "kg/m3", "constant density").positive();
  s->quantity("viscosity", "Pa s", "constant dynamic viscosity").positive();
  s->quantity("heat_capacity", "J/(kg K)", "constant heat capacity").defaults("1005 J/kg/K").positive();
  s->quantity("conductivity", "W/(m K)", "constant thermal conductivity").defaults("0.026 W/m/K").positive();
  return s;
}

std::shared_ptr<Schema> solver_schema(const char* type, const char* preconditioner, const char* relative) {
  auto s = std::make_shared<Schema>();
  s->choice("type", {"pcg", "bicgstab", "gauss_seidel"},
            "pcg (symmetric: the pressure), bicgstab, or gauss_seidel sweeps")
      .defaults(type);
  s->string("preconditioner", "pcg: amg | dic | diagonal; bicgstab: ilu | diagonal; gauss_seidel: symmetric | forward")
      .defaults(preconditioner);
  s->quantity("tolerance", "1", "absolute tolerance of the residual").defaults("1e-8").positive();
  s->quantity("relative_tolerance", "1", "stop once the residual fell by this factor (0: never)")
      .defaults(relative)
      .min(0.0)
      .max(1.0);
  s->integer("max_iterations", "iterations at most").defaults("1000").min(1);
  return s;
}

std::shared_ptr<Schema> solvers_schema() {
  auto s = std::make_shared<Schema>();
  s->map("pressure", "the pressure equation's solver (default: CG preconditioned by algebraic multigrid, to 0.05 relative)")
      .defaults("{}")
      .with(solver_schema("pcg", "amg", "0.05"));
  s->map("momentum", "the momentum equations' solver (default: symmetric Gauss-Seidel to 0.1 relative)")
      .defaults("{}")
      .with(solver_schema("gauss_seidel", "symmetric", "0.1"));
  return s;
}

fluid::LinearSolverSettings solver_settings(const Parameters& p) {
  return {p.string("type"), p.string("preconditioner"), p.quantity("tolerance"),
          static_cast<int>(p.integer("max_iterations")), p.quantity("relative_tolerance")};
}

std::shared_ptr<Schema> coupling_schema() {
  auto s = std::make_shared<Schema>();
  s->map("void_fraction", "the void-fraction scheme (default {type: void_fraction/divided})");
  s->map("drag", "the drag law (default {type: drag/beetstra})");
  s->choice("pressure", {"shared", "fluid_only"},
            "shared: the fluid carries eps grad p and eps rho g, the particles feel the drag and -V grad p; "
            "fluid_only: the fluid carries grad p and rho g, the particles feel the drag divided by eps and their "
            "buoyancy")
      .defaults("shared");
  return s;
}

// The fluid state at the exchange, cell by cell, for the particles' surroundings.
struct ZoneSurroundings final : SurroundingsData {
  std::string component;
  double time = 0.0;
  const coupling::CellLocator* locator = nullptr;
  std::vector<FluidSample> cells;
  std::shared_ptr<const thermo::Fluid> model;
  std::vector<std::string> no_species;

  FluidSample at(const Position& x) const override {
    const long c = locator->find(Vec3{x[0], x[1], x[2]});
    if (c < 0) {
      std::ostringstream where;
      where << "(" << x[0] << ", " << x[1] << ", " << x[2] << ") m";
      throw SimulationError(component, "surroundings", where.str(), time,
                            "a particle asked for the fluid state outside every cell of the zone's mesh");
    }
    return cells[static_cast<std::size_t>(c)];
  }
  const std::vector<std::string>& species() const override { return no_species; }
  const thermo::Fluid& fluid() const override { return *model; }
};

// The coupling stages a zone times (CFDEMcoupling's split): where the run's time goes.
enum Stage { kLocate, kForces, kDeposit, kFlow, kEnergy, kStages };
constexpr const char* kStageNames[kStages] = {"locate and weigh", "forces", "deposit", "flow", "energy"};

// Adds the wall time of its scope to one stage's total.
class StageTimer {
 public:
  explicit StageTimer(double& total) : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point start_;
};

class PorousZone final : public Component {
 public:
  PorousZone(const Parameters& p, const BuildContext& ctx) : Component(ctx.name) {
    // Fluid properties.
    const Parameters fp = p.nested("fluid");
    p_op_ = p.quantity("pressure");
    T0_ = p.quantity("temperature");
    if (fp.given("name")) {
      if (fp.given("density") || fp.given("viscosity"))
        fp.fail("name", "give either a fluid 'name' or constant 'density' and 'viscosity', not both");
      try {
        model_ = thermo::make_fluid(*ctx.species, fp.string("name"), {}, fp.location("name"));
      } catch (const InputError& e) {
        if (e.where().known()) throw;
        fp.fail("name", e.message());
      }
      variable_density_ = model_->is_gas();
    } else {
      if (!fp.given("density") || !fp.given("viscosity"))
        p.fail("fluid", "the fluid needs a 'name' (e.g. air) or a constant 'density' and 'viscosity'");
      thermo::FluidProperties props;
      props.density = fp.quantity("density");
      props.viscosity = fp.quantity("viscosity");
      props.cp = fp.quantity("heat_capacity");
      props.conductivity = fp.quantity("conductivity");
      model_ = thermo::make_constant_fluid(props, "constant-property fluid");
    }
    const auto props0 = model_->properties(T0_, p_op_);

    // Boundaries, by patch name; the mesh (its generated patches get the types asked for).
    const Config bnode = p.node("boundaries");
    if (!bnode.is_map() || bnode.keys().empty())
      p.fail("boundaries", "'boundaries' maps every patch of the mesh to {type: inlet | outlet | wall | symmetry | empty}");
    std::map<std::string, std::string> patch_types;
    for (const auto& name : bnode.keys()) {
      const Parameters b(boundary_schema(), bnode[name]);
      BoundarySetting s;
      const std::string type = b.string("type");
      s.kind = type == "inlet"    ? BoundaryKind::Inlet
               : type == "outlet" ? BoundaryKind::Outlet
               : type == "wall"   ? BoundaryKind::Wall
               : type == "symmetry" ? BoundaryKind::Symmetry
                                    : BoundaryKind::Empty;
      if (s.kind == BoundaryKind::Inlet) {
        if (!b.given("velocity")) b.fail("type", "an inlet needs a 'velocity'");
        const auto u = b.vector("velocity");
        s.velocity = Vec3{u[0], u[1], u[2]};
        if (b.given("velocity_schedule"))
          s.schedule = thermo::PropertyCurve::read_table(b.node("velocity_schedule"), "s", "t",
                                                         [](const Config& cell) { return cell.quantity("1"); });
      } else if (b.given("velocity")) {
        b.fail("velocity", "only an inlet takes a 'velocity'");
      } else if (b.given("velocity_schedule")) {
        b.fail("velocity_schedule", "only an inlet takes a 'velocity_schedule'");
      }
      if (b.given("pressure") && s.kind != BoundaryKind::Outlet) b.fail("pressure", "only an outlet takes a 'pressure'");
      s.pressure = b.quantity("pressure");
      if (b.given("temperature")) {
        if (s.kind != BoundaryKind::Inlet && s.kind != BoundaryKind::Wall)
          b.fail("temperature", "an inlet or a wall takes a 'temperature'");
        s.temperature = b.quantity("temperature");
      }
      if (b.given("temperature_start") && s.kind != BoundaryKind::Inlet)
        b.fail("temperature_start", "only an inlet takes a 'temperature_start'");
      s.temperature_start = b.quantity("temperature_start");
      if (s.kind == BoundaryKind::Empty) patch_types[name] = "empty";
      if (s.kind == BoundaryKind::Wall) patch_types[name] = "wall";
      boundaries_[name] = s;
      locations_[name] = bnode.key_location(name);
    }
    mesh_ = std::make_unique<fluid::Mesh>(fluid::mesh_from_config(p.node("mesh"), patch_types));
    mesh_location_ = p.location("mesh");
    std::vector<std::string> patch_names;
    for (const auto& patch : mesh_->patches()) patch_names.push_back(patch.name);
    for (const auto& [name, s] : boundaries_)
      if (!mesh_->find_patch(name))
        throw InputError(locations_.at(name), "the mesh has no patch '" + name + "'; " + suggest(name, patch_names));
    std::string missing;
    for (const auto& name : patch_names)
      if (!boundaries_.count(name)) missing += (missing.empty() ? "" : ", ") + name;
    if (!missing.empty()) p.fail("boundaries", "every patch of the mesh needs a boundary; missing: " + missing);
    bool outlet = false;
    for (const auto& [name, s] : boundaries_) outlet = outlet || s.kind == BoundaryKind::Outlet;
    if (!outlet) p.fail("boundaries", "the zone has no outlet: give one patch {type: outlet, pressure: 0 Pa}");

    // Fields and their conditions.
    const auto u0 = p.vector("velocity");
    U_ = std::make_unique<VectorField>(*mesh_, "U", "m/s", Vec3{u0[0], u0[1], u0[2]});
    P_ = std::make_unique<ScalarField>(*mesh_, "p", "Pa", 0.0);
    T_ = std::make_unique<ScalarField>(*mesh_, "T", "K", T0_);
    energy_on_ = p.boolean("energy");
    for (const auto& [name, s] : boundaries_) {
      switch (s.kind) {
        case BoundaryKind::Inlet:
          U_->set_bc(name, std::make_unique<fluid::FixedValue<Vec3>>(s.schedule ? (*s.schedule)(0.0) * s.velocity : s.velocity));
          P_->set_bc(name, std::make_unique<fluid::FixedFluxPressure>());
          if (energy_on_) {
            if (!s.temperature) throw InputError(locations_.at(name), "an inlet needs a 'temperature' (the zone solves the energy)");
            auto bc = std::make_unique<fluid::FixedValue<double>>(s.temperature_start > 0.0 ? T0_ : *s.temperature);
            if (s.temperature_start > 0.0) delayed_inlets_.push_back({bc.get(), s.temperature_start, *s.temperature});
            T_->set_bc(name, std::move(bc));
          }
          break;
        case BoundaryKind::Outlet:
          P_->set_bc(name, std::make_unique<fluid::FixedValue<double>>(s.pressure));
          break;
        case BoundaryKind::Wall:
          U_->set_bc(name, std::make_unique<fluid::NoSlip>());
          P_->set_bc(name, std::make_unique<fluid::FixedFluxPressure>());
          if (s.temperature) T_->set_bc(name, std::make_unique<fluid::FixedValue<double>>(*s.temperature));
          break;
        case BoundaryKind::Symmetry:
          U_->set_bc(name, std::make_unique<fluid::Symmetry<Vec3>>());
          T_->set_bc(name, std::make_unique<fluid::Symmetry<double>>());
          P_->set_bc(name, std::make_unique<fluid::FixedFluxPressure>());  // (no normal gradient but the weight's)
          break;
        case BoundaryKind::Empty:
          U_->set_bc(name, std::make_unique<fluid::Empty<Vec3>>());
          T_->set_bc(name, std::make_unique<fluid::Empty<double>>());
          P_->set_bc(name, std::make_unique<fluid::Empty<double>>());
          break;
      }
    }
    U_->correct_boundary();
    P_->correct_boundary();
    T_->correct_boundary();

    // The flow solver.
    fluid::FlowSettings fs;
    fs.viscosity = props0.viscosity;
    fs.density = props0.density;
    const auto g = p.vector("gravity");
    gravity_ = Vec3{g[0], g[1], g[2]};
    fs.gravity = gravity_;
    // fluid_only: the fluid carries grad p and rho g whole (the particles feel the drag over
    // eps and their buoyancy, ParticleFluidExchange); shared: eps grad p and eps rho g.
    fs.porous_pressure = p.nested("coupling").string("pressure") == "shared";
    fs.relax_u = p.quantity("relaxation_velocity");
    fs.relax_p = p.quantity("relaxation_pressure");
    fs.tolerance_u = p.quantity("tolerance_velocity");
    fs.tolerance_p = p.quantity("tolerance_pressure");
    const Parameters solvers = p.nested("solvers");
    fs.pressure_solver = solver_settings(solvers.nested("pressure"));
    fs.momentum_solver = solver_settings(solvers.nested("momentum"));
    fs.max_iterations = p.integer("max_iterations");
    fs.convection = p.string("convection");
    steady_ = p.string("mode") == "steady";
    step_ = p.quantity("time_step");
    flow_ = std::make_unique<fluid::FlowSolver>(*mesh_, *U_, *P_, fs);
    if (p.given("porous_zones")) {
      const Config zones = p.node("porous_zones");
      auto zs = std::make_shared<Schema>();
      zs->quantity("d", "1/m2", "Darcy coefficient (viscous resistance)").defaults("0 1/m2").min(0.0);
      zs->quantity("f", "1/m", "Forchheimer coefficient (inertial resistance)").defaults("0 1/m").min(0.0);
      for (const auto& zone : zones.keys()) {
        const Parameters z(zs, zones[zone]);
        bool found = false;
        std::vector<std::string> names;
        for (const auto& cz : mesh_->zones()) {
          found = found || cz.name == zone;
          names.push_back(cz.name);
        }
        if (!found)
          throw InputError(zones.key_location(zone), "the mesh has no cell zone '" + zone + "'; " + suggest(zone, names));
        flow_->add_porous_zone(zone, z.quantity("d"), z.quantity("f"));
      }
    }
    if (energy_on_) {
      // A TVD scheme keeps the temperature within its bounds (no new extrema).
      energy_ = std::make_unique<fluid::ScalarTransport>(flow_->geometry(), *T_, "van_leer");
    }
    update_properties();

    // Coupling to particles.
    const Parameters cp = p.nested("coupling");
    const Config vf = cp.given("void_fraction") ? cp.node("void_fraction")
                                                : Config::parse_string("{type: void_fraction/divided}", "default");
    const Config dr = cp.given("drag") ? cp.node("drag") : Config::parse_string("{type: drag/beetstra}", "default");
    if (!vf.has("type")) vf.fail("a void-fraction scheme is a map with a 'type'");
    if (!dr.has("type")) dr.fail("a drag law is a map with a 'type'");
    exchange_ = std::make_unique<coupling::ParticleFluidExchange>(
        *mesh_, coupling::void_fraction_schemes().create(vf["type"].scalar(), vf),
        coupling::drag_laws().create(dr["type"].scalar(), dr),
        cp.string("pressure") == "shared" ? coupling::PressureForm::Shared : coupling::PressureForm::FluidOnly, gravity_);
    update_coupling_fields();

    log::info(name() + ": mesh of " + std::to_string(mesh_->n_cells()) + " cells, " +
              std::to_string(mesh_->patches().size()) + " patches (" + mesh_->source() + ")");
  }

  // ---- ports ---------------------------------------------------------------------------
  std::shared_ptr<const PortData> publish(const std::string& port) override {
    if (port != "surroundings") return Component::publish(port);
    auto s = std::make_shared<ZoneSurroundings>();
    s->component = name();
    s->time = time_;
    s->locator = &exchange_->locator();
    s->model = model_;
    const long nc = mesh_->n_cells();
    s->cells.resize(nc);
    const auto& u_seen = seen_velocity();
    for (long c = 0; c < nc; ++c) {
      FluidSample& f = s->cells[c];
      f.temperature = T_->cells()[c];
      f.pressure = p_op_ + P_->cells()[c];
      const Vec3 u = u_seen[c];
      f.velocity = {u.x, u.y, u.z};
      const auto props = model_->properties(f.temperature, f.pressure);
      f.density = flow_->density()[c];
      f.cp = props.cp;
      f.viscosity = flow_->settings().viscosity;
      f.conductivity = props.conductivity;
      f.radiation_temperature = f.temperature;
      f.porosity = flow_->porosity()[c];  // U is interstitial: the bed correlations want eps U
    }
    return s;
  }

  void receive(const std::string& port, std::shared_ptr<const PortData> data) override {
    if (port == "particles") {
      const auto& d = static_cast<const ParticlesData&>(*data);
      positions_.resize(d.positions.size());
      velocities_.resize(d.positions.size());
      for (std::size_t i = 0; i < d.positions.size(); ++i) {
        positions_[i] = Vec3{d.positions[i][0], d.positions[i][1], d.positions[i][2]};
        velocities_[i] = Vec3{d.velocities[i][0], d.velocities[i][1], d.velocities[i][2]};
      }
      long outside = -1;
      {
        StageTimer timer(seconds_[kLocate]);
        outside = exchange_->locate(positions_, d.radii);
      }
      if (outside >= 0) {
        const auto& x = d.positions[static_cast<std::size_t>(outside)];
        std::ostringstream where;
        where << "particle id " << d.ids[static_cast<std::size_t>(outside)] << " at (" << x[0] << ", " << x[1] << ", "
              << x[2] << ") m";
        // Before the first exchange it is the setup: the mesh does not cover the bed.
        if (!coupled_ && time_ == 0.0)
          throw InputError(mesh_location_, "the mesh of zone '" + name() + "' does not cover the particles coupled to it: " +
                                               where.str() + " lies outside every cell (make the mesh span the bed's domain)");
        throw SimulationError(name(), "particle position", where.str(), time_, "outside every cell of the zone's mesh");
      }
      coupled_ = true;
      apply_porosity();
      // The forces of the fluid on the particles, held by the bed until the next exchange.
      std::vector<Vec3> force(positions_.size());
      {
        StageTimer timer(seconds_[kForces]);
        particle_forces(force);
      }
      if (d.external_force) {
        auto& slot = *d.external_force;
        slot.resize(force.size());
        for (std::size_t i = 0; i < force.size(); ++i) slot[i] = {force[i].x, force[i].y, force[i].z};
      }
      return;
    }
    if (port == "sources") {
      const auto& s = static_cast<const SourcesData&>(*data);
      // The heat the particles gave since the last exchange, spread over the coming
      // interval at the particles' positions (the weights of the porosity when the same
      // particles are coupled, else the cell holding each particle).
      const std::size_t nc = static_cast<std::size_t>(mesh_->n_cells());
      const bool implicit = s.conductance.size() == s.heat.size() && s.fluid_temperature.size() == s.heat.size();
      std::vector<double> GT(s.heat.size(), 0.0);
      if (implicit)
        for (std::size_t i = 0; i < GT.size(); ++i) GT[i] = s.conductance[i] * s.fluid_temperature[i];
      // Heat is extensive: what arrives adds to what is pending (a restart repeats the
      // exchange with nothing more). The conductances describe the particles over the
      // last interval: a message without them (that repeat, before the particles have
      // seen the fluid again) leaves the last ones.
      pending_heat_.resize(nc, 0.0);
      if (implicit) {
        pending_conductance_.assign(nc, 0.0);
        pending_gt_.assign(nc, 0.0);
      }
      StageTimer timer(seconds_[kDeposit]);
      const bool same = coupled_ && s.positions.size() == positions_.size();
      if (same) {
        exchange_->deposit(s.heat, pending_heat_);
        if (implicit) {
          exchange_->deposit(s.conductance, pending_conductance_);
          exchange_->deposit(GT, pending_gt_);
        }
      } else {
        for (std::size_t i = 0; i < s.positions.size(); ++i) {
          const auto& x = s.positions[i];
          const long c = exchange_->locator().find(Vec3{x[0], x[1], x[2]});
          if (c < 0) {
            std::ostringstream where;
            where << "(" << x[0] << ", " << x[1] << ", " << x[2] << ") m";
            throw SimulationError(name(), "heat source", where.str(), time_, "a particle's heat arrives outside every cell");
          }
          pending_heat_[static_cast<std::size_t>(c)] += s.heat[i];
          if (implicit) {
            pending_conductance_[static_cast<std::size_t>(c)] += s.conductance[i];
            pending_gt_[static_cast<std::size_t>(c)] += GT[i];
          }
        }
      }
      heat_received_ += s.total_heat();
      const double m = s.total_mass();
      mass_received_ += m;
      if (m != 0.0 && !warned_mass_) {
        log::warning(name() + ": the particles release mass (" + std::to_string(m) +
                     " kg this exchange); the zone does not carry species yet: it is tallied, not transported");
        warned_mass_ = true;
      }
      return;
    }
    Component::receive(port, std::move(data));
  }

  // ---- stepping ------------------------------------------------------------------------
  double preferred_step() const override { return steady_ ? std::numeric_limits<double>::infinity() : step_; }

  void advance(double t, double dt, long steps) override {
    try {
      advance_fluid(t, dt, steps);
    } catch (const SimulationError& e) {
      // The solvers know the cell and the iteration; the run log needs the zone and its time.
      throw e.in(name(), solve_time_);
    }
  }

  void advance_fluid(double t, double dt, long steps) {
    const double interval = dt * static_cast<double>(steps);
    // Heat from the particles over this interval [W/m3], linearised in the cell's
    // temperature where the particles give their surface conductance: the rate at T is
    // Q/interval - G (T - T*) (T* what the particles saw), so a cell cannot give more heat
    // than it has: explicitly, particles in a slow gas would cool it below their own
    // temperature within one interval.
    if (energy_) {
      auto& src = energy_->source();
      auto& sp = energy_->source_coefficient();
      const bool given = !pending_heat_.empty();
      const bool implicit = given && !pending_conductance_.empty();
      for (long c = 0; c < mesh_->n_cells(); ++c) {
        const double V = mesh_->cell_volumes()[c];
        const double q = given ? pending_heat_[c] / interval : 0.0;
        src[c] = (q + (implicit ? pending_gt_[c] : 0.0)) / V;
        sp[c] = implicit ? -pending_conductance_[c] / V : 0.0;
      }
    }
    if (steady_) {
      solve_time_ = t + interval;
      set_inlet_velocities(t + interval);
      {
        StageTimer timer(seconds_[kFlow]);
        last_ = flow_->solve_steady();
      }
      if (!last_.converged)
        log::warning(name() + ": SIMPLE did not converge at t = " + io::format_double(t + interval) + " s in " +
                     std::to_string(last_.iteration) + " iterations (momentum residual " +
                     io::format_double(last_.momentum) + ", pressure " + io::format_double(last_.pressure) + ")");
      if (energy_) {
        StageTimer timer(seconds_[kEnergy]);
        switch_inlet_temperatures(t + interval, interval);
        set_energy_coefficients();
        energy_->solve_steady(flow_->mass_flux());
      }
      update_properties();
    } else {
      for (long k = 0; k < steps; ++k) {
        solve_time_ = t + static_cast<double>(k + 1) * dt;
        set_inlet_velocities(solve_time_);
        {
          StageTimer timer(seconds_[kFlow]);
          last_ = flow_->advance(dt);
        }
        if (energy_) {
          StageTimer timer(seconds_[kEnergy]);
          switch_inlet_temperatures(t + static_cast<double>(k + 1) * dt, dt);
          set_energy_coefficients();
          energy_->advance(flow_->mass_flux(), dt);
        }
        update_properties();
      }
    }
    if (energy_) {
      // What the gas took from the particles' sources over the interval, at the solved T.
      const auto& src = energy_->source();
      const auto& sp = energy_->source_coefficient();
      for (long c = 0; c < mesh_->n_cells(); ++c)
        heat_into_gas_ += (src[c] + sp[c] * T_->cells()[c]) * mesh_->cell_volumes()[c] * interval;
    }
    pending_heat_.clear();
    pending_conductance_.clear();
    pending_gt_.clear();
    time_ = t + interval;
    update_coupling_fields();
  }

  // ---- probes --------------------------------------------------------------------------
  std::vector<ProbeQuantity> extra_probes() const override {
    std::vector<ProbeQuantity> out;
    for (const auto& patch : mesh_->patches()) {
      if (boundaries_.at(patch.name).kind == BoundaryKind::Empty) continue;
      out.push_back({"p_" + patch.name, "Pa", "area-averaged pressure on patch " + patch.name + " (relative)"});
      out.push_back({"T_" + patch.name, "K", "area-averaged temperature on patch " + patch.name});
      out.push_back({"mass_flow_" + patch.name, "kg/s", "mass flow out through patch " + patch.name});
      out.push_back({"momentum_flow_" + patch.name, "N",
                     "normal momentum carried out through patch " + patch.name +
                         ": sum of the face mass flux times the face velocity along the outward normal"});
    }
    for (const auto& z : mesh_->zones()) {
      out.push_back({"porosity_" + z.name, "1", "volume-averaged porosity in cell zone " + z.name});
      out.push_back({"superficial_velocity_" + z.name, "m/s", "magnitude of the volume-averaged eps u in cell zone " + z.name});
      out.push_back({"pressure_gradient_" + z.name, "Pa/m",
                     "-(grad p - rho g) along the mean superficial velocity, averaged over cell zone " + z.name});
      out.push_back({"density_" + z.name, "kg/m3", "volume-averaged fluid density in cell zone " + z.name});
    }
    out.push_back({"viscosity", "Pa s", "the fluid's dynamic viscosity (one value per zone)"});
    return out;
  }

  double probe(const std::string& q) const override {
    if (q == "pressure_drop") return pressure_drop();
    if (q == "iterations") return static_cast<double>(last_.iteration);
    if (q == "min_porosity") {
      double m = 1.0;
      for (double e : flow_->porosity()) m = std::min(m, e);
      return m;
    }
    if (q == "heat_received") return heat_received_;
    if (q == "viscosity") return flow_->settings().viscosity;
    for (const char* prefix : {"porosity_", "superficial_velocity_", "pressure_gradient_", "density_"}) {
      const std::string pre(prefix);
      if (q.rfind(pre, 0) != 0) continue;
      for (const auto& z : mesh_->zones())
        if (z.name == q.substr(pre.size())) return zone_average(z, pre.substr(0, pre.size() - 1));
    }
    if (q == "heat_into_gas") return heat_into_gas_;
    for (const char* prefix : {"p_", "T_", "mass_flow_", "momentum_flow_"}) {
      const std::string pre(prefix);
      if (q.rfind(pre, 0) == 0 && mesh_->find_patch(q.substr(pre.size()))) {
        const fluid::Patch& patch = *mesh_->find_patch(q.substr(pre.size()));
        if (pre == "p_") return patch_average(patch, P_->boundary());
        if (pre == "T_") return patch_average(patch, T_->boundary());
        double m = 0.0;
        for (long f = patch.start; f < patch.start + patch.size; ++f)
          m += flow_->mass_flux()[f] *
               (pre == "mass_flow_" ? 1.0 : dot(U_->boundary_value(f), normalized(mesh_->face_areas()[f])));
        return m;
      }
    }
    return Component::probe(q);
  }

  // ---- output --------------------------------------------------------------------------
  bool has_volume() const override { return true; }
  void volume_snapshot(io::VolumeSnapshot& out) const override {
    const auto& m = *mesh_;
    out.points.resize(m.n_points());
    for (long i = 0; i < m.n_points(); ++i) out.points[i] = m.points()[i].array();
    out.face_offsets.assign(m.data().face_offsets.begin(), m.data().face_offsets.end());
    out.face_points.assign(m.data().face_points.begin(), m.data().face_points.end());
    out.cell_offsets.assign(m.cell_face_offsets().begin(), m.cell_face_offsets().end());
    out.cell_faces.assign(m.cell_faces().begin(), m.cell_faces().end());
    std::vector<double> p(P_->cells()), rho(flow_->density());
    out.scalars = {{"pressure", p}, {"porosity", flow_->porosity()}, {"density", rho}};
    if (energy_) out.scalars.push_back({"temperature", T_->cells()});
    std::vector<std::array<double, 3>> u(m.n_cells());
    for (long c = 0; c < m.n_cells(); ++c) u[c] = U_->cells()[c].array();
    out.vectors = {{"velocity", u}};
  }

  // The zone as an OpenFOAM case: the mesh once, then U, p, T and the porosity at `time`,
  // every patch as `calculated` with its boundary values (empty patches `empty`), which
  // every utility reads whatever the condition was here.
  void write_openfoam(const std::string& dir, double time) const override {
    namespace fsys = std::filesystem;
    if (!fsys::exists(fsys::path(dir) / "constant" / "polyMesh" / "owner")) fluid::write_polymesh(*mesh_, dir);
    const long ni = mesh_->n_internal_faces();
    auto patches = [&](auto&& boundary_of, int components) {
      std::map<std::string, fluid::FoamPatchField> out;
      for (const auto& patch : mesh_->patches()) {
        fluid::FoamPatchField f;
        if (patch.type == "empty") {
          f.type = "empty";
        } else {
          for (long k = patch.start; k < patch.start + patch.size; ++k)
            for (int c = 0; c < components; ++c) f.values.push_back(boundary_of(k - ni, c));
        }
        out[patch.name] = f;
      }
      return out;
    };
    const std::string t = io::format_double(time);
    fluid::FoamCellField U{"U", 3, "[0 1 -1 0 0 0 0]", {}, {}};
    for (const Vec3& u : U_->cells()) U.cell_values.insert(U.cell_values.end(), {u.x, u.y, u.z});
    U.patches = patches([&](long b, int c) { return U_->boundary()[b][c]; }, 3);
    fluid::write_foam_field(*mesh_, dir, t, U);
    fluid::FoamCellField p{"p", 1, "[1 -1 -2 0 0 0 0]", P_->cells(), {}};
    p.patches = patches([&](long b, int) { return P_->boundary()[b]; }, 1);
    fluid::write_foam_field(*mesh_, dir, t, p);
    if (energy_) {
      fluid::FoamCellField T{"T", 1, "[0 0 0 1 0 0 0]", T_->cells(), {}};
      T.patches = patches([&](long b, int) { return T_->boundary()[b]; }, 1);
      fluid::write_foam_field(*mesh_, dir, t, T);
    }
    fluid::FoamCellField eps{"porosity", 1, "[0 0 0 0 0 0 0]", flow_->porosity(), {}};
    eps.patches = patches(
        [&](long b, int) { return flow_->porosity()[mesh_->owner()[ni + b]]; }, 1);
    fluid::write_foam_field(*mesh_, dir, t, eps);
  }

  // ---- checkpoints ---------------------------------------------------------------------
  void save(io::CheckpointWriter& out, const std::string& group) const override {
    out.write(group + "/flow", flow_->save_state());
    out.write(group + "/temperature", energy_ ? energy_->save_state() : T_->cells());
    out.write(group + "/pending_heat", pending_heat_);
    out.write(group + "/pending_conductance", pending_conductance_);
    out.write(group + "/pending_gt", pending_gt_);
    out.write(group + "/totals", std::vector<double>{time_, heat_received_, mass_received_, heat_into_gas_});
  }
  void restore(const io::CheckpointReader& in, const std::string& group) override {
    flow_->restore_state(in.read_doubles(group + "/flow"));
    const auto T = in.read_doubles(group + "/temperature");
    try {
      if (energy_) {
        energy_->restore_state(T);
      } else {
        if (T.size() != T_->cells().size()) throw std::invalid_argument("another number of cells");
        T_->cells() = T;
        T_->correct_boundary();
      }
    } catch (const std::invalid_argument& e) {
      throw InputError(SourceLocation{in.path(), 0, 0}, "'" + group + "/temperature' does not fit the zone: " + e.what());
    }
    pending_heat_ = in.read_doubles(group + "/pending_heat");
    pending_conductance_ = in.read_doubles(group + "/pending_conductance");
    pending_gt_ = in.read_doubles(group + "/pending_gt");
    const auto tot = in.read_doubles(group + "/totals");
    if (tot.size() != 4) throw InputError(SourceLocation{in.path(), 0, 0}, "'" + group + "/totals' is malformed");
    time_ = tot[0];
    heat_received_ = tot[1];
    mass_received_ = tot[2];
    heat_into_gas_ = tot[3];
    update_properties();
    update_coupling_fields();
  }

  std::vector<std::string> summary() const override {
    std::ostringstream os;
    os.precision(6);
    os << mesh_->n_cells() << " cells, pressure drop " << pressure_drop() << " Pa, heat from the "
       << "particles " << heat_received_ << " J as they computed it, " << heat_into_gas_
       << " J as the gas took it (the linearised exchange at the gas's new temperature)";
    if (mass_received_ != 0.0) os << ", mass received (not transported) " << mass_received_ << " kg";
    std::ostringstream stages;
    stages.precision(3);
    stages << "time in the coupling stages:";
    for (int k = 0; k < kStages; ++k) stages << (k ? ", " : " ") << kStageNames[k] << " " << seconds_[k] << " s";
    return {os.str(), stages.str()};
  }

 private:
  // The scheduled inlets' velocities at time t (the end of the step being solved).
  void set_inlet_velocities(double t) {
    bool changed = false;
    const auto& patches = mesh_->patches();
    for (std::size_t k = 0; k < patches.size(); ++k) {
      const BoundarySetting& b = boundaries_.at(patches[k].name);
      if (!b.schedule) continue;
      auto& bc = dynamic_cast<fluid::FixedValue<Vec3>&>(U_->bc(static_cast<int>(k)));
      const Vec3 u = (*b.schedule)(t) * b.velocity;
      for (auto& v : bc.values()) v = u;
      changed = true;
    }
    if (changed) U_->correct_boundary();
  }

  // Volume averages over a cell zone of the mesh (the bed's region): porosity, superficial
  // velocity eps u (its magnitude), and the pressure gradient that drives the flow through
  // it, -(grad p - rho g) along the mean superficial velocity: what a manometer across a
  // packed bed reads per length, without the hydrostatic part.
  double zone_average(const fluid::CellZone& z, const std::string& what) const {
    double V = 0.0, eps = 0.0, rho = 0.0;
    Vec3 q{}, drive{};
    const auto& porosity = flow_->porosity();
    const auto& density = flow_->density();
    for (long c : z.cells) {
      const double v = mesh_->cell_volumes()[c];
      V += v;
      eps += v * porosity[c];
      rho += v * density[c];
      q = q + v * u_superficial_[c];
      drive = drive + v * (density[c] * gravity_ - flow_->pressure_gradient()[c]);
    }
    if (V <= 0.0) return 0.0;
    if (what == "porosity") return eps / V;
    if (what == "density") return rho / V;
    const double speed = std::sqrt(dot(q, q)) / V;
    if (what == "superficial_velocity") return speed;
    return speed > 0.0 ? dot(drive, q) / (std::sqrt(dot(q, q)) * V) : 0.0;
  }

  double patch_average(const fluid::Patch& patch, const std::vector<double>& boundary) const {
    double sum = 0.0, area = 0.0;
    const long ni = mesh_->n_internal_faces();
    for (long f = patch.start; f < patch.start + patch.size; ++f) {
      const double a = mesh_->face_magnitudes()[f];
      sum += a * boundary[f - ni];
      area += a;
    }
    return area > 0.0 ? sum / area : 0.0;
  }
  // Mean pressure on the inlets minus that on the outlets.
  double pressure_drop() const {
    double in = 0.0, out = 0.0;
    int n_in = 0, n_out = 0;
    for (const auto& patch : mesh_->patches()) {
      const auto kind = boundaries_.at(patch.name).kind;
      if (kind == BoundaryKind::Inlet) in += patch_average(patch, P_->boundary()), ++n_in;
      if (kind == BoundaryKind::Outlet) out += patch_average(patch, P_->boundary()), ++n_out;
    }
    return (n_in ? in / n_in : 0.0) - (n_out ? out / n_out : 0.0);
  }

  // Inlets whose temperature_start has come take their temperature for the step that ends
  // at t_end (the gas entering over it is hot); before, the zone's initial temperature.
  void switch_inlet_temperatures(double t_end, double dt) {
    bool changed = false;
    for (auto& d : delayed_inlets_) {
      const double T = t_end > d.start + 1e-9 * dt ? d.temperature : T0_;
      if (d.bc->values().empty() || d.bc->values().front() == T) continue;
      std::fill(d.bc->values().begin(), d.bc->values().end(), T);
      changed = true;
    }
    if (changed) T_->correct_boundary();
  }

  void update_properties() {
    if (!variable_density_) return;
    auto& rho = flow_->density();
    for (long c = 0; c < mesh_->n_cells(); ++c) rho[c] = model_->properties(T_->cells()[c], p_op_ + P_->cells()[c]).density;
  }

  void set_energy_coefficients() {
    auto& cap = energy_->capacity();
    auto& flux = energy_->flux_factor();
    auto& gamma = energy_->diffusivity();
    const auto& eps = flow_->porosity();
    const auto& rho = flow_->density();
    for (long c = 0; c < mesh_->n_cells(); ++c) {
      const auto props = model_->properties(T_->cells()[c], p_op_ + P_->cells()[c]);
      cap[c] = eps[c] * rho[c] * props.cp;
      flux[c] = props.cp;
      gamma[c] = eps[c] * props.conductivity;
    }
  }

  void apply_porosity() {
    const auto& eps = exchange_->porosity();
    for (long c = 0; c < mesh_->n_cells(); ++c)
      if (!(eps[c] > 0.0)) {
        std::ostringstream where;
        const Vec3 x = mesh_->cell_centres()[c];
        where << "cell " << c << " at (" << x.x << ", " << x.y << ", " << x.z << ") m";
        throw SimulationError(name(), "porosity", where.str(), time_,
                              "the particles fill more than the cell (porosity " + io::format_double(eps[c]) +
                                  "): use a smoothing void-fraction scheme or larger cells");
      }
    flow_->porosity() = eps;
  }

  // The pressure gradient and the velocity the particles see, after every solve.
  void update_coupling_fields() {
    // The interstitial velocity the particles see: reconstructed from the conservative
    // face fluxes (superficial, eps u . S), not the cell-centred velocity of the
    // pressure-velocity coupling, which next to a particle's concentrated drag (or any jump
    // of the resistance) carries the part of the force that the cell's Gauss pressure
    // gradient does not balance: a sphere settling in a closed column would see its cell's
    // fluid move with it although no fluid crosses any face.
    const auto& geom = flow_->geometry();
    const auto& mflux = flow_->mass_flux();
    std::vector<double> rho_f(mflux.size()), q(mflux.size());
    fluid::fvc::interpolate(geom, flow_->density(), rho_f);
    for (std::size_t f = 0; f < q.size(); ++f) q[f] = mflux[f] / rho_f[f];
    fluid::fvc::reconstruct(geom, q, u_superficial_);
  }

  // The interstitial velocity from the fluxes at the porosity of now (an exchange may have
  // changed it since the solve).
  const std::vector<Vec3>& seen_velocity() {
    const auto& eps = flow_->porosity();
    u_seen_.resize(u_superficial_.size());
    for (std::size_t c = 0; c < u_seen_.size(); ++c) u_seen_[c] = (1.0 / eps[c]) * u_superficial_[c];
    return u_seen_;
  }

  void particle_forces(std::vector<Vec3>& force) {
    const auto& rho = flow_->density();
    std::vector<double> mu(mesh_->n_cells(), flow_->settings().viscosity);
    // The pressure gradient of the solver's own face balance (hydrostatic to round-off at
    // rest): the buoyancy of a particle is then its displaced weight, in every cell.
    const coupling::CellFluidState cells{seen_velocity(), flow_->pressure_gradient(), rho, mu};
    std::vector<double> K(mesh_->n_cells());
    std::vector<Vec3> S(mesh_->n_cells()), D(mesh_->n_cells());
    exchange_->forces(cells, velocities_, force, K, S, D);
    // Into the flow solver per unit volume: beta (u_p - u) implicit, u_p = S / K, and held
    // beside it the difference between the drag the particles took (at the velocity they
    // see, from the face fluxes) and that implicit form at the cell velocities of now, so
    // that at the exchange the gas loses exactly what the bed gains (sum over cells = sum
    // over particles) and the implicit part follows the flow within the interval.
    auto& beta = flow_->drag_coefficient();
    auto& up = flow_->drag_velocity();
    auto& held = flow_->drag_force();
    const auto& u = U_->cells();
    for (long c = 0; c < mesh_->n_cells(); ++c) {
      const double V = mesh_->cell_volumes()[c];
      beta[c] = K[c] / V;
      up[c] = K[c] > 0.0 ? (1.0 / K[c]) * S[c] : Vec3{};
      held[c] = (1.0 / V) * (D[c] + K[c] * u[c] - S[c]);
    }
  }

  std::unique_ptr<fluid::Mesh> mesh_;
  std::unique_ptr<VectorField> U_;
  std::unique_ptr<ScalarField> P_, T_;
  std::unique_ptr<fluid::FlowSolver> flow_;
  std::unique_ptr<fluid::ScalarTransport> energy_;
  std::unique_ptr<coupling::ParticleFluidExchange> exchange_;
  std::shared_ptr<const thermo::Fluid> model_;
  std::map<std::string, BoundarySetting> boundaries_;
  struct DelayedInlet {
    fluid::FixedValue<double>* bc;  // owned by T_
    double start, temperature;
  };
  std::vector<DelayedInlet> delayed_inlets_;
  std::map<std::string, SourceLocation> locations_;
  SourceLocation mesh_location_;
  double solve_time_ = 0.0;  // the time being solved for (failure messages)
  bool variable_density_ = false, energy_on_ = true, steady_ = true, coupled_ = false, warned_mass_ = false;
  double p_op_ = 101325.0, T0_ = 300.0, step_ = 1e-3, time_ = 0.0;
  Vec3 gravity_{};
  fluid::FlowResiduals last_;
  std::vector<Vec3> positions_, velocities_;
  std::vector<Vec3> u_superficial_, u_seen_;  // eps u and u from the face fluxes, per cell
  std::vector<double> pending_heat_, pending_conductance_, pending_gt_;
  double heat_received_ = 0.0, heat_into_gas_ = 0.0, mass_received_ = 0.0;
  double seconds_[kStages] = {};  // wall time per coupling stage (the run log; not state)
};

}  // namespace

void register_cfd_porous_zone() {
  auto s = std::make_shared<Schema>();
  s->map("mesh", "{box: {min, max, cells, grading, names}} | {column: {radius, height, cells: [across, along]}} | "
                 "{drum: {radius, length, cells}} | {openfoam: <case folder>}")
      .required();
  s->map("fluid", "{name: air} (properties at each cell's temperature) or {density, viscosity, heat_capacity, "
                  "conductivity} (constant)")
      .required()
      .with(fluid_schema());
  s->quantity("pressure", "Pa", "operating pressure (the solver's pressure is relative to it)").defaults("1 atm").positive();
  s->quantity("temperature", "K", "initial temperature").defaults("300 K").positive();
  s->vector("velocity", "m/s", "initial velocity").defaults("[0, 0, 0]").size(3);
  s->vector("gravity", "m/s2", "gravity").defaults("[0, 0, -9.81]").size(3);
  s->map("boundaries", "every patch of the mesh: {type: inlet, velocity, temperature} | {type: outlet, pressure} | "
                       "{type: wall, temperature} | {type: symmetry} | {type: empty}")
      .required();
  s->boolean("energy", "solve the energy equation (temperature)").defaults("true");
  s->choice("mode", {"steady", "transient"},
            "steady: SIMPLE to convergence at every coupling time; transient: PISO with time_step")
      .defaults("steady");
  s->quantity("time_step", "s", "fluid time step in transient mode").defaults("1 ms").positive();
  s->choice("convection", {"upwind", "linear_upwind", "van_leer", "minmod", "linear"}, "convection scheme")
      .defaults("linear_upwind");
  s->quantity("relaxation_velocity", "1", "SIMPLE under-relaxation of the velocity").defaults("0.7").positive().max(1.0);
  s->quantity("relaxation_pressure", "1", "SIMPLE under-relaxation of the pressure").defaults("0.3").positive().max(1.0);
  s->quantity("tolerance_velocity", "1", "normalised momentum residual at which SIMPLE stops").defaults("1e-6").positive();
  s->quantity("tolerance_pressure", "1", "normalised pressure residual at which SIMPLE stops").defaults("1e-6").positive();
  s->map("solvers", "linear solvers: {pressure: {type, preconditioner, tolerance, relative_tolerance}, momentum: {...}}")
      .defaults("{}")
      .with(solvers_schema());
  s->integer("max_iterations", "SIMPLE iterations per coupling time at most").defaults("2000").min(1);
  s->map("porous_zones", "Darcy-Forchheimer resistance on cell zones of the mesh: {zone: {d: <1/m2>, f: <1/m>}}");
  s->map("coupling", "how the zone couples to a particles/bed: void fraction, drag law, pressure form")
      .defaults("{}")
      .with(coupling_schema());

  std::vector<PortSpec> ports{
      {"surroundings", PortKind::Surroundings, Direction::Out, false,
       {{"temperature", "K", false}, {"pressure", "Pa", false}, {"velocity", "m/s", false}},
       "the fluid state of the cell around each position"},
      {"particles", PortKind::Particles, Direction::In, false, {{"position", "m", false}},
       "the particles of a bed: porosity per cell, drag and pressure forces written back"},
      {"sources", PortKind::Sources, Direction::In, false, {{"heat", "J", true}, {"mass", "kg", true}},
       "heat the particles give to the gas, deposited in the cells (mass: tallied)"}};
  component_registry().add(
      "cfd/porous_zone",
      "A finite-volume fluid zone on a generated or OpenFOAM mesh: the volume-averaged mass, momentum and energy "
      "equations of the gas between the particles (SIMPLE or PISO), with the porosity, drag and heat of a coupled "
      "particles/bed, or Darcy-Forchheimer cell zones.",
      s, [](const Parameters& p, const BuildContext& ctx) { return std::make_unique<PorousZone>(p, ctx); },
      ComponentInfo{ports,
                    {{"pressure_drop", "Pa", "mean inlet pressure minus mean outlet pressure"},
                     {"iterations", "1", "SIMPLE iterations (or PISO step residual count) of the last solve"},
                     {"min_porosity", "1", "smallest cell porosity"},
                     {"heat_received", "J", "heat the particles gave since the start, as they computed it"},
                     {"heat_into_gas", "J", "heat the gas took from the particles since the start, at its own temperature"}}});
}

}  // namespace xdem::plugins
