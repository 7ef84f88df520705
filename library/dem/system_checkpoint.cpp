// dem::System: save and restore through core/state_archive.hpp, for a bit-for-bit restart.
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

namespace xdem::dem {
using namespace detail;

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
  graph_.save(out, group, store_.id());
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
  if (!discharge_.empty()) {
    std::vector<std::int64_t> id;
    std::vector<double> inserted, t, mass, radius;
    std::vector<StateVec3> x;
    for (const auto& p : discharged_) {
      id.push_back(p.id);
      inserted.push_back(p.inserted);
      t.push_back(p.time);
      mass.push_back(p.mass);
      radius.push_back(p.radius);
      x.push_back(p.position.array());
    }
    out.write(g + "discharged/id", id);
    out.write(g + "discharged/inserted", inserted);
    out.write(g + "discharged/time", t);
    out.write(g + "discharged/mass", mass);
    out.write(g + "discharged/radius", radius);
    out.write(g + "discharged/position", x);
  }
}

void System::restore(const StateReader& in, const std::string& group) {
  const std::string g = group + "/";
  const SourceLocation where{in.path(), 0, 0};
  // The contacts first: a checkpoint of another contact model or other contact fields is
  // refused before anything of this run is overwritten. They wait, keyed by ids, for
  // the lists rebuilt below.
  graph_.read(in, group, model_.describe());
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
  discharged_.clear();
  if (!discharge_.empty()) {
    const auto id = in.read_ints(g + "discharged/id");
    const auto inserted = in.read_doubles(g + "discharged/inserted");
    const auto t = in.read_doubles(g + "discharged/time");
    const auto mass = in.read_doubles(g + "discharged/mass");
    const auto radius = in.read_doubles(g + "discharged/radius");
    const auto x = in.read_vec3s(g + "discharged/position");
    const std::size_t n = id.size();
    if (inserted.size() != n || t.size() != n || mass.size() != n || radius.size() != n || x.size() != n)
      throw InputError(where, "checkpoint datasets '" + g + "discharged/*' differ in length");
    for (std::size_t k = 0; k < n; ++k) discharged_.push_back({id[k], inserted[k], t[k], mass[k], radius[k], Vec3(x[k])});
  }
  // The lists exactly as the interrupted run built them: from the positions and wall
  // poses of its last build, without removing or re-sorting anything.
  for (auto& w : walls_) w->move_to(t_ref_);
  build_lists(x_ref_, true);
  for (auto& w : walls_) w->move_to(time_);
  graph_.apply_by_ids(store_.id(), x_ref_, store_.radius(), false);
  pack();
  partition();
  forces_valid_ = true;
}

}  // namespace xdem::dem
