// dem::System: the force evaluation over the contact graph with the compiled kernel of the
// chosen sub-models (contact_force.hpp, contact_batch.hpp), split into per-thread chunks.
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
#include "dem/system.hpp"
#include "dem/system_internal.hpp"
#include "dem/contact_batch.hpp"
#include "dem/contact_force.hpp"

namespace xdem::dem {
using namespace detail;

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

void System::partition() {
  threads_ = wanted_threads(store_.size());
  const std::size_t n = store_.size();
  row_begin_.assign(static_cast<std::size_t>(threads_) + 1, n);
  row_begin_[0] = 0;
  // Balance rows by work: pairs, wall contacts and the particle itself.
  const auto off = graph_.pair_offsets();
  const auto woff = graph_.wall_offsets();
  std::vector<double>& prefix = prefix_;
  prefix.assign(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double work = 2.0 + (off[i + 1] - off[i]) + 2.0 * (woff[i + 1] - woff[i]);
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
  // The graph's arrays as raw pointers, taken once: the loops index them per contact.
  const std::uint32_t* off = graph_.pair_offsets().data();
  const std::uint32_t* partner = graph_.partners().data();
  const PackedSphere* xr = packed_.data();
  double* hist = graph_.pair_history().data();
  std::uint8_t* touch = graph_.pair_touching().data();
  std::uint8_t* wtouch = graph_.wall_touching().data();
  const std::uint32_t* woff = graph_.wall_offsets().data();
  const ContactGraph::WallContact* wc = graph_.wall_contacts().data();
  double* whist = graph_.wall_history().data();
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
        const ContactGraph::WallContact& c = wc[k];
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


void System::compute_forces(bool advance_history, bool loads_set) {
  const auto t0 = Clock::now();
  if (threads_ != wanted_threads(store_.size())) partition();
  with_kernel(model_.settings(), [&]<class K>() {
    if (record_) force_loop<K, true>(advance_history, loads_set);
    else force_loop<K, false>(advance_history, loads_set);
  });
  times_.forces += seconds_since(t0);
}

}  // namespace xdem::dem
