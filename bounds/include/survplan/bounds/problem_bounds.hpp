#pragma once
// Every certified bound of a single-vehicle problem at once: what `survplan bound` prints and the sweep records.
#include <optional>

#include "survplan/bounds/cetsp_bound.hpp"
#include "survplan/bounds/tte_bound.hpp"

namespace survplan {

struct ProblemBounds {
  CetspResult tour;                       ///< the close-enough TSP of the instance's own balls (3D where it is)
  std::optional<CetspResult> horizontal;  ///< of the balls projected to the plane; none for a planar instance
  TteBound tte;
  bool planar = true;                     ///< every location at one altitude
  double seconds = 0.0;                   ///< wall time of both searches
  /// The bound of the horizontal length the TTE bound used.
  double horizontal_lb_m() const { return horizontal ? horizontal->lower_bound : tour.lower_bound; }
  bool proven() const { return tour.proven && (!horizontal || horizontal->proven); }
};

/// Both searches share `time_limit_s` (the first gets half of it when there are two); `gap` as in CetspOptions.
ProblemBounds problem_bounds(const Problem& problem, std::optional<double> time_limit_s, double gap = 1e-6);

}  // namespace survplan
