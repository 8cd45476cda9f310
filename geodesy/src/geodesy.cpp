#include "survplan/geodesy/geodesy.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>

#include <fmt/format.h>

#include "survplan/system/error.hpp"

namespace survplan {

double local_frame_span_m() { return 6371008.8 * std::acos(1.0 - 1e-3); }

double geodesic_distance_m(double lat1, double lon1, double lat2, double lon2) {
  double s = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(lat1, lon1, lat2, lon2, s);
  return s;
}

LocalFrame::LocalFrame(const GeoOrigin& origin) : origin_(origin) {
  check_geo_point(origin.latitude, origin.longitude, "the geodetic origin");
  if (origin.height) check_height(*origin.height, "the geodetic origin");
}

Vec3 LocalFrame::to_local(const GeoPoint& p, const std::string& where) const {
  const double distance = geodesic_distance_m(origin_.latitude, origin_.longitude, p.latitude, p.longitude);
  if (distance > local_frame_span_m())
    throw InputError(fmt::format("{}: {:.1f} km from the take-off point, beyond the {:.0f} km over which survplan's "
                                 "local plane keeps distances within 0.1 % (docs/field.md); split the area",
                                 where, distance / 1000.0, local_frame_span_m() / 1000.0));
  const double h0 = origin_.height.value_or(0.0);
  const GeographicLib::LocalCartesian frame(origin_.latitude, origin_.longitude, h0);
  double x = 0.0, y = 0.0, z = 0.0;
  frame.Forward(p.latitude, p.longitude, h0 + p.altitude, x, y, z);
  return Vec3(x, y, p.altitude);  // z: the altitude, not the tangent plane's up (which drops with the distance)
}

GeoPoint LocalFrame::to_geo(const Vec3& local) const {
  if (!(std::hypot(local.x(), local.y()) <= local_frame_span_m()))
    throw InputError(fmt::format("a point {:.1f} km from the take-off point is beyond the {:.0f} km of survplan's "
                                 "local plane (docs/field.md)",
                                 std::hypot(local.x(), local.y()) / 1000.0, local_frame_span_m() / 1000.0));
  const double h0 = origin_.height.value_or(0.0);
  const GeographicLib::LocalCartesian frame(origin_.latitude, origin_.longitude, h0);
  // The tangent plane's up coordinate at which the point has the wanted height: the Earth's curvature puts it
  // about d^2 / 2R below the altitude; Newton's steps on it converge in two or three.
  const double wanted = h0 + local.z();
  double up = local.z() - (local.x() * local.x() + local.y() * local.y()) / (2.0 * 6371000.0);
  GeoPoint p;
  double h = 0.0;
  for (int step = 0; step < 6; ++step) {
    frame.Reverse(local.x(), local.y(), up, p.latitude, p.longitude, h);
    if (std::abs(h - wanted) < 1e-9) break;
    up += wanted - h;
  }
  p.altitude = h - h0;
  return p;
}

MapFrame::MapFrame(const GeoOrigin& origin, const Vec3& anchor) : frame_(origin), anchor_(anchor) {}

std::optional<double> MapFrame::ellipsoidal_height(const Vec3& p) const {
  if (!origin().height) return std::nullopt;
  return *origin().height + (p.z() - anchor_.z());
}

}  // namespace survplan
