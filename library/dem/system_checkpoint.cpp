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

namespace {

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
