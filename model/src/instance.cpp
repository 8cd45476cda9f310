#include "survplan/model/instance.hpp"

#include <cmath>

#include <fmt/format.h>

#include "survplan/model/input_limits.hpp"
#include "survplan/system/error.hpp"

namespace survplan {

bool Instance::planar() const {
  for (const auto& l : locations)
    if (l.position.z() != locations.front().position.z()) return false;
  return true;
}

void check_instance(const Instance& instance, const std::string& source) {
  if (instance.locations.empty()) throw InputError(fmt::format("{}: no locations (empty file?)", source));
  if (instance.size() > kMaxLocations)
    throw InputError(fmt::format("{}: {} locations, more than the {} the model supports", source, instance.size(),
                                 kMaxLocations));
  for (std::size_t i = 0; i < instance.size(); ++i) {
    const Location& l = instance.locations[i];
    const bool in_range = std::abs(l.position.x()) <= kMaxCoordinate && std::abs(l.position.y()) <= kMaxCoordinate &&
                          std::abs(l.position.z()) <= kMaxCoordinate;  // false for NaN too
    if (!in_range)
      throw InputError(fmt::format("{}: location {} at ({}, {}, {}): a coordinate beyond +-{:g} m, the range the "
                                   "model supports",
                                   source, i, l.position.x(), l.position.y(), l.position.z(), kMaxCoordinate));
    if (l.radius && !(*l.radius >= 0.0))
      throw InputError(fmt::format("{}: location {}: negative or undefined radius {}", source, i, *l.radius));
    if (l.radius && *l.radius > kMaxRadius)
      throw InputError(fmt::format("{}: location {}: radius {} beyond the {:g} m the model supports", source, i,
                                   *l.radius, kMaxRadius));
  }
  if (instance.size() < 2) {
    throw InputError(fmt::format("{}: {} location found, at least 2 are needed (the depot and one more)", source,
                                 instance.size()));
  }
}

double Problem::radius(std::size_t i) const {
  const auto& r = instance.locations.at(i).radius;
  if (r) return *r;
  return i == 0 ? 0.0 : delta;
}

Vec3 Problem::into_neighbourhood(std::size_t i, const Vec3& p) const {
  const Vec3& s = instance.locations.at(i).position;
  const double r = inner_radius(i), d = (p - s).norm();
  if (d <= r) return p;
  return d > 0.0 ? Vec3(s + r * (p - s) / d) : s;
}

void Problem::validate() const {
  if (!std::isfinite(delta) || delta < 0.0) {
    throw InputError(fmt::format("sensing distance delta must be finite and non-negative, got {}", delta));
  }
  if (delta > kMaxRadius)
    throw InputError(fmt::format("sensing distance delta {} is beyond the {:g} m the model supports", delta, kMaxRadius));
  limits.validate();
}

}  // namespace survplan
