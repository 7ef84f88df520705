// dem::System: construction, particles and walls, the clock, the first evaluation.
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
#include "dem/contact_batch.hpp"  // System owns the batches: its destructor needs the type

namespace xdem::dem {
using namespace detail;

System::System(MaterialTable materials, ContactSettings contact, SystemSettings settings)
    : materials_(std::move(materials)),
      model_(contact, materials_),
      settings_(std::move(settings)),
      graph_(model_.history_size()) {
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
  if (insertion_time_)  // everything there before the first step was inserted at the start
    for (double& t0 : store_.field(*insertion_time_)) t0 = t;
}

void System::add_discharge(const DischargePlane& plane) {
  const double n = norm(plane.normal);
  if (!(n > 0.0) || !std::isfinite(n)) throw std::invalid_argument("a discharge plane needs a nonzero normal");
  discharge_.push_back({plane.point, (1.0 / n) * plane.normal});
  if (!insertion_time_) {
    insertion_time_ = store_.add_field("insertion_time", 1, time_);
    for (double& t0 : store_.field(*insertion_time_)) t0 = time_;
  }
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
  const std::size_t i = store_.add(p);
  if (insertion_time_) store_.field(*insertion_time_)[i] = time_;
  return i;
}

std::size_t System::add_wall(std::unique_ptr<Wall> wall) {
  if (!wall) throw std::invalid_argument("null wall");
  if (wall->material < 0 || static_cast<std::size_t>(wall->material) >= materials_.size())
    throw std::invalid_argument("wall material index out of range");
  graph_.add_wall(wall->elements());
  wall->move_to(time_);
  walls_.push_back(std::move(wall));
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

}  // namespace xdem::dem
