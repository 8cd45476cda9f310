#pragma once
// Geographic coordinates (WGS84) and the frames survplan plans and exports in (docs/field.md, "Frames and datums").
// The planning frame is metres: x east and y north on the tangent plane at the take-off point (GeographicLib's
// LocalCartesian), z the altitude above the take-off point, as an autopilot's relative altitude is. Instances read
// from GeoJSON or a lat,lon CSV keep that point as their origin, and so does every solution of them.
#include <optional>
#include <string>

#include "survplan/model/geo_origin.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

/// The largest distance of a point from its frame's origin [m]: there the tangent plane shrinks distances towards
/// the origin by 0.1 % (1 - cos(s / R) = 1e-3, R the mean Earth radius 6 371 009 m): about 285 km. Beyond it the
/// plane is refused, not used (it folds the far side of the Earth onto the near one).
double local_frame_span_m();

/// The geodesic distance between two points on the WGS84 ellipsoid [m] (GeographicLib's Geodesic, as GeodSolve -i).
double geodesic_distance_m(double lat1, double lon1, double lat2, double lon2);

class LocalFrame {
public:
  explicit LocalFrame(const GeoOrigin& origin);
  const GeoOrigin& origin() const { return origin_; }
  /// (east, north, altitude) of a point; throws InputError naming `where` when it lies farther than
  /// local_frame_span_m() from the origin.
  Vec3 to_local(const GeoPoint& p, const std::string& where = "a point") const;
  /// The point at (east, north, altitude): the inverse of to_local, within micrometres; refused beyond the span.
  GeoPoint to_geo(const Vec3& local) const;

private:
  GeoOrigin origin_;
};

/// A solution's metric frame placed on the Earth: its point `anchor` (the instance's depot, row 0, the take-off
/// point) lies at `origin`. An instance read from a map has its depot at (0, 0, 0) and its own origin; a metric
/// instance gets one from `export --origin LAT,LON[,HEIGHT]`, which names its depot, whatever the instance's
/// coordinates are.
class MapFrame {
public:
  MapFrame(const GeoOrigin& origin, const Vec3& anchor);
  const GeoOrigin& origin() const { return frame_.origin(); }
  const Vec3& anchor() const { return anchor_; }
  /// WGS84 position of a point of the solution's frame; its altitude is above the anchor.
  GeoPoint to_geo(const Vec3& p) const { return frame_.to_geo(p - anchor_); }
  Vec3 to_local(const GeoPoint& g, const std::string& where = "a point") const {
    return frame_.to_local(g, where) + anchor_;
  }
  /// The ellipsoidal height of a point of the solution's frame, where the origin's is known.
  std::optional<double> ellipsoidal_height(const Vec3& p) const;

private:
  LocalFrame frame_;
  Vec3 anchor_;
};

}  // namespace survplan
