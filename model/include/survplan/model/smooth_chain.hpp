#pragma once
// A simple smooth tour: a G1 chain of cubic Bézier curves through given points in a given order.
#include <vector>

#include "survplan/model/path.hpp"

namespace survplan {

/// The closed chain through points[0], points[1], ..., back to points[0]: at each point the tangent is along the
/// chord between its neighbours (Catmull-Rom), each tangent length `scale` times a third of the adjacent chord.
/// Consecutive coincident points are skipped. Throws InputError with fewer than 2 distinct points, a scale outside
/// [kMinTangentScale, kMaxTangentScale] (NaN included) or a coordinate that is not finite or beyond kMaxCoordinate.
inline constexpr double kMinTangentScale = 0.01, kMaxTangentScale = 3.0;
Path catmull_rom_tour(const std::vector<Vec3>& points, double scale = 1.0);

}  // namespace survplan
