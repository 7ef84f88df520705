// Extensive amounts per particle: the heat [J] and the mass of each species [kg] that
// particles hand to a fluid (or take from it, negative) over some time. The totals are the
// sums over the particles, in particle order, so that what a fluid zone deposits cell by
// cell adds up to what the particles released. One type for what processes release in a
// step (particle/process.hpp), what a particle host accumulates between exchanges
// (particle/interior_batch.hpp) and what the `sources` port carries (flowsheet/port.hpp).
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace xdem {

struct ParticleAmounts {
  std::vector<double> heat;                         // J per particle
  std::map<std::string, std::vector<double>> mass;  // kg per species (e.g. "H2O", "H2O(l)"), per particle

  // Zeros for `particles` particles (species seen before keep their entry).
  void reset(std::size_t particles) {
    heat.assign(particles, 0.0);
    for (auto& [_, m] : mass) m.assign(particles, 0.0);
  }
  std::size_t size() const { return heat.size(); }
  void add_heat(std::size_t particle, double joules) { heat[particle] += joules; }
  void add_mass(const std::string& species, std::size_t particle, double kg) {
    auto& m = mass[species];
    if (m.size() != heat.size()) m.assign(heat.size(), 0.0);
    m[particle] += kg;
  }
  double total_heat() const { return sum(heat); }
  double total_mass(const std::string& species) const {  // 0 for a species never seen
    const auto it = mass.find(species);
    return it == mass.end() ? 0.0 : sum(it->second);
  }
  double total_mass() const {  // all species
    double s = 0.0;
    for (const auto& [_, m] : mass) s += sum(m);
    return s;
  }

 private:
  static double sum(const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return s;
  }
};

}  // namespace xdem
