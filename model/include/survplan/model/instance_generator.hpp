#pragma once
// Random instances for the paper's 3D experiments (Sec. IV): new altitudes for given locations, and random
// locations. Reproducible from the seed on any platform (no implementation-defined distributions).
#include <cstdint>

#include "survplan/model/instance.hpp"

namespace survplan {

/// The same x and y; every altitude drawn uniformly from [z_low, z_high], the depot's set to z_low (take-off).
Instance with_random_altitudes(const Instance& base, double z_low, double z_high, std::uint64_t seed);
/// n locations uniform in [0, width] x [0, height] with altitudes as above; the first is the depot.
Instance random_instance(std::size_t n, double width, double height, double z_low, double z_high, std::uint64_t seed);

}  // namespace survplan
