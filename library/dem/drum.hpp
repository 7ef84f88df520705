// A rotary drum generated as DEM walls (walls.hpp), all turning rigidly about the drum's
// axis at one angular speed: the mantle (a finite cylinder touched from inside), an end
// plate at the inlet and one at the outlet, each a disc or a ring with a central opening
// (the outlet ring's inner edge is the weir the bed spills over, the annular dam of a
// rotary drier), and lifters: straight flights running along the mantle, each a radial
// plate (a rectangle, with a thickness a slab with rounded edges) standing on the shell,
// or the triangles of an STL file in the drum's frame at t = 0. Particles leave through
// the outlet: once a sphere lies wholly beyond the outlet plane (axial coordinate above
// length + radius) it is discharged (System::add_discharge). The axis runs from the inlet
// to the outlet; tilted downwards it is the drum's inclination, which drives the axial
// transport (Sullivan, Maier & Ralston 1927, U.S. Bureau of Mines Tech. Paper 384, for
// the mean residence time). particles/bed builds it from
//
//   walls:
//     - {type: drum, point: [0, 0, 0], axis: [1, 0, 0], inclination: 3 deg, radius: 5 cm,
//        length: 30 cm, speed: 20 rpm, inlet: {opening: 0}, outlet: {opening: 3 cm},
//        lifters: {count: 6, height: 8 mm, thickness: 1 mm}, material: steel}
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "dem/walls.hpp"

namespace xdem::dem {

struct DrumLifters {
  int count = 0;             // 0: none
  double height = 0.0;       // m, radial, from the shell inwards
  double thickness = 0.0;    // m; 0: thin plates
  double s0 = 0.0, s1 = 0.0; // axial range from the inlet end (s1 <= s0: the whole drum)
  double phase = 0.0;        // rad, angular position of the first lifter about the axis
  std::optional<SurfaceMesh> mesh;  // instead of generated flights (drum frame at t = 0)
};

struct DrumSpec {
  Vec3 point;                 // the axis at the inlet end plate
  Vec3 axis{1, 0, 0};         // from the inlet to the outlet (normalised by drum_walls)
  double radius = 0.0, length = 0.0;
  double speed = 0.0;         // rad/s about the axis (right-handed)
  double inlet_opening = 0.0, outlet_opening = 0.0;  // m, radius of the opening in the end plate (0: closed)
  DrumLifters lifters;
};

// A defect of a drum, with the key of `walls: [{type: drum, ...}]` it belongs to
// ("lifters.height"), so that the reader can point at its line.
class DrumError : public std::invalid_argument {
 public:
  DrumError(std::string key, const std::string& what) : std::invalid_argument(what), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// The walls of the drum, turning with it, in this order: mantle, inlet plate (none when
// its opening is the whole radius), outlet plate (likewise), lifters. Throws DrumError
// for a geometry that cannot be built: lifters taller than the radius, touching each
// other at their tips, longer than the drum or (STL) outside the shell.
std::vector<std::unique_ptr<Wall>> drum_walls(const DrumSpec& d);

// The axis of a drum tilted by `inclination` [rad] downwards against `gravity`, from the
// horizontal direction `axis` towards the outlet (normalised). Throws DrumError at
// "inclination" without gravity, at "axis" for an axis that is not horizontal.
Vec3 inclined_axis(const Vec3& axis, double inclination, const Vec3& gravity);

// Checks against the particles: the largest diameter passes the outlet opening and the
// gap between neighbouring lifters' tips. Throws DrumError.
void check_drum_particles(const DrumSpec& d, double largest_diameter);

// The drum's box in world coordinates, with `beyond` of extra length past the outlet
// (where the discharged particles must still be inside the domain).
void drum_bounds(const DrumSpec& d, double beyond, Vec3& lo, Vec3& hi);

}  // namespace xdem::dem
