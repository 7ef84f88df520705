#include "dem/walls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace xdem::dem {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec3 unit_or_throw(const Vec3& v, const char* what) {
  const double n = norm(v);
  if (!(n > 0.0) || !std::isfinite(n)) throw std::invalid_argument(std::string(what) + " must be a nonzero vector");
  return (1.0 / n) * v;
}

// Any unit vector perpendicular to n.
Vec3 perpendicular(const Vec3& n) {
  const Vec3 t = std::abs(n.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  return normalized(cross(n, t));
}

Vec3 mul(const std::array<double, 9>& m, const Vec3& v) {
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
          m[6] * v.x + m[7] * v.y + m[8] * v.z};
}
Vec3 mul_transposed(const std::array<double, 9>& m, const Vec3& v) {
  return {m[0] * v.x + m[3] * v.y + m[6] * v.z, m[1] * v.x + m[4] * v.y + m[7] * v.z,
          m[2] * v.x + m[5] * v.y + m[8] * v.z};
}

// Rotation by `angle` about the unit `axis` (Rodrigues' formula).
std::array<double, 9> rotation(const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), k = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  return {c + x * x * k,     x * y * k - z * s, x * z * k + y * s,
          y * x * k + z * s, c + y * y * k,     y * z * k - x * s,
          z * x * k - y * s, z * y * k + x * s, c + z * z * k};
}

double max_corner_distance(const Vec3& c, const Vec3& lo, const Vec3& hi) {
  double d = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner{(k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z};
    d = std::max(d, norm(corner - c));
  }
  return d;
}

// A square of side `size` centred at `c` in the plane with normal n.
WallSurface square(const Vec3& c, const Vec3& n, double size) {
  const Vec3 u = perpendicular(n), v = cross(n, u);
  const double h = 0.5 * size;
  WallSurface m;
  m.points = {c - h * u - h * v, c + h * u - h * v, c + h * u + h * v, c - h * u + h * v};
  m.polygons = {{0, 1, 2, 3}};
  return m;
}

// Half extents along x, y and z of a circle of radius r about the unit axis a.
Vec3 circle_extent(const Vec3& a, double r) {
  return {r * std::sqrt(std::max(0.0, 1.0 - a.x * a.x)), r * std::sqrt(std::max(0.0, 1.0 - a.y * a.y)),
          r * std::sqrt(std::max(0.0, 1.0 - a.z * a.z))};
}

// Whether the line (centre, axis) is the line (p, unit a): a turn about it leaves a shape
// round about that line unchanged. `size` scales the tolerance.
bool same_axis(const Vec3& centre, const Vec3& axis, const Vec3& p, const Vec3& a, double size) {
  if (std::abs(std::abs(dot(axis, a)) - 1.0) > 1e-12) return false;
  const Vec3 w = centre - p;
  return norm(w - dot(w, a) * a) <= 1e-12 * std::max(1.0, size);
}

BoxCorners corners_of(const Vec3& lo, const Vec3& hi) {
  BoxCorners c;
  for (std::size_t k = 0; k < 8; ++k) c[k] = {(k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z};
  return c;
}

}  // namespace

// ---------------------------------------------------------------- Wall (motion)

void Wall::bounds_local(std::size_t, Vec3& lo, Vec3& hi) const {
  lo = {-kInf, -kInf, -kInf};
  hi = {kInf, kInf, kInf};
}

void Wall::set_motion(const WallMotion& m) {
  motion_ = m;
  const double w = norm(m.angular_velocity);
  rotates_ = w > 0.0 && !invariant_under_rotation(m.centre, (1.0 / w) * m.angular_velocity);
  move_to(t_);
}

void Wall::move_to(double t) {
  t_ = t;
  shift_ = motion_.centre + t * motion_.velocity;
  if (rotates_) {
    const double w = norm(motion_.angular_velocity);
    rot_ = rotation((1.0 / w) * motion_.angular_velocity, w * t);
  }
}

Vec3 Wall::to_world(const Vec3& local) const {
  if (!rotates_) return local + t_ * motion_.velocity;
  return shift_ + mul(rot_, local - motion_.centre);
}

Vec3 Wall::to_local(const Vec3& world) const {
  if (!rotates_) return world - t_ * motion_.velocity;
  return motion_.centre + mul_transposed(rot_, world - shift_);
}

bool Wall::nearest(std::size_t e, const Vec3& x, WallProximity& out) const {
  if (!rotates_ && t_ * norm2(motion_.velocity) == 0.0) return nearest_local(e, x, out);
  if (!nearest_local(e, to_local(x), out)) return false;
  out.point = to_world(out.point);
  if (rotates_) out.normal = mul(rot_, out.normal);
  return true;
}

Vec3 Wall::velocity_at(const Vec3& point) const {
  return motion_.velocity + cross(motion_.angular_velocity, point - shift_);
}

WallSurface Wall::surface(const Vec3& lo, const Vec3& hi) const {
  // The material frame turns with the full rotation, symmetric or not.
  std::array<double, 9> rot{1, 0, 0, 0, 1, 0, 0, 0, 1};
  const double w = norm(motion_.angular_velocity);
  if (w > 0.0) rot = rotation((1.0 / w) * motion_.angular_velocity, w * t_);
  BoxCorners extent = corners_of(lo, hi);
  for (auto& c : extent) c = motion_.centre + mul_transposed(rot, c - shift_);
  WallSurface m = surface_local(extent);
  for (auto& p : m.points) p = shift_ + mul(rot, p - motion_.centre);
  return m;
}

double Wall::displacement_bound(double t0, double t1, const Vec3& lo, const Vec3& hi) const {
  const double dt = std::abs(t1 - t0);
  double d = norm(motion_.velocity) * dt;
  if (rotates_) {
    const Vec3 c0 = motion_.centre + t0 * motion_.velocity;
    d += norm(motion_.angular_velocity) * dt * (max_corner_distance(c0, lo, hi) + d);
  }
  return d;
}

// ---------------------------------------------------------------- plane

PlaneWall::PlaneWall(const Vec3& point, const Vec3& normal) : p_(point), n_(unit_or_throw(normal, "a plane's normal")) {}

bool PlaneWall::nearest_local(std::size_t, const Vec3& x, WallProximity& out) const {
  const double d = dot(x - p_, n_);
  out.distance = d;
  out.normal = n_;
  out.point = x - d * n_;
  return true;
}

bool PlaneWall::invariant_under_rotation(const Vec3&, const Vec3& axis) const {
  return std::abs(std::abs(dot(axis, n_)) - 1.0) < 1e-12;
}

void PlaneWall::bounds_local(std::size_t, Vec3& lo, Vec3& hi) const {
  // An axis-aligned plane is flat in one coordinate: useful bounds for the cell search.
  lo = {-kInf, -kInf, -kInf};
  hi = {kInf, kInf, kInf};
  if (std::abs(n_.x) == 1.0) lo.x = hi.x = p_.x;
  if (std::abs(n_.y) == 1.0) lo.y = hi.y = p_.y;
  if (std::abs(n_.z) == 1.0) lo.z = hi.z = p_.z;
}

WallSurface PlaneWall::surface_local(const BoxCorners& box) const {
  // The polygon the plane cuts from the box: where its twelve edges cross the plane,
  // ordered by angle about the normal.
  const Vec3 u = perpendicular(n_), v = cross(n_, u);
  std::vector<Vec3> cut;
  double size = 0.0;
  for (std::size_t a = 0; a < 8; ++a) {
    size = std::max(size, norm(box[a] - box[7 - a]));
    for (std::size_t bit : {1u, 2u, 4u}) {
      if (a & bit) continue;
      const std::size_t b = a | bit;
      const double da = dot(box[a] - p_, n_), db = dot(box[b] - p_, n_);
      if ((da < 0.0 && db < 0.0) || (da > 0.0 && db > 0.0) || da == db) continue;
      const Vec3 x = box[a] + (da / (da - db)) * (box[b] - box[a]);
      bool seen = false;  // a corner on the plane ends three edges
      for (const Vec3& y : cut) seen = seen || norm(x - y) <= 1e-12 * size;
      if (!seen) cut.push_back(x);
    }
  }
  if (cut.size() < 3) {
    // The plane misses the box: a square as large as the box, opposite its centre.
    Vec3 mid;
    for (const Vec3& c : box) mid += 0.125 * c;
    return square(mid - dot(mid - p_, n_) * n_, n_, size);
  }
  Vec3 mid;
  for (const Vec3& x : cut) mid += (1.0 / static_cast<double>(cut.size())) * x;
  std::sort(cut.begin(), cut.end(), [&](const Vec3& a, const Vec3& b) {
    return std::atan2(dot(a - mid, v), dot(a - mid, u)) < std::atan2(dot(b - mid, v), dot(b - mid, u));
  });
  WallSurface m;
  m.points = cut;
  m.polygons.emplace_back();
  for (std::size_t k = 0; k < cut.size(); ++k) m.polygons.back().push_back(k);
  return m;
}

// ---------------------------------------------------------------- rectangle

RectangleWall::RectangleWall(const Vec3& centre, const Vec3& normal, const Vec3& u, double half_u, double half_v,
                             double thickness)
    : c_(centre), n_(unit_or_throw(normal, "a rectangle's normal")), a_(half_u), b_(half_v), half_t_(0.5 * thickness) {
  u_ = unit_or_throw(u - dot(u, n_) * n_, "a rectangle's edge direction u (not parallel to the normal)");
  v_ = cross(n_, u_);
  if (!(a_ > 0.0 && b_ > 0.0)) throw std::invalid_argument("a rectangle's half sizes must be positive");
  if (!(half_t_ >= 0.0) || !std::isfinite(half_t_)) throw std::invalid_argument("a rectangle's thickness must not be negative");
}

bool RectangleWall::nearest_local(std::size_t, const Vec3& x, WallProximity& out) const {
  const Vec3 w = x - c_;
  const double su = std::clamp(dot(w, u_), -a_, a_);
  const double sv = std::clamp(dot(w, v_), -b_, b_);
  out.point = c_ + su * u_ + sv * v_;
  const Vec3 d = x - out.point;
  out.distance = norm(d);
  out.normal = out.distance > 0.0 ? (1.0 / out.distance) * d : n_;
  if (half_t_ > 0.0) {
    // The slab's surface lies half a thickness out along the same normal.
    out.distance -= half_t_;
    out.point += half_t_ * out.normal;
  }
  return true;
}

void RectangleWall::bounds_local(std::size_t, Vec3& lo, Vec3& hi) const {
  const Vec3 e{a_ * std::abs(u_.x) + b_ * std::abs(v_.x), a_ * std::abs(u_.y) + b_ * std::abs(v_.y),
               a_ * std::abs(u_.z) + b_ * std::abs(v_.z)};
  const Vec3 t{half_t_, half_t_, half_t_};
  lo = c_ - e - t;
  hi = c_ + e + t;
}

WallSurface RectangleWall::surface_local(const BoxCorners&) const {
  // A thin rectangle: one quad. A slab: its two faces and four sides (edges drawn sharp).
  WallSurface m;
  if (half_t_ == 0.0) {
    m.points = {c_ - a_ * u_ - b_ * v_, c_ + a_ * u_ - b_ * v_, c_ + a_ * u_ + b_ * v_, c_ - a_ * u_ + b_ * v_};
    m.polygons = {{0, 1, 2, 3}};
    return m;
  }
  const double a = a_ + half_t_, b = b_ + half_t_;
  for (double side : {-1.0, 1.0}) {
    const Vec3 f = c_ + (side * half_t_) * n_;
    for (const Vec3& p : {f - a * u_ - b * v_, f + a * u_ - b * v_, f + a * u_ + b * v_, f - a * u_ + b * v_})
      m.points.push_back(p);
  }
  m.polygons = {{3, 2, 1, 0}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  return m;
}

// ---------------------------------------------------------------- annulus

AnnulusWall::AnnulusWall(const Vec3& centre, const Vec3& normal, double inner, double outer)
    : c_(centre), n_(unit_or_throw(normal, "an annulus' normal")), u_(perpendicular(n_)), ri_(inner), ro_(outer) {
  if (!(ri_ >= 0.0) || !(ro_ > ri_) || !std::isfinite(ro_))
    throw std::invalid_argument("an annulus needs 0 <= inner_radius < outer_radius");
}

bool AnnulusWall::nearest_local(std::size_t, const Vec3& x, WallProximity& out) const {
  const Vec3 w = x - c_;
  const double h = dot(w, n_);
  const Vec3 radial = w - h * n_;
  const double rho = norm(radial);
  // On the axis the closest points of a ring with a hole form a circle: any one will do.
  const Vec3 er = rho > 0.0 ? (1.0 / rho) * radial : u_;
  out.point = c_ + std::clamp(rho, ri_, ro_) * er;
  const Vec3 d = x - out.point;
  out.distance = norm(d);
  out.normal = out.distance > 0.0 ? (1.0 / out.distance) * d : n_;
  return true;
}

bool AnnulusWall::invariant_under_rotation(const Vec3& centre, const Vec3& axis) const {
  return same_axis(centre, axis, c_, n_, ro_);
}

void AnnulusWall::bounds_local(std::size_t, Vec3& lo, Vec3& hi) const {
  const Vec3 e = circle_extent(n_, ro_);
  lo = c_ - e;
  hi = c_ + e;
}

WallSurface AnnulusWall::surface_local(const BoxCorners&) const {
  // 64 quads between the inner and the outer circle (a disc: triangles to the centre),
  // counter-clockwise about the normal.
  const std::size_t segments = 64;
  const Vec3 v = cross(n_, u_);
  WallSurface m;
  for (std::size_t k = 0; k < segments; ++k) {
    const double phi = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(segments);
    const Vec3 e = std::cos(phi) * u_ + std::sin(phi) * v;
    m.points.push_back(c_ + ri_ * e);
    m.points.push_back(c_ + ro_ * e);
  }
  for (std::size_t k = 0; k < segments; ++k) {
    const std::size_t a = 2 * k, b = 2 * k + 1, c = 2 * ((k + 1) % segments), d = c + 1;
    if (ri_ > 0.0) m.polygons.push_back({a, b, d, c});
    else m.polygons.push_back({a, b, d});
  }
  return m;
}

// ---------------------------------------------------------------- cylinder

CylinderWall::CylinderWall(const Vec3& point, const Vec3& axis, double radius, CylinderSide side, double s0, double s1)
    : p_(point), a_(unit_or_throw(axis, "a cylinder's axis")), r_(radius), side_(side), s0_(s0), s1_(s1) {
  if (!(r_ > 0.0)) throw std::invalid_argument("a cylinder's radius must be positive");
  if (!(s0_ < s1_)) throw std::invalid_argument("a cylinder's length must run from a lower to a higher axial position");
}

bool CylinderWall::nearest_local(std::size_t, const Vec3& x, WallProximity& out) const {
  const Vec3 w = x - p_;
  const double s = dot(w, a_);
  if (s < s0_ || s > s1_) return false;
  const Vec3 radial = w - s * a_;
  const double rho = norm(radial);
  if (!(rho > 0.0)) return false;  // on the axis: no direction to the mantle
  const Vec3 er = (1.0 / rho) * radial;
  out.point = p_ + s * a_ + r_ * er;
  if (side_ == CylinderSide::Inside) {
    out.distance = r_ - rho;
    out.normal = -er;
  } else {
    out.distance = rho - r_;
    out.normal = er;
  }
  return true;
}

bool CylinderWall::invariant_under_rotation(const Vec3& centre, const Vec3& axis) const {
  return same_axis(centre, axis, p_, a_, r_);
}

void CylinderWall::bounds_local(std::size_t, Vec3& lo, Vec3& hi) const {
  lo = {-kInf, -kInf, -kInf};
  hi = {kInf, kInf, kInf};
  if (std::isfinite(s0_) && std::isfinite(s1_)) {
    const Vec3 e0 = p_ + s0_ * a_, e1 = p_ + s1_ * a_;
    const Vec3 ext = circle_extent(a_, r_);
    lo = Vec3{std::min(e0.x, e1.x), std::min(e0.y, e1.y), std::min(e0.z, e1.z)} - ext;
    hi = Vec3{std::max(e0.x, e1.x), std::max(e0.y, e1.y), std::max(e0.z, e1.z)} + ext;
  }
}

WallSurface CylinderWall::surface_local(const BoxCorners& box) const {
  double s0 = s0_, s1 = s1_;
  if (!std::isfinite(s0) || !std::isfinite(s1)) {
    // Clip an infinite cylinder to the axial extent of the box.
    double smin = kInf, smax = -kInf;
    for (const Vec3& corner : box) {
      const double s = dot(corner - p_, a_);
      smin = std::min(smin, s);
      smax = std::max(smax, s);
    }
    if (!std::isfinite(s0)) s0 = smin;
    if (!std::isfinite(s1)) s1 = smax;
  }
  const std::size_t segments = 64;
  const Vec3 u = perpendicular(a_), v = cross(a_, u);
  WallSurface m;
  for (std::size_t k = 0; k < segments; ++k) {
    const double phi = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(segments);
    const Vec3 e = std::cos(phi) * u + std::sin(phi) * v;
    m.points.push_back(p_ + s0 * a_ + r_ * e);
    m.points.push_back(p_ + s1 * a_ + r_ * e);
  }
  for (std::size_t k = 0; k < segments; ++k) {
    const std::size_t a = 2 * k, b = 2 * k + 1, c = 2 * ((k + 1) % segments), d = c + 1;
    // Counter-clockwise seen from the particles' side.
    if (side_ == CylinderSide::Outside) {
      m.polygons.push_back({a, c, d});
      m.polygons.push_back({a, d, b});
    } else {
      m.polygons.push_back({a, d, c});
      m.polygons.push_back({a, b, d});
    }
  }
  return m;
}

// ---------------------------------------------------------------- triangle mesh

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  // Classify p by the Voronoi regions of the triangle's vertices, edges and face,
  // using the barycentric coordinates of its projection.
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + (vb * denom) * ab + (vc * denom) * ac;
}

MeshWall::MeshWall(SurfaceMesh mesh) : mesh_(std::move(mesh)) {
  if (mesh_.triangles.empty()) throw std::invalid_argument("a mesh wall needs at least one triangle");
  for (const auto& t : mesh_.triangles)
    for (std::size_t k : t)
      if (k >= mesh_.points.size()) throw std::invalid_argument("a mesh triangle refers to a missing point");
}

bool MeshWall::nearest_local(std::size_t e, const Vec3& x, WallProximity& out) const {
  const auto& t = mesh_.triangles[e];
  const Vec3& a = mesh_.points[t[0]];
  const Vec3& b = mesh_.points[t[1]];
  const Vec3& c = mesh_.points[t[2]];
  out.point = closest_point_on_triangle(x, a, b, c);
  const Vec3 d = x - out.point;
  out.distance = norm(d);
  out.normal = out.distance > 0.0 ? (1.0 / out.distance) * d : normalized(cross(b - a, c - a));
  return true;
}

void MeshWall::bounds_local(std::size_t e, Vec3& lo, Vec3& hi) const {
  const auto& t = mesh_.triangles[e];
  lo = hi = mesh_.points[t[0]];
  for (int k = 1; k < 3; ++k) {
    const Vec3& p = mesh_.points[t[static_cast<std::size_t>(k)]];
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
}

WallSurface MeshWall::surface_local(const BoxCorners&) const {
  WallSurface m;
  m.points = mesh_.points;
  for (const auto& t : mesh_.triangles) m.polygons.push_back({t[0], t[1], t[2]});
  return m;
}

// ---------------------------------------------------------------- helpers

std::vector<std::unique_ptr<Wall>> box_walls(const Vec3& lo, const Vec3& hi) {
  if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) throw std::invalid_argument("a box needs min < max in x, y and z");
  std::vector<std::unique_ptr<Wall>> w;
  w.push_back(std::make_unique<PlaneWall>(lo, Vec3{1, 0, 0}));
  w.push_back(std::make_unique<PlaneWall>(hi, Vec3{-1, 0, 0}));
  w.push_back(std::make_unique<PlaneWall>(lo, Vec3{0, 1, 0}));
  w.push_back(std::make_unique<PlaneWall>(hi, Vec3{0, -1, 0}));
  w.push_back(std::make_unique<PlaneWall>(lo, Vec3{0, 0, 1}));
  w.push_back(std::make_unique<PlaneWall>(hi, Vec3{0, 0, -1}));
  return w;
}

SurfaceMesh read_stl(const std::string& path, double scale) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open STL file '" + path + "'");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  SurfaceMesh m;
  auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const std::size_t k = m.points.size();
    m.points.push_back(scale * a);
    m.points.push_back(scale * b);
    m.points.push_back(scale * c);
    m.triangles.push_back({k, k + 1, k + 2});
  };
  // Binary STL: 80-byte header, uint32 count, 50 bytes per triangle. Some binary files
  // start with "solid" too, so the size decides.
  if (data.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4);
    if (data.size() == 84 + 50 * static_cast<std::size_t>(count)) {
      for (std::size_t t = 0; t < count; ++t) {
        const char* rec = data.data() + 84 + 50 * t;
        float f[12];
        std::memcpy(f, rec, sizeof f);
        add({f[3], f[4], f[5]}, {f[6], f[7], f[8]}, {f[9], f[10], f[11]});
      }
      if (m.triangles.empty()) throw std::runtime_error("STL file '" + path + "' has no triangles");
      return m;
    }
  }
  std::istringstream text(data);
  std::string word;
  std::vector<Vec3> vertices;
  while (text >> word) {
    if (word != "vertex") continue;
    Vec3 v;
    if (!(text >> v.x >> v.y >> v.z)) throw std::runtime_error("STL file '" + path + "': malformed vertex");
    vertices.push_back(v);
    if (vertices.size() == 3) {
      add(vertices[0], vertices[1], vertices[2]);
      vertices.clear();
    }
  }
  if (!vertices.empty()) throw std::runtime_error("STL file '" + path + "': a facet without three vertices");
  if (m.triangles.empty()) throw std::runtime_error("STL file '" + path + "' has no triangles (neither ASCII nor binary STL)");
  return m;
}

}  // namespace xdem::dem
