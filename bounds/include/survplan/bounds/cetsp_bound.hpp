#pragma once
// The close-enough TSP solved with a certificate: the shortest closed tour from the depot that meets every
// location's ball, by branch-and-bound over partial visiting orders (after Coutinho et al., INFORMS J. Computing
// 2016; docs/bounds.md). Anytime: at its deadline it reports the best tour and the bound it has proven.
#include <cstdint>
#include <vector>

#include "survplan/system/deadline.hpp"
#include "survplan/model/instance.hpp"

namespace survplan {

struct CetspOptions {
  double gap = 1e-6;  ///< stop once (upper - lower) / upper is at most this (0.0001 %)
  Deadline deadline;
  bool horizontal = false;               ///< project every ball to the plane z = 0 (the bound of the horizontal length)
  std::size_t max_open_nodes = 100'000'000;  ///< 16 bytes each (and 12 per node ever made); the search stops, with its bound, beyond
};

struct CetspResult {
  double lower_bound = 0.0;  ///< certified: no closed tour from the depot meeting every ball is shorter
  double upper_bound = 0.0;  ///< the length of `points`' closed polygon, a tour that meets every ball
  std::vector<std::size_t> order;  ///< instance rows of the tour's vertices, the depot first
  std::vector<Vec3> points;        ///< the vertices, each inside the ball of its row
  std::int64_t nodes = 0;          ///< subproblems solved
  std::size_t implied = 0;         ///< locations left out because another ball or the depot implies them
  bool proven = false;             ///< the gap was reached
  bool exact_tsp = false;          ///< every radius is 0: the exact Euclidean TSP answered
  std::string stopped_by;          ///< "gap", "deadline" or "node limit"
  double relative_gap() const { return upper_bound > 0.0 ? (upper_bound - lower_bound) / upper_bound : 0.0; }
};

/// The balls are problem.radius(i) around each location (the depot's own radius where its row gives one, else 0).
CetspResult solve_cetsp(const Problem& problem, const CetspOptions& options = {});

}  // namespace survplan
