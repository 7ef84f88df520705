#include "components/particles/single/particles_single.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "flowsheet/component.hpp"
#include "flowsheet/step_clock.hpp"
#include "io/checkpoint.hpp"
#include "io/particle_vtk_writer.hpp"
#include "particle/heat_conduction.hpp"
#include "particle/heat_transfer_correlations.hpp"
#include "particle/process.hpp"
#include "thermo/condensed_phase.hpp"
#include "thermo/fluid.hpp"

namespace xdem::plugins {
namespace {

using namespace xdem::flowsheet;
using particle::HeatConductionBatch;
using particle::Shape;

std::vector<std::string> correlation_choices() {
  auto names = particle::correlation_names();
  names.emplace_back("constant");
  return names;
}

class SingleParticles final : public Component {
 public:
  SingleParticles(const Parameters& p, const BuildContext& ctx)
      : Component(ctx.name),
        shape_(*particle::parse_shape(p.string("shape"))),
        batch_(shape_, static_cast<std::size_t>(p.nested("interior").integer("cells")), count_of(p),
               options(p, ctx.name)) {
    const std::string material = p.string("material");
    if (!ctx.condensed->contains(material))
      p.fail("material", "unknown material '" + material + "'; " + suggest(material, ctx.condensed->names()));
    material_ = &ctx.condensed->get(material);
    diameter_ = p.quantity("diameter");
    const double T0 = p.quantity("temperature");
    batch_.set_radius(diameter_ / 2);
    batch_.set_temperature(T0);
    emissivity_ = p.has("emissivity") ? p.quantity("emissivity") : material_->emissivity();
    if (p.given("positions")) {
      Config list = p.node("positions");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const auto x = list[i].quantity_vector("m");
        if (x.size() != 3) list[i].fail("a position needs 3 components");
        positions_.push_back({x[0], x[1], x[2]});
      }
    } else {
      for (std::size_t i = 0; i < batch_.size(); ++i) positions_.push_back({3 * diameter_ * static_cast<double>(i), 0, 0});
    }

    Parameters ht = p.nested("heat_transfer");
    correlation_name_ = ht.string("correlation");
    if (correlation_name_ == "constant") {
      if (!ht.given("alpha")) ht.fail("correlation", "correlation 'constant' needs 'alpha'");
      alpha_constant_ = ht.quantity("alpha");
    } else {
      if (ht.given("alpha")) ht.fail("alpha", "'alpha' is only used with correlation: constant");
      correlation_ = *particle::parse_correlation(correlation_name_);
    }
    void_fraction_ = ht.quantity("void_fraction");
    if (ht.given("void_fraction") && correlation_ != particle::NusseltCorrelation::Gunn)
      ht.fail("void_fraction", "'void_fraction' is only used with correlation: gunn");

    if (p.given("processes")) {
      Config list = p.node("processes");
      particle::ProcessBuildContext pctx{ctx.name, batch_.size(), batch_.cells(), shape_, material_,
                                         ctx.species,  ctx.condensed,  &batch_};
      for (std::size_t i = 0; i < list.size(); ++i) {
        Config node = list[i];
        if (!node.is_map() || !node.has("type"))
          node.fail("a process is a map with a 'type'; " + suggest("", particle::process_registry().names()));
        processes_.push_back(particle::process_registry().create(node["type"].scalar(), node, pctx));
      }
    }

    const auto* mat = material_;
    const auto* procs = &processes_;
    batch_.set_property_evaluator([mat, procs](const double* T, std::size_t n, double* rho_cp, double* k) {
      mat->density_curve().evaluate(T, n, rho_cp);
      mat->cp_curve().multiply(T, n, rho_cp);
      mat->conductivity_curve().evaluate(T, n, k);
      for (const auto& proc : *procs) proc->adjust_properties(T, n, rho_cp, k);
    });
    // Default step: a quarter of the diffusion time of one cell at the initial state,
    // rounded down to 1, 2 or 5 x 10^k so that the usual output times are on its grid.
    const double dr = diameter_ / 2 / static_cast<double>(batch_.cells());
    const double a = mat->conductivity(T0) / (mat->density(T0) * mat->cp(T0));
    step_ = p.has("time_step") ? p.quantity("time_step") : round_step_down(0.25 * dr * dr / a);
    energy_start_ = enthalpy_content();
  }

  void receive(const std::string& port, std::shared_ptr<const PortData> data) override {
    if (port != "surroundings") return Component::receive(port, std::move(data));
    surroundings_ = std::static_pointer_cast<const SurroundingsData>(data);
  }

  std::shared_ptr<const PortData> publish(const std::string& port) override {
    if (port != "sources") return Component::publish(port);
    auto s = std::make_shared<SourcesData>();
    s->heat = heat_to_fluid_pending_;
    s->mass = mass_pending_;
    heat_to_fluid_pending_ = 0.0;
    mass_pending_.clear();
    return s;
  }

  void initialize(double t) override {
    batch_.set_time(t);
    set_boundary();
    batch_.update_outputs();
  }

  double preferred_step() const override { return step_; }

  void advance(double t, double dt, long steps) override {
    for (long k = 0; k < steps; ++k) step(t + static_cast<double>(k) * dt, dt);
  }

  void step(double t, double dt) {
    set_boundary();
    if (!processes_.empty()) {
      std::fill(batch_.heat_source().begin(), batch_.heat_source().end(), 0.0);
      released_.clear();
      particle::ProcessContext pc{batch_, *material_, environment_, released_, t};
      for (auto& proc : processes_) proc->before_heat_step(pc, dt);
      batch_.step(dt);
      for (auto& proc : processes_) proc->after_heat_step(pc, dt);
      for (const auto& [species, m] : released_.mass) {
        mass_pending_[species] += m;
        mass_released_total_ += m;
      }
      heat_to_fluid_pending_ += released_.heat;
      heat_released_total_ += released_.heat;
    } else {
      batch_.step(dt);
    }
    double q = 0;
    for (double h : batch_.surface_heat()) q += h;
    heat_in_total_ += q;
    heat_to_fluid_pending_ -= q;
  }

  std::vector<ProbeQuantity> extra_probes() const override {
    std::vector<ProbeQuantity> out;
    for (const auto& proc : processes_)
      for (const auto& q : proc->probes()) out.push_back({q.name, q.unit, q.doc + " (particle 0)"});
    return out;
  }


  double probe(const std::string& q) const override {
    if (q == "T_centre") return batch_.centre_temperature()[0];
    if (q == "T_surface") return batch_.surface_temperature()[0];
    if (q == "T_mean") return batch_.mean_temperature()[0];
    if (q == "radius") return batch_.radius()[0];
    if (q == "alpha") return batch_.heat_transfer_coefficient()[0];
    if (q == "heat_in") return heat_in_total_;
    if (q == "mass_released") return mass_released_total_;
    for (const auto& proc : processes_)
      for (const auto& pq : proc->probes())
        if (pq.name == q) return proc->probe(q, 0);
    return Component::probe(q);
  }

  bool has_particles() const override { return true; }

  void particle_snapshot(io::ParticleSnapshot& out) const override {
    const std::size_t n = batch_.size();
    out.time = batch_.time();
    out.positions = positions_;
    std::vector<std::int64_t> ids(n);
    for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::int64_t>(i);
    out.integers.push_back({"id", ids});
    auto copy = [](std::span<const double> s) { return std::vector<double>(s.begin(), s.end()); };
    out.scalars.push_back({"radius", copy(batch_.radius())});
    out.scalars.push_back({"T_surface", copy(batch_.surface_temperature())});
    out.scalars.push_back({"T_centre", copy(batch_.centre_temperature())});
    out.scalars.push_back({"T_mean", copy(batch_.mean_temperature())});
    out.scalars.push_back({"alpha", copy(batch_.heat_transfer_coefficient())});
    out.vectors.push_back({"velocity", std::vector<io::Vec3>(n, io::Vec3{0, 0, 0})});
    for (const auto& proc : processes_)
      for (auto& field : proc->particle_fields()) out.scalars.push_back(std::move(field));
  }

  void save(io::CheckpointWriter& out, const std::string& group) const override {
    out.write(group + "/interior", batch_.save_state());
    out.write(group + "/energy", std::vector<double>{heat_in_total_, heat_to_fluid_pending_, energy_start_,
                                                     heat_released_total_, mass_released_total_});
    std::vector<double> pending;
    std::string names;
    for (const auto& [species, m] : mass_pending_) {
      names += species + "\n";
      pending.push_back(m);
    }
    out.write_string(group + "/mass_pending_species", names);
    out.write(group + "/mass_pending", pending);
    for (std::size_t i = 0; i < processes_.size(); ++i)
      out.write(group + "/process_" + std::to_string(i), processes_[i]->save_state());
  }

  void restore(const io::CheckpointReader& in, const std::string& group) override {
    try {
      batch_.restore_state(in.read_doubles(group + "/interior"));
    } catch (const std::invalid_argument& e) {
      throw InputError(SourceLocation{in.path(), 0, 0},
                       "checkpoint state of '" + name() + "' does not fit this flowsheet: " + e.what());
    }
    const auto e = in.read_doubles(group + "/energy");
    if (e.size() != 5) throw InputError(SourceLocation{in.path(), 0, 0}, "'" + group + "/energy' is malformed");
    heat_in_total_ = e[0];
    heat_to_fluid_pending_ = e[1];
    energy_start_ = e[2];
    heat_released_total_ = e[3];
    mass_released_total_ = e[4];
    mass_pending_.clear();
    const auto pending = in.read_doubles(group + "/mass_pending");
    std::istringstream names(in.read_string(group + "/mass_pending_species"));
    std::size_t k = 0;
    for (std::string species; std::getline(names, species) && k < pending.size(); ++k) mass_pending_[species] = pending[k];
    for (std::size_t i = 0; i < processes_.size(); ++i)
      processes_[i]->restore_state(in.read_doubles(group + "/process_" + std::to_string(i)));
  }

  std::vector<std::string> summary() const override {
    const double change = enthalpy_content() - energy_start_;
    std::ostringstream os;
    os.precision(6);
    if (processes_.empty()) {
      os << "energy balance: heat in through surfaces " << heat_in_total_ << " J, enthalpy change " << change
         << " J, difference " << (heat_in_total_ - change) << " J ("
         << (change != 0 ? 100 * (heat_in_total_ - change) / std::abs(change) : 0.0)
         << " %; nonzero only through temperature-dependent properties)";
    } else {
      os << "heat in through surfaces " << heat_in_total_ << " J; released with " << mass_released_total_
         << " kg of mass: " << heat_released_total_ << " J (process balances follow)";
    }
    std::vector<std::string> lines{os.str()};
    for (const auto& proc : processes_)
      for (auto& line : proc->summary()) lines.push_back(std::move(line));
    return lines;
  }

 private:
  static std::size_t count_of(const Parameters& p) {
    if (p.given("positions")) return p.node("positions").size();
    return static_cast<std::size_t>(p.integer("count"));
  }
  static particle::HeatConductionOptions options(const Parameters& p, const std::string& name) {
    particle::HeatConductionOptions o;
    o.scheme = *particle::parse_time_scheme(p.nested("interior").string("scheme"));
    o.component = name;
    return o;
  }

  // Enthalpy content of all particles from the material's h(T), sum over cells of rho V h.
  double enthalpy_content() const {
    const auto& grid = batch_.grid();
    double e = 0;
    const auto T = batch_.temperature();
    for (std::size_t p = 0; p < batch_.size(); ++p) {
      const double R = batch_.radius()[p];
      for (std::size_t i = 0; i < batch_.cells(); ++i) {
        const double Ti = T[batch_.index(p, i)];
        e += particle::angle_factor(shape_) * grid.cell_volume(i, R) * material_->density(Ti) * material_->enthalpy(Ti);
      }
    }
    return e;
  }

  void set_boundary() {
    if (!surroundings_) return;
    auto alpha = batch_.heat_transfer_coefficient();
    auto Tinf = batch_.ambient_temperature();
    auto eps = batch_.emissivity();
    auto Trad = batch_.radiation_temperature();
    const auto Ts = batch_.surface_temperature();
    const std::size_t n = batch_.size();
    environment_.temperature.resize(n);
    environment_.pressure.resize(n);
    environment_.speed.resize(n);
    environment_.alpha.resize(n);
    environment_.fluid = &surroundings_->fluid();
    for (std::size_t p = 0; p < batch_.size(); ++p) {
      const FluidSample f = surroundings_->at(positions_[p]);
      environment_.temperature[p] = f.temperature;
      environment_.pressure[p] = f.pressure;
      Tinf[p] = f.temperature;
      Trad[p] = f.radiation_temperature;
      eps[p] = emissivity_;
      const double speed = std::sqrt(f.velocity[0] * f.velocity[0] + f.velocity[1] * f.velocity[1] +
                                     f.velocity[2] * f.velocity[2]);
      environment_.speed[p] = speed;
      if (!correlation_) {
        alpha[p] = environment_.alpha[p] = alpha_constant_;
        continue;
      }
      const double d = 2 * batch_.radius()[p];
      // Properties at the free-stream temperature (Ranz-Marshall, Whitaker as published);
      // Whitaker's viscosity correction at the surface temperature. For the bed
      // correlations (Wakao-Kaguei, Gunn) the stream's velocity is the superficial one.
      const double re = particle::reynolds(f.density, speed, d, f.viscosity);
      const double pr = particle::prandtl(f.cp, f.viscosity, f.conductivity);
      double mu_ratio = 1.0;
      if (*correlation_ == particle::NusseltCorrelation::Whitaker && Ts[p] > 0)
        mu_ratio = f.viscosity / surroundings_->fluid().properties(Ts[p], f.pressure).viscosity;
      alpha[p] = environment_.alpha[p] = particle::heat_transfer_coefficient(
          particle::nusselt(*correlation_, re, pr, mu_ratio, void_fraction_), f.conductivity, d);
    }
  }

  Shape shape_;
  HeatConductionBatch batch_;
  const thermo::CondensedPhase* material_ = nullptr;
  double diameter_ = 0, emissivity_ = 0, step_ = 0;
  std::vector<io::Vec3> positions_;
  std::string correlation_name_;
  std::optional<particle::NusseltCorrelation> correlation_;
  double alpha_constant_ = 0;
  double void_fraction_ = 1;  // Gunn's bed void fraction
  std::shared_ptr<const SurroundingsData> surroundings_;
  double heat_in_total_ = 0, heat_to_fluid_pending_ = 0, energy_start_ = 0;
  std::vector<std::unique_ptr<particle::Process>> processes_;
  particle::ParticleEnvironment environment_;
  particle::ReleasedSources released_;
  std::map<std::string, double> mass_pending_;
  double heat_released_total_ = 0, mass_released_total_ = 0;
};

}  // namespace

void register_particles_single() {
  auto interior = std::make_shared<Schema>();
  interior->integer("cells", "radial cells of the interior model").defaults("20").min(1);
  interior->choice("scheme", {"tr_bdf2", "crank_nicolson", "backward_euler"}, "implicit time scheme").defaults("tr_bdf2");
  auto ht = std::make_shared<Schema>();
  ht->choice("correlation", correlation_choices(),
             "Nusselt correlation: ranz_marshall, whitaker (sphere), wakao_kaguei, gunn (sphere in a packed or "
             "fluidised bed; the stream velocity is the superficial one), churchill_bernstein (cylinder), "
             "flat_plate, or constant (give alpha)")
      .defaults("ranz_marshall");
  ht->quantity("void_fraction", "1", "bed void fraction for correlation: gunn").defaults("0.4").positive().max(1.0);
  ht->quantity("alpha", "W/(m2 K)", "heat transfer coefficient for correlation: constant").min(0.0);

  auto s = std::make_shared<Schema>();
  s->choice("shape", {"plate", "cylinder", "sphere"}, "geometry of the interior model (n = 0, 1, 2)").defaults("sphere");
  s->quantity("diameter", "m", "outer diameter (plate: thickness)").required().positive();
  s->string("material", "condensed phase of data/thermo/condensed.yaml (wood, ice, WO3, ...)").required();
  s->quantity("temperature", "K", "initial uniform temperature").required().positive();
  s->integer("count", "number of identical particles (placed 3 diameters apart on x)").defaults("1").min(1);
  s->list("positions", "particle centres [[x, y, z], ...] (instead of count)");
  s->map("interior", "the 1D interior model").with(interior);
  s->map("heat_transfer", "convective heat transfer at the surface").with(ht);
  s->quantity("emissivity", "1", "surface emissivity for radiation to the surroundings (default: the material's)")
      .min(0.0)
      .max(1.0);
  s->quantity("time_step", "s", "interior time step (default: 1/4 of the diffusion time of one cell, rounded down to 1, 2 or 5 x 10^k)").positive();
  s->list("processes", "what happens inside the particles: [{type: melting/enthalpy, ...}] (xdem components lists them)");

  std::vector<PortSpec> ports{
      {"surroundings", PortKind::Surroundings, Direction::In, true,
       {{"temperature", "K", false}, {"pressure", "Pa", false}, {"velocity", "m/s", false}},
       "the fluid around the particles (temperature, pressure, velocity, transport properties)"},
      {"sources", PortKind::Sources, Direction::Out, false, {{"heat", "J", true}, {"mass", "kg", true}},
       "heat and mass (per species) given to the fluid since the last exchange (heat negative when the "
       "particles heat up)"}};

  component_registry().add(
      "particles/single",
      "One or a few particles at fixed positions, each with its 1D transient interior model (plate, cylinder or "
      "sphere; implicit finite volumes, temperature-dependent properties), heated or cooled by convection "
      "(Nusselt correlation) and radiation at the surface (seed eq. Tbc).",
      s, [](const Parameters& p, const BuildContext& ctx) { return std::make_unique<SingleParticles>(p, ctx); },
      ComponentInfo{ports, {{"T_centre", "K", "centre temperature of particle 0"},
            {"T_surface", "K", "surface temperature of particle 0"},
            {"T_mean", "K", "volume-mean temperature of particle 0"},
            {"radius", "m", "outer radius of particle 0"},
            {"alpha", "W/(m2 K)", "heat transfer coefficient of particle 0"},
            {"heat_in", "J", "heat that entered all particles through their surfaces since the start"},
            {"mass_released", "kg", "mass released by the particles' processes since the start"}}});
}

}  // namespace xdem::plugins
