#include "components/particles/bed/particles_bed.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>
#include <unordered_map>

#include "core/log.hpp"
#include "dem/analysis.hpp"
#include "dem/input_schema.hpp"
#include "dem/insertion.hpp"
#include "dem/system.hpp"
#include "dem/thermal.hpp"
#include "flowsheet/component.hpp"
#include "flowsheet/particle_surroundings.hpp"
#include "flowsheet/step_clock.hpp"
#include "io/checkpoint.hpp"
#include "io/particle_vtk_writer.hpp"
#include "thermo/condensed_phase.hpp"
#include "particle/heat_conduction.hpp"
#include "particle/interior_batch.hpp"

namespace xdem::plugins {
namespace {

using namespace xdem::flowsheet;
using dem::Vec3;

Vec3 vec3(const std::vector<double>& v) { return {v.at(0), v.at(1), v.at(2)}; }

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// ------------------------------------------------------------------ schemas

std::shared_ptr<Schema> material_schema() {
  auto s = std::make_shared<Schema>();
  s->quantity("density", "kg/m3", "solid density").required().positive();
  s->quantity("youngs_modulus", "Pa", "Young's modulus E").required().positive();
  s->quantity("poisson_ratio", "1", "Poisson's ratio nu").required().min(-0.999).max(0.5);
  s->quantity("restitution", "1", "coefficient of restitution e with itself").defaults("0.5").positive().max(1.0);
  s->quantity("friction", "1", "sliding friction coefficient mu with itself").defaults("0.5").min(0.0);
  s->quantity("rolling_friction", "1", "rolling friction coefficient mu_r with itself").defaults("0").min(0.0);
  s->quantity("conductivity", "W/(m K)", "thermal conductivity (thermal DEM)").min(0.0);
  s->quantity("heat_capacity", "J/(kg K)", "specific heat capacity (thermal DEM)").min(0.0);
  s->quantity("emissivity", "1", "surface emissivity (thermal DEM)").min(0.0).max(1.0);
  return s;
}

std::shared_ptr<Schema> interaction_schema() {
  auto s = std::make_shared<Schema>();
  s->list("materials", "the two materials of the pair, [a, b]").required();
  s->quantity("restitution", "1", "coefficient of restitution of the pair (default: mean of the two)").positive().max(1.0);
  s->quantity("friction", "1", "sliding friction coefficient of the pair (default: mean of the two)").min(0.0);
  s->quantity("rolling_friction", "1", "rolling friction coefficient of the pair (default: mean of the two)").min(0.0);
  return s;
}

std::shared_ptr<Schema> bed_schema() {
  auto neighbour = std::make_shared<Schema>();
  neighbour->quantity("skin", "m", "Verlet skin (default: 20 % of the largest radius)").positive();
  neighbour->integer("sort_every", "neighbour builds between re-sorts along the Morton curve (0: never)")
      .defaults("1")
      .min(0);
  auto box = std::make_shared<Schema>();
  box->vector("min", "m", "lower corner").required().size(3);
  box->vector("max", "m", "upper corner").required().size(3);

  auto s = std::make_shared<Schema>();
  s->quantity("time_step", "s", "DEM time step (default: 10 % of the Rayleigh time, linear: 1/50 of the contact time, rounded down to 1, 2 or 5 x 10^k)")
      .positive();
  s->vector("gravity", "m/s2", "gravitational acceleration").defaults("[0, 0, -9.81]").size(3);
  s->map("domain", "particles outside this box are removed and reported").with(box);
  s->map("contact", "the contact model, composed from registered sub-models").with(dem::contact_schema());
  s->map("materials", "materials by name: {name: {density, youngs_modulus, poisson_ratio, restitution, friction, "
                      "rolling_friction}}")
      .required();
  s->list("interactions", "properties of material pairs: [{materials: [a, b], restitution, friction, rolling_friction}]")
      .with(interaction_schema());
  s->list("walls",
          "walls: plane {point, normal}, box {min, max}, rectangle {centre, normal, u, half_sizes}, cylinder {point, "
          "axis, radius, side, length}, mesh {file, scale}; each with material and optional velocity, "
          "angular_velocity, rotation_centre");
  s->list("insertion",
          "particles at the start: random {count, region}, lattice {region, spacing, count}, list {positions, "
          "velocities}, and during the run: inflow {region, rate, start, end, every}; each with diameter, material, "
          "velocity, seed, temperature")
      .required();
  s->map("neighbour", "neighbour search").with(neighbour);
  s->map("packing_region", "box for the probe packing_fraction").with(box);
  s->quantity("max_initial_overlap", "1",
              "largest overlap allowed at the start, as a fraction of the smaller radius (a preloaded contact)")
      .defaults("0")
      .min(0.0)
      .max(0.1);
  auto thermal = std::make_shared<Schema>();
  thermal->quantity("temperature", "K", "initial temperature of the particles (insertion entries may set their own)")
      .required()
      .positive();
  thermal->boolean("conduction", "contact conduction (seed eq. nconduction) over the Hertz contact area").defaults("true");
  thermal->boolean("radiation", "radiation between neighbours with view factors (seed eq. nradiation)").defaults("false");
  thermal->quantity("radiation_reach", "1", "neighbours radiate when their gap is below this many mean radii")
      .defaults("1")
      .min(0.0);
  thermal->integer("every", "DEM steps between updates of the particle temperatures").defaults("100").min(1);
  thermal->map("wall_temperatures", "fixed temperatures of named walls {name: 400 K}; other walls are adiabatic");
  auto interior = std::make_shared<Schema>();
  interior->integer("cells", "radial cells of each particle's interior (the seed's 1D energy equation)").required().min(1);
  interior->choice("scheme", {"tr_bdf2", "crank_nicolson", "backward_euler"}, "implicit time scheme").defaults("tr_bdf2");
  interior->string("material",
                   "condensed phase of data/thermo/condensed.yaml whose temperature-dependent rho, cp and k the "
                   "interiors take (default: the constant density, heat_capacity and conductivity of each particle's "
                   "DEM material)");
  interior->list("processes", "what happens inside the particles: [{type: drying/thermal, ...}] (xdem components lists them)");
  thermal->map("interior", "resolve each particle's interior temperature (default: lumped particles)").with(interior);
  thermal->map("heat_transfer", "convection to the fluid of the connected surroundings (with interior)")
      .with(HeatTransferModel::schema());
  s->map("thermal", "lumped particle temperatures heated through contacts and radiation (thermal DEM)").with(thermal);
  return s;
}

// ------------------------------------------------------------------ parsing helpers

int material_index(const dem::MaterialTable& mats, const Parameters& p, const std::string& key) {
  if (!p.given(key)) return 0;
  const std::string name = p.string(key);
  const auto m = mats.find(name);
  if (!m) p.fail(key, "unknown material '" + name + "'; " + suggest(name, mats.names()));
  return *m;
}

Vec3 parse_vec3_item(const Config& node, const std::string& unit, const std::string& what) {
  const auto v = node.quantity_vector(unit);
  if (v.size() != 3) node.fail(what + " needs 3 components");
  return vec3(v);
}

// ------------------------------------------------------------------ the component

class ParticleBed final : public Component {
 public:
  ParticleBed(const Parameters& p, const BuildContext& ctx) : Component(ctx.name) {
    dem::MaterialTable mats = parse_materials(p);
    dem::ContactSettings contact = dem::parse_contact(p.node("contact"));
    dem::SystemSettings settings;
    settings.name = ctx.name;
    settings.gravity = vec3(p.vector("gravity"));
    if (p.given("domain")) {
      const Parameters d = p.nested("domain");
      domain_ = dem::Box{vec3(d.vector("min")), vec3(d.vector("max"))};
      if (!(domain_->lo.x < domain_->hi.x && domain_->lo.y < domain_->hi.y && domain_->lo.z < domain_->hi.z))
        d.fail("max", "the domain needs min < max in x, y and z");
      settings.domain = domain_;
    }
    const Parameters nb = p.nested("neighbour");
    if (nb.given("skin")) settings.skin = nb.quantity("skin");
    settings.sort_every = static_cast<int>(nb.integer("sort_every"));
    if (p.given("time_step")) settings.time_step = p.quantity("time_step");
    if (p.given("packing_region")) {
      const Parameters d = p.nested("packing_region");
      packing_ = dem::Box{vec3(d.vector("min")), vec3(d.vector("max"))};
      if (!(packing_->lo.x < packing_->hi.x && packing_->lo.y < packing_->hi.y && packing_->lo.z < packing_->hi.z))
        d.fail("max", "the packing region needs min < max in x, y and z");
    }
    try {
      system_ = std::make_unique<dem::System>(mats, contact, settings);
    } catch (const std::invalid_argument& e) {
      p.fail("contact", e.what());
    }
    if (p.given("walls")) add_walls(p.node("walls"));
    if (p.given("thermal")) setup_thermal(p);
    max_initial_overlap_ = p.quantity("max_initial_overlap");
    add_particles(p.node("insertion"));
    if (thermal_ && p.nested("thermal").given("interior")) {
      setup_interior(p.nested("thermal"), ctx);
    } else if (p.given("thermal") && p.nested("thermal").given("heat_transfer")) {
      p.nested("thermal").fail("heat_transfer", "'heat_transfer' belongs to resolved interiors (thermal: {interior: {cells: ...}})");
    }
    if (system_->particles().empty() && !p.given("time_step"))
      p.fail("insertion", "a bed that starts empty (only inflows) needs an explicit time_step");
    set_output_extent();
    check_time_step(p);
    log::info(name() + ": " + std::to_string(system_->particles().size()) + " particles, " +
              std::to_string(system_->wall_count()) + " walls, contact model " + system_->contact_model().describe() +
              "; " + system_->time_step_report().message);
  }

  double preferred_step() const override { return nominal_step_; }

  void advance(double, double sub, long steps) override {
    // The scheduler fits the nominal step into each coupling interval; the DEM runs the
    // steps in one go, so that the half kicks fuse.
    if (sub != system_->time_step()) system_->set_time_step(sub);
    // Temperatures and inflows are updated every so many DEM steps, counted from the
    // start, so a restarted run updates them at the same steps.
    for (long left = steps; left > 0;) {
      const long step = system_->step_count();
      long chunk = left;
      if (thermal_) chunk = std::min(chunk, thermal_every_ - step % thermal_every_);
      for (const auto& f : inflows_) chunk = std::min(chunk, f.every - step % f.every);
      system_->run(chunk);
      left -= chunk;
      const long now = system_->step_count();
      if (thermal_ && now % thermal_every_ == 0) update_temperatures(static_cast<double>(thermal_every_) * sub);
      for (auto& f : inflows_)
        if (now % f.every == 0) feed(f);
    }
    report_losses();
  }

  double probe(const std::string& q) const override {
    const auto& st = system_->contact_statistics();
    if (q == "count") return static_cast<double>(system_->particles().size());
    if (q == "lost") return static_cast<double>(system_->lost_count());
    if (q == "kinetic_energy") return system_->kinetic_energy();
    if (q == "translational_energy") return system_->translational_energy();
    if (q == "rotational_energy") return system_->rotational_energy();
    if (q == "mean_height") return mean_height();
    if (q == "contacts") return static_cast<double>(st.closed);
    if (q == "max_overlap") return st.max_overlap;
    if (q == "max_normal_force") return st.max_normal_force;
    if (q == "peak_overlap") return st.peak_overlap;
    if (q == "peak_normal_force") return st.peak_normal_force;
    if (q == "contact_time") return st.contact_time;
    if (q == "inserted" || q == "blocked") {
      std::size_t c = 0;
      for (const auto& f : inflows_) c += q == "inserted" ? f.inserted : f.blocked;
      return static_cast<double>(c);
    }
    if (q == "coordination_number") {
      const auto c = system_->coordination_numbers();
      double sum = 0.0;
      for (int k : c) sum += k;
      return c.empty() ? 0.0 : sum / static_cast<double>(c.size());
    }
    if (q == "packing_fraction") {
      if (!packing_)
        throw SimulationError(name(), q, "probe " + name() + "." + q, system_->time(),
                              "the probe packing_fraction needs 'packing_region: {min: [...], max: [...]}'");
      return dem::packing_fraction(*system_, packing_->lo, packing_->hi);
    }
    if (q == "mean_temperature" || q == "particle0_T" || q == "particle1_T" || q == "heat_from_walls") {
      if (!thermal_)
        throw SimulationError(name(), q, "probe " + name() + "." + q, system_->time(),
                              "the probe " + q + " needs the 'thermal' block");
      const auto& ps = system_->particles();
      const auto T = ps.field(temperature_);
      if (q == "heat_from_walls") return heat_from_walls_;
      if (q == "mean_temperature") {
        double mt = 0.0, m = 0.0;
        for (std::size_t i = 0; i < ps.size(); ++i) {
          mt += ps.mass()[i] * T[i];
          m += ps.mass()[i];
        }
        return m > 0.0 ? mt / m : 0.0;
      }
      const auto i = ps.find(q == "particle0_T" ? 0 : 1);
      if (!i) throw SimulationError(name(), q, q, system_->time(), "that particle is no longer in the bed");
      return T[*i];
    }
    if (q == "heat_from_fluid") {
      if (!interior_)
        throw SimulationError(name(), q, "probe " + name() + "." + q, system_->time(),
                              "the probe heat_from_fluid needs resolved interiors (thermal: {interior: ...})");
      return heat_from_fluid_;
    }
    if (interior_)
      for (const auto& proc : interior_->processes())
        for (const auto& pq : proc->probes())
          if (pq.name == q) {
            const auto i = system_->particles().find(0);
            if (!i) throw SimulationError(name(), q, "particle 0", system_->time(), "particle 0 is no longer in the bed");
            return proc->probe(q, static_cast<std::size_t>(system_->particles().field(slot_)[*i]));
          }
    if (q.rfind("particle0_", 0) == 0) return particle0(q.substr(10));
    return Component::probe(q);
  }

  bool has_particles() const override { return true; }

  void particle_snapshot(io::ParticleSnapshot& out) const override {
    const auto& s = system_->particles();
    const std::size_t n = s.size();
    out.time = system_->time();
    out.positions.resize(n);
    auto to_io = [](std::span<const Vec3> a) {
      std::vector<io::Vec3> v(a.size());
      for (std::size_t i = 0; i < a.size(); ++i) v[i] = a[i].array();
      return v;
    };
    out.positions = to_io(s.position());
    out.integers.push_back({"id", std::vector<std::int64_t>(s.id().begin(), s.id().end())});
    out.integers.push_back({"material", std::vector<std::int64_t>(s.material().begin(), s.material().end())});
    out.scalars.push_back({"radius", std::vector<double>(s.radius().begin(), s.radius().end())});
    const auto cn = system_->coordination_numbers();
    out.scalars.push_back({"coordination_number", std::vector<double>(cn.begin(), cn.end())});
    out.vectors.push_back({"velocity", to_io(s.velocity())});
    out.vectors.push_back({"angular_velocity", to_io(s.angular_velocity())});
    out.vectors.push_back({"force", to_io(s.force())});
    for (std::size_t k = 0; k < s.field_count(); ++k) {
      const dem::FieldId f{k};
      const auto values = s.field(f);
      if (s.field_components(f) == 1) out.scalars.push_back({s.field_name(f), {values.begin(), values.end()}});
      if (s.field_components(f) == 3) {
        std::vector<io::Vec3> v(n);
        for (std::size_t i = 0; i < n; ++i) v[i] = {values[3 * i], values[3 * i + 1], values[3 * i + 2]};
        out.vectors.push_back({s.field_name(f), v});
      }
    }
    // The processes' fields, from the interiors into the store's order.
    if (interior_) {
      const auto slot = s.field(slot_);
      for (const auto& proc : interior_->processes())
        for (auto& [field, values] : proc->particle_fields()) {
          std::vector<double> v(n);
          for (std::size_t i = 0; i < n; ++i) v[i] = values.at(static_cast<std::size_t>(slot[i]));
          out.scalars.push_back({field, std::move(v)});
        }
    }
    // A lumped particle is isothermal: its centre is at its surface temperature.
    if (thermal_ && !interior_) {
      const auto T = s.field(temperature_);
      out.scalars.push_back({"T_centre", {T.begin(), T.end()}});
    }
    if (system_->wall_count() > 0) out.walls = wall_snapshot();
  }

  // Every wall at its current pose as polygons, clipped to the output box, with cell data
  // wall (index), name_id (index into the field data wall_names), material and, when
  // walls have temperatures, temperature (NaN for adiabatic walls).
  io::SurfaceSnapshot wall_snapshot() const {
    io::SurfaceSnapshot out;
    out.time = system_->time();
    std::vector<std::string> names;
    std::vector<std::int64_t> wall, name_id, material;
    std::vector<double> temperature;
    bool hot = false;
    for (double T : wall_temperature_) hot = hot || std::isfinite(T);
    for (std::size_t w = 0; w < system_->wall_count(); ++w) {
      const dem::Wall& wl = system_->wall(w);
      auto found = std::find(names.begin(), names.end(), wl.name);
      if (found == names.end()) found = names.insert(names.end(), wl.name);
      const auto id = static_cast<std::int64_t>(found - names.begin());
      const dem::WallSurface surface = wl.surface(output_lo_, output_hi_);
      const std::size_t base = out.points.size();
      for (const Vec3& p : surface.points) out.points.push_back(p.array());
      for (const auto& polygon : surface.polygons) {
        std::vector<std::size_t> corners(polygon);
        for (auto& c : corners) c += base;
        out.add_polygon(corners);
        wall.push_back(static_cast<std::int64_t>(w));
        name_id.push_back(id);
        material.push_back(wl.material);
        if (hot) temperature.push_back(wall_temperature_[w]);
      }
    }
    out.integers = {{"wall", wall}, {"name_id", name_id}, {"material", material}};
    if (hot) out.scalars.push_back({"temperature", temperature});
    out.strings.push_back({"wall_names", names});
    return out;
  }

  void save(io::CheckpointWriter& out, const std::string& group) const override {
    system_->save(out, group + "/dem");
    out.write_int(group + "/losses_reported", static_cast<std::int64_t>(losses_reported_));
    out.write_scalar(group + "/nominal_step", nominal_step_);
    out.write_scalar(group + "/heat_from_walls", heat_from_walls_);
    if (interior_) {
      for (const auto& [key, values] : interior_->save()) out.write(group + "/interior/" + key, values);
      out.write_scalar(group + "/heat_from_fluid", heat_from_fluid_);
    }
    for (std::size_t k = 0; k < inflows_.size(); ++k) {
      const auto st = inflows_[k].rng.state();
      std::vector<std::int64_t> v;
      for (auto x : st) v.push_back(static_cast<std::int64_t>(x));
      v.push_back(static_cast<std::int64_t>(inflows_[k].inserted));
      v.push_back(static_cast<std::int64_t>(inflows_[k].blocked));
      out.write(group + "/inflow/" + std::to_string(k), v);
    }
  }

  void restore(const io::CheckpointReader& in, const std::string& group) override {
    system_->restore(in, group + "/dem");
    losses_reported_ = static_cast<std::size_t>(in.read_int(group + "/losses_reported"));
    heat_from_walls_ = in.read_scalar(group + "/heat_from_walls");
    for (std::size_t k = 0; k < inflows_.size(); ++k) {
      const auto v = in.read_ints(group + "/inflow/" + std::to_string(k));
      if (v.size() != 6)
        throw InputError(SourceLocation{in.path(), 0, 0}, "checkpoint inflow state of '" + name() + "' is malformed");
      std::array<std::uint64_t, 4> st;
      for (std::size_t e = 0; e < 4; ++e) st[e] = static_cast<std::uint64_t>(v[e]);
      inflows_[k].rng.set_state(st);
      inflows_[k].inserted = static_cast<std::size_t>(v[4]);
      inflows_[k].blocked = static_cast<std::size_t>(v[5]);
    }
    if (interior_) {
      try {
        interior_->restore(in.read_doubles_under(group + "/interior"));
        heat_from_fluid_ = in.read_scalar(group + "/heat_from_fluid");
      } catch (const std::invalid_argument& e) {
        throw InputError(SourceLocation{in.path(), 0, 0},
                         "checkpoint interiors of '" + name() + "' do not fit this flowsheet: " + e.what());
      }
    }
    const double saved = in.read_scalar(group + "/nominal_step");
    if (saved != nominal_step_)
      log::warning(name() + ": the checkpoint ran with time step " + fmt(saved) + " s, continuing with " +
                   fmt(nominal_step_) + " s (not bit-for-bit)");
  }

  void initialize(double t) override {
    system_->set_time(t);
    if (surroundings_ && !interior_)
      log::warning(name() + ": the connected surroundings are not used: without thermal.interior the particles exchange "
                            "no heat with the fluid (and the bed computes no drag of its own)");
  }

  void receive(const std::string& port, std::shared_ptr<const PortData> data) override {
    if (port != "surroundings") return Component::receive(port, std::move(data));
    surroundings_ = std::static_pointer_cast<const SurroundingsData>(data);
  }

  std::shared_ptr<const PortData> publish(const std::string& port) override {
    auto& st = system_->particles();
    const std::size_t n = st.size();
    if (port == "particles") {
      apply_external_forces();  // what the receiver wrote since the last exchange
      auto d = std::make_shared<ParticlesData>();
      d->positions.resize(n);
      d->velocities.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        d->positions[i] = st.position()[i].array();
        d->velocities[i] = st.velocity()[i].array();
      }
      d->radii.assign(st.radius().begin(), st.radius().end());
      d->ids.assign(st.id().begin(), st.id().end());
      d->external_force = std::make_shared<std::vector<std::array<double, 3>>>(n, std::array<double, 3>{0.0, 0.0, 0.0});
      force_slot_ = d->external_force;
      force_ids_ = d->ids;
      return d;
    }
    if (port == "sources") {
      auto s = std::make_shared<SourcesData>();
      s->positions.resize(n);
      for (std::size_t i = 0; i < n; ++i) s->positions[i] = st.position()[i].array();
      if (!interior_) {
        s->reset(n);  // lumped particles exchange nothing with the fluid
        return s;
      }
      sync_interiors();
      const ParticleAmounts taken = interior_->take_sources();
      const auto slot = st.field(slot_);
      s->reset(n);
      for (std::size_t i = 0; i < n; ++i) s->heat[i] = taken.heat[static_cast<std::size_t>(slot[i])];
      for (const auto& [species, m] : taken.mass) {
        auto& into = s->mass[species];
        into.assign(n, 0.0);
        for (std::size_t i = 0; i < n; ++i) into[i] = m[static_cast<std::size_t>(slot[i])];
      }
      // and what the particles that left since the last exchange gave, where they left
      const std::size_t d = departed_.size();
      s->positions.insert(s->positions.end(), departed_positions_.begin(), departed_positions_.end());
      s->heat.insert(s->heat.end(), departed_.heat.begin(), departed_.heat.end());
      for (auto& [species, m] : s->mass) m.resize(n + d, 0.0);
      for (const auto& [species, m] : departed_.mass) {
        auto& into = s->mass[species];
        into.resize(n + d, 0.0);
        for (std::size_t j = 0; j < d; ++j) into[n + j] = m[j];
      }
      departed_ = {};
      departed_positions_.clear();
      return s;
    }
    return Component::publish(port);
  }

  std::vector<std::string> summary() const override {
    const auto& st = system_->stage_times();
    std::vector<std::string> lines;
    lines.push_back(std::to_string(system_->particles().size()) + " particles at the end, " +
                    std::to_string(system_->lost_count()) + " left the domain; " +
                    std::to_string(system_->step_count()) + " DEM steps, " + std::to_string(st.builds) +
                    " neighbour builds (" + std::to_string(st.sorts) + " re-sorts)");
    std::ostringstream os;
    os.precision(4);
    os << "DEM stages (wall s): forces " << st.forces << ", neighbour search " << st.neighbour << ", integration "
       << st.integrate << ", thread reduction " << st.reduce;
    lines.push_back(os.str());
    lines.push_back(system_->time_step_report().message);
    if (interior_) {
      std::ostringstream h;
      h.precision(6);
      h << "interiors: heat from the fluid " << heat_from_fluid_ << " J, from the walls " << heat_from_walls_
        << " J; released with " << interior_->mass_released_total() << " kg of mass: " << interior_->heat_released_total() << " J";
      lines.push_back(h.str());
      for (const auto& proc : interior_->processes())
        for (auto& line : proc->summary()) lines.push_back(std::move(line));
    }
    return lines;
  }

 private:
  static dem::MaterialTable parse_materials(const Parameters& p) {
    dem::MaterialTable mats;
    const Config node = p.node("materials");
    if (!node.is_map() || node.keys().empty()) p.fail("materials", "'materials' needs at least one named material");
    for (const auto& name : node.keys()) {
      const Parameters m(material_schema(), node[name]);
      dem::Material mat;
      mat.name = name;
      mat.density = m.quantity("density");
      mat.youngs_modulus = m.quantity("youngs_modulus");
      mat.poisson_ratio = m.quantity("poisson_ratio");
      mat.restitution = m.quantity("restitution");
      mat.friction = m.quantity("friction");
      mat.rolling_friction = m.quantity("rolling_friction");
      if (m.given("conductivity")) mat.conductivity = m.quantity("conductivity");
      if (m.given("heat_capacity")) mat.heat_capacity = m.quantity("heat_capacity");
      if (m.given("emissivity")) mat.emissivity = m.quantity("emissivity");
      try {
        mats.add(mat);
      } catch (const std::invalid_argument& e) {
        node[name].fail(e.what());
      }
    }
    if (p.given("interactions")) {
      const Config list = p.node("interactions");
      for (std::size_t k = 0; k < list.size(); ++k) {
        const Parameters q(interaction_schema(), list[k]);
        const Config names = q.node("materials");
        if (!names.is_sequence() || names.size() != 2) q.fail("materials", "'materials' needs two names, [a, b]");
        int idx[2];
        for (std::size_t e = 0; e < 2; ++e) {
          const std::string n = names[e].scalar();
          const auto m = mats.find(n);
          if (!m) names[e].fail("unknown material '" + n + "'; " + suggest(n, mats.names()));
          idx[e] = *m;
        }
        dem::PairProperties pp = mats.pair(idx[0], idx[1]);
        if (q.given("restitution")) pp.restitution = q.quantity("restitution");
        if (q.given("friction")) pp.friction = q.quantity("friction");
        if (q.given("rolling_friction")) pp.rolling_friction = q.quantity("rolling_friction");
        mats.set_pair(idx[0], idx[1], pp);
      }
    }
    return mats;
  }

  void add_walls(const Config& list) {
    if (!list.is_sequence()) list.fail("'walls' must be a list");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Config item = list[k];
      const auto& kinds = dem::wall_types();
      if (!item.is_map() || !item.has("type")) item.fail("a wall needs a 'type' (" + join(kinds, ", ") + ")");
      const std::string type = item["type"].scalar();
      if (std::find(kinds.begin(), kinds.end(), type) == kinds.end())
        item["type"].fail("unknown wall type '" + type + "'; " + suggest(type, kinds));
      const Parameters w(dem::wall_schema(type), item);
      const int material = material_index(system_->materials(), w, "material");
      dem::WallMotion motion;
      if (w.given("velocity")) motion.velocity = vec3(w.vector("velocity"));
      if (w.given("angular_velocity")) motion.angular_velocity = vec3(w.vector("angular_velocity"));
      if (w.given("rotation_centre")) motion.centre = vec3(w.vector("rotation_centre"));
      std::vector<std::unique_ptr<dem::Wall>> made;
      try {
        if (type == "plane") {
          made.push_back(std::make_unique<dem::PlaneWall>(vec3(w.vector("point")), vec3(w.vector("normal"))));
        } else if (type == "box") {
          made = dem::box_walls(vec3(w.vector("min")), vec3(w.vector("max")));
        } else if (type == "rectangle") {
          const auto hs = w.vector("half_sizes");
          made.push_back(std::make_unique<dem::RectangleWall>(vec3(w.vector("centre")), vec3(w.vector("normal")),
                                                              vec3(w.vector("u")), hs[0], hs[1]));
        } else if (type == "cylinder") {
          double s0 = -INFINITY, s1 = INFINITY;
          if (w.given("length")) {
            const auto len = w.vector("length");
            s0 = len[0];
            s1 = len[1];
          }
          const auto side = w.string("side") == "inside" ? dem::CylinderSide::Inside : dem::CylinderSide::Outside;
          made.push_back(std::make_unique<dem::CylinderWall>(vec3(w.vector("point")), vec3(w.vector("axis")),
                                                             w.quantity("radius"), side, s0, s1));
        } else {
          std::filesystem::path file = w.string("file");
          if (file.is_relative()) file = std::filesystem::path(item.file()).parent_path() / file;
          made.push_back(std::make_unique<dem::MeshWall>(dem::read_stl(file.string(), w.quantity("scale"))));
        }
      } catch (const std::invalid_argument& e) {
        item.fail(e.what());
      } catch (const std::runtime_error& e) {
        w.fail("file", e.what());
      }
      for (std::size_t e = 0; e < made.size(); ++e) {
        made[e]->material = material;
        made[e]->name = w.given("name") ? w.string("name") : type + " " + std::to_string(k);
        if (motion.moving()) made[e]->set_motion(motion);
        system_->add_wall(std::move(made[e]));
      }
    }
  }

  void add_particles(const Config& list) {
    if (!list.is_sequence() || list.size() == 0) list.fail("'insertion' needs at least one entry");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Config item = list[k];
      const auto& kinds = dem::insertion_types();
      if (!item.is_map() || !item.has("type")) item.fail("an insertion needs a 'type' (" + join(kinds, ", ") + ")");
      const std::string type = item["type"].scalar();
      if (std::find(kinds.begin(), kinds.end(), type) == kinds.end())
        item["type"].fail("unknown insertion type '" + type + "'; " + suggest(type, kinds));
      const Parameters q(dem::insertion_schema(type), item);
      dem::InsertionSpec spec;
      spec.diameter = dem::parse_diameter(q.node("diameter"));
      spec.material = material_index(system_->materials(), q, "material");
      spec.velocity = vec3(q.vector("velocity"));
      spec.angular_velocity = vec3(q.vector("angular_velocity"));
      dem::Rng rng(static_cast<std::uint64_t>(q.integer("seed")));
      const std::size_t first = system_->particles().size();
      if (q.given("temperature") && !thermal_) q.fail("temperature", "particle temperatures need the 'thermal' block");
      if (type == "random") {
        const auto region = dem::parse_region(q.nested("region"));
        const auto count = static_cast<std::size_t>(q.integer("count"));
        const std::size_t done = dem::insert_random(*system_, region, count, spec, rng,
                                                    static_cast<std::size_t>(q.integer("attempts")));
        if (done < count) {
          const double solid = static_cast<double>(count) * std::pow(spec.diameter.largest(), 3) * std::numbers::pi / 6;
          q.fail("count", "only " + std::to_string(done) + " of " + std::to_string(count) +
                              " particles fit into the region without overlap (the requested ones would fill about " +
                              fmt(100 * solid / region.volume()) +
                              " % of it; random insertion jams near 30-40 %): enlarge the region or insert fewer");
        }
      } else if (type == "lattice") {
        const auto region = dem::parse_region(q.nested("region"));
        try {
          dem::insert_lattice(*system_, region, q.quantity("spacing"), static_cast<std::size_t>(q.integer("count")),
                              spec, rng);
        } catch (const std::invalid_argument& e) {
          q.fail("spacing", e.what());
        }
      } else if (type == "inflow") {
        Inflow f;
        f.region = dem::parse_region(q.nested("region"));
        f.spec = spec;
        f.rate = q.quantity("rate");
        f.start = q.quantity("start");
        if (q.given("end")) f.end = q.quantity("end");
        if (!(f.end > f.start)) q.fail("end", "the inflow must end after it starts");
        f.every = q.integer("every");
        f.attempts = static_cast<std::size_t>(q.integer("attempts"));
        f.rng = rng;
        if (q.given("temperature")) f.temperature = q.quantity("temperature");
        inflows_.push_back(f);
      } else {
        add_list(q, spec, rng);
      }
      if (thermal_ && q.given("temperature")) {
        auto T = system_->particles().field(temperature_);
        for (std::size_t i = first; i < system_->particles().size(); ++i) T[i] = q.quantity("temperature");
      }
    }
    // Particles that overlap at the start would explode apart: refuse them, naming both.
    const auto x = system_->particles().position();
    const auto r = system_->particles().radius();
    const auto id = system_->particles().id();
    dem::CellGrid grid;
    double rmax = 0.0;
    for (double ri : r) rmax = std::max(rmax, ri);
    dem::PairList pairs;
    if (!x.empty()) {
      grid.build(x, 2 * rmax);
      grid.pairs(x, r, 0.0, pairs, 1);
    }
    for (std::size_t i = 0; i < pairs.rows(); ++i)
      for (std::uint32_t k = pairs.offsets[i]; k < pairs.offsets[i + 1]; ++k) {
        const std::size_t j = pairs.partners[k];
        const double overlap = r[i] + r[j] - dem::norm(x[i] - x[j]);
        if (overlap > std::max(1e-9, max_initial_overlap_) * std::min(r[i], r[j]))
          list.fail("particles " + std::to_string(id[i]) + " at " + point(x[i]) + " and " + std::to_string(id[j]) +
                    " at " + point(x[j]) + " overlap by " + fmt(overlap) +
                    " m at the start (raise max_initial_overlap for a preloaded contact)");
      }
    dem::WallProximity prox;
    for (std::size_t w = 0; w < system_->wall_count(); ++w) {
      const dem::Wall& wall = system_->wall(w);
      for (std::size_t e = 0; e < wall.elements(); ++e)
        for (std::size_t i = 0; i < x.size(); ++i) {
          if (!wall.nearest(e, x[i], prox)) continue;
          const double overlap = r[i] - prox.distance;
          if (overlap > std::max(1e-9, max_initial_overlap_) * r[i] && prox.distance > -r[i])
            list.fail("particle " + std::to_string(id[i]) + " at " + point(x[i]) + " overlaps wall '" + wall.name +
                      "' by " + fmt(overlap) + " m at the start");
        }
    }
    if (domain_)
      for (std::size_t i = 0; i < x.size(); ++i)
        if (!domain_->contains(x[i]))
          list.fail("particle " + std::to_string(id[i]) + " at " + point(x[i]) + " starts outside the domain");
  }

  void add_list(const Parameters& q, const dem::InsertionSpec& spec, dem::Rng& rng) {
    const Config pos = q.node("positions");
    if (!pos.is_sequence() || pos.size() == 0) q.fail("positions", "'positions' needs at least one [x, y, z]");
    const Config vel = q.given("velocities") ? q.node("velocities") : Config();
    const Config ang = q.given("angular_velocities") ? q.node("angular_velocities") : Config();
    if (vel.defined() && vel.size() != pos.size()) q.fail("velocities", "one velocity per position, please");
    if (ang.defined() && ang.size() != pos.size()) q.fail("angular_velocities", "one angular velocity per position, please");
    const double density = system_->materials()[static_cast<std::size_t>(spec.material)].density;
    for (std::size_t i = 0; i < pos.size(); ++i) {
      dem::ParticleSpec ps;
      ps.position = parse_vec3_item(pos[i], "m", "a position");
      ps.velocity = vel.defined() ? parse_vec3_item(vel[i], "m/s", "a velocity") : spec.velocity;
      ps.angular_velocity = ang.defined() ? parse_vec3_item(ang[i], "rad/s", "an angular velocity") : spec.angular_velocity;
      ps.radius = 0.5 * spec.diameter.sample(rng);
      ps.density = density;
      ps.material = spec.material;
      system_->add_particle(ps);
    }
  }

  void check_time_step(const Parameters& p) {
    nominal_step_ = system_->time_step();
    if (system_->particles().empty()) return;  // checked when the first inflowing particles arrive
    dem::TimeStepReport rep = system_->time_step_report();
    if (!p.given("time_step")) {
      // Hertz: 10 % of the Rayleigh time; linear: 1/50 of the contact time pi sqrt(m*/k).
      // Rounded down to 1, 2 or 5 x 10^k, so that the usual output times are on its grid.
      double dt = 0.0;
      switch (system_->contact_model().settings().normal) {
        case dem::NormalModel::Hertz: dt = 0.1 * rep.rayleigh_time; break;
        case dem::NormalModel::Linear: dt = system_->time_step() / rep.fraction * (std::numbers::pi / 2) / 50; break;
      }
      system_->set_time_step(round_step_down(dt));
      rep = system_->time_step_report();
    }
    nominal_step_ = system_->time_step();
    if (rep.unstable) p.fail("time_step", rep.message);
    if (rep.warn) log::warning(name() + ": " + rep.message);
  }

  void setup_thermal(const Parameters& p) {
    const Parameters t = p.nested("thermal");
    dem::ThermalSettings ts;
    ts.conduction = t.boolean("conduction");
    ts.radiation = t.boolean("radiation");
    ts.radiation_reach = t.quantity("radiation_reach");
    thermal_every_ = t.integer("every");
    const auto& mats = system_->materials();
    for (std::size_t m = 0; m < mats.size(); ++m) {
      const dem::Material& mt = mats[m];
      if (!(mt.heat_capacity > 0.0))
        p.fail("thermal", "thermal DEM needs 'heat_capacity' of material '" + mt.name + "'");
      if (ts.conduction && !(mt.conductivity > 0.0))
        p.fail("thermal", "contact conduction needs 'conductivity' of material '" + mt.name + "'");
      if (ts.radiation && !(mt.emissivity > 0.0))
        p.fail("thermal", "radiation needs 'emissivity' of material '" + mt.name + "'");
    }
    wall_temperature_.assign(system_->wall_count(), std::numeric_limits<double>::quiet_NaN());
    if (t.given("wall_temperatures")) {
      const Config map = t.node("wall_temperatures");
      if (!map.is_map()) t.fail("wall_temperatures", "'wall_temperatures' must be a map {wall name: temperature}");
      std::vector<std::string> names;
      for (std::size_t w = 0; w < system_->wall_count(); ++w) names.push_back(system_->wall(w).name);
      for (const auto& key : map.keys()) {
        bool found = false;
        for (std::size_t w = 0; w < system_->wall_count(); ++w)
          if (system_->wall(w).name == key) {
            wall_temperature_[w] = map[key].quantity("K");
            found = true;
          }
        if (!found) map[key].fail("no wall named '" + key + "'; " + suggest(key, names));
      }
    }
    temperature_ = system_->particles().add_field("T_surface", 1, t.quantity("temperature"));
    thermal_ = std::make_unique<dem::ThermalExchange>(ts);
  }

  // Explicit update of the lumped temperatures, m c_p dT/dt = Q, sub-cycled with frozen
  // geometry when the contacts' conductances demand a shorter step than dt.
  void update_temperatures(double dt) {
    if (interior_) return update_interiors(dt);
    auto& st = system_->particles();
    const std::size_t n = st.size();
    heat_.resize(n);
    auto T = st.field(temperature_);
    double done = 0.0;
    while (done < dt) {
      thermal_->heat_flow(*system_, T, wall_temperature_, heat_);
      double h = dt - done;
      const double k = thermal_->stiffness();
      if (k * h > 0.5) h = 0.5 / k;
      double wall_heat = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double cap = st.mass()[i] * system_->materials()[static_cast<std::size_t>(st.material()[i])].heat_capacity;
        T[i] += h * heat_[i] / cap;
        wall_heat += heat_[i];
      }
      heat_from_walls_ += h * wall_heat;
      done += h;
      if (!std::isfinite(wall_heat))
        throw SimulationError(name(), "temperature", "thermal DEM", system_->time(), "non-finite heat flow");
    }
  }

  // One interior model per particle (seed energy equation), hosted by particle::InteriorBatch
  // with the processes of thermal.interior. The interiors are found through the DEM field
  // interior_slot, which follows every re-sort; when particles come (inflow) or go (out of
  // the domain) the host appends and compacts them (sync_interiors()). Without
  // interior.material each particle's cells take the constant density, heat_capacity and
  // conductivity of its DEM material.
  void setup_interior(const Parameters& t, const BuildContext& ctx) {
    const Parameters q = t.nested("interior");
    auto& st = system_->particles();
    const std::size_t n = st.size();
    particle::HeatConductionOptions o;
    o.scheme = *particle::parse_time_scheme(q.string("scheme"));
    o.component = name();
    const thermo::CondensedPhase* material = nullptr;
    if (q.given("material")) {
      const std::string m = q.string("material");
      if (!ctx.condensed->contains(m)) q.fail("material", "unknown material '" + m + "'; " + suggest(m, ctx.condensed->names()));
      material = &ctx.condensed->get(m);
    } else {
      const dem::Material& m = system_->materials()[0];
      own_material_ = std::make_unique<thermo::CondensedPhase>(
          thermo::CondensedPhase::constant(m.name, m.density, m.heat_capacity, m.conductivity));
      material = own_material_.get();
    }
    interior_ = std::make_unique<particle::InteriorBatch>(particle::Shape::Sphere, static_cast<std::size_t>(q.integer("cells")),
                                                          n, *material, o);
    auto& b = *interior_;
    dem_material_ = b.state().add("particles/bed/material", particle::StateExtent::Particle, 1, 0.0);
    dem_id_ = b.state().add("particles/bed/id", particle::StateExtent::Particle, 1, -1.0);
    slot_ = st.add_field("interior_slot", 1, -1.0);
    auto slot = st.field(slot_);
    for (std::size_t i = 0; i < n; ++i) {
      slot[i] = static_cast<double>(i);
      set_up_interior(i, i);
    }
    if (q.given("processes")) {
      b.add_processes(q.node("processes"), {name(), ctx.species, ctx.condensed});
      for (const auto& proc : b.processes())
        if (!inflows_.empty() && !proc->follows_particles())
          q.fail("processes", "the process '" + proc->type() + "' cannot follow particles into the bed yet, so it does "
                              "not work with an inflow");
    }
    if (!q.given("material")) {
      if (b.processes().empty()) {
        b.use_constant_properties();  // the cells' rho cp and k as set per particle
      } else {
        // The processes adjust each particle's constant base from its DEM material.
        b.set_base_properties([this](const double*, std::size_t count, double* rho_cp, double* k) {
          const auto mat = interior_->state().values(dem_material_);
          const std::size_t cells = interior_->cells();
          for (std::size_t j = 0; j < count; ++j) {
            const dem::Material& m = system_->materials()[static_cast<std::size_t>(mat[j / cells])];
            rho_cp[j] = m.density * m.heat_capacity;
            k[j] = m.conductivity;
          }
        });
      }
    }
    heat_transfer_ = HeatTransferModel::parse(t.nested("heat_transfer"));
    b.heat().update_outputs();
    centre_ = st.add_field("T_centre", 1);
    copy_interior_outputs();
  }

  // Interior k takes store particle i as it is now: radius, uniform temperature, material.
  void set_up_interior(std::size_t i, std::size_t k) {
    auto& st = system_->particles();
    auto& heat = interior_->heat();
    const dem::Material& m = system_->materials()[static_cast<std::size_t>(st.material()[i])];
    heat.radius()[k] = st.radius()[i];
    const double T = st.field(temperature_)[i];
    for (std::size_t c = 0; c < heat.cells(); ++c) {
      heat.temperature()[heat.index(k, c)] = T;
      heat.rho_cp()[heat.index(k, c)] = m.density * m.heat_capacity;
      heat.conductivity()[heat.index(k, c)] = m.conductivity;
    }
    interior_->state().values(dem_material_)[k] = static_cast<double>(st.material()[i]);
    interior_->state().values(dem_id_)[k] = static_cast<double>(st.id()[i]);
  }

  // What the interiors of particles that left the domain gave the fluid since the last
  // exchange stays with the fluid, at the place the DEM lost them.
  void keep_departed_sources(const std::vector<std::size_t>& order) {
    std::vector<char> kept(interior_->size(), 0);
    for (std::size_t k : order) kept[k] = 1;
    const auto& pending = interior_->pending_sources();
    const auto ids = interior_->state().values(dem_id_);
    for (std::size_t k = 0; k < kept.size(); ++k) {
      if (kept[k]) continue;
      Position where{0.0, 0.0, 0.0};
      for (auto it = system_->lost_particles().rbegin(); it != system_->lost_particles().rend(); ++it)
        if (static_cast<double>(it->id) == ids[k]) {
          where = it->position.array();
          break;
        }
      const std::size_t j = departed_.size();
      departed_positions_.push_back(where);
      departed_.heat.push_back(0.0);
      for (auto& [_, m] : departed_.mass) m.push_back(0.0);
      departed_.add_heat(j, pending.heat[k]);
      for (const auto& [species, m] : pending.mass) departed_.add_mass(species, j, m[k]);
    }
  }

  // Newcomers (slot -1) get interiors; interiors of particles that left are dropped; the
  // interiors are then in the order of the store (slot i = i).
  void sync_interiors() {
    auto& st = system_->particles();
    auto slot = st.field(slot_);
    const std::size_t n = st.size();
    std::size_t fresh = 0;
    for (std::size_t i = 0; i < n; ++i) fresh += slot[i] < 0.0;
    if (fresh == 0 && n == interior_->size()) return;
    try {
      std::size_t next = interior_->size();
      if (fresh > 0) interior_->append(fresh);
      std::vector<std::size_t> order(n);
      for (std::size_t i = 0; i < n; ++i) {
        if (slot[i] < 0.0) {
          set_up_interior(i, next);
          slot[i] = static_cast<double>(next++);
        }
        order[i] = static_cast<std::size_t>(slot[i]);
      }
      keep_departed_sources(order);
      interior_->select(order);
    } catch (const std::logic_error& e) {
      throw SimulationError(name(), "particles", "interiors", system_->time(), e.what());
    }
    for (std::size_t i = 0; i < n; ++i) slot[i] = static_cast<double>(i);
    interior_->heat().update_outputs();
  }

  void copy_interior_outputs() {
    auto& st = system_->particles();
    auto T = st.field(temperature_);
    auto Tc = st.field(centre_);
    const auto slot = st.field(slot_);
    const auto& heat = interior_->heat();
    for (std::size_t i = 0; i < st.size(); ++i) {
      const auto k = static_cast<std::size_t>(slot[i]);
      T[i] = heat.surface_temperature()[k];
      Tc[i] = heat.centre_temperature()[k];
    }
  }

  // The fluid around every particle from the surroundings port (one batched sample at the
  // particles' positions, relative to their velocities), held over an interior update.
  void set_interior_surroundings() {
    if (!surroundings_) return;  // none: the surfaces exchange heat only with contacts and neighbours
    auto& st = system_->particles();
    const std::size_t n = st.size();
    positions_.resize(n);
    velocities_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      positions_[i] = st.position()[i].array();
      velocities_[i] = st.velocity()[i].array();
    }
    // after sync_interiors() slot i = i: the store's order is the interiors' order
    const auto& heat = interior_->heat();
    sample_surroundings(*surroundings_, positions_, velocities_, heat.radius(), heat.surface_temperature(), heat_transfer_,
                        interior_->environment(), samples_);
  }

  // The surface fluxes of contacts and radiation, held over each interior step; the step
  // is cut so that no outer cell receives more than half its heat capacity per kelvin of
  // contact temperature difference (the explicit part of the coupling stays stable). The
  // fluid's share of the surface heat goes to the sources; the contacts' does not.
  void update_interiors(double dt) {
    sync_interiors();
    auto& st = system_->particles();
    const std::size_t n = st.size();
    heat_.resize(n);
    auto& b = *interior_;
    auto& heat = b.heat();
    set_interior_surroundings();
    const double four_pi = 4.0 * std::numbers::pi;
    const double t0 = system_->time() - dt;
    double done = 0.0;
    while (done < dt) {
      copy_interior_outputs();
      thermal_->heat_flow(*system_, st.field(temperature_), wall_temperature_, heat_);
      double h = dt - done;
      double stiff = 0.0;
      std::fill(heat.extra_heat_flux().begin(), heat.extra_heat_flux().end(), 0.0);
      double wall_heat = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double R = heat.radius()[i];
        heat.extra_heat_flux()[i] = -heat_[i] / (four_pi * R * R);
        const double outer = four_pi * heat.grid().cell_volume(heat.cells() - 1, R) * heat.rho_cp()[heat.index(i, heat.cells() - 1)];
        stiff = std::max(stiff, thermal_->conductance(i) / outer);
        wall_heat += heat_[i];
      }
      if (stiff * h > 0.5) h = 0.5 / stiff;
      b.step(t0 + done, h);
      // The host booked all surface heat as taken from the fluid; the contacts' is not.
      auto& pending = b.pending_sources().heat;
      for (std::size_t i = 0; i < n; ++i) {
        pending[i] += heat_[i] * h;
        heat_from_fluid_ += heat.surface_heat()[i] - heat_[i] * h;
      }
      heat_from_walls_ += h * wall_heat;
      done += h;
    }
    copy_interior_outputs();
    // One radius: a particle whose interior shrank (melting, burning) shrinks in the DEM.
    for (std::size_t i = 0; i < n; ++i)
      if (heat.radius()[i] != st.radius()[i])
        st.set_radius(i, heat.radius()[i], system_->materials()[static_cast<std::size_t>(st.material()[i])].density);
  }

  // External forces a receiver wrote into the slot of the last `particles` exchange, by
  // id, held from now until the next exchange (particles that arrived since get none).
  void apply_external_forces() {
    if (!force_slot_) return;
    const auto& f = *force_slot_;
    bool any = false;
    for (const auto& v : f) any = any || v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0;
    auto& st = system_->particles();
    if (!any && !st.external_loads()) return;  // nothing to apply: keep the kernels' fast path
    std::unordered_map<std::int64_t, std::size_t> index;
    for (std::size_t i = 0; i < st.size(); ++i) index[st.id()[i]] = i;
    auto ext = st.external_force();
    std::vector<Vec3> next(st.size());
    for (std::size_t j = 0; j < f.size(); ++j)
      if (const auto it = index.find(force_ids_[j]); it != index.end()) next[it->second] = Vec3{f[j][0], f[j][1], f[j][2]};
    // The loads of this instant already hold the old external force (the integrator
    // evaluated them at the end of the last step): they take the new one too, so that
    // the new force acts from this instant on, in both half kicks around it.
    auto loads = st.force();
    for (std::size_t i = 0; i < st.size(); ++i) {
      loads[i] += next[i] - ext[i];
      ext[i] = next[i];
    }
  }

  // The box that infinite walls are clipped to in the output: the domain, else what the
  // finite walls, the particles at the start and the inflow regions span, plus 5 %.
  void set_output_extent() {
    if (domain_) {
      output_lo_ = domain_->lo;
      output_hi_ = domain_->hi;
      return;
    }
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::array<double, 3> lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    auto cover = [&](const Vec3& a, const Vec3& b) {
      const auto pa = a.array(), pb = b.array();
      for (std::size_t k = 0; k < 3; ++k) {
        if (std::isfinite(pa[k])) lo[k] = std::min(lo[k], pa[k]);
        if (std::isfinite(pb[k])) hi[k] = std::max(hi[k], pb[k]);
      }
    };
    for (std::size_t w = 0; w < system_->wall_count(); ++w) {
      const dem::Wall& wl = system_->wall(w);
      Vec3 a, b;
      for (std::size_t e = 0; e < wl.elements(); ++e) {
        wl.bounds_local(e, a, b);
        cover(wl.to_world(a), wl.to_world(b));
      }
    }
    const auto& st = system_->particles();
    for (std::size_t i = 0; i < st.size(); ++i) {
      const double r = st.radius()[i];
      cover(st.position()[i] - Vec3{r, r, r}, st.position()[i] + Vec3{r, r, r});
    }
    for (const auto& f : inflows_)
      if (f.region.shape == dem::Region::Shape::Box) cover(f.region.lo, f.region.hi);
    double size = 0.0;
    for (std::size_t k = 0; k < 3; ++k)
      if (lo[k] <= hi[k]) size = std::max(size, hi[k] - lo[k]);
    if (!(size > 0.0)) size = 1.0;
    for (std::size_t k = 0; k < 3; ++k) {
      if (!(lo[k] <= hi[k])) lo[k] = hi[k] = std::isfinite(lo[k]) ? lo[k] : (std::isfinite(hi[k]) ? hi[k] : 0.0);
      const double pad = lo[k] < hi[k] ? 0.05 * size : 0.5 * size;
      lo[k] -= pad;
      hi[k] += pad;
    }
    output_lo_ = {lo[0], lo[1], lo[2]};
    output_hi_ = {hi[0], hi[1], hi[2]};
  }

  struct Inflow {
    dem::Region region;
    dem::InsertionSpec spec;
    double rate = 0.0, start = 0.0, end = std::numeric_limits<double>::infinity();
    long every = 100;
    std::size_t attempts = 1000;
    dem::Rng rng;
    std::size_t inserted = 0, blocked = 0;
    std::optional<double> temperature;
  };

  // Inserts what the rate asks for by now; particles that do not fit (the region is still
  // occupied by earlier ones) are counted as blocked and tried again at the next insertion.
  void feed(Inflow& f) {
    const double t = std::min(system_->time(), f.end);
    if (t < f.start) return;
    const auto target = static_cast<std::size_t>(std::floor(f.rate * (t - f.start)));
    if (target <= f.inserted) return;
    const std::size_t want = target - f.inserted;
    const std::size_t first = system_->particles().size();
    const std::size_t done = dem::insert_random(*system_, f.region, want, f.spec, f.rng, f.attempts);
    f.inserted += done;
    if (done > 0) system_->refresh();  // lists and forces with the newcomers (and a valid checkpoint)
    if (done < want) {
      if (f.blocked == 0)
        log::warning(name() + ": inflow blocked at t = " + fmt(system_->time()) + " s: " + std::to_string(want - done) +
                     " particle(s) did not fit into its region (counted; retried at the next insertion)");
      f.blocked += want - done;
    }
    if (thermal_ && f.temperature) {
      auto T = system_->particles().field(temperature_);
      for (std::size_t i = first; i < system_->particles().size(); ++i) T[i] = *f.temperature;
    }
    if (done > 0 && !inflow_step_checked_) {
      inflow_step_checked_ = true;
      const dem::TimeStepReport rep = system_->time_step_report();
      if (rep.unstable)
        throw SimulationError(name(), "time step", "inflow", system_->time(),
                              "for the inflowing particles the " + rep.message);
      if (rep.warn) log::warning(name() + ": " + rep.message);
    }
  }

  void report_losses() {
    const std::size_t lost = system_->lost_count();
    if (lost == losses_reported_) return;
    losses_reported_ = lost;
    log::info(name() + ": " + std::to_string(lost) + " particle(s) have left the domain by t = " +
              fmt(system_->time()) + " s");
  }

  double mean_height() const {
    const Vec3 g = system_->settings().gravity;
    const Vec3 up = dem::norm(g) > 0 ? (-1.0 / dem::norm(g)) * g : Vec3{0, 0, 1};
    const auto x = system_->particles().position();
    double sum = 0.0;
    for (const auto& p : x) sum += dem::dot(p, up);
    return x.empty() ? 0.0 : sum / static_cast<double>(x.size());
  }

  double particle0(const std::string& what) const {
    const auto i = system_->particles().find(0);
    if (!i)
      throw SimulationError(name(), "particle0_" + what, "particle 0", system_->time(),
                            "particle 0 is no longer in the bed (it left the domain)");
    const auto& s = system_->particles();
    const Vec3 x = s.position()[*i], v = s.velocity()[*i], w = s.angular_velocity()[*i];
    const std::string c = what.substr(what.size() - 1);
    const int axis = c == "x" ? 0 : (c == "y" ? 1 : 2);
    if (what.size() == 1) return x[axis];
    if (what[0] == 'v') return v[axis];
    return w[axis];
  }

  static std::string point(const Vec3& x) {
    std::ostringstream os;
    os.precision(6);
    os << "(" << x.x << ", " << x.y << ", " << x.z << ") m";
    return os.str();
  }

  std::unique_ptr<dem::System> system_;
  std::optional<dem::Box> domain_, packing_;
  Vec3 output_lo_, output_hi_;  // infinite walls are clipped to this box in the output
  double nominal_step_ = 0.0;
  double max_initial_overlap_ = 0.0;
  std::size_t losses_reported_ = 0;
  std::unique_ptr<dem::ThermalExchange> thermal_;
  dem::FieldId temperature_;
  long thermal_every_ = 100;
  std::vector<double> wall_temperature_, heat_;
  double heat_from_walls_ = 0.0;
  std::unique_ptr<thermo::CondensedPhase> own_material_;  // interiors without interior.material
  std::unique_ptr<particle::InteriorBatch> interior_;
  particle::InteriorState::Id dem_material_ = 0, dem_id_ = 0;  // each interior's DEM material index and particle id
  ParticleAmounts departed_;                // sources of interiors whose particles left, until the next exchange
  std::vector<Position> departed_positions_;
  dem::FieldId centre_, slot_;
  HeatTransferModel heat_transfer_;
  std::shared_ptr<const SurroundingsData> surroundings_;
  std::vector<Position> positions_;
  std::vector<std::array<double, 3>> velocities_;
  std::vector<FluidSample> samples_;
  double heat_from_fluid_ = 0.0;  // J the fluid gave the particles' surfaces since the start
  std::shared_ptr<std::vector<std::array<double, 3>>> force_slot_;  // of the last particles exchange
  std::vector<std::int64_t> force_ids_;
  std::vector<Inflow> inflows_;
  bool inflow_step_checked_ = false;
};

}  // namespace

void register_particles_bed() {
  std::vector<ProbeQuantity> probes{
      {"count", "1", "particles in the bed"},
      {"lost", "1", "particles that have left the domain since the start"},
      {"kinetic_energy", "J", "translational plus rotational kinetic energy"},
      {"translational_energy", "J", "sum of m v^2 / 2"},
      {"rotational_energy", "J", "sum of I w^2 / 2"},
      {"mean_height", "m", "mean centre height against gravity"},
      {"contacts", "1", "closed contacts (pairs and walls)"},
      {"coordination_number", "1", "mean number of contacts per particle"},
      {"max_overlap", "m", "largest overlap of a closed contact now"},
      {"max_normal_force", "N", "largest normal contact force now"},
      {"peak_overlap", "m", "largest overlap since the start"},
      {"peak_normal_force", "N", "largest normal contact force since the start"},
      {"contact_time", "s", "simulated time during which at least one contact was closed"},
      {"inserted", "1", "particles the inflows have inserted since the start"},
      {"blocked", "1", "particles the inflows could not insert (their region was full)"},
      {"packing_fraction", "1", "solid fraction in packing_region"},
      {"mean_temperature", "K", "mass-weighted mean particle temperature (thermal DEM)"},
      {"particle0_T", "K", "temperature of particle 0 (thermal DEM)"},
      {"particle1_T", "K", "temperature of particle 1 (thermal DEM)"},
      {"heat_from_walls", "J", "heat conducted from the walls into the particles since the start (thermal DEM)"},
      {"heat_from_fluid", "J", "heat the fluid gave the particles' surfaces since the start (thermal interiors)"}};
  for (const char* q : {"x", "y", "z"}) probes.push_back({std::string("particle0_") + q, "m", "position of particle 0"});
  for (const char* q : {"vx", "vy", "vz"}) probes.push_back({std::string("particle0_") + q, "m/s", "velocity of particle 0"});
  for (const char* q : {"wx", "wy", "wz"})
    probes.push_back({std::string("particle0_") + q, "rad/s", "angular velocity of particle 0"});

  std::vector<PortSpec> ports{
      {"particles", PortKind::Particles, Direction::Out, false,
       {{"position", "m", false}, {"velocity", "m/s", false}, {"radius", "m", false}},
       "the particles at each exchange (positions, velocities, radii, ids) and a slot for external forces (drag) that "
       "the bed applies from the next exchange on"},
      {"surroundings", PortKind::Surroundings, Direction::In, false,
       {{"temperature", "K", false}, {"pressure", "Pa", false}, {"velocity", "m/s", false}},
       "the fluid around the particles; with thermal.interior their surfaces exchange heat with it "
       "(thermal.heat_transfer) and their processes see it"},
      {"sources", PortKind::Sources, Direction::Out, false, {{"heat", "J", true}, {"mass", "kg", true}},
       "heat and mass (per species) each particle gave the fluid since the last exchange, with its position"}};
  component_registry().add(
      "particles/bed",
      "A bed of soft spheres simulated with the DEM engine: Hertz or linear contacts with damping from the "
      "restitution, Mindlin tangential spring with history and Coulomb limit, rolling resistance, plane, box, "
      "cylinder and STL walls that may translate and rotate, insertion by random packing, lattice or list with "
      "size distributions; velocity-Verlet integration with linked-cell neighbour search.",
      bed_schema(), [](const Parameters& p, const BuildContext& ctx) { return std::make_unique<ParticleBed>(p, ctx); },
      ComponentInfo{ports, probes});
}

}  // namespace xdem::plugins
