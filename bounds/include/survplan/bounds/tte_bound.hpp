#pragma once
// Certified lower bounds of the travel time of any trajectory within the limits (docs/bounds.md).
#include "survplan/model/instance.hpp"

namespace survplan {

/// The least time to cover a distance d along a line from rest to rest with speed at most v and acceleration at
/// most a: d/v + v/a when d >= v^2/a (accelerate, cruise, brake), else 2 sqrt(d/a).
double rest_to_rest_time(double d, double v, double a);

struct TteBound {
  double horizontal_s = 0.0;  ///< from the horizontal length bound and the horizontal limits
  double vertical_s = 0.0;    ///< from the heights the tour must reach and the vertical limits
  double tte_s = 0.0;         ///< the larger: no trajectory of the problem is faster
};

/// The bound of every closed tour of the problem that starts and ends at rest, given a lower bound of its
/// horizontal length (the close-enough TSP of the balls projected to the plane).
TteBound tte_lower_bound(const Problem& problem, double horizontal_length_lb);

}  // namespace survplan
