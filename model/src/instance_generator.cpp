#include "survplan/model/instance_generator.hpp"

#include <cmath>
#include <random>

#include <fmt/format.h>

#include "survplan/system/error.hpp"
#include "survplan/model/input_limits.hpp"

namespace survplan {
namespace {

// Uniform in [0, 1) from the top 53 bits: the same numbers from the same seed everywhere.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void check_range(double low, double high) {
  if (!std::isfinite(low) || !std::isfinite(high) || low > high) {
    throw InputError(fmt::format("altitude range [{}, {}] is not a finite interval", low, high));
  }
  if (std::abs(low) > kMaxCoordinate || std::abs(high) > kMaxCoordinate)
    throw InputError(fmt::format("altitude range [{}, {}] leaves +-{:g} m, the range the model supports", low, high,
                                 kMaxCoordinate));
}

}  // namespace

Instance with_random_altitudes(const Instance& base, double z_low, double z_high, std::uint64_t seed) {
  check_range(z_low, z_high);
  std::mt19937_64 rng(seed);
  Instance out = base;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double z = z_low + (z_high - z_low) * unit(rng);
    out.locations[i].position.z() = i == 0 ? z_low : z;
  }
  return out;
}

Instance random_instance(std::size_t n, double width, double height, double z_low, double z_high, std::uint64_t seed) {
  if (n < 2) throw InputError(fmt::format("an instance needs at least 2 locations, asked for {}", n));
  if (!(width > 0.0) || !(height > 0.0) || !std::isfinite(width) || !std::isfinite(height)) {
    throw InputError(fmt::format("area {} x {} must be positive and finite", width, height));
  }
  if (width > kMaxCoordinate || height > kMaxCoordinate)
    throw InputError(fmt::format("area {} x {} leaves +-{:g} m, the range the model supports", width, height,
                                 kMaxCoordinate));
  check_range(z_low, z_high);
  std::mt19937_64 rng(seed);
  Instance out;
  out.name = fmt::format("random{}", n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = width * unit(rng), y = height * unit(rng);
    const double z = z_low + (z_high - z_low) * unit(rng);
    out.locations.push_back({Vec3(x, y, i == 0 ? z_low : z), std::nullopt});
  }
  return out;
}

}  // namespace survplan
