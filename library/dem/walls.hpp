// Rigid walls of the DEM engine: planes (infinite and one-sided, or finite rectangles
// touched from both sides), cylinders touched from inside or outside (infinite, or
// finite between two axial positions; the ends are separate planes), and triangle meshes
// read from STL files, and flat rings (annuli, discs: the end plates of a drum with a
// discharge opening). A rectangle may have a thickness: the slab it sweeps with a sphere
// of half that thickness (rounded edges), one contact per particle however it touches
// (a drum's lifter flight). A wall may move rigidly: it translates with a constant velocity
// and rotates with a constant angular velocity about an axis through `centre`, so its
// pose at time t is known in closed form (x = c + v t + R(w t)(x0 - c)), which keeps a
// restarted run bit-for-bit identical. A rotating drum is a cylinder turning about its
// own axis: the shape does not change, only the surface velocity, which the contacts see
// (v_wall(p) = v + w x (p - c(t))). Contacts with walls use the particle-pair kernel with
// the wall as a body of infinite mass and radius (Hertz sphere-plane: R* = r, m* = m).
//
//   walls:
//     - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: steel}
//     - {type: box, min: [0, 0, 0], max: [0.1, 0.1, 0.2 m], material: steel}     # six planes, facing inwards
//     - {type: rectangle, centre: [...], normal: [...], u: [...], half_sizes: [a, b], thickness: 2 mm}
//     - {type: annulus, centre: [...], normal: [...], inner_radius: 2 cm, outer_radius: 5 cm}
//     - {type: cylinder, point: [0, 0, 0], axis: [1, 0, 0], radius: 0.1 m, side: inside,
//        length: [0, 0.1 m], angular_velocity: [0.5 rad/s, 0, 0], rotation_centre: [0, 0, 0]}
//     - {type: mesh, file: hopper.stl, scale: 0.001, material: steel}
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/vec3.hpp"

namespace xdem::dem {

// Closest point of a wall element to a particle centre.
struct WallProximity {
  double distance = 0.0;  // centre to surface (negative: behind a one-sided wall)
  Vec3 normal;            // unit, from the surface towards the centre
  Vec3 point;             // the closest surface point
};

struct WallMotion {
  Vec3 velocity;          // m/s, translation
  Vec3 angular_velocity;  // rad/s, rotation about an axis through `centre`
  Vec3 centre;            // a point on the rotation axis at t = 0 (moves with the translation)
  bool moving() const { return !(velocity == Vec3{}) || !(angular_velocity == Vec3{}); }
};

// A triangulated surface: the geometry of a mesh wall.
struct SurfaceMesh {
  std::vector<Vec3> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

// A wall's surface for output (the .vtp of the walls): polygons by point index, each
// counter-clockwise about the side the particles see (planes: their normal).
struct WallSurface {
  std::vector<Vec3> points;
  std::vector<std::vector<std::size_t>> polygons;
};

// The eight corners of an output box, corner k at (k & 1 ? hi.x : lo.x, k & 2 ? hi.y :
// lo.y, k & 4 ? hi.z : lo.z): corners that differ in one bit share an edge. In the wall's
// own frame the box may be turned, so it is passed by its corners.
using BoxCorners = std::array<Vec3, 8>;

class Wall {
 public:
  virtual ~Wall() = default;

  virtual std::string kind() const = 0;
  // Number of elements (1, or the triangles of a mesh); contact history is per element.
  virtual std::size_t elements() const { return 1; }
  // Closest point of element `e` to `x`, both in the wall's own frame at t = 0. Returns
  // false when the sphere cannot touch the element (x beyond a finite wall's extent).
  virtual bool nearest_local(std::size_t e, const Vec3& x, WallProximity& out) const = 0;
  // The wall's surface in its own frame, for output: an infinite wall is clipped to the
  // output box `extent` (planes to the polygon they cut from it, infinite cylinders to
  // its axial extent); finite walls ignore it.
  virtual WallSurface surface_local(const BoxCorners& extent) const = 0;
  // Whether turning about the line (centre, axis) leaves the shape unchanged (a cylinder
  // about its own axis, a plane about its normal): then only the surface velocity changes.
  virtual bool invariant_under_rotation(const Vec3& /*centre*/, const Vec3& /*axis*/) const { return false; }
  // Axis-aligned bounds of element e in its own frame (infinite walls: +-inf components).
  virtual void bounds_local(std::size_t e, Vec3& lo, Vec3& hi) const;

  // Pose at time t; nearest() and velocity_at() refer to the last pose set.
  void set_motion(const WallMotion& m);
  const WallMotion& motion() const { return motion_; }
  void move_to(double t);
  double pose_time() const { return t_; }
  bool nearest(std::size_t e, const Vec3& x, WallProximity& out) const;
  Vec3 velocity_at(const Vec3& point) const;
  Vec3 to_world(const Vec3& local) const;
  Vec3 to_local(const Vec3& world) const;
  // The surface at the last pose, clipped to the box [lo, hi] (world frame), for output.
  // Its points move with the wall's material: also under a rotation that leaves the shape
  // unchanged (a drum turning about its axis), so that the turning shows in ParaView.
  WallSurface surface(const Vec3& lo, const Vec3& hi) const;
  // Upper bound of how far any surface point inside the box [lo, hi] moved between
  // times t0 and t1 (for the Verlet-skin test).
  double displacement_bound(double t0, double t1, const Vec3& lo, const Vec3& hi) const;

  int material = 0;
  std::string name;

 private:
  WallMotion motion_;
  bool rotates_ = false;  // rotation changes the geometry (not a symmetry of the shape)
  double t_ = 0.0;
  std::array<double, 9> rot_{1, 0, 0, 0, 1, 0, 0, 0, 1};  // local -> world rotation at t_
  Vec3 shift_;            // centre(t_) = centre + v t_
};

// Infinite plane through `point`; particles live on the side `normal` points to. A
// centre behind the plane (distance < 0) still gets pushed back, up to one radius deep.
class PlaneWall final : public Wall {
 public:
  PlaneWall(const Vec3& point, const Vec3& normal);
  std::string kind() const override { return "plane"; }
  bool nearest_local(std::size_t e, const Vec3& x, WallProximity& out) const override;
  WallSurface surface_local(const BoxCorners& extent) const override;
  bool invariant_under_rotation(const Vec3& centre, const Vec3& axis) const override;
  void bounds_local(std::size_t e, Vec3& lo, Vec3& hi) const override;
  const Vec3& point() const { return p_; }
  const Vec3& normal() const { return n_; }

 private:
  Vec3 p_, n_;
};

// Rectangle centred at `centre` with edges along u and v = normal x u, half sizes a, b;
// touched from both sides and at its edges and corners. With a thickness t > 0 it is the
// slab of points within t/2 of the rectangle: faces at +-t/2 and edges rounded with
// radius t/2 (the distance to the rectangle minus t/2).
class RectangleWall final : public Wall {
 public:
  RectangleWall(const Vec3& centre, const Vec3& normal, const Vec3& u, double half_u, double half_v,
                double thickness = 0.0);
  std::string kind() const override { return "rectangle"; }
  bool nearest_local(std::size_t e, const Vec3& x, WallProximity& out) const override;
  WallSurface surface_local(const BoxCorners& extent) const override;
  void bounds_local(std::size_t e, Vec3& lo, Vec3& hi) const override;

 private:
  Vec3 c_, n_, u_, v_;
  double a_, b_, half_t_;
};

// Flat ring in the plane through `centre` with normal n: the points whose distance from
// the centre lies in [inner, outer] (inner = 0: a disc), touched from both sides and at
// its edges. Turning about its own axis leaves it unchanged (a drum's end plate; the
// inner edge of an outlet plate is the weir the bed spills over).
class AnnulusWall final : public Wall {
 public:
  AnnulusWall(const Vec3& centre, const Vec3& normal, double inner, double outer);
  std::string kind() const override { return "annulus"; }
  bool nearest_local(std::size_t e, const Vec3& x, WallProximity& out) const override;
  WallSurface surface_local(const BoxCorners& extent) const override;
  bool invariant_under_rotation(const Vec3& centre, const Vec3& axis) const override;
  void bounds_local(std::size_t e, Vec3& lo, Vec3& hi) const override;

 private:
  Vec3 c_, n_, u_;
  double ri_, ro_;
};

enum class CylinderSide { Inside, Outside };

// Cylinder of radius R about the line (point, axis); particles inside (a drum, a pipe) or
// outside (a shaft). With a length [s0, s1] (axial coordinates from `point`), only centres
// whose axial coordinate lies within it touch the mantle.
class CylinderWall final : public Wall {
 public:
  CylinderWall(const Vec3& point, const Vec3& axis, double radius, CylinderSide side, double s0 = -INFINITY,
               double s1 = INFINITY);
  std::string kind() const override { return "cylinder"; }
  bool nearest_local(std::size_t e, const Vec3& x, WallProximity& out) const override;
  WallSurface surface_local(const BoxCorners& extent) const override;
  bool invariant_under_rotation(const Vec3& centre, const Vec3& axis) const override;
  void bounds_local(std::size_t e, Vec3& lo, Vec3& hi) const override;

 private:
  Vec3 p_, a_;
  double r_;
  CylinderSide side_;
  double s0_, s1_;
};

// Triangles touched from both sides, at faces, edges and corners (closest point on a
// triangle by its Voronoi regions). A sphere touching two triangles along their shared
// edge gets two contacts; meshes should therefore be reasonably smooth at that scale.
class MeshWall final : public Wall {
 public:
  explicit MeshWall(SurfaceMesh mesh);
  std::string kind() const override { return "mesh"; }
  std::size_t elements() const override { return mesh_.triangles.size(); }
  bool nearest_local(std::size_t e, const Vec3& x, WallProximity& out) const override;
  WallSurface surface_local(const BoxCorners& extent) const override;
  void bounds_local(std::size_t e, Vec3& lo, Vec3& hi) const override;
  const SurfaceMesh& mesh() const { return mesh_; }

 private:
  SurfaceMesh mesh_;
};

// The six inward-facing planes of the box [lo, hi].
std::vector<std::unique_ptr<Wall>> box_walls(const Vec3& lo, const Vec3& hi);

// Reads an STL file (ASCII or binary), scaled by `scale` (e.g. 0.001 for millimetres).
// Throws std::runtime_error naming the file on a read or format error.
SurfaceMesh read_stl(const std::string& path, double scale = 1.0);

// The closest point of triangle (a, b, c) to p.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace xdem::dem
