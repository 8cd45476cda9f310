#pragma once
// The range of inputs the model supports (docs/reliability.md). Beyond it an input is refused up front with exit
// code 2 and the limit named, instead of exhausting memory, looping for hours or tripping an assertion of a library.
#include <cstddef>

namespace survplan {

/// |x|, |y|, |z| of every location, control point, arc centre and waypoint [m]: 1000 km, a continent.
inline constexpr double kMaxCoordinate = 1e6;
/// A sensing radius or delta [m].
inline constexpr double kMaxRadius = 1e6;
/// Locations of an instance.
inline constexpr std::size_t kMaxLocations = 100'000;
/// Segments of a path.
inline constexpr std::size_t kMaxSegments = 100'000;
/// |sweep| of an arc segment [rad]: 1000 rad is 159 full turns.
inline constexpr double kMaxArcSweep = 1e3;
/// States of an exported trajectory (duration / dt): about 800 MB of CSV.
inline constexpr std::size_t kMaxTrajectorySamples = 10'000'000;

}  // namespace survplan
