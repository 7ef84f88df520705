// dem::System: when and how the contact graph (contact_graph.hpp) is rebuilt: the
// displacement bound of moving walls, removing lost particles and re-sorting along the
// curve between keying the contacts by ids and putting them back, the positions of the
// last build and the packed spheres of the force loop.
#include <algorithm>
#include <span>
#include <utility>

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

void System::build_lists(std::span<const Vec3> x, bool bin) {
  const auto r = store_.radius();
  double rmax = 0.0;
  for (double ri : r) rmax = std::max(rmax, ri);
  // The default skin follows the particles, so it is fixed at the first build that has some.
  if (skin_ == 0.0) skin_ = settings_.skin > 0.0 ? settings_.skin : 0.2 * rmax;
  const double skin = skin_ > 0.0 ? skin_ : 1e-3;  // no particles yet: any positive value will do
  const int threads = wanted_threads(store_.size());
  if (bin) grid_.build(x, 2.0 * rmax + skin);
  graph_.build(grid_, x, r, skin, threads, walls_);
}

void System::rebuild(bool allow_changes) {
  const auto t0 = Clock::now();
  graph_.collect_by_ids(store_.id());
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
  graph_.apply_by_ids(store_.id(), store_.position(), store_.radius(), true);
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
  const auto ia = store_.find(id_a), ib = store_.find(id_b);
  // Particles added since the last build are not in the lists yet.
  if (!ia || !ib || graph_.rows() != store_.size()) return {};
  const auto h = graph_.pair_history(static_cast<std::uint32_t>(*ia), static_cast<std::uint32_t>(*ib));
  return {h.begin(), h.end()};
}

std::vector<double> System::wall_history(std::int64_t id, std::size_t wall, std::size_t element) const {
  const auto i = store_.find(id);
  if (!i || graph_.wall_offsets().size() != store_.size() + 1) return {};
  const auto h = graph_.wall_history(static_cast<std::uint32_t>(*i), wall, element);
  return {h.begin(), h.end()};
}

}  // namespace xdem::dem
