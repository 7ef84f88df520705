#include "dem/drum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/system_internal.hpp"

namespace xdem::dem {
namespace {

std::string num(double v) { return detail::format_number(v); }

// The unit vectors across the axis that the lifters' angles are measured from (the same
// as a cylinder's output mesh uses: any vector perpendicular to the axis).
void frame(const Vec3& a, Vec3& u, Vec3& v) {
  const Vec3 t = std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  u = normalized(cross(a, t));
  v = cross(a, u);
}

void check_geometry(const DrumSpec& d) {
  if (!(d.radius > 0.0)) throw DrumError("radius", "the drum's radius must be positive");
  if (!(d.length > 0.0)) throw DrumError("length", "the drum's length must be positive");
  if (!(norm(d.axis) > 0.0)) throw DrumError("axis", "the drum's axis must not be zero");
  for (const auto& [key, r] : {std::pair{"inlet.opening", d.inlet_opening}, std::pair{"outlet.opening", d.outlet_opening}})
    if (!(r >= 0.0) || r > d.radius)
      throw DrumError(key, "the opening's radius " + num(r) + " m must lie between 0 (closed) and the drum's radius " +
                               num(d.radius) + " m (open end)");
  const DrumLifters& l = d.lifters;
  if (l.count < 0) throw DrumError("lifters.count", "the number of lifters must not be negative");
  if (l.count == 0 || l.mesh) return;
  if (!(l.height > 0.0)) throw DrumError("lifters.height", "the lifters' height must be positive");
  if (l.height >= d.radius)
    throw DrumError("lifters.height", "lifters of height " + num(l.height) + " m reach across the axis of a drum of radius " +
                                          num(d.radius) + " m: they must be lower than the radius");
  if (!(l.thickness >= 0.0) || l.thickness >= 2.0 * l.height)
    throw DrumError("lifters.thickness", "the lifters' thickness " + num(l.thickness) +
                                             " m must lie between 0 (thin plates) and twice their height");
  if (l.s1 > l.s0 && (l.s0 < 0.0 || l.s1 > d.length))
    throw DrumError("lifters.length", "the lifters' axial range [" + num(l.s0) + ", " + num(l.s1) +
                                          "] m runs beyond the drum [0, " + num(d.length) + "] m");
  if (l.count >= 2) {
    const double gap = 2.0 * (d.radius - l.height) * std::sin(std::numbers::pi / l.count) - l.thickness;
    if (!(gap > 0.0))
      throw DrumError("lifters.count", std::to_string(l.count) + " lifters of height " + num(l.height) +
                                           " m and thickness " + num(l.thickness) +
                                           " m intersect each other at their tips (gap " + num(gap) + " m)");
  }
}

// The lifters of an STL file: every vertex inside the shell and between the end plates.
void check_mesh(const DrumSpec& d, const Vec3& a) {
  const SurfaceMesh& m = *d.lifters.mesh;
  const double tol = 1e-9 * std::max(d.radius, d.length);
  for (std::size_t k = 0; k < m.points.size(); ++k) {
    const Vec3 w = m.points[k] - d.point;
    const double s = dot(w, a), rho = norm(w - s * a);
    if (rho > d.radius + tol || s < -tol || s > d.length + tol)
      throw DrumError("lifters.file", "the lifters intersect the shell: vertex " + std::to_string(k) + " at (" +
                                          num(m.points[k].x) + ", " + num(m.points[k].y) + ", " + num(m.points[k].z) +
                                          ") m lies " + num(rho) + " m from the axis at axial position " + num(s) +
                                          " m, outside the drum (radius " + num(d.radius) + " m, length " +
                                          num(d.length) + " m)");
  }
}

}  // namespace

std::vector<std::unique_ptr<Wall>> drum_walls(const DrumSpec& d) {
  check_geometry(d);
  const Vec3 a = normalized(d.axis);
  if (d.lifters.mesh) check_mesh(d, a);
  std::vector<std::unique_ptr<Wall>> w;
  w.push_back(std::make_unique<CylinderWall>(d.point, a, d.radius, CylinderSide::Inside, 0.0, d.length));
  if (d.inlet_opening < d.radius) w.push_back(std::make_unique<AnnulusWall>(d.point, a, d.inlet_opening, d.radius));
  if (d.outlet_opening < d.radius)
    w.push_back(std::make_unique<AnnulusWall>(d.point + d.length * a, a, d.outlet_opening, d.radius));
  const DrumLifters& l = d.lifters;
  if (l.mesh) {
    w.push_back(std::make_unique<MeshWall>(*l.mesh));
  } else if (l.count > 0) {
    const double s0 = l.s1 > l.s0 ? l.s0 : 0.0, s1 = l.s1 > l.s0 ? l.s1 : d.length;
    const double t2 = 0.5 * l.thickness;
    // Each flight is the rectangle whose slab of half-thickness t/2 stands on the shell
    // and reaches height h inwards: radial range [R - h + t/2, R], axial [s0 + t/2, s1 - t/2].
    const double half_axial = 0.5 * (s1 - s0) - t2, half_radial = 0.5 * (l.height - t2);
    if (!(half_axial > 0.0))
      throw DrumError("lifters.thickness", "lifters of thickness " + num(l.thickness) + " m do not fit the axial range " +
                                               num(s1 - s0) + " m");
    Vec3 u, v;
    frame(a, u, v);
    for (int k = 0; k < l.count; ++k) {
      const double phi = l.phase + 2.0 * std::numbers::pi * k / l.count;
      const Vec3 er = std::cos(phi) * u + std::sin(phi) * v;
      const Vec3 centre = d.point + (0.5 * (s0 + s1)) * a + (d.radius - half_radial) * er;
      w.push_back(std::make_unique<RectangleWall>(centre, cross(a, er), a, half_axial, half_radial, l.thickness));
    }
  }
  WallMotion motion;
  motion.angular_velocity = d.speed * a;
  motion.centre = d.point;
  for (auto& wall : w)
    if (motion.moving()) wall->set_motion(motion);
  return w;
}

void check_drum_particles(const DrumSpec& d, double largest) {
  if (d.outlet_opening > 0.0 && d.outlet_opening < d.radius && largest >= 2.0 * d.outlet_opening)
    throw DrumError("outlet.opening", "particles of up to " + num(largest) + " m do not pass the outlet opening of " +
                                          num(2.0 * d.outlet_opening) + " m diameter");
  const DrumLifters& l = d.lifters;
  if (l.mesh || l.count < 2) return;
  const double gap = 2.0 * (d.radius - l.height) * std::sin(std::numbers::pi / l.count) - l.thickness;
  if (largest >= gap)
    throw DrumError("lifters.count", "particles of up to " + num(largest) + " m do not fit between the lifters (" +
                                         num(gap) + " m between neighbouring tips)");
}

void drum_bounds(const DrumSpec& d, double beyond, Vec3& lo, Vec3& hi) {
  // The box of the mantle, lengthened past the outlet.
  CylinderWall(d.point, normalized(d.axis), d.radius, CylinderSide::Inside, 0.0, d.length + beyond).bounds_local(0, lo, hi);
}

Vec3 inclined_axis(const Vec3& axis, double inclination, const Vec3& gravity) {
  if (!(norm(gravity) > 0.0)) throw DrumError("inclination", "an inclination is a tilt against gravity, and there is none");
  const Vec3 a = normalized(axis), up = (-1.0 / norm(gravity)) * gravity;
  if (std::abs(dot(a, up)) > 1e-9)
    throw DrumError("axis", "with 'inclination' the axis gives the horizontal direction towards the outlet, but this one "
                            "is tilted against gravity; give the tilt either in the axis or as the inclination");
  return std::cos(inclination) * a - std::sin(inclination) * up;
}

}  // namespace xdem::dem
