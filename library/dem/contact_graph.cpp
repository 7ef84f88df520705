// dem::ContactGraph (contact_graph.hpp): the lists by index, their values keyed by ids
// across rebuilds and checkpoints.
#include "dem/contact_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/error.hpp"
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

void ContactGraph::add_wall(std::size_t elements) {
  if (wall_elements_ + elements > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("too many wall elements (wall contact keys number them in 32 bits)");
  wall_base_.push_back(static_cast<std::uint32_t>(wall_elements_));
  wall_elements_ += elements;
}

// ------------------------------------------------------------------ lookups by index

std::span<const double> ContactGraph::pair_history(std::uint32_t a, std::uint32_t b) const {
  const std::size_t s = history_size_;
  for (const auto& [i, j] : {std::pair{a, b}, std::pair{b, a}}) {
    if (i >= pairs_.rows()) continue;
    for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k)
      if (pairs_.partners[k] == j) return {pair_hist_.data() + k * s, s};
  }
  return {};
}

std::span<const double> ContactGraph::wall_history(std::uint32_t i, std::size_t wall, std::size_t element) const {
  const std::size_t s = history_size_;
  if (std::size_t{i} + 1 >= wall_offsets_.size()) return {};
  for (std::uint32_t k = wall_offsets_[i]; k < wall_offsets_[i + 1]; ++k)
    if (wall_contacts_[k].wall == wall && wall_contacts_[k].element == element) return {wall_hist_.data() + k * s, s};
  return {};
}

// ------------------------------------------------------------------ fields

ContactGraph::FieldId ContactGraph::add_field(const std::string& name, std::size_t components) {
  if (components == 0) throw std::invalid_argument("contact field '" + name + "' needs at least one component");
  if (auto f = find_field(name)) {
    if (fields_[f->index].components != components)
      throw std::invalid_argument("contact field '" + name + "' exists with " +
                                  std::to_string(fields_[f->index].components) + " components, not " +
                                  std::to_string(components));
    return *f;
  }
  Field field;
  field.name = name;
  field.components = components;
  field.values.assign(pairs_.pairs() * components, 0.0);
  fields_.push_back(std::move(field));
  return FieldId{fields_.size() - 1};
}

std::optional<ContactGraph::FieldId> ContactGraph::find_field(const std::string& name) const {
  for (std::size_t k = 0; k < fields_.size(); ++k)
    if (fields_[k].name == name) return FieldId{k};
  return std::nullopt;
}

// ------------------------------------------------------------------ keyed by ids

void ContactGraph::key_history(std::span<const std::int64_t> id, HistoryTable& pair_table,
                               HistoryTable& wall_table) const {
  const std::size_t s = history_size_;
  std::size_t touching = 0, wall_touching = 0;
  for (std::uint8_t t : pair_touch_) touching += t;
  for (std::uint8_t t : wall_touch_) wall_touching += t;
  pair_table.reset(s, touching);
  wall_table.reset(s, wall_touching);
  if (s == 0) return;
  const std::size_t rows = std::min(pairs_.rows(), id.size());
  for (std::size_t i = 0; i < rows; ++i)
    for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k)
      if (pair_touch_[k] && any_nonzero(&pair_hist_[k * s], s))
        pair_table.insert(pair_key(id[i], id[pairs_.partners[k]]), &pair_hist_[k * s]);
  const std::size_t wrows = wall_offsets_.empty() ? 0 : std::min(wall_offsets_.size() - 1, id.size());
  for (std::size_t i = 0; i < wrows; ++i)
    for (std::uint32_t k = wall_offsets_[i]; k < wall_offsets_[i + 1]; ++k)
      if (wall_touch_[k] && any_nonzero(&wall_hist_[k * s], s)) {
        const auto& c = wall_contacts_[k];
        wall_table.insert(wall_key(id[i], element_base(c.wall) + c.element), &wall_hist_[k * s]);
      }
}

void ContactGraph::key_field(const Field& field, std::span<const std::int64_t> id, HistoryTable& table) const {
  const std::size_t c = field.components;
  std::size_t used = 0;
  for (std::size_t k = 0; k * c < field.values.size(); ++k) used += any_nonzero(&field.values[k * c], c) ? 1 : 0;
  table.reset(c, used);
  if (used == 0 || field.values.size() != pairs_.pairs() * c) return;
  for (std::size_t i = 0; i < std::min(pairs_.rows(), id.size()); ++i)
    for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k)
      if (any_nonzero(&field.values[k * c], c)) table.insert(pair_key(id[i], id[pairs_.partners[k]]), &field.values[k * c]);
}

void ContactGraph::collect_by_ids(std::span<const std::int64_t> id) {
  key_history(id, pair_table_, wall_table_);
  for (auto& field : fields_) key_field(field, id, field.carried);
}

void ContactGraph::apply_by_ids(std::span<const std::int64_t> id, std::span<const Vec3> x,
                                std::span<const double> r, bool only_touching) {
  const std::size_t s = history_size_;
  if (s > 0 && pair_table_.size() > 0)
    for (std::size_t i = 0; i < pairs_.rows(); ++i)
      for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k) {
        const std::uint32_t j = pairs_.partners[k];
        if (only_touching) {
          const double reach = r[i] + r[j];
          if (norm2(x[i] - x[j]) >= reach * reach) continue;
        }
        if (const double* h = pair_table_.find(pair_key(id[i], id[j]))) {
          std::copy(h, h + s, &pair_hist_[k * s]);
          pair_touch_[k] = 1;
        }
      }
  if (s > 0 && wall_table_.size() > 0)
    for (std::size_t i = 0; i + 1 < wall_offsets_.size(); ++i)
      for (std::uint32_t k = wall_offsets_[i]; k < wall_offsets_[i + 1]; ++k) {
        const auto& c = wall_contacts_[k];
        if (const double* h = wall_table_.find(wall_key(id[i], element_base(c.wall) + c.element))) {
          std::copy(h, h + s, &wall_hist_[k * s]);
          wall_touch_[k] = 1;
        }
      }
  for (auto& field : fields_) {
    const std::size_t c = field.components;
    if (field.carried.size() == 0) continue;
    for (std::size_t i = 0; i < pairs_.rows(); ++i)
      for (std::uint32_t k = pairs_.offsets[i]; k < pairs_.offsets[i + 1]; ++k)
        if (const double* v = field.carried.find(pair_key(id[i], id[pairs_.partners[k]])))
          std::copy(v, v + c, &field.values[k * c]);
  }
}

// ------------------------------------------------------------------ building

void ContactGraph::build(const CellGrid& grid, std::span<const Vec3> x, std::span<const double> r, double skin,
                         int threads, std::span<const std::unique_ptr<Wall>> walls) {
  const std::size_t n = x.size();
  double rmax = 0.0;
  for (double ri : r) rmax = std::max(rmax, ri);
  grid.pairs(x, r, skin, pairs_, threads);
  const std::size_t s = history_size_;
  pair_hist_.assign(pairs_.pairs() * s, 0.0);
  pair_touch_.assign(pairs_.pairs(), 0);

  // Wall candidates: particles whose centre is within r + skin of an element.
  std::vector<std::uint32_t>& count = wall_offsets_;
  count.assign(n + 1, 0);
  std::vector<WallCandidate>& found = wall_found_;
  found.clear();
  std::vector<std::uint32_t>& near = wall_near_;
  WallProximity p;
  for (std::size_t wi = 0; wi < walls.size(); ++wi) {
    const Wall& w = *walls[wi];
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
      grid.particles_near_box(lo, hi, rmax + skin, near);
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
  for (auto& field : fields_) field.values.assign(pairs_.pairs() * field.components, 0.0);
}

// ------------------------------------------------------------------ checkpoints

void ContactGraph::save(StateWriter& out, const std::string& group, std::span<const std::int64_t> id) const {
  const std::string g = group + "/";
  HistoryTable pt, wt;
  key_history(id, pt, wt);
  write_table(out, g + "pair_history", pt);
  write_table(out, g + "wall_history", wt);
  out.write_int(g + "history_size", static_cast<std::int64_t>(history_size_));
  for (const auto& field : fields_) {
    HistoryTable table;
    key_field(field, id, table);
    const std::string fg = g + "contact_fields/" + field.name;
    out.write_int(fg + "/components", static_cast<std::int64_t>(field.components));
    write_table(out, fg, table);
  }
}

void ContactGraph::read(const StateReader& in, const std::string& group, const std::string& model) {
  const std::string g = group + "/";
  const SourceLocation where{in.path(), 0, 0};
  const auto s = static_cast<std::size_t>(in.read_int(g + "history_size"));
  if (s != history_size_)
    throw InputError(where, "the checkpoint's contact model keeps " + std::to_string(s) +
                                " history values per contact, this flowsheet's " + model + " keeps " +
                                std::to_string(history_size_));
  read_table(in, g + "pair_history", s, pair_table_);
  read_table(in, g + "wall_history", s, wall_table_);
  const auto stored_fields = in.has(g + "contact_fields") ? in.children(g + "contact_fields") : std::vector<std::string>{};
  for (const auto& name : stored_fields)
    if (!find_field(name))
      throw InputError(where, "the checkpoint holds the contact field '" + name +
                                  "', which no module of this flowsheet uses");
  for (auto& field : fields_) {
    const std::string fg = g + "contact_fields/" + field.name;
    if (!in.has(fg)) throw InputError(where, "checkpoint lacks the contact field '" + field.name + "'");
    const auto c = static_cast<std::size_t>(in.read_int(fg + "/components"));
    if (c != field.components)
      throw InputError(where, "checkpoint contact field '" + field.name + "' has " + std::to_string(c) +
                                  " components, this flowsheet's " + std::to_string(field.components));
    read_table(in, fg, c, field.carried);
  }
}

}  // namespace xdem::dem
