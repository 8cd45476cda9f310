#pragma once
// A certified lower bound on the flight time of one visiting order (docs/bounds.md section 6): no trajectory within
// the limits (|v_xy| <= v_horiz, |a_xy| <= a_horiz, |v_z| <= v_vert, |a_z| <= a_vert), at rest at the depot at both
// ends, that meets the balls in this order is faster. A relaxation of the continuous problem: each leg between two
// visits is sampled at `samples` equal steps h, and between samples every such trajectory satisfies
// |v+ - v| <= a h, |p+ - p| <= v_max h and |p+ - p - h (v + v+) / 2| <= a h^2 / 4 (horizontal and vertical parts
// apart), the visits' positions in their balls. The legs share only the visits' states; a Lagrangian decomposition
// over them (multipliers from column generation) bounds the whole by a sum over legs, each certified over all its
// durations by Lagrangian bounds of LP duals, so an inexact solve only weakens it.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "survplan/system/deadline.hpp"
#include "survplan/model/instance.hpp"

namespace survplan {

/// A point of one leg's relaxation: its duration and the states (position, then velocity; 2 or 3 components each)
/// at its two ends. A column of the decomposition's master, valid for any multipliers.
struct OrderTimeColumn {
  double tau = 0.0;
  std::array<double, 6> start{}, end{};
};

/// What a bound of a neighbouring order can start from: multipliers of every visit's state (the depot at both ends
/// included, where they are 0) and each leg's columns. Any multipliers give a valid bound, so a start only changes
/// how fast the column generation gets there. It serves only a bound at as many steps per leg as its own
/// (`samples`): its columns are points of that relaxation, and from a looser one's columns and multipliers the
/// column generation settled on a lower value (issue #37: a full order re-bounded at 16 steps from its 8-step start
/// certified 25.66 s where a cold start certifies 25.87 s; at 2 steps it stayed at the length bound).
struct OrderTimeWarmStart {
  std::vector<std::array<double, 6>> multipliers;    ///< sequence.size() + 1
  std::vector<std::vector<OrderTimeColumn>> columns;  ///< sequence.size() legs
  int samples = 0;                                    ///< the steps per leg of the bound it came from
};

/// The start for the order with one more location at `position` (1..sequence.size()) of the sequence: the legs
/// that stay keep their columns, the split leg's two halves start empty, the new visit takes the mean of its
/// neighbours' multipliers.
OrderTimeWarmStart warm_start_with_insertion(const OrderTimeWarmStart& start, std::size_t position);

struct OrderTimeBoundOptions {
  /// A known flight time of this order (a verified tour's TTE): legs longer than it need not be searched. Without
  /// it the bound searches legs up to 1e5 s.
  std::optional<double> upper_s;
  double gap = 1e-3;     ///< column generation stops once its estimate is within this (relative) of the master's value
  int max_rounds = 400;  ///< column-generation rounds at the most
  int samples = 8;       ///< steps per leg (1..64): more is tighter and slower
  Deadline deadline;     ///< ends the column generation; the certification of its best multipliers follows
  /// Past it nothing more is solved: the bound is then the legs' shortest durations or the length bound
  /// (OrderTimeBound::cut_short). `bound --order` sets it to its time limit; unset, the bound always finishes.
  Deadline hard_deadline;
  const OrderTimeWarmStart* warm = nullptr;  ///< a start of this sequence's shape (ignored when it is not)
};

struct OrderTimeBound {
  double lower_s = 0.0;       ///< certified: no trajectory meeting the balls in this order is faster
  double relaxation_s = 0.0;  ///< the decomposition's certified value alone (lower_s also takes the length bound)
  double estimate_s = 0.0;    ///< its best multipliers' value on the pricing grid (not certified)
  std::size_t lps = 0;        ///< linear programs solved
  int rounds = 0;             ///< column-generation rounds
  bool converged = false;     ///< the column generation met its gap and the certified value is within the gap of
                              ///< its estimate (or of upper_s)
  OrderTimeWarmStart warm;    ///< the best multipliers and every column: a start for a neighbouring order
  /// Why the relaxation did not run to the end, when it did not (the bound is then the legs' shortest durations
  /// or the length bound): out of time or beyond the LPs memory holds.
  std::string cut_short;
};

/// The bound for `sequence` (instance rows, the depot first, each location once, as a solution's sequence).
/// Throws InputError for a sequence that does not start at row 0 or names a row twice or beyond the instance.
OrderTimeBound order_time_bound(const Problem& problem, const std::vector<std::size_t>& sequence,
                                const OrderTimeBoundOptions& options = {});

}  // namespace survplan
