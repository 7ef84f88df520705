// Filling a DEM system with particles: random non-overlapping packing in a region (random
// sequential addition: candidate centres drawn uniformly, a candidate that overlaps a
// particle already there is rejected; the sphere lies entirely inside the region, like
// LIGGGHTS' insert/pack with all_in), a simple cubic lattice, and diameters drawn from a
// size distribution: constant, uniform, normal or log-normal (both truncated to
// [min, max], by number) or discrete (diameters with number fractions). Drawing uses the
// project's own xoshiro256** generator and transforms (never std::*_distribution, whose
// output differs between standard libraries), so a seed gives the same packing
// everywhere and the generator state goes into checkpoints.
//
//   insertion:
//     - {type: random, count: 20000, region: {min: [0.002, 0.002, 0.002], max: [0.098, 0.098, 0.198]},
//        diameter: {distribution: constant, value: 3 mm}, material: glass, seed: 1}
//     - {type: lattice, region: {...}, spacing: 3.3 mm, diameter: {distribution: normal, mean: 3 mm, std: 0.2 mm,
//        min: 2.5 mm, max: 3.5 mm}, material: glass}
//     - {type: list, positions: [[0, 0, 0.01]], velocities: [[0, 0, -1]], diameter: {...}, material: glass}
//     - {type: inflow, region: {...}, rate: 2000 1/s, ...}   # particles/bed: insert_random() every few steps
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace xdem::dem {

class System;

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 1);
  std::uint64_t next();
  double uniform();                 // [0, 1), 53 random bits
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  double normal();                  // standard normal (Box-Muller, both values used)
  std::array<std::uint64_t, 4> state() const { return s_; }
  void set_state(const std::array<std::uint64_t, 4>& s) { s_ = s; spare_valid_ = false; }

 private:
  std::array<std::uint64_t, 4> s_{};
  double spare_ = 0.0;
  bool spare_valid_ = false;
};

enum class SizeDistributionKind { Constant, Uniform, Normal, LogNormal, Discrete };

struct SizeDistribution {
  SizeDistributionKind kind = SizeDistributionKind::Constant;
  double value = 0.0;             // constant: the diameter, m
  double mean = 0.0, std = 0.0;   // normal, log-normal: mean and standard deviation of the diameter, m
  double min = 0.0, max = 0.0;    // uniform: the range; normal, log-normal: truncation (0 = none)
  std::vector<double> diameters;  // discrete
  std::vector<double> fractions;  // discrete: number fractions (normalised on use)

  // Throws std::invalid_argument naming the defect.
  void check() const;
  double sample(Rng& rng) const;   // a diameter, m
  double largest() const;          // the largest diameter it can give
};

struct Region {
  enum class Shape { Box, Cylinder } shape = Shape::Box;
  Vec3 lo, hi;                 // box
  Vec3 point, axis{0, 0, 1};   // cylinder: axis line, radius, axial range from `point`
  double radius = 0.0, s0 = 0.0, s1 = 0.0;
  // Whether a sphere of radius r at c lies entirely inside.
  bool holds(const Vec3& c, double r) const;
  // A uniformly distributed centre for which a sphere of radius r may fit.
  Vec3 sample(Rng& rng, double r) const;
  double volume() const;
};

struct InsertionSpec {
  SizeDistribution diameter;
  int material = 0;
  Vec3 velocity;
  Vec3 angular_velocity;
};

// Random non-overlapping insertion of up to `count` particles into `region`, avoiding the
// particles already in the system and its walls at their current pose. Gives up after `attempts_per_particle` failed
// candidates in a row; returns the number inserted (the caller reports a shortfall).
std::size_t insert_random(System& system, const Region& region, std::size_t count, const InsertionSpec& spec,
                          Rng& rng, std::size_t attempts_per_particle = 1000);

// A simple cubic lattice of centres `spacing` apart filling the region (spheres entirely
// inside), at most `count` (0 = as many as fit). Spacing below the largest diameter
// throws std::invalid_argument. Returns the number inserted.
std::size_t insert_lattice(System& system, const Region& region, double spacing, std::size_t count,
                           const InsertionSpec& spec, Rng& rng);

}  // namespace xdem::dem
