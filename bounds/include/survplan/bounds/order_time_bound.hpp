#pragma once
// A certified lower bound on the flight time of one visiting order (docs/bounds.md, "The flight time of an order"):
// no trajectory within the limits (|v_xy| <= v_horiz, |a_xy| <= a_horiz, |v_z| <= v_vert, |a_z| <= a_vert), at rest
// at the depot at both ends, that meets the balls in this order is faster. A relaxation of the continuous problem:
// at the visits the positions lie in their balls and the velocities within the speed limits, and between two
// visits tau apart every such trajectory satisfies |v+ - v| <= a tau, |p+ - p| <= v_max tau and
// |p+ - p - tau (v + v+) / 2| <= a tau^2 / 4 (horizontal and vertical parts apart). Branch-and-bound over the legs'
// durations makes that non-convex relaxation linear on each box (McCormick, secants, polygons outside the discs);
// every node's value is a safe Lagrangian bound from its LP's dual, so an inexact solve only weakens it.
#include <cstddef>
#include <optional>
#include <vector>

#include "survplan/core/deadline.hpp"
#include "survplan/core/instance.hpp"

namespace survplan {

struct OrderTimeBoundOptions {
  /// A known flight time of this order (a verified tour's TTE): legs longer than it need not be searched. Without
  /// it the bound searches legs up to 1e5 s.
  std::optional<double> upper_s;
  double gap = 0.01;              ///< stop once (upper - lower) <= gap * upper (with an upper bound)
  std::size_t max_nodes = 20000;  ///< LPs solved at the most
  int sides = 16;                 ///< sides of the polygons around the speed and acceleration discs
  int tighten_rounds = 8;         ///< rounds of bound tightening of the legs' durations at the root
  Deadline deadline;
};

struct OrderTimeBound {
  double lower_s = 0.0;  ///< certified: no trajectory meeting the balls in this order is faster
  std::size_t nodes = 0;  ///< linear programs solved
  bool converged = false;  ///< stopped by the gap (or the whole tree searched), not by the deadline or nodes
};

/// The bound for `sequence` (instance rows, the depot first, each location once, as a solution's sequence).
/// Throws InputError for a sequence that does not start at row 0 or names a row twice or beyond the instance.
OrderTimeBound order_time_bound(const Problem& problem, const std::vector<std::size_t>& sequence,
                                const OrderTimeBoundOptions& options = {});

}  // namespace survplan
