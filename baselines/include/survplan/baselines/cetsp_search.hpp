#pragma once
// A heuristic for the close-enough TSP (issue #25): the shortest closed tour from the depot that meets every
// location's ball, by an iterated local search over visiting orders (docs/bounds.md, section 4). A tour is an
// order of some balls and one touring point in each; a ball off the order is met by a leg of the polygon.
// - Touring points: each in turn moved to the point of its ball closest to the path through its neighbours (the
//   sum of two distances, minimised on the ball), until the length settles.
// - Moves: 2-opt on the polygon, and relocating a ball to the leg where the detour through its ball is cheapest
//   (nothing, when the leg already crosses it: the ball leaves the order).
// - Perturbation (ruin and recreate): a ball and its nearest neighbours leave the order; every ball the polygon no
//   longer meets goes back, in random order, where it costs least; then the local search. A result within a
//   threshold of the best tour, falling to 0 over the iterations, becomes the current tour (record-to-record travel). A
//   quarter of the perturbations are a double bridge instead: the order cut in three places, two runs swapped.
// The best tour's length is the exact shortest polygon of its order (shortest_ordered_tour), checked to meet every
// ball. Balls that contain another ball are left out from the start: meeting the smaller one meets them.
#include <functional>
#include <cstdint>
#include <utility>
#include <vector>

#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/baselines/stop_and_go.hpp"
#include "survplan/system/deadline.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/solvers/solver.hpp"

namespace survplan {

struct CetspSearchOptions {
  std::uint64_t seed = 1;
  Deadline deadline;              ///< the search returns its best tour when it expires
  long long iterations = 1000;    ///< perturbations, at most
  double ruin = 0.2;              ///< the largest share of the order's balls one perturbation removes
  double bridge = 0.25;           ///< the share of perturbations that are a double bridge instead (cetsp_search.cpp)
  double threshold = 0.001;       ///< record-to-record travel: a tour within this share of the best is accepted,
                                  ///< falling linearly to 0 over the iterations (not the time: cetsp_search.cpp)
  long long stall = 300;          ///< perturbations without a better tour before a restart from a new one (0: never)
  /// Called with the polygon of each shorter tour the search finds (before the final exact solve of its order).
  std::function<void(const NeighbourhoodPolygon&)> on_best;
};

struct CetspSearchResult {
  NeighbourhoodPolygon polygon;    ///< instance rows (depot first), touring points, exact length
  double order_lower_bound = 0.0;  ///< certified bound of every tour in that order (not of every tour)
  std::size_t implied = 0;         ///< locations left out because another's ball implies theirs
  long long iterations = 0, improvements = 0, restarts = 0;
  double seconds = 0.0, seconds_to_best = 0.0;
  std::vector<std::pair<double, double>> history;  ///< (seconds, length) at the start and each improvement
};

/// The best tour the search finds from `options.seed` within the deadline and the iterations.
CetspSearchResult cetsp_search(const Problem& problem, const CetspSearchOptions& options = {});

/// `cetsp`, a solver: the search's tour flown stop-and-go with straight legs (polygon_plan), as stop-and-go flies
/// the length-only sequencing's.
class CetspSolver : public Solver {
public:
  std::string name() const override { return "cetsp"; }
  std::vector<ParameterSpec> parameters() const override;

protected:
  Plan plan(const PlanContext& context) const override;
};

}  // namespace survplan
