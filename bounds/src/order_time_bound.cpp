// The certified flight-time bound of one visiting order (order_time_bound.hpp, docs/bounds.md section 6).
//
// Leg k joins visit k to visit k + 1; its relaxation, sampled at M equal steps of its duration tau, is convex for a
// fixed tau. The legs are coupled only through the position and velocity they share at each visit. Dualising that
// coupling with multipliers y (Lagrangian decomposition) gives, for ANY y,
//   T >= sum_k min over tau_k, leg k of [tau_k + y_k . s0_k - y_{k+1} . s1_k]          (y_0 = y_n = 0),
// since for a trajectory the y terms telescope to zero. Column generation (Dantzig-Wolfe) finds good multipliers,
// pricing each leg on a grid of durations; the last step certifies the bound of the best multipliers by a
// one-dimensional branch-and-bound over each leg's duration, with Lagrangian bounds of LP duals.
#include "survplan/bounds/order_time_bound.hpp"


#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <queue>

#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/bounds/tte_bound.hpp"
#include "survplan/lp/linear_program.hpp"
#include "survplan/system/error.hpp"

#include "leg_relaxation.hpp"

namespace survplan {
namespace {

using detail::LegRelaxation;
using detail::Lp;
using detail::State;
using detail::lagrangian_bound;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kLongestLeg = 1e5;    // [s] without a known flight time
constexpr double kArtificial = 20.0;   // [s per m, s per m/s] of the master's slack on a visit's coupling
constexpr double kShortestStep = 0.05; // [s] between the pricing grid's durations, at the least
constexpr double kGridRatio = 1.3;      // and their ratio, at the least
constexpr int kRefinements = 1;            // grid refinements about each round's best point
constexpr std::size_t kMostGridPoints = 28;  // per leg
constexpr int kRepairs = 4;                  // passes of generation and certification at the most
constexpr std::size_t kMostRepairedGridPoints = kMostGridPoints + kRepairs;
constexpr std::size_t kMostGridLps = 12000;  // the grids' LPs of one order at the most (measured: ~170 KB each)
constexpr double kFinestGrid = 2e-3;         // [relative] spacing below which the grid is not refined
constexpr double kMaxSlack = 1e4;       // [m, m/s]
// [relative] excess of a norm at which the leg LPs' cuts stop, and their rounds per solve at the most: none while
// pricing (it only steers the multipliers, and the first 16 tangents do that at half the time), fine where the
// bound is certified.
constexpr double kPricingTolerance = 1.0;
constexpr int kPricingCutRounds = 0;
constexpr double kSmoothing = 0.5;      // Wentges: the next multipliers' weight on the best so far
constexpr double kCertifyTolerance = 1e-4;
constexpr int kCertifyCutRounds = 30;
constexpr double kFinestInterval = 1e-4;  // [s] the certification splits no duration range further
constexpr std::size_t kWarmColumns = 48;  // per leg, passed on in a warm start

// The program of `lp` for CLP, unscaled (cuts are added to it later).
LinearProgram program_of(const Lp& lp) {
  const int n = static_cast<int>(lp.lo.size());
  LinearProgram program(0, n, false);
  for (int j = 0; j < n; ++j) {
    const auto k = static_cast<std::size_t>(j);
    program.set_column(j, lp.lo[k], lp.hi[k]);
    program.set_cost(j, lp.cost[k]);
  }
  for (const Lp::Row& r : lp.rows) program.add_row(r.a, r.lo, r.hi);
  return program;
}

}  // namespace

namespace detail {
// The cuts that the point x (the LP's columns) needs: the tangent of every norm that it exceeds by more than
// tolerance (relative to the norm's bound).
std::vector<LegRelaxation::Cut> LegRelaxation::violated(const double* sol, double tau, double tolerance) const {
  const double h = tau / steps_;
  std::vector<Cut> out;
  for (std::size_t f = 0; f < norms_.size(); ++f) {
    Vec3 u = Vec3::Zero();
    double bound = 0.0;
    vector_terms(norms_[f], h, [&](int d, int column, double s) { u[d] += s * sol[column]; }, bound);
    if (norms_[f].kind == Kind::ball) u -= ends_[norms_[f].i == 0 ? 0 : 1].centre;
    else if (sol[slack()] > 0.0) bound += sol[slack()];
    if (norms_[f].kind != Kind::ball || dims_ == 2) u.z() = 0.0;
    const double length = u.norm();
    if (length > bound * (1.0 + tolerance) + 1e-9) {
      out.push_back({static_cast<int>(f), u / length});
    } else if (norms_[f].kind == Kind::drift && length > 1e-9) {
      // The drift's bound less its velocity change along it (leg_relaxation.hpp), cut at that change's tangent.
      const Norm& n = norms_[f];
      const double t = h * n.span, a = limits_.a_horiz;
      const Vec3 dir = u / length;
      double w = 0.0;
      for (int d = 0; d < 2; ++d) w += dir[d] * (sol[v(n.i + n.span, d)] - sol[v(n.i, d)]);
      const double kappa = std::clamp(w / (a * t), -0.95, 0.95);
      if (length + w * w / (4.0 * a) > bound * (1.0 + tolerance) + 1e-9 && kappa != 0.0)
        out.push_back({static_cast<int>(f), dir, kappa});
    }
  }
  return out;
}
}  // namespace detail

namespace {

// An LP of one leg at one duration with its cuts, kept so that later solves start from its basis.
struct LegLp {
  double tau = 0.0;
  std::vector<LegRelaxation::Cut> cuts;
  LinearProgram model;
};

struct Priced {
  double value = kInf;  // tau + the objective
  double tau = 0.0;
  State s0{}, s1{};
};

class LegPricer {
public:
  LegPricer(LegRelaxation leg, double lo, double hi) : leg_(std::move(leg)) {
    for (double t = lo;; t = next_grid_point(t)) {
      const double tau = std::min(t, hi);
      grid_.push_back(make(tau, tau, 0.0, leg_.first_cuts()));
      if (tau >= hi) break;
    }
  }
  static double next_grid_point(double t) { return std::max(t + kShortestStep, t * kGridRatio); }
  // The grid's size for durations [lo, hi], before any refinement.
  static std::size_t grid_points(double lo, double hi) {
    std::size_t count = 1;
    for (double t = lo; std::min(t, hi) < hi; t = next_grid_point(t)) ++count;
    return count;
  }
  struct Range {
    double ta, tb;
  };
  // The grid's ranges, which cover [lo, hi].
  std::vector<Range> ranges() const {
    std::vector<Range> out;
    if (grid_.size() == 1) out.push_back({grid_[0].tau, grid_[0].tau});
    for (std::size_t i = 0; i + 1 < grid_.size(); ++i) out.push_back({grid_[i].tau, grid_[i + 1].tau});
    return out;
  }

  // Adds a grid point at duration tau (within the grid's range, not already on it, while the grid has room).
  void add_point(double tau) {
    if (grid_.size() >= kMostRepairedGridPoints || tau <= grid_.front().tau || tau >= grid_.back().tau) return;
    const auto it = std::lower_bound(grid_.begin(), grid_.end(), tau, [](const LegLp& g, double t) { return g.tau < t; });
    if (std::abs(it->tau - tau) < kFinestGrid * (1.0 + tau) ||
        std::abs(std::prev(it)->tau - tau) < kFinestGrid * (1.0 + tau))
      return;
    const std::vector<LegRelaxation::Cut> cuts = it->cuts;
    grid_.insert(it, make(tau, tau, 0.0, cuts));
  }

  // The objective's coefficients on the state columns of both ends.
  void objective(const State& in, const State& out) { in_ = in, out_ = out; }

  // The least value over the grid, after refining the grid about its best point (the new points stay).
  Priced price(std::size_t& lps) {
    Priced best;
    std::size_t at = 0;
    for (std::size_t i = 0; i < grid_.size(); ++i) {
      const Priced p = solve(grid_[i], lps, kPricingTolerance, kPricingCutRounds);
      if (p.value < best.value) best = p, at = i;
    }
    for (int level = 0; level < kRefinements && std::isfinite(best.value); ++level) {
      for (const std::size_t side : {at, at + 1}) {  // between at - 1 and at, then between at and at + 1
        if (side == 0 || side >= grid_.size() || grid_.size() >= kMostGridPoints) continue;
        const double ta = grid_[side - 1].tau, tb = grid_[side].tau;
        if (tb - ta < kFinestGrid * (1.0 + tb)) continue;
        LegLp g = make(0.5 * (ta + tb), 0.5 * (ta + tb), 0.0, grid_[side].cuts);
        const Priced p = solve(g, lps, kPricingTolerance, kPricingCutRounds);
        grid_.insert(grid_.begin() + static_cast<std::ptrdiff_t>(side), std::move(g));
        if (side <= at) ++at;
        if (p.value < best.value) best = p, at = side;
      }
    }
    return best;
  }

  // Over durations [ta, tb]: a certified lower bound of the least tau + the objective, and that sum at the middle
  // (where no trajectory of that duration exists, a high value). The bound takes the duals y of the middle's LP: the
  // Lagrangian bound of y is concave in tau (its tau terms are y_i a h, y_i V h, y_i a h^2 / 4 with y_i <= 0 on
  // upper rows, and mins of affine functions of h over the columns' boxes), so its least over the range is at one
  // of its ends.
  std::pair<double, double> range_bound(double ta, double tb, std::size_t& lps) const {
    const double mid = 0.5 * (ta + tb);
    LegLp middle = make(mid, tb, kMaxSlack, nearest(mid).cuts);
    const Priced p = solve(middle, lps, kCertifyTolerance, kCertifyCutRounds);
    std::vector<double> y(static_cast<std::size_t>(middle.model.rows()), 0.0);  // zero duals bound too
    if (std::isfinite(p.value)) std::copy(middle.model.duals(), middle.model.duals() + y.size(), y.begin());
    double bound = kInf;
    for (const double tau : {ta, tb}) {
      Lp at = leg_.build(tau, tb, kMaxSlack, middle.cuts);
      set_costs(at);
      bound = std::min(bound, tau + lagrangian_bound(at, y.data()));
    }
    return {bound, p.value};
  }

  // A bound over the grid's range r from the duals its two grid points' LPs hold (their last solve's, for the
  // current objective if price() ran last): no LP is solved. -inf where neither point was solved to optimality.
  double grid_bound(std::size_t r) const {
    const std::size_t a = std::min(r, grid_.size() - 1), b = std::min(r + 1, grid_.size() - 1);
    const double ta = grid_[a].tau, tb = grid_[b].tau;
    double best = -kInf;
    for (const std::size_t g : {a, b}) {
      const LinearProgram& model = grid_[g].model;
      if (!model.optimal()) continue;
      double bound = kInf;
      for (const double tau : {ta, tb}) {
        Lp at = leg_.build(tau, tb, kMaxSlack, grid_[g].cuts);
        set_costs(at);
        bound = std::min(bound, tau + lagrangian_bound(at, model.duals()));
      }
      best = std::max(best, bound);
    }
    return best;
  }

private:
  LegLp make(double tau, double box_tau, double slack_max, const std::vector<LegRelaxation::Cut>& cuts) const {
    return LegLp{tau, cuts, program_of(leg_.build(tau, box_tau, slack_max, cuts))};
  }
  const LegLp& nearest(double tau) const {
    const auto it = std::lower_bound(grid_.begin(), grid_.end(), tau, [](const LegLp& g, double t) { return g.tau < t; });
    return it == grid_.end() ? grid_.back() : *it;
  }

  void set_costs(Lp& lp) const {
    for (int c = 0; c < leg_.state_size(); ++c) {
      lp.cost[static_cast<std::size_t>(leg_.state_column(0, c))] += in_[static_cast<std::size_t>(c)];
      lp.cost[static_cast<std::size_t>(leg_.state_column(1, c))] -= out_[static_cast<std::size_t>(c)];
    }
  }

  // Solves g for the current objective: the primal simplex from its last basis, then the dual after each round of
  // cuts, until no norm is exceeded by more than tolerance or after `rounds` of them.
  Priced solve(LegLp& g, std::size_t& lps, double tolerance, int rounds) const {
    LinearProgram& model = g.model;
    for (int c = 0; c < leg_.state_size(); ++c) {
      model.set_cost(leg_.state_column(0, c), in_[static_cast<std::size_t>(c)]);
      model.set_cost(leg_.state_column(1, c), -out_[static_cast<std::size_t>(c)]);
    }
    model.solve(model.solved() ? LinearProgram::Start::primal_warm : LinearProgram::Start::dual);
    ++lps;
    for (int round = 0; round < rounds && model.optimal(); ++round) {
      const std::vector<LegRelaxation::Cut> cuts = leg_.violated(model.primal(), g.tau, tolerance);
      if (cuts.empty()) break;
      Lp rows;
      rows.lo.assign(static_cast<std::size_t>(leg_.slack() + 1), 0.0);
      for (const LegRelaxation::Cut& c : cuts) leg_.add_cut(rows, c, g.tau / leg_.steps()), g.cuts.push_back(c);
      for (const Lp::Row& r : rows.rows) model.add_row(r.a, -kInf, r.hi);
      model.solve(LinearProgram::Start::dual_warm);
      ++lps;
    }
    Priced p;
    if (!model.optimal()) return p;
    p.tau = g.tau, p.value = g.tau + model.objective();
    const double* x = model.primal();
    for (int c = 0; c < leg_.state_size(); ++c) {
      p.s0[static_cast<std::size_t>(c)] = x[leg_.state_column(0, c)];
      p.s1[static_cast<std::size_t>(c)] = x[leg_.state_column(1, c)];
    }
    return p;
  }
  LegRelaxation leg_;
  std::vector<LegLp> grid_;
  State in_{}, out_{};
};

// The restricted master of the decomposition: convex weights over each leg's columns, the coupled visits' states
// equal (slack at kArtificial per unit keeps it feasible from the first column on).
class Master {
public:
  Master(std::size_t legs, int state)
      : legs_(legs), state_(state), model_(static_cast<int>(legs + (legs - 1) * static_cast<std::size_t>(state)), 0, true) {
    const int rows = model_.rows();
    for (int r = 0; r < rows; ++r) {
      const double b = r < static_cast<int>(legs) ? 1.0 : 0.0;
      model_.set_row(r, b, b);
    }
    for (int r = static_cast<int>(legs); r < rows; ++r)
      for (const double s : {1.0, -1.0}) model_.add_column({{r, s}}, 0.0, kInf, kArtificial);
  }
  // The coupling row of state component c at visit j (1..legs-1).
  int coupling(std::size_t j, int c) const { return static_cast<int>(legs_ + (j - 1) * static_cast<std::size_t>(state_)) + c; }

  void add(std::size_t k, const Priced& p) {
    Terms elements{{static_cast<int>(k), 1.0}};
    for (int c = 0; c < state_; ++c) {
      if (k + 1 < legs_) elements.push_back({coupling(k + 1, c), p.s1[static_cast<std::size_t>(c)]});
      if (k > 0) elements.push_back({coupling(k, c), -p.s0[static_cast<std::size_t>(c)]});
    }
    model_.add_column(elements, 0.0, kInf, p.tau);
  }
  bool solve() {
    return model_.solve(model_.solved() ? LinearProgram::Start::primal_warm : LinearProgram::Start::fresh);
  }
  double value() const { return model_.objective(); }
  double convexity_dual(std::size_t k) const { return model_.duals()[k]; }
  // The multipliers of visit j's state (zero at the depot's ends, which are not coupled).
  State multipliers(std::size_t j) const {
    State y{};
    if (j == 0 || j >= legs_) return y;
    for (int c = 0; c < state_; ++c) y[static_cast<std::size_t>(c)] = model_.duals()[coupling(j, c)];
    return y;
  }

private:
  std::size_t legs_;
  int state_;
  LinearProgram model_;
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

// The certified minimum over leg k's durations of tau + the objective: a best-first search over duration ranges
// that splits the lowest until it is within `tolerance` of the least value found at a duration. The grid's ranges
// start with the bounds of their points' duals; one is solved at its middle when it comes first.
double certify(LegPricer& pricer, double tolerance, const Deadline& deadline, std::size_t& lps, double& least_tau) {
  struct Range {
    double bound, ta, tb;
    bool solved;
    bool operator>(const Range& other) const { return bound > other.bound; }
  };
  std::priority_queue<Range, std::vector<Range>, std::greater<>> open;
  pricer.price(lps);  // the grid's duals now belong to this objective
  double best = kInf;  // the least value of a certification LP at a duration
  const auto push = [&](double ta, double tb, double floor) {
    const auto [bound, value] = pricer.range_bound(ta, tb, lps);
    open.push({std::max(bound, floor), ta, tb, true});
    if (value < best) best = value, least_tau = 0.5 * (ta + tb);
  };
  const std::vector<LegPricer::Range> ranges = pricer.ranges();
  for (std::size_t r = 0; r < ranges.size(); ++r) open.push({pricer.grid_bound(r), ranges[r].ta, ranges[r].tb, false});
  while (!deadline.expired()) {
    const Range r = open.top();
    if (r.bound >= best - tolerance || r.tb - r.ta < kFinestInterval) break;
    open.pop();
    if (!r.solved) {
      push(r.ta, r.tb, r.bound);
      continue;
    }
    const double mid = 0.5 * (r.ta + r.tb);
    push(r.ta, mid, r.bound);
    push(mid, r.tb, r.bound);
  }
  return std::min(best, open.top().bound);
}

OrderTimeColumn column(const Priced& p) {
  OrderTimeColumn c;
  c.tau = p.tau, c.start = p.s0, c.end = p.s1;
  return c;
}

Priced as_priced(const OrderTimeColumn& c) {
  Priced p;
  p.tau = c.tau, p.s0 = c.start, p.s1 = c.end, p.value = 0.0;
  return p;
}

}  // namespace

OrderTimeWarmStart warm_start_with_insertion(const OrderTimeWarmStart& start, std::size_t position) {
  OrderTimeWarmStart out = start;
  if (position == 0 || position >= start.multipliers.size() || start.columns.size() + 1 != start.multipliers.size())
    throw InputError(fmt::format("a warm start of {} visits has no position {} to insert at",
                                 start.multipliers.size(), position));
  std::array<double, 6> mean{};
  for (std::size_t c = 0; c < mean.size(); ++c)
    mean[c] = 0.5 * (start.multipliers[position - 1][c] + start.multipliers[position][c]);
  out.multipliers.insert(out.multipliers.begin() + static_cast<std::ptrdiff_t>(position), mean);
  // Leg position - 1 joined the visits either side of the new one: its two halves start without columns.
  out.columns[position - 1].clear();
  out.columns.insert(out.columns.begin() + static_cast<std::ptrdiff_t>(position), std::vector<OrderTimeColumn>{});
  return out;
}

OrderTimeBound order_time_bound(const Problem& problem, const std::vector<std::size_t>& sequence,
                                const OrderTimeBoundOptions& options) {
  problem.validate();
  check_sequence(problem, sequence);
  if (options.samples < 1 || options.samples > 64)
    throw InputError(fmt::format("the flight-time bound's samples per leg must lie in 1..64, not {}", options.samples));
  if (options.upper_s && !(std::isfinite(*options.upper_s) && *options.upper_s > 0.0))
    throw InputError(fmt::format("the flight-time bound's known flight time must be a positive finite number of "
                                 "seconds, not {}",
                                 *options.upper_s));
  const int samples = options.samples;
  std::vector<std::size_t> visits = sequence;
  visits.push_back(sequence.front());
  const std::size_t legs = sequence.size();
  const auto end = [&](std::size_t j) {
    const std::size_t row = visits[j];
    return LegRelaxation::End{problem.instance.locations[row].position, problem.radius(row), j == 0 || j == legs};
  };
  std::vector<LegRelaxation> raw;
  double shortest = 0.0;
  for (std::size_t k = 0; k < legs; ++k) {
    raw.emplace_back(problem, end(k), end(k + 1), samples);
    shortest += raw.back().shortest();
  }
  const double upper = options.upper_s ? *options.upper_s : kLongestLeg * static_cast<double>(legs);
  OrderTimeBound out;
  const double by_length = length_bound(problem, sequence);
  if (shortest >= upper) {
    out.lower_s = upper, out.converged = true;
    return out;
  }
  // Where the relaxation cannot run (out of time, or more LPs than memory holds), the bound of zero multipliers:
  // every leg at its shortest duration, or the length bound (issue #35, finding 7: 2 000 legs took 8.7 GB and over
  // 120 s of a 2-s limit).
  const auto cut_short = [&](std::string why) {
    out.lower_s = std::min(std::max(shortest, by_length), upper);
    out.relaxation_s = shortest, out.estimate_s = shortest, out.converged = false;
    out.cut_short = std::move(why);
    return out;
  };
  // A trajectory with a leg longer than upper - (the other legs' shortest) takes at least `upper`: the ranges
  // below cover every faster one, so the bound is min(upper, the decomposition's) whether or not upper is flown.
  std::vector<double> longest(legs);
  std::size_t grid_lps = 0;
  for (std::size_t k = 0; k < legs; ++k) {
    longest[k] = std::max(raw[k].shortest(), upper - (shortest - raw[k].shortest()));
    grid_lps += LegPricer::grid_points(raw[k].shortest(), longest[k]);
  }
  if (grid_lps > kMostGridLps)
    return cut_short(fmt::format("its relaxation would hold {} LPs, more than the {} that fit in about 2 GB", grid_lps,
                                 kMostGridLps));
  std::vector<LegPricer> pricers;
  for (std::size_t k = 0; k < legs; ++k) {
    if (options.hard_deadline.expired()) return cut_short("the time limit passed while its LPs were built");
    pricers.emplace_back(raw[k], raw[k].shortest(), longest[k]);
  }
  const int state = raw.front().state_size();
  const bool warm = options.warm && options.warm->samples == samples && options.warm->multipliers.size() == legs + 1 &&
                    options.warm->columns.size() == legs;
  std::vector<State> best_y = warm ? options.warm->multipliers : std::vector<State>(legs + 1, State{});
  best_y.front() = best_y.back() = State{};
  double best_estimate = -kInf;
  std::vector<std::vector<OrderTimeColumn>> columns(legs);
  bool settled = legs <= 1;  // the column generation met its gap (not the deadline or the rounds)
  std::optional<Master> master;
  if (legs > 1) {
    master.emplace(legs, state);
    if (warm)
      for (std::size_t k = 0; k < legs; ++k)
        for (const OrderTimeColumn& c : options.warm->columns[k]) master->add(k, as_priced(c)), columns[k].push_back(c);
  }
  // The best certified value of all passes and its multipliers. A pass whose certified value falls short of its
  // estimate by more than the gap found durations between the grid's points where the legs are faster than the
  // grid showed (the master's multipliers lean on the gaps): those durations join the grid, and the generation
  // goes on from there (issue #37: one 3D order's bound 3.6 % below its flight with 1.0 s of its estimate lost
  // between grid points).
  double lower = -kInf;
  std::vector<State> lower_y = best_y;
  std::vector<State> y = best_y;
  for (int pass = 0;; ++pass) {
    if (master) {
      const Deadline generation = options.deadline.share(0.5);  // the rest is the certification's
      for (int round = 0; round < options.max_rounds && !generation.expired(); ++round) {
        double estimate = 0.0;  // the Lagrangian value of y on the grid (not certified: an estimate)
        std::vector<Priced> priced(legs);
        bool whole = true;  // a round the deadline cut is not used
        for (std::size_t k = 0; k < legs && (whole = !options.hard_deadline.expired()); ++k) {
          pricers[k].objective(y[k], y[k + 1]);
          priced[k] = pricers[k].price(out.lps);
          estimate += priced[k].value;
        }
        if (!whole) break;
        if (estimate > best_estimate) best_estimate = estimate, best_y = y;
        for (std::size_t k = 0; k < legs; ++k)
          if (std::isfinite(priced[k].value)) master->add(k, priced[k]), columns[k].push_back(column(priced[k]));
        if (!master->solve()) break;
        ++out.rounds;
        const double value = master->value();
        if (value - best_estimate <= options.gap * value) {  // the estimate meets the master's value
          settled = true;
          break;
        }
        // Wentges smoothing: price next about the best multipliers so far, which damps the master's swings.
        for (std::size_t j = 0; j <= legs; ++j) {
          const State m = master->multipliers(j);
          for (std::size_t c = 0; c < m.size(); ++c) y[j][c] = kSmoothing * best_y[j][c] + (1.0 - kSmoothing) * m[c];
        }
      }
    }
    if (pass > 0 && best_estimate == -kInf) break;  // no round since the repair: these multipliers are certified
    // Certify the best multipliers: each leg's minimum bounded from below over all its durations.
    double certified = 0.0;
    std::vector<double> least_tau(legs, 0.0);
    const double tolerance = std::max(1e-4, options.gap * 0.5 * (best_estimate > 0 ? best_estimate : upper) /
                                                static_cast<double>(legs));
    bool whole = true;
    for (std::size_t k = 0; k < legs; ++k) {
      // Every leg's term must be certified for these multipliers; a deadline before the last leaves zero
      // multipliers, or an earlier pass's.
      if (options.hard_deadline.expired()) {
        whole = false;
        break;
      }
      pricers[k].objective(best_y[k], best_y[k + 1]);
      certified += certify(pricers[k], tolerance, options.deadline.share(1.0 / static_cast<double>(legs - k)), out.lps,
                           least_tau[k]);
    }
    if (!whole) {
      if (pass == 0) return cut_short("the time limit passed before every leg was certified");
      break;
    }
    if (certified > lower) lower = certified, lower_y = best_y;
    out.estimate_s = best_estimate;
    const bool short_of_estimate = certified < best_estimate * (1.0 - options.gap);
    if (!master || !short_of_estimate || pass + 1 >= kRepairs || options.deadline.expired()) break;
    for (std::size_t k = 0; k < legs; ++k) pricers[k].add_point(least_tau[k]);
    best_estimate = -kInf, settled = false, y = best_y;  // the estimates of the coarser grid do not hold
  }
  out.relaxation_s = lower;
  out.converged = lower >= upper * (1.0 - options.gap) || (settled && lower >= out.estimate_s * (1.0 - options.gap));
  out.lower_s = std::max(std::min(lower, upper), std::min(by_length, upper));
  out.warm.multipliers = std::move(lower_y);
  for (auto& leg : columns)  // the latest columns, so that a chain of starts keeps its masters small
    if (leg.size() > kWarmColumns) leg.erase(leg.begin(), leg.end() - static_cast<std::ptrdiff_t>(kWarmColumns));
  out.warm.columns = std::move(columns);
  out.warm.samples = samples;
  return out;
}

}  // namespace survplan
