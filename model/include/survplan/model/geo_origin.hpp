#pragma once
// Where a planning frame lies on the Earth, as plain data: the frames themselves and the conversions are
// geodesy/geodesy.hpp (GeographicLib), so that the model every method shares needs no geodesy.
#include <optional>
#include <string>

namespace survplan {

struct GeoPoint {
  double latitude = 0.0;   ///< [deg], -90..90
  double longitude = 0.0;  ///< [deg], -180..180
  double altitude = 0.0;   ///< [m] above the frame's origin (the take-off point)
};

/// The geodetic origin of a planning frame: the take-off point's latitude and longitude, and its height above the
/// WGS84 ellipsoid where the input gave one (a GeoJSON third coordinate, a CSV `height` or `amsl` column, --origin's
/// third value); without it, altitudes are known above the take-off point only.
struct GeoOrigin {
  double latitude = 0.0, longitude = 0.0;
  std::optional<double> height;  ///< ellipsoidal height of the take-off point [m]
  bool operator==(const GeoOrigin&) const = default;
};

/// The heights survplan accepts for a take-off point [m above the ellipsoid]: below the Dead Sea's shore less the
/// deepest geoid low, above any place a multi-rotor takes off from.
inline constexpr double kLowestHeight = -600.0, kHighestHeight = 9000.0;

/// "latitude and longitude within range": throws InputError naming `where` otherwise.
void check_geo_point(double latitude, double longitude, const std::string& where);
/// A take-off height within kLowestHeight..kHighestHeight: throws InputError naming `where` otherwise.
void check_height(double height, const std::string& where);

}  // namespace survplan
