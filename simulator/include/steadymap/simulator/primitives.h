#pragma once
// The solids the simulated world is made of, all in the local town frame L (x "north", y "east",
// z DOWN, metres; see town.h): vertical boxes rotated about z (buildings, fences, signs), vertical
// cylinders (poles, trunks, people), vertical-axis ellipsoids (tree canopies) and profiled boxes
// (a convex side profile extruded across the width: car and van bodies with raked screens), each
// with the surface a lidar return from it carries (true SemanticKITTI id, dynamic class, object).
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "steadymap/formats/core/dynamic_class.h"

namespace steadymap::sim {

enum SurfaceFlag : std::uint8_t {
  kWindows = 1,  ///< building facade with a window grid (glass: no return or an interior return)
  kPorous = 2,   ///< foliage: some rays pass, others return from inside
  kVehicle = 4,  ///< part of a vehicle (label noise near its edges)
  kJointLowX = 8,    ///< box: its −x end joins the next piece of the same wall (not an edge: windows run on)
  kJointHighX = 16,  ///< box: its +x end joins the next piece of the same wall
};

/// What a return from a primitive is.
struct Surface {
  std::uint16_t semantic = 0;                          ///< true SemanticKITTI id
  DynamicClass dynamic = DynamicClass::kStatic;        ///< true dynamic class
  std::uint8_t reflectivity = 40;                      ///< 0–255 intensity scale
  std::uint8_t flags = 0;                              ///< SurfaceFlag bits
  std::uint32_t object = 0;                            ///< object id, shared by the parts of one object
};

enum class Shape : std::uint8_t { kBox, kCylinder, kEllipsoid, kProfile };

/// Most vertices of a profiled box's side profile.
constexpr int kMaxProfileVertices = 8;

/// One solid in frame L (z down, so z_top < z_bottom).
struct Primitive {
  Shape shape = Shape::kBox;
  double cx = 0, cy = 0;            ///< m, centre of the footprint
  double cos_yaw = 1, sin_yaw = 0;  ///< box: its x axis is (cos, sin) in L
  double half_x = 0, half_y = 0;    ///< m, box half extents; cylinder / ellipsoid: radius in half_x
  double z_top = 0, z_bottom = 0;   ///< m, z range (z down)
  double z_ground = 0;              ///< m, ground z under the centre (facade heights are measured from it)
  /// Profiled box: the side profile, a convex polygon counter-clockwise in (u, h): u m along the
  /// box's x axis from its centre, h m above z_ground.
  float profile_u[kMaxProfileVertices] = {}, profile_h[kMaxProfileVertices] = {};
  std::uint8_t profile_n = 0;
  /// Profiled box: m above z_ground where its glass starts (a car's belt line: side windows,
  /// screens); 0 = no glass. Glass returns like a facade's windows: most rays pass, the rest come
  /// back from the inside.
  float glass_above = 0.0f;
  /// Box with windows: m added to the window grid's coordinate along the wall, so that the pieces
  /// of a wall carried through a bend (bend.h) keep its one grid.
  float window_shift = 0.0f;
  Surface surface;
  /// Radius (m) of a circle about (cx, cy) that holds the footprint.
  double footprint_radius() const;
};

/// A box of length (along yaw) × width, from z_top to z_bottom (L frame, z down).
Primitive make_box(const Eigen::Vector2d& centre, double yaw, double length, double width, double z_top,
                   double z_bottom, double z_ground, const Surface& surface);
Primitive make_cylinder(const Eigen::Vector2d& centre, double radius, double z_top, double z_bottom,
                        double z_ground, const Surface& surface);
/// Ellipsoid centred at (centre, z_centre) with horizontal radius and vertical semi-axis.
Primitive make_ellipsoid(const Eigen::Vector2d& centre, double z_centre, double radius, double half_height,
                         double z_ground, const Surface& surface);

/// A box of length × width in plan whose vertical section along its length (yaw) is the convex
/// polygon `profile` (u along yaw from the centre, h above z_ground; counter-clockwise, at most
/// kMaxProfileVertices points). Throws std::invalid_argument on a polygon that is not convex
/// counter-clockwise or does not fit the length.
Primitive make_profiled_box(const Eigen::Vector2d& centre, double yaw, double width,
                            const std::vector<Eigen::Vector2d>& profile, double z_ground, const Surface& surface);

/// A ray in frame L: origin and unit direction.
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
};

struct RayHit {
  double t = std::numeric_limits<double>::infinity();  ///< m along the ray
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    ///< unit, frame L, facing the ray
  double edge_distance = 1e9;                          ///< m from the hit to the nearest edge of the face
  Surface surface;
};

/// The first entry of the ray into the primitive within (0, t_max), with the surface effects
/// (windows, foliage) decided by hashing ray_key with the object id. False if none.
bool intersect(const Primitive& primitive, const Ray& ray, double t_max, std::uint64_t ray_key, RayHit* hit);

}  // namespace steadymap::sim
