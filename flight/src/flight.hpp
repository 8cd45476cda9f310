#pragma once
// A flight of pieces of constant acceleration (docs/bounds.md, section 5): positions x_j and velocities v_j at the
// joints (j = 0..N), piece j's acceleration a_j and duration h_j. refine's cut program gives every piece one
// duration; the exact flight (exact_flight.hpp) frees each leg's.
#include <numeric>
#include <vector>

#include "survplan/model/path.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

struct Flight {
  std::vector<double> h;
  std::vector<Vec3> x, v, a;
  double duration() const { return std::accumulate(h.begin(), h.end(), 0.0); }
};

// Piece j as a cubic Bézier curve: the parabola x_j + v_j t + a_j t^2 / 2 (its quadratic control points x_j,
// x_j + v_j h_j / 2, x_{j+1}) raised to degree 3.
inline Path flight_path(const Flight& f) {
  Path path;
  for (std::size_t j = 0; j + 1 < f.x.size(); ++j) {
    const Vec3 q1 = f.x[j] + f.v[j] * (f.h[j] / 2.0);
    path.segments.push_back(CubicBezier{f.x[j], f.x[j] + (2.0 / 3.0) * (q1 - f.x[j]),
                                        f.x[j + 1] + (2.0 / 3.0) * (q1 - f.x[j + 1]), f.x[j + 1]});
  }
  return path;
}

}  // namespace survplan
