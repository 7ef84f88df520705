#include "dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"
#include "core/log.hpp"
#include "dem/contact_batch.hpp"
#include "dem/contact_force.hpp"

namespace xdem::dem {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string format_vec(const Vec3& v, const char* unit = "m") {
  std::ostringstream os;
  os.precision(6);
  os << "(" << v.x << ", " << v.y << ", " << v.z << ") " << unit;
  return os.str();
}

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

constexpr std::int64_t kMaxId = (std::int64_t{1} << 32) - 1;

// Below this many particles a step is too short to pay for waking threads.
constexpr std::size_t kParallelMin = 2048;

int wanted_threads(std::size_t particles) {
  return particles < kParallelMin ? 1 : std::max(1, omp_get_max_threads());
}

bool any_nonzero(const double* h, std::size_t n) {
  for (std::size_t k = 0; k < n; ++k)
    if (h[k] != 0.0) return true;
  return false;
}

// A keyed table in a checkpoint group: first and second key halves and the key-major
// values, sorted by key (the file does not depend on hashing, list order or threads).
void write_table(StateWriter& out, const std::string& name, const HistoryTable& table) {
  std::vector<std::uint64_t> keys;
  std::vector<double> values;
  table.sorted(keys, values);
  std::vector<std::int64_t> a(keys.size()), b(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    a[k] = key_first(keys[k]);
    b[k] = key_second(keys[k]);
  }
  out.write(name + "/first", a);
  out.write(name + "/second", b);
  out.write(name + "/values", values);
}

void read_table(const StateReader& in, const std::string& name, std::size_t stride, HistoryTable& table) {
  const auto a = in.read_ints(name + "/first");
  const auto b = in.read_ints(name + "/second");
  const auto values = in.read_doubles(name + "/values");
  if (a.size() != b.size() || values.size() != a.size() * stride)
    throw InputError(SourceLocation{in.path(), 0, 0}, "checkpoint table '" + name + "' is malformed");
  table.reset(stride, a.size());
  for (std::size_t e = 0; e < a.size(); ++e) {
    const std::uint64_t key = (static_cast<std::uint64_t>(a[e]) << 32) | static_cast<std::uint64_t>(b[e]);
    table.insert(key, values.data() + e * stride);
  }
}

}  // namespace

System::System(MaterialTable materials, ContactSettings contact, SystemSettings settings)
    : materials_(std::move(materials)), model_(contact, materials_), settings_(std::move(settings)) {
  if (materials_.size() == 0) throw std::invalid_argument("a DEM system needs at least one material");
  set_time_step(settings_.time_step);
  if (settings_.skin < 0.0) throw std::invalid_argument("the neighbour skin must not be negative");
  if (settings_.sort_every < 0) throw std::invalid_argument("sort_every must not be negative");
}

System::~System() = default;

void System::set_time(double t) {
  if (steps_ > 0) throw std::logic_error("the DEM clock can only be set before the first step");
  if (!std::isfinite(t)) throw std::invalid_argument("the DEM start time must be finite");
  time_ = t;
  for (auto& w : walls_) w->move_to(time_);
}

void System::set_time_step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("the DEM time step must be positive");
  settings_.time_step = dt;
}

std::size_t System::add_particle(const ParticleSpec& p) {
  if (p.material < 0 || static_cast<std::size_t>(p.material) >= materials_.size())
    throw std::invalid_argument("particle material index out of range");
  if (store_.next_id() >= kMaxId) throw std::invalid_argument("too many particles (ids are limited to 2^32)");
  forces_valid_ = false;
  return store_.add(p);
}

std::size_t System::add_wall(std::unique_ptr<Wall> wall) {
  if (!wall) throw std::invalid_argument("null wall");
  if (wall->material < 0 || static_cast<std::size_t>(wall->material) >= materials_.size())
    throw std::invalid_argument("wall material index out of range");
  const std::uint32_t base =
      walls_.empty() ? 0u : wall_base_.back() + static_cast<std::uint32_t>(walls_.back()->elements());
  wall->move_to(time_);
  walls_.push_back(std::move(wall));
  wall_base_.push_back(base);
  forces_valid_ = false;
  return walls_.size() - 1;
}

// ------------------------------------------------------------------ stepping

void System::prepare() {
  if (forces_valid_) return;
  for (auto& w : walls_) w->move_to(time_);
  rebuild(true);
  compute_forces(false, false);
  forces_valid_ = true;
}

void System::step() { run(1); }

void System::run(long steps) {
  if (steps <= 0) return;
  prepare();
  const double dt = settings_.time_step, half = 0.5 * dt;
  const Vec3 g = settings_.gravity;
  for (long k = 0; k < steps; ++k) {
    auto t0 = Clock::now();
    const std::size_t n = store_.size();
    Vec3* x = store_.position().data();
    Vec3* v = store_.velocity().data();
    Vec3* w = store_.angular_velocity().data();
    Vec3* f = store_.force().data();
    Vec3* t = store_.torque().data();
    const double* m = store_.mass().data();
    const double* im = store_.inverse_mass().data();
    const double* ii = store_.inverse_inertia().data();
    const bool ext = store_.external_loads();
    const Vec3* fext = std::as_const(store_).external_force().data();
    const Vec3* text = std::as_const(store_).external_torque().data();
    const Vec3* xref = x_ref_.data();
    PackedSphere* xr = packed_.data();
    const double* r = store_.radius().data();
    // The last half kick of the previous step and the first of this one in one pass:
    // (v + h a) + h a is computed exactly as two separate passes would, so the result
    // does not depend on how the steps are grouped into run() calls. The loads are then
    // reset to gravity and the external loads for the next force evaluation.
    const bool second_kick = k > 0;
    double md2 = 0.0;
    std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(max : md2) reduction(min : bad) num_threads(threads_)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 fi = f[i], ti = t[i];
      const bool finite = std::isfinite(fi.x + fi.y + fi.z + ti.x + ti.y + ti.z);
      if (!finite) bad = std::min(bad, i);
      const double hm = half * im[i], hi = half * ii[i];
      Vec3 vi = v[i] + hm * fi, wi = w[i] + hi * ti;
      if (second_kick) {
        vi = vi + hm * fi;
        wi = wi + hi * ti;
      }
      v[i] = vi;
      w[i] = wi;
      x[i] += dt * vi;
      xr[i] = PackedSphere{x[i].x, x[i].y, x[i].z, r[i]};
      md2 = std::max(md2, norm2(x[i] - xref[i]));
      if (finite) {  // a bad load stays in place for the report
        f[i] = ext ? m[i] * g + fext[i] : m[i] * g;
        t[i] = ext ? text[i] : Vec3{};
      }
    }
    if (bad < n) check_finite();
    max_disp2_ = md2;
    time_ += dt;
    for (auto& wl : walls_) wl->move_to(time_);
    times_.integrate += seconds_since(t0);

    const double half_skin = 0.5 * skin_;
    if (max_disp2_ > half_skin * half_skin || wall_displacement() > half_skin) rebuild(true);
    compute_forces(true, true);
    ++steps_;
  }
  // The last half kick: velocities at the full step.
  const auto t0 = Clock::now();
  const std::size_t n = store_.size();
  Vec3* v = store_.velocity().data();
  Vec3* w = store_.angular_velocity().data();
  const Vec3* f = store_.force().data();
  const Vec3* t = store_.torque().data();
  const double* im = store_.inverse_mass().data();
  const double* ii = store_.inverse_inertia().data();
  std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad) num_threads(threads_)
  for (std::size_t i = 0; i < n; ++i) {
    v[i] += (half * im[i]) * f[i];
    w[i] += (half * ii[i]) * t[i];
    if (!std::isfinite(f[i].x + f[i].y + f[i].z + t[i].x + t[i].y + t[i].z)) bad = std::min(bad, i);
  }
  times_.integrate += seconds_since(t0);
  if (bad < n) check_finite();
}

void System::check_finite() const {
  const auto f = store_.force();
  const auto t = store_.torque();
  for (std::size_t i = 0; i < store_.size(); ++i) {
    const bool force_bad = !std::isfinite(f[i].x + f[i].y + f[i].z);
    if (!force_bad && std::isfinite(t[i].x + t[i].y + t[i].z)) continue;
    std::ostringstream os;
    os << "non-finite " << (force_bad ? "force" : "torque") << " on particle " << store_.id()[i] << " at "
       << format_vec(store_.position()[i]) << ", t = " << time_ << " s (radius " << store_.radius()[i]
       << " m, velocity " << format_vec(store_.velocity()[i], "m/s") << "); check the time step (" << time_step_report().message << ") and the material properties";
    throw SimulationError(settings_.name, force_bad ? "force" : "torque",
                          "particle " + std::to_string(store_.id()[i]) + " at " + format_vec(store_.position()[i]),
                          time_, os.str());
  }
}

double System::wall_displacement() const {
  if (walls_.empty()) return 0.0;
  const Vec3 lo = grid_.lower(), hi = grid_.upper();
  double d = 0.0;
  for (const auto& w : walls_)
    if (w->motion().moving()) d = std::max(d, w->displacement_bound(t_ref_, time_, lo, hi));
  return d;
}

// ------------------------------------------------------------------ neighbour lists

void System::collect_history(HistoryTable& pair_table, HistoryTable& wall_table) const {
  const std::size_t s = model_.history_size();
  std::size_t touching = 0, wall_touching = 0;
  for (std::uint8_t t : pair_touch_) touching += t;
  for (std::uint8_t t : wall_touch_) wall_touching += t;
  pair_table.reset(s, touching);
  wall_table.reset(s, wall_touching);
  if (s == 0) return;
  const auto id = store_.id();
  const std::size_t rows = std::min(pairs_.rows(), store_.size());
  for (std::size_t i = 0; i < rows; ++i)
    for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k)
      if (pair_touch_[k] && any_nonzero(&pair_hist_[k * s], s))
        pair_table.insert(pair_key(id[i], id[pairs_.partners[k]]), &pair_hist_[k * s]);
  const std::size_t wrows = wall_offsets_.empty() ? 0 : std::min(wall_offsets_.size() - 1, store_.size());
  for (std::size_t i = 0; i < wrows; ++i)
    for (std::uint32_t k = wall_offsets_[i]; k < wall_offsets_[i + 1]; ++k)
      if (wall_touch_[k] && any_nonzero(&wall_hist_[k * s], s)) {
        const auto& c = wall_contacts_[k];
        wall_table.insert(wall_key(id[i], element_base(c.wall) + c.element), &wall_hist_[k * s]);
      }
}

void System::apply_history(const HistoryTable& pair_table, const HistoryTable& wall_table, bool only_touching) {
  const std::size_t s = model_.history_size();
  if (s == 0) return;
  const auto id = store_.id();
  const auto x = store_.position();
  const auto r = store_.radius();
  if (pair_table.size() > 0)
    for (std::size_t i = 0; i < pairs_.rows(); ++i)
      for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k) {
        const std::uint32_t j = pairs_.partners[k];
        if (only_touching) {
          const double reach = r[i] + r[j];
          if (norm2(x[i] - x[j]) >= reach * reach) continue;
        }
        if (const double* h = pair_table.find(pair_key(id[i], id[j]))) {
          std::copy(h, h + s, &pair_hist_[k * s]);
          pair_touch_[k] = 1;
        }
      }
  if (wall_table.size() > 0)
    for (std::size_t i = 0; i + 1 < wall_offsets_.size(); ++i)
      for (std::uint32_t k = wall_offsets_[i]; k < wall_offsets_[i + 1]; ++k) {
        const auto& c = wall_contacts_[k];
        if (const double* h = wall_table.find(wall_key(id[i], element_base(c.wall) + c.element))) {
          std::copy(h, h + s, &wall_hist_[k * s]);
          wall_touch_[k] = 1;
        }
      }
}

System::ContactFieldId System::add_contact_field(const std::string& name, std::size_t components) {
  if (components == 0) throw std::invalid_argument("contact field '" + name + "' needs at least one component");
  if (auto f = find_contact_field(name)) {
    if (contact_fields_[f->index].components != components)
      throw std::invalid_argument("contact field '" + name + "' exists with " +
                                  std::to_string(contact_fields_[f->index].components) + " components, not " +
                                  std::to_string(components));
    return *f;
  }
  ContactField field;
  field.name = name;
  field.components = components;
  field.values.assign(pairs_.pairs() * components, 0.0);
  contact_fields_.push_back(std::move(field));
  return ContactFieldId{contact_fields_.size() - 1};
}

std::optional<System::ContactFieldId> System::find_contact_field(const std::string& name) const {
  for (std::size_t k = 0; k < contact_fields_.size(); ++k)
    if (contact_fields_[k].name == name) return ContactFieldId{k};
  return std::nullopt;
}

void System::field_table(const ContactField& field, HistoryTable& table) const {
  const auto id = store_.id();
  const std::size_t c = field.components;
  std::size_t used = 0;
  for (std::size_t k = 0; k * c < field.values.size(); ++k) used += any_nonzero(&field.values[k * c], c) ? 1 : 0;
  table.reset(c, used);
  if (used == 0 || field.values.size() != pairs_.pairs() * c) return;
  for (std::size_t i = 0; i < std::min(pairs_.rows(), store_.size()); ++i)
    for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k)
      if (any_nonzero(&field.values[k * c], c)) table.insert(pair_key(id[i], id[pairs_.partners[k]]), &field.values[k * c]);
}

void System::collect_contact_fields() {
  for (auto& field : contact_fields_) field_table(field, field.carried);
}

void System::apply_contact_fields() {
  const auto id = store_.id();
  for (auto& field : contact_fields_) {
    const std::size_t c = field.components;
    field.values.assign(pairs_.pairs() * c, 0.0);
    if (field.carried.size() == 0) continue;
    for (std::size_t i = 0; i < pairs_.rows(); ++i)
      for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k)
        if (const double* v = field.carried.find(pair_key(id[i], id[pairs_.partners[k]])))
          std::copy(v, v + c, &field.values[k * c]);
  }
}

void System::remove_lost() {
  if (!settings_.domain) return;
  const auto x = store_.position();
  std::vector<std::uint8_t> flags(store_.size(), 0);
  bool any = false;
  for (std::size_t i = 0; i < store_.size(); ++i) {
    if (settings_.domain->contains(x[i])) continue;  // NaN positions are outside too
    flags[i] = 1;
    any = true;
    LostParticle p{store_.id()[i], x[i], store_.velocity()[i], store_.radius()[i], store_.mass()[i], time_};
    ++lost_total_;
    if (lost_.size() < 10000) lost_.push_back(p);
    if (lost_total_ <= 20)
      log::warning(settings_.name + ": particle " + std::to_string(p.id) + " left the domain at " +
                   format_vec(p.position) + ", t = " + format_number(time_) + " s; removed (" +
                   std::to_string(lost_total_) + " lost so far)");
    else if (lost_total_ == 21)
      log::warning(settings_.name + ": more particles leave the domain; further losses are only counted");
  }
  if (any) store_.remove(flags);
}

void System::build_lists(std::span<const Vec3> x, bool bin) {
  const auto r = store_.radius();
  const std::size_t n = store_.size();
  double rmax = 0.0;
  for (double ri : r) rmax = std::max(rmax, ri);
  // The default skin follows the particles, so it is fixed at the first build that has some.
  if (skin_ == 0.0) skin_ = settings_.skin > 0.0 ? settings_.skin : 0.2 * rmax;
  const double skin = skin_ > 0.0 ? skin_ : 1e-3;  // no particles yet: any positive value will do
  const int threads = wanted_threads(n);
  if (bin) grid_.build(x, 2.0 * rmax + skin);
  grid_.pairs(x, r, skin, pairs_, threads);
  const std::size_t s = model_.history_size();
  pair_hist_.assign(pairs_.pairs() * s, 0.0);
  pair_touch_.assign(pairs_.pairs(), 0);

  // Wall candidates: particles whose centre is within r + skin of an element.
  std::vector<std::uint32_t>& count = wall_offsets_;
  count.assign(n + 1, 0);
  std::vector<WallCandidate>& found = wall_found_;
  found.clear();
  std::vector<std::uint32_t>& near = wall_near_;
  WallProximity p;
  for (std::size_t wi = 0; wi < walls_.size(); ++wi) {
    const Wall& w = *walls_[wi];
    for (std::size_t e = 0; e < w.elements(); ++e) {
      Vec3 lo, hi;
      w.bounds_local(e, lo, hi);
      if (w.motion().moving() && std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z)) {
        // The bounds of the element at its current pose: the box of its moved corners.
        const double inf = std::numeric_limits<double>::infinity();
        Vec3 wlo{inf, inf, inf}, whi{-inf, -inf, -inf};
        for (int c = 0; c < 8; ++c) {
          const Vec3 p0 = w.to_world({(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z});
          wlo = {std::min(wlo.x, p0.x), std::min(wlo.y, p0.y), std::min(wlo.z, p0.z)};
          whi = {std::max(whi.x, p0.x), std::max(whi.y, p0.y), std::max(whi.z, p0.z)};
        }
        lo = wlo;
        hi = whi;
      } else if (w.motion().moving()) {
        const double inf = std::numeric_limits<double>::infinity();
        lo = {-inf, -inf, -inf};
        hi = {inf, inf, inf};
      }
      grid_.particles_near_box(lo, hi, rmax + skin, near);
      for (std::uint32_t i : near) {
        if (!w.nearest(e, x[i], p)) continue;
        if (p.distance < r[i] + skin && p.distance > -r[i] - skin) {
          found.push_back({i, static_cast<std::uint32_t>(wi), static_cast<std::uint32_t>(e)});
          ++count[i + 1];
        }
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) count[i + 1] += count[i];
  wall_contacts_.resize(found.size());
  std::vector<std::uint32_t> fill(count.begin(), count.end() - 1);
  for (const auto& c : found) wall_contacts_[fill[c.particle]++] = WallContact{c.wall, c.element};
  wall_hist_.assign(wall_contacts_.size() * s, 0.0);
  wall_touch_.assign(wall_contacts_.size(), 0);
}

void System::rebuild(bool allow_changes) {
  const auto t0 = Clock::now();
  HistoryTable& pair_table = pair_table_;
  HistoryTable& wall_table = wall_table_;
  collect_history(pair_table, wall_table);
  collect_contact_fields();
  bool sorted = false;
  if (allow_changes) {
    remove_lost();
    ++builds_since_sort_;
    const bool sort = settings_.sort_every > 0 && (times_.builds == 0 || builds_since_sort_ >= settings_.sort_every);
    if (sort && store_.size() > 1) {
      double rmax = 0.0;
      for (double ri : store_.radius()) rmax = std::max(rmax, ri);
      const double sk = skin_ > 0.0 ? skin_ : (settings_.skin > 0.0 ? settings_.skin : 0.2 * rmax);
      grid_.build(store_.position(), 2.0 * rmax + sk);
      const auto& order = grid_.curve_order();
      store_.permute(order);
      grid_.reorder(order);
      builds_since_sort_ = 0;
      ++times_.sorts;
      sorted = true;
    }
  }
  build_lists(store_.position(), !sorted);
  x_ref_.assign(store_.position().begin(), store_.position().end());
  pack();
  t_ref_ = time_;
  apply_history(pair_table, wall_table, true);
  apply_contact_fields();
  partition();
  ++times_.builds;
  times_.neighbour += seconds_since(t0);
}

void System::pack() {
  const auto x = store_.position();
  const auto r = store_.radius();
  packed_.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) packed_[i] = PackedSphere{x[i].x, x[i].y, x[i].z, r[i]};
}

void System::partition() {
  threads_ = wanted_threads(store_.size());
  const std::size_t n = store_.size();
  row_begin_.assign(static_cast<std::size_t>(threads_) + 1, n);
  row_begin_[0] = 0;
  // Balance rows by work: pairs, wall contacts and the particle itself.
  std::vector<double>& prefix = prefix_;
  prefix.assign(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double work = 2.0 + (pairs_.offsets[i + 1] - pairs_.offsets[i]) + 2.0 * (wall_offsets_[i + 1] - wall_offsets_[i]);
    prefix[i + 1] = prefix[i] + work;
  }
  std::size_t i = 0;
  for (int t = 1; t < threads_; ++t) {
    const double target = prefix[n] * t / threads_;
    while (i < n && prefix[i] < target) ++i;
    row_begin_[static_cast<std::size_t>(t)] = i;
  }
  if (threads_ > 1) {
    buf_f_.resize(static_cast<std::size_t>(threads_));
    buf_t_.resize(static_cast<std::size_t>(threads_));
    for (auto& b : buf_f_) b.assign(n, Vec3{});
    for (auto& b : buf_t_) b.assign(n, Vec3{});
  } else {
    buf_f_.clear();
    buf_t_.clear();
  }
}

// ------------------------------------------------------------------ forces

template <class Kernel, bool Record>
void System::force_loop(bool advance_history, bool loads_set) {
  constexpr std::size_t S = Kernel::history_size;
  constexpr bool kRolling = Kernel::rolling_model != RollingModel::None;
  constexpr bool kEpsd = Kernel::rolling_model == RollingModel::Epsd;
  // The common Hertz + history model runs through the vectorised batch kernel.
  constexpr bool kBatched = !Record && Kernel::normal_model == NormalModel::Hertz &&
                            Kernel::tangential_model == TangentialModel::History && !kRolling &&
                            Kernel::twisting_model == TwistingModel::None;
  const std::size_t n = store_.size();
  const Vec3* x = store_.position().data();
  const Vec3* v = store_.velocity().data();
  const Vec3* w = store_.angular_velocity().data();
  Vec3* f = store_.force().data();
  Vec3* t = store_.torque().data();
  const Vec3* fext = std::as_const(store_).external_force().data();
  const Vec3* text = std::as_const(store_).external_torque().data();
  const double* r = store_.radius().data();
  const double* m = store_.mass().data();
  const double* inertia = store_.inertia().data();
  const std::int32_t* mat = store_.material().data();
  const std::int64_t* id = store_.id().data();
  const std::uint32_t* off = pairs_.offsets.data();
  const std::uint32_t* partner = pairs_.partners.data();
  const PackedSphere* xr = packed_.data();
  double* hist = pair_hist_.data();
  std::uint8_t* touch = pair_touch_.data();
  std::uint8_t* wtouch = wall_touch_.data();
  const std::uint32_t* woff = wall_offsets_.data();
  const WallContact* wc = wall_contacts_.data();
  double* whist = wall_hist_.data();
  const PairCoefficients* table = model_.table();
  const std::size_t nm = model_.materials();
  const ContactSettings& cs = model_.settings();
  const double dt = advance_history ? settings_.time_step : 0.0;
  const Vec3 g = settings_.gravity;
  const int nthreads = threads_;
  const bool buffered = nthreads > 1;
  if (Record) thread_records_.assign(static_cast<std::size_t>(nthreads), {});
  chunk_stats_.assign(static_cast<std::size_t>(nthreads), ChunkStats{});
  if (kBatched && batches_.size() < static_cast<std::size_t>(nthreads)) batches_.resize(static_cast<std::size_t>(nthreads));

  // One chunk of rows per thread. A chunk writes the forces of its own rows and puts
  // reactions on particles beyond its rows into its own buffer, so the result depends
  // on the chunks only, never on which thread runs which chunk or when.
#pragma omp parallel for schedule(static, 1) num_threads(nthreads)
  for (int chunk = 0; chunk < nthreads; ++chunk) {
    const auto tid = static_cast<std::size_t>(chunk);
    const std::size_t a = row_begin_[tid], b = row_begin_[tid + 1];
    Vec3* bf = buffered ? buf_f_[tid].data() : f;
    Vec3* bt = buffered ? buf_t_[tid].data() : t;
    if (!loads_set)
      for (std::size_t i = a; i < b; ++i) {
        f[i] = m[i] * g + fext[i];
        t[i] = text[i];
      }
    double scratch[S > 0 ? S : 1];
    std::size_t closed = 0;
    double max_overlap = 0.0, max_force = 0.0;
    HertzHistoryBatch* batch = kBatched ? &batches_[tid] : nullptr;
    // Evaluates the gathered contacts and adds their forces and torques.
    auto flush = [&]() {
      HertzHistoryBatch& bt_ = *batch;
      bt_.evaluate(dt, cs.limit_force);
      for (int c = 0; c < bt_.count; ++c) {
        const std::uint32_t i = bt_.i[c], j = bt_.j[c];
        const Vec3 force{bt_.fx[c], bt_.fy[c], bt_.fz[c]};
        const Vec3 nxf{bt_.cx[c], bt_.cy[c], bt_.cz[c]};
        f[i] += force;
        t[i] += -bt_.ri[c] * nxf;
        if (j >= a && j < b) {
          f[j] -= force;
          t[j] += -bt_.rj[c] * nxf;
        } else {
          bf[j] -= force;
          bt[j] += -bt_.rj[c] * nxf;
        }
        if (advance_history) {
          double* h = hist + static_cast<std::size_t>(bt_.k[c]) * 3;
          h[0] = bt_.sx[c];
          h[1] = bt_.sy[c];
          h[2] = bt_.sz[c];
        }
        max_overlap = std::max(max_overlap, bt_.overlap[c]);
        max_force = std::max(max_force, bt_.fn[c]);
      }
      closed += static_cast<std::size_t>(bt_.count);
      bt_.count = 0;
    };
    if constexpr (kBatched) {
      batch->count = 0;
      batch->uniform = nm == 1;
    }
    for (std::size_t i = a; i < b; ++i) {
      const Vec3 xi = x[i], vi = v[i], wi = w[i];
      const double ri = r[i], mi = m[i];
      const std::size_t row = static_cast<std::size_t>(mat[i]) * nm;
      Vec3 fi{}, ti{};
      for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
        const std::uint32_t j = partner[k];
        const PackedSphere pj = xr[j];  // centre and radius in one cache line
        const Vec3 d{xi.x - pj.x, xi.y - pj.y, xi.z - pj.z};
        const double rj = pj.r;
        const double rs = ri + rj;
        const double d2 = norm2(d);
        if (d2 >= rs * rs) {
          // An open contact forgets its springs; the flag saves reading them every step.
          if constexpr (S > 0)
            if (touch[k]) {
              touch[k] = 0;
              std::fill(hist + static_cast<std::size_t>(k) * S, hist + static_cast<std::size_t>(k + 1) * S, 0.0);
            }
          continue;
        }
        double* h = hist + static_cast<std::size_t>(k) * S;
        if constexpr (S > 0)
          if (advance_history) touch[k] = 1;
        if constexpr (kBatched) {
          HertzHistoryBatch& bt_ = *batch;
          const int c = bt_.count++;
          const PairCoefficients& pc = table[row + static_cast<std::size_t>(mat[j])];
          const Vec3 dv = vi - v[j];
          const Vec3 arm = ri * wi + rj * w[j];
          bt_.i[c] = static_cast<std::uint32_t>(i);
          bt_.j[c] = j;
          bt_.k[c] = k;
          bt_.dx[c] = d.x;
          bt_.dy[c] = d.y;
          bt_.dz[c] = d.z;
          bt_.d2[c] = d2;
          bt_.ri[c] = ri;
          bt_.rj[c] = rj;
          bt_.mi[c] = mi;
          bt_.mj[c] = m[j];
          bt_.vx[c] = dv.x;
          bt_.vy[c] = dv.y;
          bt_.vz[c] = dv.z;
          bt_.ax[c] = arm.x;
          bt_.ay[c] = arm.y;
          bt_.az[c] = arm.z;
          bt_.sx[c] = h[0];
          bt_.sy[c] = h[1];
          bt_.sz[c] = h[2];
          if (!bt_.uniform || c == 0) {
            bt_.youngs[c] = pc.youngs;
            bt_.shear[c] = pc.shear;
            bt_.damping[c] = pc.damping;
            bt_.ratio[c] = pc.tangential_damping_ratio;
            bt_.friction[c] = pc.friction;
          }
          if (bt_.count == HertzHistoryBatch::kSize) flush();
          continue;
        }
        ContactState cst;
        ContactResult res;
        const double dist = std::sqrt(d2);
        const Vec3 nrm = (1.0 / dist) * d;
        const double mj = m[j];
        cst.normal = nrm;
        cst.overlap = rs - dist;
        cst.arm_i = ri;
        cst.arm_j = rj;
        cst.r_eff = ri * rj / rs;
        cst.m_eff = mi * mj / (mi + mj);
        cst.v_rel = vi - v[j] - cross(ri * wi + rj * w[j], nrm);
        if constexpr (kRolling) cst.w_rel = wi - w[j];
        if constexpr (kEpsd) {
          cst.rolling_inertia = 1.0 / (1.0 / (inertia[i] + mi * ri * ri) + 1.0 / (inertia[j] + mj * rj * rj));
        }
        double* hk = h;
        if constexpr (S > 0)
          if (!advance_history) {
            std::copy(h, h + S, scratch);
            hk = scratch;
          }
        Kernel::evaluate(table[row + static_cast<std::size_t>(mat[j])], cs, cst, dt, hk, res);
        ++closed;
        max_overlap = std::max(max_overlap, cst.overlap);
        max_force = std::max(max_force, res.normal_force);
        fi += res.force;
        ti += res.torque_i;
        if (j >= a && j < b) {
          f[j] -= res.force;
          t[j] += res.torque_j;
        } else {
          bf[j] -= res.force;
          bt[j] += res.torque_j;
        }
        if constexpr (Record) {
          thread_records_[tid].push_back(ContactRecord{id[i], id[j], -1, 0, cst.overlap, res.normal_force, nrm,
                                                       res.force, xi - (ri - 0.5 * cst.overlap) * nrm});
        }
      }
      WallProximity p;
      for (std::uint32_t k = woff[i]; k < woff[i + 1]; ++k) {
        const WallContact& c = wc[k];
        const Wall& wall = *walls_[c.wall];
        double* h = whist + static_cast<std::size_t>(k) * S;
        const bool near = wall.nearest(c.element, xi, p);
        const double overlap = ri - p.distance;
        if (!near || overlap <= 0.0 || p.distance < -ri) {
          if constexpr (S > 0)
            if (wtouch[k]) {
              wtouch[k] = 0;
              std::fill(h, h + S, 0.0);
            }
          continue;
        }
        if constexpr (S > 0)
          if (advance_history) wtouch[k] = 1;
        ContactState cst;
        ContactResult res;
        cst.normal = p.normal;
        cst.overlap = overlap;
        cst.arm_i = ri;
        cst.arm_j = 0.0;
        cst.r_eff = ri;
        cst.m_eff = mi;
        const Vec3 wall_v = wall.motion().moving() ? wall.velocity_at(p.point) : Vec3{};
        cst.v_rel = vi - ri * cross(wi, p.normal) - wall_v;
        if constexpr (kRolling) cst.w_rel = wi - wall.motion().angular_velocity;
        if constexpr (kEpsd) cst.rolling_inertia = inertia[i] + mi * ri * ri;
        double* hk = h;
        if constexpr (S > 0)
          if (!advance_history) {
            std::copy(h, h + S, scratch);
            hk = scratch;
          }
        Kernel::evaluate(table[row + static_cast<std::size_t>(wall.material)], cs, cst, dt, hk, res);
        ++closed;
        max_overlap = std::max(max_overlap, overlap);
        max_force = std::max(max_force, res.normal_force);
        fi += res.force;
        ti += res.torque_i;
        if constexpr (Record) {
          thread_records_[tid].push_back(ContactRecord{id[i], -1, static_cast<int>(c.wall), c.element, overlap,
                                                       res.normal_force, p.normal, res.force,
                                                       xi - (ri - 0.5 * overlap) * p.normal});
        }
      }
      f[i] += fi;
      t[i] += ti;
    }
    if constexpr (kBatched)
      if (batch->count > 0) flush();
    chunk_stats_[tid].closed = closed;
    chunk_stats_[tid].overlap = max_overlap;
    chunk_stats_[tid].force = max_force;
  }
  stats_.closed = 0;
  stats_.max_overlap = stats_.max_normal_force = 0.0;
  for (const auto& c : chunk_stats_) {
    stats_.closed += c.closed;
    stats_.max_overlap = std::max(stats_.max_overlap, c.overlap);
    stats_.max_normal_force = std::max(stats_.max_normal_force, c.force);
  }
  if (advance_history) {
    stats_.peak_overlap = std::max(stats_.peak_overlap, stats_.max_overlap);
    stats_.peak_normal_force = std::max(stats_.peak_normal_force, stats_.max_normal_force);
    if (stats_.closed > 0) stats_.contact_time += settings_.time_step;
  }
  if (buffered) {
    const auto t0 = Clock::now();
#pragma omp parallel for schedule(static) num_threads(nthreads)
    for (std::size_t k = 0; k < n; ++k) {
      for (int th = 0; th < nthreads; ++th) {
        Vec3& bfk = buf_f_[static_cast<std::size_t>(th)][k];
        Vec3& btk = buf_t_[static_cast<std::size_t>(th)][k];
        f[k] += bfk;
        t[k] += btk;
        bfk = Vec3{};
        btk = Vec3{};
      }
    }
    times_.reduce += seconds_since(t0);
  }
  if (Record) {
    records_.clear();
    for (auto& tr : thread_records_) records_.insert(records_.end(), tr.begin(), tr.end());
  }
}

namespace {

// Turns the run-time choice of sub-models into one compiled kernel. Every switch names
// every value; a value outside the enum is a bug, never quietly another model.
[[noreturn]] void invalid_choice(const char* role, int value) {
  throw std::logic_error(std::string("no compiled kernel for ") + role + " model " + std::to_string(value));
}

template <class F>
void with_kernel(const ContactSettings& s, F&& call) {
  auto twist = [&]<NormalModel N, TangentialModel T, RollingModel R>() {
    switch (s.twisting) {
      case TwistingModel::None: return call.template operator()<ContactKernel<N, T, R, TwistingModel::None>>();
    }
    invalid_choice("twisting", static_cast<int>(s.twisting));
  };
  auto roll = [&]<NormalModel N, TangentialModel T>() {
    switch (s.rolling) {
      case RollingModel::None: return twist.template operator()<N, T, RollingModel::None>();
      case RollingModel::ConstantTorque: return twist.template operator()<N, T, RollingModel::ConstantTorque>();
      case RollingModel::Epsd: return twist.template operator()<N, T, RollingModel::Epsd>();
    }
    invalid_choice("rolling", static_cast<int>(s.rolling));
  };
  auto tang = [&]<NormalModel N>() {
    switch (s.tangential) {
      case TangentialModel::None: return roll.template operator()<N, TangentialModel::None>();
      case TangentialModel::History: return roll.template operator()<N, TangentialModel::History>();
    }
    invalid_choice("tangential", static_cast<int>(s.tangential));
  };
  switch (s.normal) {
    case NormalModel::Hertz: return tang.template operator()<NormalModel::Hertz>();
    case NormalModel::Linear: return tang.template operator()<NormalModel::Linear>();
  }
  invalid_choice("normal", static_cast<int>(s.normal));
}

}  // namespace

void System::compute_forces(bool advance_history, bool loads_set) {
  const auto t0 = Clock::now();
  if (threads_ != wanted_threads(store_.size())) partition();
  with_kernel(model_.settings(), [&]<class K>() {
    if (record_) force_loop<K, true>(advance_history, loads_set);
    else force_loop<K, false>(advance_history, loads_set);
  });
  times_.forces += seconds_since(t0);
}

// ------------------------------------------------------------------ diagnostics

double System::translational_energy() const {
  const auto v = store_.velocity();
  const auto m = store_.mass();
  double e = 0.0;
  for (std::size_t i = 0; i < store_.size(); ++i) e += 0.5 * m[i] * norm2(v[i]);
  return e;
}

double System::rotational_energy() const {
  const auto w = store_.angular_velocity();
  const auto inertia = store_.inertia();
  double e = 0.0;
  for (std::size_t i = 0; i < store_.size(); ++i) e += 0.5 * inertia[i] * norm2(w[i]);
  return e;
}

double System::potential_energy() const {
  const auto x = store_.position();
  const auto m = store_.mass();
  double e = 0.0;
  for (std::size_t i = 0; i < store_.size(); ++i) e -= m[i] * dot(settings_.gravity, x[i]);
  return e;
}

std::vector<int> System::coordination_numbers() const {
  const std::size_t n = store_.size();
  std::vector<int> c(n, 0);
  if (pairs_.rows() != n || wall_offsets_.size() != n + 1) return c;
  const auto x = store_.position();
  const auto r = store_.radius();
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k) {
      const std::uint32_t j = pairs_.partners[k];
      const double reach = r[i] + r[j];
      if (norm2(x[i] - x[j]) < reach * reach) {
        ++c[i];
        ++c[j];
      }
    }
  WallProximity p;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = wall_offsets_[i]; k < wall_offsets_[i + 1]; ++k) {
      const auto& wc = wall_contacts_[k];
      if (walls_[wc.wall]->nearest(wc.element, x[i], p) && p.distance < r[i] && p.distance > -r[i]) ++c[i];
    }
  return c;
}

std::size_t System::contact_count() const {
  std::size_t total = 0;
  for (int c : coordination_numbers()) total += static_cast<std::size_t>(c);
  return total;  // pair contacts counted twice, wall contacts once
}

TimeStepReport System::time_step_report() const {
  TimeStepReport rep;
  rep.time_step = settings_.time_step;
  const auto r = store_.radius();
  const auto m = store_.mass();
  const auto mat = store_.material();
  double best = std::numeric_limits<double>::infinity();
  std::size_t which = 0;
  for (std::size_t i = 0; i < store_.size(); ++i) {
    const Material& mt = materials_[static_cast<std::size_t>(mat[i])];
    const double rho = m[i] / (4.0 / 3.0 * std::numbers::pi * r[i] * r[i] * r[i]);
    const double shear = mt.youngs_modulus / (2.0 * (1.0 + mt.poisson_ratio));
    const double tr = std::numbers::pi * r[i] * std::sqrt(rho / shear) / (0.1631 * mt.poisson_ratio + 0.8766);
    if (tr < best) {
      best = tr;
      which = i;
    }
  }
  if (store_.empty()) {
    rep.message = "no particles";
    return rep;
  }
  rep.rayleigh_time = best;
  rep.critical_id = store_.id()[which];
  rep.critical_radius = r[which];
  rep.critical_material = materials_[static_cast<std::size_t>(mat[which])].name;
  std::ostringstream os;
  os.precision(4);
  // Each normal model has its own limit (the constructor refused values outside the enum).
  switch (model_.settings().normal) {
    case NormalModel::Linear: {
      // Velocity Verlet is stable for dt < 2/omega, omega = sqrt(k/m*); the lightest
      // particle against an equal one (m* = m/2) is the stiffest oscillator.
      double mmin = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < store_.size(); ++i)
        if (m[i] < mmin) {
          mmin = m[i];
          which = i;
        }
      const double limit = 2.0 * std::sqrt(0.5 * mmin / model_.settings().stiffness);
      rep.fraction = settings_.time_step / limit;
      os << "time step " << settings_.time_step << " s is " << 100 * rep.fraction
         << " % of the stability limit 2 sqrt(m*/k_n) = " << limit << " s of particle " << store_.id()[which]
         << " (radius " << r[which] << " m)";
      break;
    }
    case NormalModel::Hertz:
      rep.fraction = settings_.time_step / best;
      os << "time step " << settings_.time_step << " s is " << 100 * rep.fraction << " % of the Rayleigh time "
         << best << " s of particle " << rep.critical_id << " (radius " << rep.critical_radius << " m, material '"
         << rep.critical_material << "')";
      break;
  }
  rep.warn = rep.fraction > 0.2;
  rep.unstable = rep.fraction > 1.0;
  if (rep.unstable) os << ": above the stable limit, reduce the time step";
  else if (rep.warn) os << ": above the usual 20 %, contacts are poorly resolved";
  rep.message = os.str();
  return rep;
}

std::vector<double> System::pair_history(std::int64_t id_a, std::int64_t id_b) const {
  const std::size_t s = model_.history_size();
  const auto ia = store_.find(id_a), ib = store_.find(id_b);
  if (!ia || !ib || pairs_.rows() != store_.size()) return {};
  for (const auto& [i, j] : {std::pair{*ia, *ib}, std::pair{*ib, *ia}})
    for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k)
      if (pairs_.partners[k] == j) return std::vector<double>(&pair_hist_[k * s], &pair_hist_[k * s] + s);
  return {};
}

std::vector<double> System::wall_history(std::int64_t id, std::size_t wall, std::size_t element) const {
  const std::size_t s = model_.history_size();
  const auto i = store_.find(id);
  if (!i || wall_offsets_.size() != store_.size() + 1) return {};
  for (std::uint32_t k = wall_offsets_[*i]; k < wall_offsets_[*i + 1]; ++k)
    if (wall_contacts_[k].wall == wall && wall_contacts_[k].element == element)
      return std::vector<double>(&wall_hist_[k * s], &wall_hist_[k * s] + s);
  return {};
}

// ------------------------------------------------------------------ checkpoints

void System::save(StateWriter& out, const std::string& group) const {
  if (!forces_valid_) throw std::logic_error("DEM checkpoint before the first step");
  const std::string g = group + "/";
  store_.save(out, g + "particles");
  out.write_scalar(g + "time", time_);
  out.write_int(g + "steps", steps_);
  out.write_scalar(g + "time_step", settings_.time_step);
  out.write_scalar(g + "skin", skin_);
  out.write_scalar(g + "t_ref", t_ref_);
  out.write_int(g + "builds_since_sort", builds_since_sort_);
  out.write_int(g + "builds", times_.builds);
  std::vector<StateVec3> xr(x_ref_.size());
  for (std::size_t i = 0; i < x_ref_.size(); ++i) xr[i] = x_ref_[i].array();
  out.write(g + "x_ref", xr);
  HistoryTable pt, wt;
  collect_history(pt, wt);
  write_table(out, g + "pair_history", pt);
  write_table(out, g + "wall_history", wt);
  out.write_int(g + "history_size", static_cast<std::int64_t>(model_.history_size()));
  for (const auto& field : contact_fields_) {
    HistoryTable table;
    field_table(field, table);
    const std::string fg = g + "contact_fields/" + field.name;
    out.write_int(fg + "/components", static_cast<std::int64_t>(field.components));
    write_table(out, fg, table);
  }
  out.write(g + "contact_statistics", std::vector<double>{static_cast<double>(stats_.closed), stats_.max_overlap,
                                                          stats_.max_normal_force, stats_.peak_overlap,
                                                          stats_.peak_normal_force, stats_.contact_time});
  out.write_int(g + "lost_total", static_cast<std::int64_t>(lost_total_));
  std::vector<std::int64_t> lost_id;
  std::vector<double> lost_t;
  std::vector<StateVec3> lost_x;
  for (const auto& p : lost_) {
    lost_id.push_back(p.id);
    lost_t.push_back(p.time);
    lost_x.push_back(p.position.array());
  }
  out.write(g + "lost/id", lost_id);
  out.write(g + "lost/time", lost_t);
  out.write(g + "lost/position", lost_x);
}

void System::restore(const StateReader& in, const std::string& group) {
  const std::string g = group + "/";
  const SourceLocation where{in.path(), 0, 0};
  const auto s = static_cast<std::size_t>(in.read_int(g + "history_size"));
  if (s != model_.history_size())
    throw InputError(where, "the checkpoint's contact model keeps " + std::to_string(s) +
                                " history values per contact, this flowsheet's " + model_.describe() + " keeps " +
                                std::to_string(model_.history_size()));
  store_.restore(in, g + "particles");
  for (auto m : store_.material())
    if (m < 0 || static_cast<std::size_t>(m) >= materials_.size())
      throw InputError(where, "the checkpoint refers to a material this flowsheet does not define");
  time_ = in.read_scalar(g + "time");
  steps_ = static_cast<long>(in.read_int(g + "steps"));
  // The step in use when the checkpoint was written (a caller that sub-steps may have
  // rounded it); a deliberate change of the configured step is kept, with a warning.
  const double dt = in.read_scalar(g + "time_step");
  if (std::abs(dt - settings_.time_step) <= 1e-9 * settings_.time_step) {
    settings_.time_step = dt;
  } else {
    log::warning(settings_.name + ": the checkpoint was written with time step " + format_number(dt) +
                 " s, this run uses " + format_number(settings_.time_step) + " s: the continuation is not bit-for-bit");
  }
  skin_ = in.read_scalar(g + "skin");
  t_ref_ = in.read_scalar(g + "t_ref");
  builds_since_sort_ = static_cast<long>(in.read_int(g + "builds_since_sort"));
  times_.builds = static_cast<long>(in.read_int(g + "builds"));
  const auto xr = in.read_vec3s(g + "x_ref");
  if (xr.size() != store_.size()) throw InputError(where, "checkpoint dataset '" + g + "x_ref' has the wrong size");
  x_ref_.resize(xr.size());
  for (std::size_t i = 0; i < xr.size(); ++i) x_ref_[i] = Vec3(xr[i]);
  HistoryTable tables[2];
  read_table(in, g + "pair_history", s, tables[0]);
  read_table(in, g + "wall_history", s, tables[1]);
  const auto stored_fields = in.has(g + "contact_fields") ? in.children(g + "contact_fields") : std::vector<std::string>{};
  for (const auto& name : stored_fields)
    if (!find_contact_field(name))
      throw InputError(where, "the checkpoint holds the contact field '" + name +
                                  "', which no module of this flowsheet uses");
  for (auto& field : contact_fields_) {
    const std::string fg = g + "contact_fields/" + field.name;
    if (!in.has(fg)) throw InputError(where, "checkpoint lacks the contact field '" + field.name + "'");
    const auto c = static_cast<std::size_t>(in.read_int(fg + "/components"));
    if (c != field.components)
      throw InputError(where, "checkpoint contact field '" + field.name + "' has " + std::to_string(c) +
                                  " components, this flowsheet's " + std::to_string(field.components));
    read_table(in, fg, c, field.carried);
  }
  const auto cstat = in.read_doubles(g + "contact_statistics");
  if (cstat.size() != 6) throw InputError(where, "checkpoint dataset '" + g + "contact_statistics' is malformed");
  stats_ = ContactStatistics{static_cast<std::size_t>(cstat[0]), cstat[1], cstat[2], cstat[3], cstat[4], cstat[5]};
  lost_total_ = static_cast<std::size_t>(in.read_int(g + "lost_total"));
  lost_.clear();
  const auto lid = in.read_ints(g + "lost/id");
  const auto lt = in.read_doubles(g + "lost/time");
  const auto lx = in.read_vec3s(g + "lost/position");
  for (std::size_t k = 0; k < lid.size() && k < lt.size() && k < lx.size(); ++k) {
    LostParticle p;
    p.id = lid[k];
    p.time = lt[k];
    p.position = Vec3(lx[k]);
    lost_.push_back(p);
  }
  // The lists exactly as the interrupted run built them: from the positions and wall
  // poses of its last build, without removing or re-sorting anything.
  for (auto& w : walls_) w->move_to(t_ref_);
  build_lists(x_ref_, true);
  for (auto& w : walls_) w->move_to(time_);
  apply_history(tables[0], tables[1], false);
  apply_contact_fields();
  pack();
  partition();
  forces_valid_ = true;
}

}  // namespace xdem::dem
