#include "survplan/core/geodesy.hpp"

#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>

#include <fmt/format.h>

#include "survplan/core/error.hpp"

namespace survplan {

void check_geo_point(double latitude, double longitude, const std::string& where) {
  if (!std::isfinite(latitude) || latitude < -90.0 || latitude > 90.0)
    throw InputError(fmt::format("{}: latitude {} is outside -90..90 degrees", where, latitude));
  if (!std::isfinite(longitude) || longitude < -180.0 || longitude > 180.0)
    throw InputError(fmt::format("{}: longitude {} is outside -180..180 degrees", where, longitude));
}

LocalFrame::LocalFrame(const GeoOrigin& origin) : origin_(origin) {
  check_geo_point(origin.latitude, origin.longitude, "the geodetic origin");
  if (!std::isfinite(origin.height)) throw InputError("the geodetic origin: its height is not a finite number");
}

Vec3 LocalFrame::to_local(const GeoPoint& p) const {
  const GeographicLib::LocalCartesian frame(origin_.latitude, origin_.longitude, origin_.height);
  double x = 0.0, y = 0.0, z = 0.0;
  frame.Forward(p.latitude, p.longitude, origin_.height + p.altitude, x, y, z);
  return Vec3(x, y, p.altitude);  // z: the altitude, not the tangent plane's up (which drops with the distance)
}

GeoPoint LocalFrame::to_geo(const Vec3& local) const {
  const GeographicLib::LocalCartesian frame(origin_.latitude, origin_.longitude, origin_.height);
  // The tangent plane's up coordinate at which the point has the wanted height: the Earth's curvature puts it
  // about d^2 / 2R below the altitude; Newton's steps on it converge in two or three.
  const double wanted = origin_.height + local.z();
  double up = local.z() - (local.x() * local.x() + local.y() * local.y()) / (2.0 * 6371000.0);
  GeoPoint p;
  double h = 0.0;
  for (int step = 0; step < 6; ++step) {
    frame.Reverse(local.x(), local.y(), up, p.latitude, p.longitude, h);
    if (std::abs(h - wanted) < 1e-9) break;
    up += wanted - h;
  }
  p.altitude = h - origin_.height;
  return p;
}

}  // namespace survplan
