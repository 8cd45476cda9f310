#pragma once
// A surveillance instance: the depot and the sensing locations (paper Sec. II), and the problem posed on it.
#include <optional>
#include <string>
#include <vector>

#include "survplan/model/geo_origin.hpp"
#include "survplan/model/limits.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

struct Location {
  Vec3 position;
  std::optional<double> radius;  ///< the location's own sensing radius, overriding the global delta
};

struct Instance {
  std::string name;                ///< file stem, or the TSPLIB NAME
  std::vector<Location> locations;  ///< locations[0] is the depot
  std::optional<GeoOrigin> origin;  ///< where the local frame lies on the Earth, when it was read from a map

  std::size_t size() const { return locations.size(); }
  const Vec3& depot() const { return locations.front().position; }
  /// True when every location has the same altitude (the constant-altitude, 2D case).
  bool planar() const;
};

/// What every reader checks of what it read: at least 2 and at most kMaxLocations locations, coordinates and radii
/// finite and within the model's range (input_limits.hpp), radii not negative. Throws InputError naming `source`.
void check_instance(const Instance& instance, const std::string& source);
/// The problem every solver answers: visit the radius-neighbourhood of every location on a closed tour that starts
/// and ends at rest at the depot, as fast as the limits allow.
struct Problem {
  Instance instance;
  double delta = 0.0;  ///< global sensing distance [m]
  VehicleLimits limits;

  /// The sensing radius of location i: its own where given, else 0 for the depot and delta for the others.
  double radius(std::size_t i) const;
  /// radius(i) less a relative 1e-9: where solvers place waypoints, so rounding never carries one outside.
  double inner_radius(std::size_t i) const { return radius(i) * (1.0 - 1e-9); }
  /// p if it lies within inner_radius(i) of location i, else the closest point of that ball.
  Vec3 into_neighbourhood(std::size_t i, const Vec3& p) const;
  /// Throws InputError when delta is negative or not finite, or the limits are invalid.
  void validate() const;
};

}  // namespace survplan
