#include "dem/insertion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

#include "dem/system.hpp"

namespace xdem::dem {
namespace {

// One particle of an insertion at centre c with the spec's motion and material.
void add_inserted(System& system, const InsertionSpec& spec, const Vec3& c, double radius, double density) {
  ParticleSpec p;
  p.position = c;
  p.velocity = spec.velocity;
  p.angular_velocity = spec.angular_velocity;
  p.radius = radius;
  p.density = density;
  p.material = spec.material;
  system.add_particle(p);
}

// Whether a sphere at c would overlap a wall at its current pose (a rotating lifter
// sweeping an inflow region): the same test as the check of the start state.
bool overlaps_wall(const System& system, const Vec3& c, double radius) {
  WallProximity prox;
  for (std::size_t w = 0; w < system.wall_count(); ++w) {
    const Wall& wall = system.wall(w);
    for (std::size_t e = 0; e < wall.elements(); ++e)
      if (wall.nearest(e, c, prox) && radius - prox.distance > 1e-9 * radius && prox.distance > -radius) return true;
  }
  return false;
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// A hash grid over the particles for overlap checks during insertion.
class OverlapGrid {
 public:
  explicit OverlapGrid(double cell) : cell_(cell), inv_(1.0 / cell) {}
  void add(const Vec3& c, double r) {
    centres_.push_back(c);
    radii_.push_back(r);
    cells_[key(c)].push_back(centres_.size() - 1);
  }
  bool overlaps(const Vec3& c, double r) const {
    const auto ix = index(c.x), iy = index(c.y), iz = index(c.z);
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(pack(ix + dx, iy + dy, iz + dz));
          if (it == cells_.end()) continue;
          for (std::size_t k : it->second) {
            const double reach = r + radii_[k];
            if (norm2(c - centres_[k]) < reach * reach) return true;
          }
        }
    return false;
  }

 private:
  std::int64_t index(double v) const { return static_cast<std::int64_t>(std::floor(v * inv_)); }
  static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    return (static_cast<std::uint64_t>(x & 0x1fffff) << 42) | (static_cast<std::uint64_t>(y & 0x1fffff) << 21) |
           static_cast<std::uint64_t>(z & 0x1fffff);
  }
  std::uint64_t key(const Vec3& c) const { return pack(index(c.x), index(c.y), index(c.z)); }
  double cell_, inv_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

double system_max_radius(const System& s) {
  double r = 0.0;
  for (double ri : s.particles().radius()) r = std::max(r, ri);
  return r;
}

}  // namespace

// ---------------------------------------------------------------- Rng

Rng::Rng(std::uint64_t seed) {
  std::uint64_t x = seed;
  for (auto& s : s_) s = splitmix64(x);
}

std::uint64_t Rng::next() {
  // xoshiro256** (Blackman & Vigna 2018).
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Rng::normal() {
  if (spare_valid_) {
    spare_valid_ = false;
    return spare_;
  }
  double u1 = uniform();
  while (u1 <= 0.0) u1 = uniform();
  const double u2 = uniform();
  const double rad = std::sqrt(-2.0 * std::log(u1));
  spare_ = rad * std::sin(2.0 * std::numbers::pi * u2);
  spare_valid_ = true;
  return rad * std::cos(2.0 * std::numbers::pi * u2);
}

// ---------------------------------------------------------------- sizes

void SizeDistribution::check() const {
  switch (kind) {
    case SizeDistributionKind::Constant:
      if (!(value > 0.0)) throw std::invalid_argument("a constant diameter must be positive");
      break;
    case SizeDistributionKind::Uniform:
      if (!(min > 0.0 && max >= min)) throw std::invalid_argument("a uniform distribution needs 0 < min <= max");
      break;
    case SizeDistributionKind::Normal:
    case SizeDistributionKind::LogNormal:
      if (!(mean > 0.0 && std >= 0.0)) throw std::invalid_argument("the distribution needs mean > 0 and std >= 0");
      if (min < 0.0 || (max > 0.0 && max < min)) throw std::invalid_argument("the truncation needs 0 <= min <= max");
      if (max > 0.0 && (mean < min || mean > max))
        throw std::invalid_argument("the mean diameter lies outside the truncation [min, max]");
      if (kind == SizeDistributionKind::Normal && !(max > 0.0) && std > 0.25 * mean)
        throw std::invalid_argument("a normal distribution with std > mean/4 needs min and max (it would give diameters near zero)");
      break;
    case SizeDistributionKind::Discrete:
      if (diameters.empty() || diameters.size() != fractions.size())
        throw std::invalid_argument("a discrete distribution needs as many fractions as diameters");
      for (double d : diameters)
        if (!(d > 0.0)) throw std::invalid_argument("discrete diameters must be positive");
      double sum = 0.0;
      for (double f : fractions) {
        if (!(f >= 0.0)) throw std::invalid_argument("discrete fractions must not be negative");
        sum += f;
      }
      if (!(sum > 0.0)) throw std::invalid_argument("discrete fractions must not all be zero");
      break;
  }
}

double SizeDistribution::sample(Rng& rng) const {
  switch (kind) {
    case SizeDistributionKind::Constant: return value;
    case SizeDistributionKind::Uniform: return rng.uniform(min, max);
    case SizeDistributionKind::Normal:
    case SizeDistributionKind::LogNormal: {
      // Log-normal by the mean and std of the diameter: s^2 = ln(1 + (std/mean)^2), mu = ln(mean) - s^2/2.
      const double s2 = std::log(1.0 + (std / mean) * (std / mean));
      const double mu = std::log(mean) - 0.5 * s2;
      const double lo = min > 0.0 ? min : 0.0, hi = max > 0.0 ? max : INFINITY;
      for (int attempt = 0; attempt < 100000; ++attempt) {
        const double z = rng.normal();
        const double d = kind == SizeDistributionKind::Normal ? mean + std * z : std::exp(mu + std::sqrt(s2) * z);
        if (d > 0.0 && d >= lo && d <= hi) return d;
      }
      return mean;
    }
    case SizeDistributionKind::Discrete: {
      double sum = 0.0;
      for (double f : fractions) sum += f;
      double u = rng.uniform() * sum;
      for (std::size_t k = 0; k < diameters.size(); ++k) {
        if (u < fractions[k]) return diameters[k];
        u -= fractions[k];
      }
      return diameters.back();
    }
  }
  return value;
}

double SizeDistribution::largest() const {
  switch (kind) {
    case SizeDistributionKind::Constant: return value;
    case SizeDistributionKind::Uniform: return max;
    case SizeDistributionKind::Normal: return max > 0.0 ? max : mean + 6.0 * std;
    case SizeDistributionKind::LogNormal: {
      if (max > 0.0) return max;
      const double s2 = std::log(1.0 + (std / mean) * (std / mean));
      return std::exp(std::log(mean) - 0.5 * s2 + 6.0 * std::sqrt(s2));
    }
    case SizeDistributionKind::Discrete: return *std::max_element(diameters.begin(), diameters.end());
  }
  return value;
}

// ---------------------------------------------------------------- regions

bool Region::holds(const Vec3& c, double r) const {
  if (shape == Shape::Box)
    return c.x - r >= lo.x && c.x + r <= hi.x && c.y - r >= lo.y && c.y + r <= hi.y && c.z - r >= lo.z &&
           c.z + r <= hi.z;
  const Vec3 a = normalized(axis);
  const Vec3 w = c - point;
  const double s = dot(w, a);
  return s - r >= s0 && s + r <= s1 && norm(w - s * a) + r <= radius;
}

Vec3 Region::sample(Rng& rng, double r) const {
  if (shape == Shape::Box)
    return {rng.uniform(lo.x + r, hi.x - r), rng.uniform(lo.y + r, hi.y - r), rng.uniform(lo.z + r, hi.z - r)};
  const Vec3 a = normalized(axis);
  const Vec3 t = std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalized(cross(a, t)), v = cross(a, u);
  const double rr = radius - r;
  const double rho = rr * std::sqrt(rng.uniform());  // uniform over the disc
  const double phi = 2.0 * std::numbers::pi * rng.uniform();
  const double s = rng.uniform(s0 + r, s1 - r);
  return point + s * a + (rho * std::cos(phi)) * u + (rho * std::sin(phi)) * v;
}

double Region::volume() const {
  if (shape == Shape::Box) return (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z);
  return std::numbers::pi * radius * radius * (s1 - s0);
}

// ---------------------------------------------------------------- insertion

std::size_t insert_random(System& system, const Region& region, std::size_t count, const InsertionSpec& spec,
                          Rng& rng, std::size_t attempts_per_particle) {
  spec.diameter.check();
  const double density = system.materials()[static_cast<std::size_t>(spec.material)].density;
  const double rmax = std::max(0.5 * spec.diameter.largest(), system_max_radius(system));
  OverlapGrid grid(2.0 * rmax);
  const auto x = system.particles().position();
  const auto r = system.particles().radius();
  for (std::size_t i = 0; i < system.particles().size(); ++i) grid.add(x[i], r[i]);
  std::size_t inserted = 0;
  while (inserted < count) {
    const double radius = 0.5 * spec.diameter.sample(rng);
    bool placed = false;
    for (std::size_t attempt = 0; attempt < attempts_per_particle; ++attempt) {
      const Vec3 c = region.sample(rng, radius);
      if (!region.holds(c, radius) || grid.overlaps(c, radius) || overlaps_wall(system, c, radius)) continue;
      add_inserted(system, spec, c, radius, density);
      grid.add(c, radius);
      placed = true;
      break;
    }
    if (!placed) break;
    ++inserted;
  }
  return inserted;
}

std::size_t insert_lattice(System& system, const Region& region, double spacing, std::size_t count,
                           const InsertionSpec& spec, Rng& rng) {
  spec.diameter.check();
  if (!(spacing >= spec.diameter.largest()))
    throw std::invalid_argument("the lattice spacing is smaller than the largest diameter");
  const double density = system.materials()[static_cast<std::size_t>(spec.material)].density;
  Vec3 lo = region.lo, hi = region.hi;
  if (region.shape == Region::Shape::Cylinder) {
    const double e = region.radius + std::max(std::abs(region.s0), std::abs(region.s1));
    lo = region.point - Vec3{e, e, e};
    hi = region.point + Vec3{e, e, e};
  }
  const double half = 0.5 * spacing;
  std::size_t inserted = 0;
  for (double z = lo.z + half; z <= hi.z - half + 1e-12 * spacing; z += spacing)
    for (double y = lo.y + half; y <= hi.y - half + 1e-12 * spacing; y += spacing)
      for (double xx = lo.x + half; xx <= hi.x - half + 1e-12 * spacing; xx += spacing) {
        if (count > 0 && inserted >= count) return inserted;
        const double radius = 0.5 * spec.diameter.sample(rng);
        const Vec3 c{xx, y, z};
        if (!region.holds(c, radius)) continue;
        add_inserted(system, spec, c, radius, density);
        ++inserted;
      }
  return inserted;
}

}  // namespace xdem::dem
