#pragma once
// The certified core of the flight-time bound of one order (docs/bounds.md, section 6): what its validity rests on,
// apart from the search that only makes it tight (order_time_bound.cpp: the pricing grid, column generation, the
// smoothing, which cuts to add, the certification's search over durations).
// - "The relaxation": a leg's rows, which every trajectory of duration tau within the limits satisfies
//   (LegRelaxation::build and ::add_cut; any set of tangent rows of a norm is a relaxation of it).
// - "Certified": the Lagrangian bound of any duals (lagrangian_bound), with its margin for rounding.
// The slack of every dynamics row keeps each LP feasible; its cost only makes a range no trajectory fits high.
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "survplan/lp/linear_program.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/model/limits.hpp"
#include "survplan/model/vec.hpp"

namespace survplan::detail {

inline constexpr double kPenalty = 1e4;      // [s per m, s per m/s] of the slack
inline constexpr int kFirstDirections = 16;  // tangents of every norm before any cut

// A linear program with boxed columns: min cost.x, rows lo <= a.x <= hi (one side may be infinite).
struct Lp {
  struct Row {
    Terms a;
    double lo, hi;
  };
  std::vector<double> lo, hi, cost;
  std::vector<Row> rows;

  void row(Terms a, double l, double h) { rows.push_back({std::move(a), l, h}); }
};

// The Lagrangian bound of the duals y: sum_i y_i b_i + sum_j min over [lo_j, hi_j] of (c - A^T y)_j x_j, b_i the
// row bound on y_i's side (y_i = 0 where that side is infinite). It holds for any y; in long double with a margin
// of 1e-12 of the sum of the terms' magnitudes, which covers the rounding of the sums (docs/bounds.md).
inline double lagrangian_bound(const Lp& lp, const double* y) {
  std::vector<long double> d(lp.cost.begin(), lp.cost.end());
  long double value = 0.0L, magnitude = 0.0L;
  for (std::size_t i = 0; i < lp.rows.size(); ++i) {
    const Lp::Row& r = lp.rows[i];
    const long double yi = y[i];
    const double b = yi > 0.0L ? r.lo : r.hi;
    if (yi == 0.0L || !std::isfinite(b)) continue;
    value += yi * b, magnitude += std::fabs(yi * b);
    for (const auto& [j, a] : r.a) d[static_cast<std::size_t>(j)] -= yi * a, magnitude += std::fabs(yi * a);
  }
  for (std::size_t j = 0; j < d.size(); ++j) {
    const long double term = d[j] > 0.0L ? d[j] * lp.lo[j] : d[j] * lp.hi[j];
    value += term, magnitude += std::fabs(term);
  }
  return static_cast<double>(value - 1e-12L * magnitude);
}

// What both ends of a leg share with the neighbouring legs: position and velocity, 2 * dims numbers.
using State = std::array<double, 6>;

// One leg's relaxation, visit a to visit b in M steps of h = tau / M, on columns x_i, v_i (i = 0..M) and a slack.
// Every trajectory of duration tau within the limits satisfies, between samples,
//   |v+ - v| <= a h,  |x+ - x| <= V h,  |x+ - x - h (v + v+) / 2| <= a h^2 / 4,  |v| <= V
// (horizontal norms, the vertical part alike), its ends in their balls. Each norm |u| <= r enters as tangent rows
// n.u <= r, which every point of the disc (ball) meets, so any set of them is a relaxation: the LPs start from a
// few directions and add the tangent where their point exceeds a norm (cutting planes).
// The drift is tighter than its norm: along any unit n, the acceleration's component lies in [-a, a], so the drift
// D = x+ - x - t (v + v+) / 2 and the velocity change w = v+ - v over a step t satisfy |n.D| <= a t^2 / 4 -
// (n.w)^2 / (4 a) (the bang-bang bound of a displacement for a given velocity change: the most is a tau' (t - tau')
// with w = a (2 tau' - t)). Since (n.w)^2 >= 2 q (n.w) - q^2 for every q, with q = kappa a t each
//   n.D + (kappa t / 2) n.w <= (1 + kappa^2) a t^2 / 4
// holds for every kappa: a drift cut with kappa != 0, its coefficients affine in t like the plain drift row's.
class LegRelaxation {
public:
  struct End {
    Vec3 centre;
    double radius;
    bool rest;  // the depot: at rest
  };
  // A norm constraint: the ball of end sample i, or the speed at sample i, or the acceleration, step length or
  // drift of step i.
  enum class Kind { ball, speed, accel, step, drift };
  struct Norm {
    Kind kind;
    int i, span = 1;  // the step from sample i to i + span
  };
  struct Cut {
    int norm;
    Vec3 n;
    double kappa = 0.0;  // a drift's tangent of its velocity change (below): 0 is the plain drift row
  };

  LegRelaxation(const Problem& problem, End a, End b, int steps)
      : limits_(problem.limits), dims_(problem.instance.planar() ? 2 : 3), steps_(steps), ends_{a, b} {
    for (int e = 0; e < 2; ++e)
      if (ends_[e].radius > 0.0) norms_.push_back({Kind::ball, e == 0 ? 0 : steps_});
    for (int i = 0; i <= steps_; ++i)
      if (!((i == 0 && a.rest) || (i == steps_ && b.rest))) norms_.push_back({Kind::speed, i});
    // Steps of 1, 2, 4, ... samples and the whole leg: so that M samples are never weaker than M / 2, nor than one.
    std::vector<int> spans;
    for (int span = 1; span <= steps_ && steps_ % span == 0; span *= 2) spans.push_back(span);
    if (spans.back() != steps_) spans.push_back(steps_);
    for (const int span : spans)
      for (int i = 0; i + span <= steps_; i += span)
        for (const Kind k : {Kind::accel, Kind::step, Kind::drift}) norms_.push_back({k, i, span});
    // The first directions: the axes' four (and in 3D the balls' six) and the diagonals.
    for (std::size_t f = 0; f < norms_.size(); ++f) {
      const bool sphere = norms_[f].kind == Kind::ball && dims_ == 3;
      for (int m = 0; m < kFirstDirections; ++m) {
        const double t = 2.0 * std::numbers::pi * m / kFirstDirections;
        first_.push_back({static_cast<int>(f), Vec3(std::cos(t), std::sin(t), 0.0)});
      }
      if (!sphere) continue;
      for (int m = 0; m < 8; ++m)
        first_.push_back({static_cast<int>(f), Vec3(m & 1 ? 1 : -1, m & 2 ? 1 : -1, m & 4 ? 1 : -1).normalized()});
      for (const double z : {1.0, -1.0}) first_.push_back({static_cast<int>(f), Vec3(0, 0, z)});
    }
  }

  int state_size() const { return 2 * dims_; }
  int steps() const { return steps_; }
  int x(int i, int d) const { return i * 2 * dims_ + d; }
  int v(int i, int d) const { return i * 2 * dims_ + dims_ + d; }
  int slack() const { return (steps_ + 1) * 2 * dims_; }
  // The column of state component c (positions, then velocities) at end e (0 or 1).
  int state_column(int e, int c) const {
    const int i = e == 0 ? 0 : steps_;
    return c < dims_ ? x(i, c) : v(i, c - dims_);
  }
  const std::vector<Cut>& first_cuts() const { return first_; }

  // The least duration: the horizontal and vertical gaps between the two balls at full speed.
  double shortest() const {
    const Vec3 &a = ends_[0].centre, &b = ends_[1].centre;
    const double gap = ends_[0].radius + ends_[1].radius;
    const double h = std::max(0.0, std::hypot(a.x() - b.x(), a.y() - b.y()) - gap);
    const double z = std::max(0.0, std::abs(a.z() - b.z()) - gap);
    return std::max(h / limits_.v_horiz, dims_ == 3 ? z / limits_.v_vert : 0.0);
  }

  // The relaxation at duration tau with these cuts, its positions boxed for every duration up to box_tau (so that
  // the same columns serve a range of durations). The slack (at kPenalty per unit, boxed [0, slack_max]) loosens
  // every dynamics row: with slack_max > 0 the LP is feasible at every duration, and one no trajectory fits gets a
  // high value, never a wrong one.
  Lp build(double tau, double box_tau, double slack_max, const std::vector<Cut>& cuts) const {
    const double h = tau / steps_;
    Lp lp;
    lp.lo.assign(static_cast<std::size_t>(slack() + 1), 0.0);
    lp.hi = lp.lo, lp.cost = lp.lo;
    lp.hi.back() = slack_max, lp.cost.back() = kPenalty;
    for (int d = 0; d < dims_; ++d) {
      const double vmax = d < 2 ? limits_.v_horiz : limits_.v_vert;
      const double lo0 = ends_[0].centre[d] - ends_[0].radius, lo1 = ends_[1].centre[d] - ends_[1].radius;
      const double hi0 = ends_[0].centre[d] + ends_[0].radius, hi1 = ends_[1].centre[d] + ends_[1].radius;
      // |x(t) - x(0)| <= V t and |x(t) - x(tau)| <= V (tau - t) keep every sample within these.
      const double lo = 0.5 * (lo0 + lo1 - vmax * box_tau) - 1e-9, hi = 0.5 * (hi0 + hi1 + vmax * box_tau) + 1e-9;
      for (int i = 0; i <= steps_; ++i) {
        const auto xi = static_cast<std::size_t>(x(i, d)), vi = static_cast<std::size_t>(v(i, d));
        lp.lo[xi] = std::min(lo, std::min(lo0, lo1)), lp.hi[xi] = std::max(hi, std::max(hi0, hi1));
        const bool rest = (i == 0 && ends_[0].rest) || (i == steps_ && ends_[1].rest);
        lp.lo[vi] = rest ? 0.0 : -vmax, lp.hi[vi] = rest ? 0.0 : vmax;
      }
      for (int e = 0; e < 2; ++e) {
        const auto xi = static_cast<std::size_t>(x(e == 0 ? 0 : steps_, d));
        lp.lo[xi] = e == 0 ? lo0 : lo1, lp.hi[xi] = e == 0 ? hi0 : hi1;
        if (ends_[e].radius == 0.0) lp.lo[xi] = lp.hi[xi] = ends_[e].centre[d];
      }
    }
    if (dims_ == 3) {  // the vertical part of each step: one-sided rows, each side apart
      const double av = limits_.a_vert, vv = limits_.v_vert;
      for (const Norm& f : norms_) {
        const int i = f.i, j = f.i + f.span;
        const double t = h * f.span;
        for (const double s : {1.0, -1.0}) {
          if (f.kind == Kind::accel) lp.row({{v(j, 2), s}, {v(i, 2), -s}, {slack(), -1.0}}, -std::numeric_limits<double>::infinity(), av * t);
          if (f.kind == Kind::step) lp.row({{x(j, 2), s}, {x(i, 2), -s}, {slack(), -1.0}}, -std::numeric_limits<double>::infinity(), vv * t);
          if (f.kind == Kind::drift)  // the plain row, and the tangents of the velocity change at kappa = +-1/2
            for (const double kappa : {0.0, 0.5, -0.5})
              lp.row({{x(j, 2), s}, {x(i, 2), -s}, {v(i, 2), -0.5 * s * t * (1.0 + kappa)},
                      {v(j, 2), -0.5 * s * t * (1.0 - kappa)}, {slack(), -1.0}},
                     -std::numeric_limits<double>::infinity(), (1.0 + kappa * kappa) * av * t * t / 4.0);
        }
      }
    }
    for (const Cut& c : cuts) add_cut(lp, c, h);
    return lp;
  }

  // The tangent row of cut c at step h.
  void add_cut(Lp& lp, const Cut& c, double h) const {
    Terms a;
    double bound = 0.0;
    const Norm& f = norms_[static_cast<std::size_t>(c.norm)];
    const double t = h * f.span;
    vector_terms(f, h, [&](int d, int column, double s) {
      // The kappa term n.w (t kappa / 2) falls on the velocities' columns, which the drift already has.
      if (c.kappa != 0.0 && column == v(f.i + f.span, d)) s += 0.5 * c.kappa * t;
      if (c.kappa != 0.0 && column == v(f.i, d)) s -= 0.5 * c.kappa * t;
      a.push_back({column, s * c.n[d]});
    }, bound);
    if (c.kappa != 0.0) bound *= 1.0 + c.kappa * c.kappa;
    if (f.kind == Kind::ball) bound += c.n.dot(ends_[f.i == 0 ? 0 : 1].centre);
    else a.push_back({slack(), -1.0});
    lp.row(std::move(a), -std::numeric_limits<double>::infinity(), bound);
  }

  // The cuts that the point x (the LP's columns) needs: the tangent of every norm that it exceeds by more than
  // tolerance (relative to the norm's bound). Which cuts are added only steers the LPs: order_time_bound.cpp.
  std::vector<Cut> violated(const double* sol, double tau, double tolerance) const;

private:
  // The vector u of a norm, as terms (component d, column, coefficient), and the norm's bound at step h.
  template <class Term>
  void vector_terms(const Norm& f, double step, Term&& term, double& bound) const {
    const double h = step * f.span;
    const int j = f.i + f.span;
    const int dims = f.kind == Kind::ball ? dims_ : 2;
    for (int d = 0; d < dims; ++d) {
      switch (f.kind) {
        case Kind::ball: term(d, x(f.i, d), 1.0); break;
        case Kind::speed: term(d, v(f.i, d), 1.0); break;
        case Kind::accel: term(d, v(j, d), 1.0), term(d, v(f.i, d), -1.0); break;
        case Kind::step: term(d, x(j, d), 1.0), term(d, x(f.i, d), -1.0); break;
        case Kind::drift:
          term(d, x(j, d), 1.0), term(d, x(f.i, d), -1.0);
          term(d, v(j, d), -0.5 * h), term(d, v(f.i, d), -0.5 * h);
          break;
      }
    }
    switch (f.kind) {
      case Kind::ball: bound = ends_[f.i == 0 ? 0 : 1].radius; break;
      case Kind::speed: bound = limits_.v_horiz; break;
      case Kind::accel: bound = limits_.a_horiz * h; break;
      case Kind::step: bound = limits_.v_horiz * h; break;
      case Kind::drift: bound = limits_.a_horiz * h * h / 4.0; break;
    }
  }

  VehicleLimits limits_;
  int dims_, steps_;
  std::array<End, 2> ends_;
  std::vector<Norm> norms_;
  std::vector<Cut> first_;
};

}  // namespace survplan::detail
