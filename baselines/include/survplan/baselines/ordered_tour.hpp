#pragma once
// The shortest closed tour that meets balls in a given order: the convex core of the close-enough TSP
// (docs/bounds.md). Solved by a barrier method on its second-order-cone form; every answer carries a dual
// certificate, a lower bound of every tour in that order that holds however inexact the solve was.
#include <vector>

#include "survplan/system/deadline.hpp"
#include "survplan/model/kept_balls.hpp"
#include "survplan/model/vec.hpp"

namespace survplan {

struct OrderedTour {
  std::vector<Vec3> points;  ///< one per ball, in order, inside its ball (at the centre of a ball of radius 0)
  double length = 0.0;       ///< of the closed polygon through `points`
  double lower_bound = 0.0;  ///< certified: no closed tour meeting the balls in this order is shorter
  int newton_steps = 0;
};

struct OrderedTourOptions {
  double relative_gap = 1e-7;  ///< stop once length - lower_bound <= this share of length
  int max_newton_steps = 400;  ///< the bound stays valid when this stops the solve early, only weaker
  /// Stops the solve early too (between Newton steps): the points are still inside their balls, the bound valid.
  Deadline deadline;
};

/// The shortest closed polygon with one vertex in each ball, in order (ball 0 to 1, ..., the last back to 0).
/// Balls whose centres share one z are solved in the plane of that z.
OrderedTour shortest_ordered_tour(const std::vector<Ball>& balls, const OrderedTourOptions& options = {});

/// The dual bound of a tour in this order, sum over k of c_k.(u_{k-1} - u_k) - r_k |u_{k-1} - u_k|, where u_k is
/// the multiplier of the leg from ball k to ball k+1. Every u_k is first scaled into the unit ball, so the value is
/// a lower bound of every closed tour meeting the balls in this order for any u (docs/bounds.md).
double ordered_tour_dual_bound(const std::vector<Ball>& balls, std::vector<Vec3> u);

/// Length of the closed polygon through the points.
double closed_polygon_length(const std::vector<Vec3>& points);

/// The point of segment [a, b] closest to q: its share u of the segment (0 at a) and its distance to q.
struct SegmentPoint {
  double u = 0.0;
  double distance = 0.0;
};
SegmentPoint closest_on_segment(const Vec3& q, const Vec3& a, const Vec3& b);

}  // namespace survplan
