#pragma once
// Geographic coordinates (WGS84) and the local frame survplan plans in (docs/field.md): x east and y north on the
// tangent plane at the geodetic origin (GeographicLib's LocalCartesian), z the altitude above the origin's
// ellipsoidal height, as an autopilot's relative altitude is. Instances read from GeoJSON or a lat,lon CSV keep their
// origin, and so does every solution of them, so that every output can be given back in WGS84.
#include <optional>
#include <string>

#include "survplan/core/vec.hpp"

namespace survplan {

struct GeoPoint {
  double latitude = 0.0;   ///< [deg], -90..90
  double longitude = 0.0;  ///< [deg], -180..180
  double altitude = 0.0;   ///< [m] above the origin's ellipsoidal height
};

/// The geodetic origin of a local frame: the depot's latitude and longitude, and the ellipsoidal height that
/// altitude 0 means there (0 when the input gives altitudes above the take-off point only).
struct GeoOrigin {
  double latitude = 0.0, longitude = 0.0, height = 0.0;
  bool operator==(const GeoOrigin&) const = default;
};

/// "latitude and longitude within range": throws InputError naming `where` otherwise.
void check_geo_point(double latitude, double longitude, const std::string& where);

class LocalFrame {
public:
  explicit LocalFrame(const GeoOrigin& origin);
  const GeoOrigin& origin() const { return origin_; }
  /// (east, north, altitude) of a point.
  Vec3 to_local(const GeoPoint& p) const;
  /// The point at (east, north, altitude): the inverse of to_local, within micrometres.
  GeoPoint to_geo(const Vec3& local) const;

private:
  GeoOrigin origin_;
};

}  // namespace survplan
