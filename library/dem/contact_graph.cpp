// dem::System: the contact graph, i.e. the neighbour lists of particle pairs and particle-wall
// contacts with the history and named fields each contact carries, rebuilt from the cell
// grid and carried across rebuilds, re-sorting and restarts by particle ids.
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

}  // namespace xdem::dem
