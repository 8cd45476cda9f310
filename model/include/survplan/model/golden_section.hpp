#pragma once
// Golden-section search for the minimum of a function unimodal on an interval: the one search behind every
// "closest point" and "touring point" of the project (a helix's closest point, a Dubins tour's point in its disk,
// the CETSP heuristic's point on its ball).

#include <cmath>
#include <limits>

namespace survplan {

/// The final bracket [lo, hi] and its two inner points with their values.
struct GoldenBracket {
  double lo, hi;
  double x1, f1;  // x1 < x2 inside [lo, hi]
  double x2, f2;

  double middle() const { return 0.5 * (lo + hi); }
  /// The better inner point (x1 on a tie) and its value.
  double best_x() const { return f1 <= f2 ? x1 : x2; }
  double best_value() const { return f1 <= f2 ? f1 : f2; }
};

/// Shrinks [lo, hi] by the golden ratio per step (dropping the left part on a tie), for at most `steps` steps or
/// until it is no wider than `width`.
template <class F>
GoldenBracket golden_section(F&& f, double lo, double hi, int steps,
                             double width = -std::numeric_limits<double>::infinity()) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  GoldenBracket b{lo, hi, hi - g * (hi - lo), 0.0, lo + g * (hi - lo), 0.0};
  b.f1 = f(b.x1);
  b.f2 = f(b.x2);
  for (int k = 0; k < steps && b.hi - b.lo > width; ++k) {
    if (b.f1 < b.f2) {
      b.hi = b.x2, b.x2 = b.x1, b.f2 = b.f1;
      b.x1 = b.hi - g * (b.hi - b.lo), b.f1 = f(b.x1);
    } else {
      b.lo = b.x1, b.x1 = b.x2, b.f1 = b.f2;
      b.x2 = b.lo + g * (b.hi - b.lo), b.f2 = f(b.x2);
    }
  }
  return b;
}

}  // namespace survplan
