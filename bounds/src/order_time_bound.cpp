// The certified flight-time bound of one visiting order (order_time_bound.hpp, docs/bounds.md).
#include "survplan/bounds/order_time_bound.hpp"

#include <glpk.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/bounds/tte_bound.hpp"
#include "survplan/core/error.hpp"

namespace survplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kLongestLeg = 1e5;  // [s] without a known flight time
constexpr double kPenalty = 1e4;     // [s per m, s per m/s] of the slack that keeps every node's LP feasible
constexpr double kMaxSlack = 1e4;    // [m, m/s]

// A linear program with boxed columns: min cost.x, rows lo <= a.x <= hi (one side may be infinite).
struct Lp {
  struct Row {
    std::vector<std::pair<int, double>> a;
    double lo, hi;
  };
  std::vector<double> lo, hi, cost;
  std::vector<Row> rows;

  int column(double l, double h, double c = 0.0) {
    lo.push_back(l), hi.push_back(h), cost.push_back(c);
    return static_cast<int>(lo.size()) - 1;
  }
  void row(std::vector<std::pair<int, double>> a, double l, double h) { rows.push_back({std::move(a), l, h}); }
};

struct Solved {
  double bound = -kInf;  // certified: no x in the columns' box that meets every row has a lower cost
  std::vector<double> x;
  bool solved = false;
};

// The Lagrangian bound of the duals y: sum_i y_i b_i + sum_j min over [lo_j, hi_j] of (c - A^T y)_j x_j, b_i the
// row bound on y_i's side (y_i = 0 where that side is infinite). It holds for any y; in long double with a margin
// of 1e-12 of the sum of the terms' magnitudes, which covers the rounding of the sums (docs/bounds.md).
double lagrangian_bound(const Lp& lp, const std::vector<double>& y) {
  std::vector<long double> d(lp.cost.begin(), lp.cost.end());
  long double value = 0.0L, magnitude = 0.0L;
  for (std::size_t i = 0; i < lp.rows.size(); ++i) {
    const Lp::Row& r = lp.rows[i];
    long double yi = y[i];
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

Solved solve(const Lp& lp, double seconds) {
  glp_prob* p = glp_create_prob();
  glp_set_obj_dir(p, GLP_MIN);
  const int n = static_cast<int>(lp.lo.size()), m = static_cast<int>(lp.rows.size());
  glp_add_cols(p, n);
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    glp_set_col_bnds(p, j + 1, lp.lo[k] == lp.hi[k] ? GLP_FX : GLP_DB, lp.lo[k], lp.hi[k]);
    glp_set_obj_coef(p, j + 1, lp.cost[k]);
  }
  glp_add_rows(p, m);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (int i = 0; i < m; ++i) {
    const Lp::Row& r = lp.rows[static_cast<std::size_t>(i)];
    const int type = std::isfinite(r.lo) ? (std::isfinite(r.hi) ? GLP_DB : GLP_LO) : GLP_UP;
    glp_set_row_bnds(p, i + 1, type, std::isfinite(r.lo) ? r.lo : 0.0, std::isfinite(r.hi) ? r.hi : 0.0);
    for (const auto& [j, a] : r.a) ia.push_back(i + 1), ja.push_back(j + 1), ar.push_back(a);
  }
  glp_load_matrix(p, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.presolve = GLP_OFF;
  parm.tm_lim = static_cast<int>(std::clamp(1e3 * seconds, 1.0, 1e9));
  Solved out;
  if (glp_simplex(p, &parm) == 0 && glp_get_status(p) == GLP_OPT) {
    std::vector<double> y(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) y[static_cast<std::size_t>(i)] = glp_get_row_dual(p, i + 1);
    out.x.resize(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) out.x[static_cast<std::size_t>(j)] = glp_get_col_prim(p, j + 1);
    out.bound = lagrangian_bound(lp, y);
    out.solved = true;
  }
  glp_delete_prob(p);
  return out;
}

using Terms = std::vector<std::pair<int, double>>;

// The relaxation of one order on a box of leg durations. Visits j = 0..n (the depot at both ends), legs k = 0..n-1
// from visit k to k + 1; the columns tau_k come first.
class Relaxation {
public:
  struct LegColumns {
    std::array<int, 3> w{}, v0{}, v1{};
    int slack = 0;
  };
  struct Built {
    Lp lp;
    std::vector<LegColumns> legs;
  };

  Relaxation(const Problem& problem, const std::vector<std::size_t>& sequence, int sides)
      : problem_(problem), planar_(problem.instance.planar()), dims_(planar_ ? 2 : 3) {
    rows_ = sequence;
    rows_.push_back(sequence.front());
    for (int m = 0; m < sides; ++m) {
      const double a = 2.0 * std::numbers::pi * m / sides;
      discs_.emplace_back(std::cos(a), std::sin(a));
    }
    // Directions around a 3D ball: the disc's at five elevations, and the poles.
    for (const double e : {-1.0, -0.5, 0.0, 0.5, 1.0})
      for (const auto& [x, y] : discs_) sphere_.push_back(Vec3(x * std::cos(e), y * std::cos(e), std::sin(e)));
    sphere_.push_back(Vec3(0, 0, 1)), sphere_.push_back(Vec3(0, 0, -1));
  }

  std::size_t legs() const { return rows_.size() - 1; }

  // The shortest each leg can take: the horizontal and vertical gaps between its balls at full speed.
  double shortest_leg(std::size_t k) const {
    const Vec3 &a = centre(k), &b = centre(k + 1);
    const double gap = radius(k) + radius(k + 1);
    const double h = std::max(0.0, std::hypot(a.x() - b.x(), a.y() - b.y()) - gap);
    const double v = std::max(0.0, std::abs(a.z() - b.z()) - gap);
    return std::max(h / problem_.limits.v_horiz, planar_ ? 0.0 : v / problem_.limits.v_vert);
  }

  // The LP on the legs' durations in [lo_k, hi_k].
  Built build(const std::vector<double>& lo, const std::vector<double>& hi) const {
    const VehicleLimits& l = problem_.limits;
    Built b;
    Lp& lp = b.lp;
    const std::size_t n = legs();
    for (std::size_t k = 0; k < n; ++k) lp.column(lo[k], hi[k], 1.0);
    std::vector<std::array<int, 3>> p(n + 1), v(n + 1);
    for (std::size_t j = 0; j <= n; ++j) {
      const double r = radius(j);
      const bool rest = j == 0 || j == n;
      for (std::size_t d = 0; d < static_cast<std::size_t>(dims_); ++d) {
        const double c = centre(j)[static_cast<int>(d)], vmax = d < 2 ? l.v_horiz : l.v_vert;
        p[j][d] = lp.column(c - r, c + r);
        v[j][d] = lp.column(rest ? 0.0 : -vmax, rest ? 0.0 : vmax);
      }
      add_ball(lp, p[j], j);
      disc_rows(lp, {{v[j][0], 1.0}}, {{v[j][1], 1.0}}, {}, l.v_horiz);
    }
    for (std::size_t k = 0; k < n; ++k)
      b.legs.push_back(add_leg(lp, static_cast<int>(k), lo[k], hi[k], p[k], p[k + 1], v[k], v[k + 1]));
    return b;
  }

  // How far the LP's point is from the leg's true constraints: |w - tau m| and the secant's excess over tau^2.
  double violation(const Built& b, const std::vector<double>& x, std::size_t k) const {
    const LegColumns& cols = b.legs[k];
    const double tau = x[k];
    const auto at = [&](int column) { return x[static_cast<std::size_t>(column)]; };
    double worst = (b.lp.hi[k] - tau) * (tau - b.lp.lo[k]) * problem_.limits.a_horiz / 4.0;
    for (std::size_t d = 0; d < static_cast<std::size_t>(dims_); ++d)
      worst += std::abs(at(cols.w[d]) - tau * 0.5 * (at(cols.v0[d]) + at(cols.v1[d])));
    return worst;
  }

private:
  const Vec3& centre(std::size_t j) const { return problem_.instance.locations[rows_[j]].position; }
  double radius(std::size_t j) const { return problem_.radius(rows_[j]); }

  // For every direction n of the discs: n.(x, y) + extra <= bound, x and y sums of columns. Every point of the
  // disc |(x, y)| <= r meets these: the polygon lies outside the disc, a relaxation of it.
  void disc_rows(Lp& lp, const Terms& x, const Terms& y, const Terms& extra, double bound) const {
    for (const auto& [nx, ny] : discs_) {
      Terms a = extra;
      for (const auto& [c, s] : x) a.push_back({c, s * nx});
      for (const auto& [c, s] : y) a.push_back({c, s * ny});
      lp.row(std::move(a), -kInf, bound);
    }
  }

  void add_ball(Lp& lp, const std::array<int, 3>& p, std::size_t j) const {
    const double r = radius(j);
    if (r == 0.0) return;  // the columns are fixed at the centre
    const Vec3& c = centre(j);
    if (planar_) {
      disc_rows(lp, {{p[0], 1.0}}, {{p[1], 1.0}}, {}, r);  // about the centre: shifted below
      for (std::size_t i = lp.rows.size() - discs_.size(), m = 0; i < lp.rows.size(); ++i, ++m)
        lp.rows[i].hi += discs_[m].first * c.x() + discs_[m].second * c.y();
    } else {
      for (const Vec3& u : sphere_) lp.row({{p[0], u.x()}, {p[1], u.y()}, {p[2], u.z()}}, -kInf, r + u.dot(c));
    }
  }

  // One leg: the velocity change, the displacement at full speed and the displacement about the mean velocity,
  // each within its limit, w = tau (v0 + v1) / 2 by McCormick on the box. A slack per leg at a high cost keeps the
  // LP feasible on boxes no trajectory fits: their bound is then high, never wrong.
  LegColumns add_leg(Lp& lp, int k, double lo, double hi, const std::array<int, 3>& p0, const std::array<int, 3>& p1,
                     const std::array<int, 3>& v0, const std::array<int, 3>& v1) const {
    const VehicleLimits& l = problem_.limits;
    LegColumns cols;
    const int slack = cols.slack = lp.column(0.0, kMaxSlack, kPenalty);
    for (std::size_t d = 0; d < static_cast<std::size_t>(dims_); ++d) {
      const double vmax = d < 2 ? l.v_horiz : l.v_vert;
      cols.v0[d] = v0[d], cols.v1[d] = v1[d];
      const int w = cols.w[d] = lp.column(-hi * vmax, hi * vmax);
      // McCormick of w = tau m with m = (v0 + v1) / 2 in [-vmax, vmax] and tau in [lo, hi].
      const auto mccormick = [&](double tau_coef, double m_coef, double wlo, double whi) {
        lp.row({{w, 1.0}, {k, tau_coef}, {v0[d], 0.5 * m_coef}, {v1[d], 0.5 * m_coef}}, wlo, whi);
      };
      mccormick(vmax, -lo, lo * vmax, kInf);     // w >= lo m - vmax tau + lo vmax
      mccormick(-vmax, -hi, -hi * vmax, kInf);   // w >= hi m + vmax tau - hi vmax
      mccormick(vmax, -hi, -kInf, hi * vmax);    // w <= hi m - vmax tau + hi vmax
      mccormick(-vmax, -lo, -kInf, -lo * vmax);  // w <= lo m + vmax tau - lo vmax
    }
    // tau^2 <= (lo + hi) tau - lo hi on [lo, hi]: the right side of the mean-velocity rule, made linear.
    const double secant = lo + hi, offset = lo * hi;
    const Terms dvx{{v1[0], 1.0}, {v0[0], -1.0}}, dvy{{v1[1], 1.0}, {v0[1], -1.0}};
    const Terms dpx{{p1[0], 1.0}, {p0[0], -1.0}}, dpy{{p1[1], 1.0}, {p0[1], -1.0}};
    Terms ex = dpx, ey = dpy;
    ex.push_back({cols.w[0], -1.0}), ey.push_back({cols.w[1], -1.0});
    disc_rows(lp, dvx, dvy, {{k, -l.a_horiz}, {slack, -1.0}}, 0.0);
    disc_rows(lp, dpx, dpy, {{k, -l.v_horiz}, {slack, -1.0}}, 0.0);
    disc_rows(lp, ex, ey, {{k, -l.a_horiz / 4.0 * secant}, {slack, -1.0}}, -l.a_horiz / 4.0 * offset);
    if (dims_ == 3) {
      for (const double s : {1.0, -1.0}) {
        lp.row({{v1[2], s}, {v0[2], -s}, {k, -l.a_vert}, {slack, -1.0}}, -kInf, 0.0);
        lp.row({{p1[2], s}, {p0[2], -s}, {k, -l.v_vert}, {slack, -1.0}}, -kInf, 0.0);
        lp.row({{p1[2], s}, {p0[2], -s}, {cols.w[2], -s}, {k, -l.a_vert / 4.0 * secant}, {slack, -1.0}}, -kInf,
               -l.a_vert / 4.0 * offset);
      }
    }
    return cols;
  }

  const Problem& problem_;
  bool planar_;
  int dims_;
  std::vector<std::size_t> rows_;
  std::vector<std::pair<double, double>> discs_;
  std::vector<Vec3> sphere_;
};

struct Node {
  double bound;
  std::vector<double> lo, hi;
  bool operator>(const Node& other) const { return bound > other.bound; }
};

void check_sequence(const Problem& problem, const std::vector<std::size_t>& sequence) {
  const std::size_t n = problem.instance.size();
  if (sequence.empty() || sequence.front() != 0)
    throw InputError("the flight-time bound needs a sequence that starts at the depot, row 0");
  std::vector<bool> seen(n, false);
  for (const auto row : sequence) {
    if (row >= n) throw InputError(fmt::format("the sequence names row {}, beyond the instance's {} rows", row, n));
    if (seen[row]) throw InputError(fmt::format("the sequence names row {} twice", row));
    seen[row] = true;
  }
}

// Bound tightening: each leg's shortest and longest duration over the relaxation of the box with every slack at 0
// and the whole no longer than `upper`, in rounds while a leg's range shrinks by 1 % or more. What it cuts away is
// no trajectory, or one of at least `upper`. Returns false if the box holds none of them.
bool tighten(const Relaxation& relaxation, std::vector<double>& lo, std::vector<double>& hi, double upper,
             const Deadline& deadline, int rounds, std::size_t& lps) {
  const std::size_t legs = lo.size();
  for (int round = 0; round < rounds; ++round) {
    bool shrunk = false;
    for (std::size_t k = 0; k < legs && !deadline.expired(); ++k) {
      Relaxation::Built b = relaxation.build(lo, hi);
      for (const auto& leg : b.legs) b.lp.hi[static_cast<std::size_t>(leg.slack)] = 0.0;
      Terms total;
      for (std::size_t j = 0; j < legs; ++j) total.push_back({static_cast<int>(j), 1.0});
      b.lp.row(total, -kInf, upper);
      std::fill(b.lp.cost.begin(), b.lp.cost.end(), 0.0);
      const double before = hi[k] - lo[k];
      for (const double sign : {1.0, -1.0}) {
        b.lp.cost[k] = sign;
        const Solved s = solve(b.lp, deadline.limited() ? deadline.remaining_s() : 60.0);
        ++lps;
        if (!s.solved) continue;
        if (sign > 0) lo[k] = std::max(lo[k], s.bound);
        else hi[k] = std::min(hi[k], -s.bound);
        if (lo[k] > hi[k]) return false;
        b.lp.lo[k] = lo[k], b.lp.hi[k] = hi[k];
      }
      shrunk = shrunk || hi[k] - lo[k] < 0.99 * before;
    }
    if (!shrunk) break;
  }
  return true;
}

// Section 2's bound for this order alone: the rest-to-rest time of the shortest horizontal polygon that meets the
// balls in this order (certified by its dual), and the vertical part.
double length_bound(const Problem& problem, const std::vector<std::size_t>& sequence) {
  std::vector<Ball> balls;
  for (const auto row : sequence) {
    const Vec3& c = problem.instance.locations[row].position;
    balls.push_back({Vec3(c.x(), c.y(), 0.0), problem.radius(row)});
  }
  if (balls.size() < 2) return 0.0;
  return tte_lower_bound(problem, shortest_ordered_tour(balls).lower_bound).tte_s;
}

}  // namespace

OrderTimeBound order_time_bound(const Problem& problem, const std::vector<std::size_t>& sequence,
                                const OrderTimeBoundOptions& options) {
  problem.validate();
  check_sequence(problem, sequence);
  Relaxation relaxation(problem, sequence, std::max(options.sides, 4));
  const std::size_t legs = relaxation.legs();
  const double upper = options.upper_s ? *options.upper_s : kLongestLeg * static_cast<double>(legs);
  // A trajectory with a leg longer than upper - (the other legs' shortest) takes at least `upper`: the boxes below
  // cover every faster one, so the bound is min(upper, the tree's) whether or not `upper` is achievable.
  Node root{0.0, std::vector<double>(legs), std::vector<double>(legs)};
  double shortest = 0.0;
  for (std::size_t k = 0; k < legs; ++k) root.lo[k] = relaxation.shortest_leg(k), shortest += root.lo[k];
  OrderTimeBound out;
  if (shortest >= upper) {
    out.lower_s = upper, out.converged = true;
    return out;
  }
  for (std::size_t k = 0; k < legs; ++k) root.hi[k] = std::max(root.lo[k], upper - (shortest - root.lo[k]));
  root.bound = shortest;
  if (!tighten(relaxation, root.lo, root.hi, upper, options.deadline, options.tighten_rounds, out.nodes)) {
    out.lower_s = upper, out.converged = true;
    return out;
  }
  std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
  open.push(root);
  double floor = upper;  // the least bound of the boxes closed without children
  while (!open.empty()) {
    if (open.top().bound >= upper * (1.0 - options.gap)) break;  // every open box is within the gap
    if (options.deadline.expired() || out.nodes >= options.max_nodes) break;
    Node node = open.top();
    open.pop();
    const Relaxation::Built built = relaxation.build(node.lo, node.hi);
    const Solved s = solve(built.lp, options.deadline.limited() ? options.deadline.remaining_s() : 60.0);
    ++out.nodes;
    const double bound = s.solved ? std::max(node.bound, s.bound) : node.bound;
    if (!s.solved || bound >= upper * (1.0 - options.gap)) {
      floor = std::min(floor, bound);
      continue;
    }
    // Split the leg whose relaxation is loosest at the LP's point, near that point.
    std::size_t split = 0;
    double worst = -1.0;
    for (std::size_t k = 0; k < legs; ++k) {
      if (node.hi[k] - node.lo[k] < 1e-6 * (1.0 + node.hi[k])) continue;
      const double v = relaxation.violation(built, s.x, k);
      if (v > worst) worst = v, split = k;
    }
    if (worst <= 1e-9) {  // the LP's point is a trajectory of the relaxation's own constraints: nothing to split
      floor = std::min(floor, bound);
      continue;
    }
    const double lo = node.lo[split], hi = node.hi[split];
    const double at = std::clamp(s.x[split], lo + 0.2 * (hi - lo), hi - 0.2 * (hi - lo));
    Node left{bound, node.lo, node.hi}, right{bound, node.lo, node.hi};
    left.hi[split] = at, right.lo[split] = at;
    open.push(std::move(left));
    open.push(std::move(right));
  }
  out.converged = open.empty() || open.top().bound >= upper * (1.0 - options.gap);
  double lower = floor;
  if (!open.empty()) lower = std::min(lower, open.top().bound);
  out.lower_s = std::max(std::min(lower, upper), length_bound(problem, sequence));
  return out;
}

}  // namespace survplan
