// The check every process that keeps its state in the host's InteriorState passes: a
// batch of particles of different sizes and temperatures, re-sorted, thinned and refilled
// mid-run (InteriorBatch::select, append), continues each particle bit for bit as the
// undisturbed batch does (a newcomer as the same particle alone in a fresh batch), and a
// saved host restored into a new one continues bit for bit.
#pragma once

#include <catch2/catch.hpp>

#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "support/interior_rig.hpp"

namespace xdem::test {

// Builds a rig whose particle p has radius radii[p] and temperature temperatures[p], with
// its surroundings and process.
using MakeRig = std::function<std::unique_ptr<InteriorRig>(const std::vector<double>& radii,
                                                           const std::vector<double>& temperatures)>;

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Particle p of rig a and particle q of rig b hold the same bits: temperatures, radius,
// surface temperature, every state field, every probe, and what they released last step.
inline bool same_particle(InteriorRig& a, std::size_t p, InteriorRig& b, std::size_t q) {
  bool same = true;
  auto check = [&](double x, double y, const std::string& what) {
    if (same_bits(x, y)) return;
    UNSCOPED_INFO(what << ": " << x << " vs " << y);
    same = false;
  };
  for (std::size_t i = 0; i < a.heat.cells(); ++i)
    check(a.heat.temperature()[a.heat.index(p, i)], b.heat.temperature()[b.heat.index(q, i)], "temperature");
  check(a.heat.radius()[p], b.heat.radius()[q], "radius");
  check(a.heat.surface_temperature()[p], b.heat.surface_temperature()[q], "surface temperature");
  auto& sa = a.interior.state();
  auto& sb = b.interior.state();
  REQUIRE(sa.field_count() == sb.field_count());
  for (particle::InteriorState::Id f = 0; f < sa.field_count(); ++f) {
    if (sa.extent(f) == particle::StateExtent::Batch) continue;
    const auto x = sa.of_particle(f, p), y = sb.of_particle(f, q);
    for (std::size_t k = 0; k < x.size(); ++k) check(x[k], y[k], sa.name(f));
  }
  for (const auto& probe : a.process->probes()) check(a.probe(probe.name, p), b.probe(probe.name, q), probe.name);
  check(a.released().heat[p], b.released().heat[q], "released heat");
  for (const auto& [species, m] : a.released().mass) {
    const auto it = b.released().mass.find(species);
    check(m[p], it == b.released().mass.end() ? 0.0 : it->second[q], "released " + species);
  }
  return same;
}

// Sets particle p (appended) to the initial state of radius R at T, in the surroundings
// particle 0 of the rig has.
inline void set_newcomer(InteriorRig& rig, std::size_t p, double R, double T) {
  auto& h = rig.heat;
  auto& env = rig.env;
  h.radius()[p] = R;
  for (std::size_t i = 0; i < h.cells(); ++i) h.temperature()[h.index(p, i)] = T;
  h.emissivity()[p] = h.emissivity()[0];
  h.radiation_temperature()[p] = h.radiation_temperature()[0];
  h.heat_transfer_coefficient()[p] = h.heat_transfer_coefficient()[0];
  h.ambient_temperature()[p] = h.ambient_temperature()[0];
  if (!env.temperature.empty()) {
    for (auto* v : {&env.temperature, &env.pressure, &env.speed, &env.alpha, &env.radiation_temperature}) (*v)[p] = (*v)[0];
    const std::size_t S = env.species.size();
    for (std::size_t s = 0; s < S; ++s) env.mole_fraction[p * S + s] = env.mole_fraction[s];
  }
  h.update_outputs();
}

// Four particles stepped 2 n steps of dt undisturbed, against the same four re-sorted
// after n steps with one removed and a newcomer (radii[0], temperatures[0]) added; and a
// host saved after n steps (of the re-sorted batch) restored into one built anew.
inline void check_follows_particles(const MakeRig& make, const std::vector<double>& radii,
                                    const std::vector<double>& temperatures, int n, double dt) {
  REQUIRE(radii.size() == 4);
  auto all = make(radii, temperatures);
  for (int k = 0; k < 2 * n; ++k) all->step(dt);

  auto moved = make(radii, temperatures);
  for (int k = 0; k < n; ++k) moved->step(dt);
  const std::vector<std::size_t> order{3, 1, 0};  // particle 2 leaves
  moved->interior.select(order);
  REQUIRE(moved->interior.size() == 3);
  moved->interior.append(1);
  REQUIRE(moved->interior.size() == 4);
  set_newcomer(*moved, 3, radii[0], temperatures[0]);
  const auto saved = moved->interior.save();
  const double t_saved = moved->time;
  for (int k = 0; k < n; ++k) moved->step(dt);

  auto fresh = make({radii[0]}, {temperatures[0]});
  for (int k = 0; k < n; ++k) fresh->step(dt);
  CHECK(same_particle(*moved, 0, *all, 3));
  CHECK(same_particle(*moved, 1, *all, 1));
  CHECK(same_particle(*moved, 2, *all, 0));
  CHECK(same_particle(*moved, 3, *fresh, 0));

  // A checkpoint of the re-sorted, refilled batch restored into a host built for the
  // original four continues bit for bit.
  auto resumed = make(radii, temperatures);
  resumed->interior.restore(saved);
  resumed->env = moved->env;  // the surroundings come from the host's connections, not the checkpoint
  resumed->time = t_saved;
  for (int k = 0; k < n; ++k) resumed->step(dt);
  for (std::size_t p = 0; p < 4; ++p) CHECK(same_particle(*moved, p, *resumed, p));
  CHECK(moved->interior.save() == resumed->interior.save());
}

}  // namespace xdem::test
