#include "survplan/model/limits.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "survplan/system/error.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan {

void VehicleLimits::validate() const {
  const std::pair<const char*, double> values[] = {
      {"v_horiz", v_horiz}, {"a_horiz", a_horiz}, {"v_vert", v_vert}, {"a_vert", a_vert}};
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value) || value <= 0.0) {
      throw InputError(fmt::format("vehicle limit {} must be finite and positive, got {}", name, value));
    }
    // Beyond these the profile's times and squares leave double precision (1e-300 m/s made every TTE 0).
    if (value < kMinLimit || value > kMaxLimit)
      throw InputError(fmt::format("vehicle limit {} must lie within [{:g}, {:g}], got {}", name, kMinLimit,
                                   kMaxLimit, value));
  }
}

VehicleLimits VehicleLimits::parse(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    try {
      v.push_back(parse_number(cell, "limits"));
    } catch (const InputError&) {
      throw InputError(fmt::format("limits '{}': '{}' is not a finite number (expected vh,ah,vv,av)", text, cell));
    }
  }
  if (v.size() != 4) {
    throw InputError(fmt::format("limits '{}': expected 4 comma-separated values vh,ah,vv,av, got {}", text, v.size()));
  }
  VehicleLimits limits{v[0], v[1], v[2], v[3]};
  limits.validate();
  return limits;
}

}  // namespace survplan
