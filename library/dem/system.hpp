// The DEM engine: soft spheres under gravity, contact forces from a composed contact
// model (contact_model.hpp), rigid and moving walls (walls.hpp), neighbour search with
// linked cells and a Verlet skin (neighbour_search.hpp), and velocity-Verlet integration
// of Newton's and Euler's equations for translation and rotation (seed paper, "Governing
// Equations for the Particle": m dv/dt = m g + sum F_c + F_ext, I dw/dt = sum M_c + M_ext;
// Allen & Tildesley 1987, sec. 3.2.1):
//   v(t+dt/2) = v(t) + dt/2 F(t)/m,  x(t+dt) = x(t) + dt v(t+dt/2),
//   F(t+dt) from x(t+dt) and v(t+dt/2),  v(t+dt) = v(t+dt/2) + dt/2 F(t+dt)/m,
// and likewise for w with the torque and I (spheres: isotropic inertia).
//
// Threads: the force loop runs over rows of the half neighbour list split into fixed
// ranges per thread; a thread adds the reaction on a partner outside its range into its
// own buffer, and the buffers are summed in thread order. No atomics, no races, and the
// same thread count gives the same bits run after run. A checkpoint holds every array
// in storage order, the positions at the last neighbour build and the contact history
// keyed by particle ids, so a restarted run rebuilds exactly the same list and continues
// bit-for-bit.
//
// Bad states are reported, never hidden: a non-finite force throws a SimulationError
// naming the particle id, its position and the time; particles that leave the domain
// box are removed at the next neighbour build, counted, logged with id, position and
// time, and kept in lost_particles(). Discharge planes (add_discharge: the outlet of a
// rotary drum) take particles out as the product instead: a sphere wholly beyond such a
// plane at a neighbour build is removed and recorded with its insertion time (a
// per-particle field kept from then on), so the residence time distribution of a
// continuous run follows (discharged()); both lists go into checkpoints.
//
// The contact graph (the lists with their history and contact fields) is a
// dem::ContactGraph (contact_graph.hpp); the engine's implementation is split by concern:
// system.cpp (building), integration.cpp, system_rebuild.cpp (when and how the graph is
// rebuilt), contact_forces.cpp, diagnostics.cpp and system_checkpoint.cpp.
//
// This is the library behind `particles/bed` (components/particles/bed), where a user writes
//   time_step: 1e-5 s
//   gravity: [0, 0, -9.81 m/s2]
//   domain: {min: [0, 0, 0], max: [0.1, 0.1, 0.2 m]}
//   contact: {normal: hertz, tangential: history}
//   neighbour: {skin: 0.8 mm}
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/state_archive.hpp"
#include "dem/contact_graph.hpp"
#include "dem/contact_model.hpp"
#include "dem/material.hpp"
#include "dem/neighbour_search.hpp"
#include "dem/particle_store.hpp"
#include "dem/walls.hpp"

namespace xdem::dem {

struct HertzHistoryBatch;  // contact_batch.hpp

struct Box {
  Vec3 lo, hi;
  bool contains(const Vec3& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
};

struct SystemSettings {
  std::string name = "dem";       // component name used in messages
  double time_step = 1e-5;        // s
  Vec3 gravity{0.0, 0.0, -9.81};  // m/s2
  double skin = 0.0;              // m; 0 = 10 % of the largest particle diameter at the first build
  std::optional<Box> domain;      // particles outside are removed and reported
  int sort_every = 1;             // neighbour builds between re-sorts along the Morton curve (0 = never)
};

struct LostParticle {
  std::int64_t id = 0;
  Vec3 position, velocity;
  double radius = 0.0, mass = 0.0;
  double time = 0.0;
};

// A particle taken out through a discharge plane: residence time = time - inserted.
struct DischargedParticle {
  std::int64_t id = 0;
  double inserted = 0.0, time = 0.0;  // s
  double mass = 0.0, radius = 0.0;
  Vec3 position;
};

// Half-space beyond which particles leave as discharge: a sphere whose centre lies more
// than its radius beyond `point` along `normal`.
struct DischargePlane {
  Vec3 point, normal;
};

// One contact in touch, as seen in the last force evaluation (see record_contacts()).
struct ContactRecord {
  std::int64_t id_i = 0;
  std::int64_t id_j = -1;        // partner particle id, or -1 for a wall
  int wall = -1;                 // wall index for wall contacts
  std::size_t element = 0;       // wall element (mesh triangle)
  double overlap = 0.0;
  double normal_force = 0.0;     // signed, along `normal` (positive: compression)
  Vec3 normal;                   // from j (or the wall) to i
  Vec3 force;                    // on i
  Vec3 point;                    // contact point (midway across the overlap)
};

// The time step against the Rayleigh time of the smallest, softest particle,
// T_R = pi r sqrt(rho/G) / (0.1631 nu + 0.8766) (Li, Xu & Thornton 2005, Powder Technol.
// 160:219), and against the linear spring's contact period where that model is used.
struct TimeStepReport {
  double time_step = 0.0;
  double rayleigh_time = 0.0;      // s, smallest over the particles
  std::int64_t critical_id = -1;   // the particle that sets it
  double critical_radius = 0.0;
  std::string critical_material;
  double fraction = 0.0;           // time_step / rayleigh_time (or / the linear limit)
  bool warn = false;               // fraction > 0.2: accuracy suffers
  bool unstable = false;           // fraction > 1: the integration will blow up
  std::string message;             // a sentence for the log, naming the particle
};

// Contacts of the last force evaluation, and running extremes since the start (kept in
// checkpoints): what the impact benchmarks and probes report.
struct ContactStatistics {
  std::size_t closed = 0;        // contacts in touch (pairs and walls)
  double max_overlap = 0.0;      // m
  double max_normal_force = 0.0; // N
  double peak_overlap = 0.0;     // largest max_overlap since the start
  double peak_normal_force = 0.0;
  double contact_time = 0.0;     // s, simulated time during which some contact was closed
};

struct StageTimes {
  double integrate = 0.0, neighbour = 0.0, forces = 0.0, reduce = 0.0;
  long builds = 0, sorts = 0;
};

class System {
 public:
  System(MaterialTable materials, ContactSettings contact, SystemSettings settings);
  ~System();
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  // ---- building
  std::size_t add_particle(const ParticleSpec& p);  // index; mass from radius and density
  std::size_t add_wall(std::unique_ptr<Wall> wall);  // wall index
  ParticleStore& particles() { return store_; }
  const ParticleStore& particles() const { return store_; }
  const MaterialTable& materials() const { return materials_; }
  const ContactModel& contact_model() const { return model_; }
  const SystemSettings& settings() const { return settings_; }
  std::size_t wall_count() const { return walls_.size(); }
  Wall& wall(std::size_t k) { return *walls_.at(k); }
  const Wall& wall(std::size_t k) const { return *walls_.at(k); }
  void set_time_step(double dt);
  // The clock at the start (before the first step); walls take their pose at it.
  void set_time(double t);
  void set_gravity(const Vec3& g) { settings_.gravity = g; }
  // Call after adding or moving particles by hand: the next step rebuilds the lists and
  // evaluates the forces (without advancing contact history) before integrating.
  void invalidate() { forces_valid_ = false; }
  // Does that now (lists, forces at the current state): afterwards save() works.
  void refresh() { prepare(); }

  // ---- stepping (velocity Verlet; run(n) gives the same bits as n calls of step())
  void step();
  void run(long steps);
  // Advances the clock by `steps` steps with every particle held where it is (velocities
  // zero; the contact forces stay those of the held state): a packed bed that has settled
  // and only exchanges heat from now on, so that the DEM step costs nothing over a long
  // run. Walls keep following their motion with the clock.
  void hold(long steps);

  // ---- state and diagnostics
  double time() const { return time_; }
  long step_count() const { return steps_; }
  double time_step() const { return settings_.time_step; }
  double skin() const { return skin_; }
  double translational_energy() const;
  double rotational_energy() const;
  double kinetic_energy() const { return translational_energy() + rotational_energy(); }
  // Gravitational potential energy relative to the origin, -sum m g.x.
  double potential_energy() const;
  // Touching contacts per particle (pairs and walls), in storage order.
  std::vector<int> coordination_numbers() const;
  std::size_t contact_count() const;
  const std::vector<LostParticle>& lost_particles() const { return lost_; }
  std::size_t lost_count() const { return lost_total_; }

  // ---- continuous operation: discharge and residence times
  // Adds a discharge plane and the per-particle field "insertion_time" (s): particles
  // added from now on get the clock's time, those already there the start time (set_time
  // before the first step moves them with the clock). Before restore().
  void add_discharge(const DischargePlane& plane);
  const std::vector<DischargePlane>& discharge_planes() const { return discharge_; }
  // Every particle discharged since the start, in the order they left.
  const std::vector<DischargedParticle>& discharged() const { return discharged_; }
  std::optional<FieldId> insertion_time_field() const { return insertion_time_; }
  TimeStepReport time_step_report() const;
  const StageTimes& stage_times() const { return times_; }
  const ContactStatistics& contact_statistics() const { return stats_; }
  std::size_t neighbour_pairs() const { return graph_.pairs().pairs(); }

  // When on, every force evaluation records the contacts in touch (records()).
  void record_contacts(bool on) { record_ = on; }
  const std::vector<ContactRecord>& records() const { return records_; }

  // The lists of the last build with their history and fields (contact_graph.hpp).
  const ContactGraph& contact_graph() const { return graph_; }

  // ---- named per-contact fields of particle pairs, for the modules built on the engine
  // (coupling: liquid bridges; thermal: heat flow per contact). A field holds `components`
  // values per entry of the neighbour list (pair_list(): row i = particle i in storage
  // order, its partners in the half list). The engine carries the values with their
  // pair, keyed by the particles' ids, through list rebuilds, re-sorting along the curve
  // and checkpoints, as long as the pair stays in the list (centres closer than the sum
  // of the radii plus the skin); a pair that leaves it, or whose values are all zero, is
  // forgotten. Adding a field that exists with the same number of components returns it
  // (two modules may share one). Fields must be added before restore().
  using ContactFieldId = ContactGraph::FieldId;
  ContactFieldId add_contact_field(const std::string& name, std::size_t components) {
    return graph_.add_field(name, components);
  }
  std::optional<ContactFieldId> find_contact_field(const std::string& name) const { return graph_.find_field(name); }
  std::span<double> contact_field(ContactFieldId f) { return graph_.field(f); }
  std::span<const double> contact_field(ContactFieldId f) const { return graph_.field(f); }
  std::size_t contact_field_components(ContactFieldId f) const { return graph_.field_components(f); }
  const PairList& pair_list() const { return graph_.pairs(); }

  // The contact history of a particle pair or a particle-wall contact by ids (tests).
  std::vector<double> pair_history(std::int64_t id_a, std::int64_t id_b) const;
  std::vector<double> wall_history(std::int64_t id, std::size_t wall, std::size_t element = 0) const;

  // ---- checkpoints: complete state for a bit-for-bit restart
  void save(StateWriter& out, const std::string& group) const;
  void restore(const StateReader& in, const std::string& group);

 private:
  struct Dispatch;

  void prepare();  // first evaluation: lists and forces without advancing history
  void rebuild(bool allow_changes);
  void build_lists(std::span<const Vec3> x, bool bin);  // bin: (re)build the cell grid first
  void remove_lost();
  void partition();
  // loads_set: the integration pass has already put gravity and the external loads into
  // the force and torque arrays.
  void compute_forces(bool advance_history, bool loads_set);
  template <class Kernel, bool Record>
  void force_loop(bool advance_history, bool loads_set);
  double wall_displacement() const;
  void check_finite() const;

  MaterialTable materials_;
  ContactModel model_;
  SystemSettings settings_;
  ParticleStore store_;
  std::vector<std::unique_ptr<Wall>> walls_;

  double time_ = 0.0;
  long steps_ = 0;
  double skin_ = 0.0;
  bool forces_valid_ = false;

  // The cell grid the lists are built from, and the lists with their contact history.
  CellGrid grid_;
  ContactGraph graph_;  // history stride model_.history_size()
  std::vector<Vec3> x_ref_;       // positions at the last build
  // Centre and radius of every particle side by side (32 bytes): the neighbour loop reads
  // them for every pair in the list. Kept in step with the store by the integration pass.
  struct PackedSphere {
    double x, y, z, r;
  };
  std::vector<PackedSphere> packed_;
  void pack();
  double t_ref_ = 0.0;            // time of the last build
  long builds_since_sort_ = 0;
  double max_disp2_ = 0.0;        // largest squared displacement since the last build

  // Thread partition of the rows and the per-thread reaction buffers.
  int threads_ = 0;
  std::vector<std::size_t> row_begin_;  // threads + 1
  std::vector<double> prefix_;          // partition() scratch
  std::vector<std::vector<Vec3>> buf_f_, buf_t_;

  bool record_ = false;
  std::vector<ContactRecord> records_;
  std::vector<std::vector<ContactRecord>> thread_records_;

  std::vector<LostParticle> lost_;
  std::size_t lost_total_ = 0;
  std::vector<DischargePlane> discharge_;
  std::vector<DischargedParticle> discharged_;
  std::optional<FieldId> insertion_time_;
  StageTimes times_;
  ContactStatistics stats_;
  struct ChunkStats {
    std::size_t closed = 0;
    double overlap = 0.0, force = 0.0;
    char pad[40];  // one cache line per chunk
  };
  std::vector<ChunkStats> chunk_stats_;
  std::vector<HertzHistoryBatch> batches_;  // per thread (contact_batch.hpp)
};

}  // namespace xdem::dem
