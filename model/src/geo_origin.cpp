#include "survplan/model/geo_origin.hpp"

#include <cmath>

#include <fmt/format.h>

#include "survplan/system/error.hpp"

namespace survplan {

void check_geo_point(double latitude, double longitude, const std::string& where) {
  if (!std::isfinite(latitude) || latitude < -90.0 || latitude > 90.0)
    throw InputError(fmt::format("{}: latitude {} is outside -90..90 degrees", where, latitude));
  if (!std::isfinite(longitude) || longitude < -180.0 || longitude > 180.0)
    throw InputError(fmt::format("{}: longitude {} is outside -180..180 degrees", where, longitude));
}

void check_height(double height, const std::string& where) {
  if (!std::isfinite(height) || height < kLowestHeight || height > kHighestHeight)
    throw InputError(fmt::format("{}: height {} m above the WGS84 ellipsoid is outside {}..{} m", where, height,
                                 kLowestHeight, kHighestHeight));
}

}  // namespace survplan
