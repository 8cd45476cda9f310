#include "survplan/flight/refine.hpp"

#include "exact_flight.hpp"
#include "flight.hpp"

#include "survplan/lp/linear_program.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "survplan/model/energy.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"

namespace survplan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxCutRounds = 60;     // solves per timing of the visits at the most
constexpr double kVisitMargin = 1e-4;  // the neighbourhoods' cuts are this much (relative) inside them
constexpr double kCoarse = 1e-2;       // the cuts' excess while the rounds look for the visits' timing
constexpr double kStall = 1e-3;        // the rounds end with one that gains less than this (relative)

// The cut program: a linear program whose rows grow between solves (cuts) and some of whose rows may be replaced;
// every solve after the first starts from the previous basis: after cuts the dual simplex (the last point stays
// dual feasible), after rows were replaced the primal simplex from the last values, which the new rows usually
// keep feasible.
class CutProgram {
public:
  explicit CutProgram(int columns) : lp_(0, columns, false) {
    for (int c = 0; c < columns; ++c) lp_.set_column(c, -kInf, kInf);
  }
  void bounds(int column, double lo, double hi) { lp_.set_column(column, lo, hi); }
  void cost(int column, double c) { lp_.set_cost(column, c); }
  // Returns the row's index once added.
  int row(const Terms& terms, double lo, double hi) { return lp_.add_row(terms, lo, hi); }
  void remove(const std::vector<int>& rows) {
    lp_.remove_rows(rows);
    replaced_ = true;
  }
  bool solve(double seconds) {
    lp_.set_time_limit(seconds);
    using Start = LinearProgram::Start;
    const bool optimal = lp_.solve(!lp_.solved() ? Start::fresh : replaced_ ? Start::primal_values : Start::dual_warm);
    replaced_ = false;
    return optimal;
  }
  double value(int column) const { return lp_.primal()[column]; }

private:
  LinearProgram lp_;
  bool replaced_ = false;
};

// The transcription in scaled variables (docs/bounds.md, section 5): with w_j = h v_j the dynamics
// x_{j+1} = x_j + (w_j + w_{j+1}) / 2 do not depend on h, the acceleration limit of piece j is
// |w_{j+1} - w_j| <= A mu and the speed limit |w_j| <= V sqrt(mu), mu = h^2. Both are convex in (w, mu), so the
// fastest flight with the visits at fixed joints is a convex program: min mu. Each norm enters as tangent cuts
// (outer, added where the last solution exceeds it), sqrt(mu) as its tangents, which lie above it.
class Transcription {
public:
  Transcription(const Problem& problem, const std::vector<std::size_t>& sequence, int pieces, double h0)
      : problem_(problem), sequence_(sequence), n_(pieces), dims_(problem.instance.planar() ? 2 : 3),
        z_(problem.instance.depot().z()), lp_(mu_col() + 1) {
    lp_.cost(mu_col(), 1.0);
    lp_.bounds(mu_col(), 1e-6 * h0 * h0, 1e6 * h0 * h0);
    const Vec3& depot = problem.instance.depot();
    const bool depot_point = radius(0) == 0.0;
    for (int d = 0; d < dims_; ++d) {
      lp_.bounds(w_col(0, d), 0.0, 0.0), lp_.bounds(w_col(n_, d), 0.0, 0.0);
      if (depot_point) lp_.bounds(x_col(0, d), depot[d], depot[d]), lp_.bounds(x_col(n_, d), depot[d], depot[d]);
      else lp_.row({{x_col(n_, d), 1.0}, {x_col(0, d), -1.0}}, 0.0, 0.0);
    }
    const auto& l = problem.limits;
    for (int j = 0; j < n_; ++j)
      for (int d = 0; d < dims_; ++d)
        lp_.row({{x_col(j + 1, d), 1.0}, {x_col(j, d), -1.0}, {w_col(j, d), -0.5}, {w_col(j + 1, d), -0.5}}, 0.0,
                0.0);
    for (int m = 0; m < 4; ++m) {  // a square around each disc: the cuts add the rest where needed
      const double theta = std::numbers::pi * m / 2.0;
      const Vec3 u(std::cos(theta), std::sin(theta), 0.0);
      for (int j = 0; j < n_; ++j) acceleration_cut(j, u);
      for (int j = 1; j < n_; ++j) speed_cut(j, u, h0 * h0);
    }
    if (dims_ == 3) {
      for (int j = 0; j < n_; ++j)
        for (const double s : {1.0, -1.0})
          lp_.row({{w_col(j + 1, 2), s}, {w_col(j, 2), -s}, {mu_col(), -l.a_vert}}, -kInf, 0.0);
      for (int j = 1; j < n_; ++j)
        for (const double s : {1.0, -1.0}) climb_cut(j, s, h0 * h0);
    }
    // The first directions of every neighbourhood's cuts: the axes, and in 3D the diagonals too.
    directions_.resize(sequence.size());
    for (auto& dirs : directions_) {
      for (int d = 0; d < dims_; ++d)
        for (const double s : {1.0, -1.0}) dirs.push_back(s * Vec3::Unit(d));
      if (dims_ == 3)
        for (int m = 0; m < 8; ++m) dirs.push_back(Vec3(m & 1 ? 1 : -1, m & 2 ? 1 : -1, m & 4 ? 1 : -1).normalized());
      else
        for (int m = 0; m < 4; ++m) dirs.push_back(Vec3(m & 1 ? 1 : -1, m & 2 ? 1 : -1, 0).normalized());
    }
  }

  // The fastest flight with location sequence[k] seen at joint visit[k], within `tolerance` of the limits before
  // it is slowed down to them; none if the program fails, the deadline ends the cuts or they do not settle.
  std::optional<Flight> fly(const std::vector<int>& visit, double tolerance, const Deadline& deadline, int& solves) {
    lp_.remove(visit_rows_);
    visit_rows_.clear();
    visit_ = visit;
    for (std::size_t k = 0; k < sequence_.size(); ++k)
      for (const Vec3& u : directions_[k]) visit_cut(k, u);
    for (int round = 0; round < kMaxCutRounds; ++round) {
      if (deadline.expired() || !lp_.solve(std::min(deadline.remaining_s(), 1e6))) return std::nullopt;
      ++solves;
      if (cut(tolerance) == 0) return flight();
    }
    return std::nullopt;
  }

private:
  int x_col(int j, int d) const { return j * dims_ + d; }
  int w_col(int j, int d) const { return (n_ + 1) * dims_ + j * dims_ + d; }
  int mu_col() const { return 2 * (n_ + 1) * dims_; }
  double radius(std::size_t k) const { return problem_.radius(sequence_[k]); }
  Vec3 at(int j, bool velocity) const {
    Vec3 out(0.0, 0.0, z_);
    for (int d = 0; d < dims_; ++d) out[d] = lp_.value(velocity ? w_col(j, d) : x_col(j, d));
    if (velocity && dims_ == 2) out.z() = 0.0;
    return out;
  }

  // u.(w_{j+1} - w_j) <= A mu (horizontal u).
  void acceleration_cut(int j, const Vec3& u) {
    lp_.row({{w_col(j + 1, 0), u.x()}, {w_col(j + 1, 1), u.y()}, {w_col(j, 0), -u.x()}, {w_col(j, 1), -u.y()},
             {mu_col(), -problem_.limits.a_horiz}},
            -kInf, 0.0);
  }
  // u.w_j <= V (sqrt(mu0) + (mu - mu0) / (2 sqrt(mu0))), the tangent of V sqrt(mu) at mu0, which lies above it.
  void speed_cut(int j, const Vec3& u, double mu0) {
    const double s = std::sqrt(mu0), v = problem_.limits.v_horiz;
    lp_.row({{w_col(j, 0), u.x()}, {w_col(j, 1), u.y()}, {mu_col(), -v / (2.0 * s)}}, -kInf, v * s / 2.0);
  }
  void climb_cut(int j, double sign, double mu0) {
    const double s = std::sqrt(mu0), v = problem_.limits.v_vert;
    lp_.row({{w_col(j, 2), sign}, {mu_col(), -v / (2.0 * s)}}, -kInf, v * s / 2.0);
  }
  // u.(x - c) <= r, a tangent of the neighbourhood (the depot's is a point, fixed above).
  void visit_cut(std::size_t k, const Vec3& u) {
    const double r = radius(k);
    if (k == 0 && r == 0.0) return;
    const Vec3& c = problem_.instance.locations[sequence_[k]].position;
    const double r_cut = r * (1.0 - kVisitMargin);
    Terms t;
    for (int d = 0; d < dims_; ++d) t.push_back({x_col(visit_[k], d), u[d]});
    visit_rows_.push_back(lp_.row(t, -kInf, u.head(dims_).dot(c.head(dims_)) + r_cut));
  }

  // The last solution at joint j against the limits: its scaled velocity w and, for j < N, piece j's change of it
  // b, each norm as a share of its limit (the accelerations' without the square root of the slowing-down).
  struct Excess {
    Vec3 w, b = Vec3::Zero();
    double speed = 0.0, climb = 0.0, acceleration = 0.0, vertical = 0.0;
  };
  Excess excess(int j) const {
    const auto& l = problem_.limits;
    const double mu = lp_.value(mu_col()), h = std::sqrt(mu);
    Excess e{at(j, true)};
    e.speed = std::hypot(e.w.x(), e.w.y()) / (l.v_horiz * h);
    e.climb = std::abs(e.w.z()) / (l.v_vert * h);
    if (j < n_) {
      e.b = at(j + 1, true) - e.w;
      e.acceleration = std::hypot(e.b.x(), e.b.y()) / (l.a_horiz * mu);
      e.vertical = std::abs(e.b.z()) / (l.a_vert * mu);
    }
    return e;
  }

  // Adds a cut where the last solution exceeds a limit by more than `tolerance` or leaves a neighbourhood; returns
  // how many.
  int cut(double tolerance) {
    const double mu = lp_.value(mu_col());
    int added = 0;
    for (int j = 0; j <= n_; ++j) {
      const Excess e = excess(j);
      const bool inner = j > 0 && j < n_;  // the ends are at rest
      if (inner && e.speed > 1.0 + tolerance) speed_cut(j, Vec3(e.w.x(), e.w.y(), 0.0).normalized(), mu), ++added;
      if (inner && dims_ == 3 && e.climb > 1.0 + tolerance) climb_cut(j, e.w.z() > 0 ? 1.0 : -1.0, mu), ++added;
      if (j < n_ && e.acceleration > 1.0 + tolerance)
        acceleration_cut(j, Vec3(e.b.x(), e.b.y(), 0.0).normalized()), ++added;
    }
    for (std::size_t k = 0; k < sequence_.size(); ++k) {
      if (k == 0 && radius(0) == 0.0) continue;
      const Vec3& c = problem_.instance.locations[sequence_[k]].position;
      Vec3 d = at(visit_[k], false) - c;
      if (dims_ == 2) d.z() = 0.0;
      if (d.norm() <= radius(k)) continue;
      directions_[k].push_back(d.normalized());
      visit_cut(k, directions_[k].back());
      ++added;
    }
    return added;
  }

  // The last solution slowed by the limits' largest excess: speeds scale by 1/s and accelerations by 1/s^2.
  Flight flight() const {
    double slow = 1.0;
    for (int j = 0; j <= n_; ++j) {
      const Excess e = excess(j);
      slow = std::max({slow, e.speed, e.climb, std::sqrt(e.acceleration), std::sqrt(e.vertical)});
    }
    Flight f;
    const double h = std::sqrt(lp_.value(mu_col())) * slow * (1.0 + 1e-9);
    for (int j = 0; j <= n_; ++j) {
      f.x.push_back(at(j, false));
      f.v.push_back(at(j, true) / h);
      if (j < n_) f.a.push_back((at(j + 1, true) - at(j, true)) / (h * h)), f.h.push_back(h);
    }
    return f;
  }

  const Problem& problem_;
  const std::vector<std::size_t>& sequence_;
  int n_, dims_;
  double z_;
  CutProgram lp_;
  std::vector<int> visit_;                   // the joint at which each location of the sequence is seen
  std::vector<int> visit_rows_;              // the rows of the neighbourhoods' cuts, replaced at each timing
  std::vector<std::vector<Vec3>> directions_;  // each neighbourhood's cut directions so far
};

// Joints strictly increasing from 1 with room for the ones after: two locations never share a joint.
std::vector<int> spread(std::vector<int> visit, int pieces) {
  const int n = static_cast<int>(visit.size());
  visit[0] = 0;
  for (int k = 1; k < n; ++k) visit[k] = std::clamp(visit[k], visit[k - 1] + 1, pieces - (n - k));
  return visit;
}

// The joint at which the input's trajectory passes each waypoint, in order.
std::vector<int> input_timing(const Solution& s, const Trajectory& trajectory, int pieces) {
  const double duration = trajectory.duration();
  const auto states = trajectory.sample(duration / (8.0 * pieces));
  std::vector<int> visit{0};
  std::size_t from = 0;
  for (std::size_t k = 1; k < s.sequence.size(); ++k) {
    std::size_t best = from;
    for (std::size_t i = from; i < states.size(); ++i)
      if ((states[i].position - s.waypoints[k]).norm() < (states[best].position - s.waypoints[k]).norm()) best = i;
    from = best;
    visit.push_back(static_cast<int>(std::lround(states[best].t / duration * pieces)));
  }
  return spread(visit, pieces);
}

// Each location seen where a flight comes closest to its centre, after the joint of the one before and not after
// the next one's last joint.
std::vector<int> flight_timing(const Problem& problem, const std::vector<std::size_t>& sequence, const Flight& f,
                               const std::vector<int>& previous) {
  const int pieces = static_cast<int>(f.a.size()), n = static_cast<int>(sequence.size());
  std::vector<int> visit{0};
  for (int k = 1; k < n; ++k) {
    const int lo = visit.back() + 1;
    const int hi = std::max(lo, std::min(k + 1 < n ? previous[k + 1] : pieces - 1, pieces - (n - k)));
    const Vec3& c = problem.instance.locations[sequence[k]].position;
    int best = lo;
    for (int j = lo; j <= hi; ++j)
      if ((f.x[j] - c).norm() < (f.x[best] - c).norm()) best = j;
    visit.push_back(best);
  }
  return spread(visit, pieces);
}

// A trajectory sampled at N + 1 equal times: its positions and velocities there, each piece's mean acceleration.
Flight sampled(const Trajectory& trajectory, int pieces) {
  Flight f;
  const double h = trajectory.duration() / pieces;
  for (int j = 0; j <= pieces; ++j) {
    const TrajectoryState state = trajectory.at_time(h * j);
    f.x.push_back(state.position), f.v.push_back(state.velocity);
  }
  f.v.front() = f.v.back() = Vec3::Zero();
  for (int j = 0; j < pieces; ++j) f.a.push_back((f.v[j + 1] - f.v[j]) / h), f.h.push_back(h);
  return f;
}

void check(const Problem& problem, const Solution& input, const RefineOptions& options) {
  problem.validate();
  if (input.path.empty()) throw InputError("refine: the solution has no path");
  const std::size_t n = problem.instance.size();
  if (input.sequence.size() != n || input.sequence.front() != 0 || input.waypoints.size() != n)
    throw InputError(fmt::format("refine: the solution needs its sequence of all {} locations from the depot and "
                                 "their waypoints",
                                 n));
  if (!(options.step_s > 0.0 && options.rounds >= 1 && options.tolerance >= kMinRefineTolerance &&
        options.tolerance <= kMaxRefineTolerance && options.split >= 1 && options.split <= kMaxRefineSplit))
    throw InputError(fmt::format("refine: the step must be positive, the tolerance within [{:g}, {:g}], at least "
                                 "1 round and the split within [1, {}]",
                                 kMinRefineTolerance, kMaxRefineTolerance, kMaxRefineSplit));
}

}  // namespace

RefineResult refine(const Problem& problem, const Solution& input, const RefineOptions& options) {
  check(problem, input, options);
  const std::size_t n = problem.instance.size();
  RefineResult result;
  result.solution = input;
  VelocityProfiler profiler(problem.limits);
  // Under a deadline the visits' first timing comes from a coarse profile, a starting guess that costs a few per
  // cent of a full one, and the input's exact TTE is computed only to compare a flight found: the full profile of
  // a tour of many near-cusps (a solver cut short on 500 locations) takes a good part of a second, which no
  // deadline interrupts. Without one, as before.
  const bool hurried = options.deadline.limited();
  const Trajectory trajectory = hurried ? VelocityProfiler(problem.limits, {25, 4}).trajectory(input.path)
                                        : profiler.trajectory(input.path);
  result.input_tte_s = trajectory.duration();
  const double least = static_cast<double>(2 * n + 2);
  const int pieces =
      static_cast<int>(std::clamp(std::ceil(result.input_tte_s / options.step_s), std::max(8.0, least),
                                  std::max(1500.0, least)));
  std::vector<int> visit = input_timing(input, trajectory, pieces);
  std::optional<Flight> best;
  std::vector<int> best_visit;
  // The programs get half of the time left: the flight's profile and verification, and the input's exact profile,
  // come after them.
  const Deadline programs = options.deadline.share(0.5);
  Transcription t(problem, input.sequence, pieces, result.input_tte_s / pieces);
  // The rounds look for the visits' timing with the cuts stopped at a coarse excess (they only choose the timing);
  // the best timing is then flown to the tolerance asked for.
  const double coarse = std::max(options.tolerance, kCoarse);
  for (int round = 0; round < options.rounds && !programs.expired(); ++round) {
    const std::optional<Flight> f = t.fly(visit, coarse, programs, result.linear_programs);
    if (!f) break;
    const bool stalled = best && f->duration() > (1.0 - kStall) * best->duration();
    if (!best || f->duration() < best->duration()) best = f, best_visit = visit;
    if (stalled) break;
    std::vector<int> next = flight_timing(problem, input.sequence, *f, visit);
    if (next == visit) break;
    visit = std::move(next);
  }
  // The best timing flown to the tolerance asked for. With the exact stage only where that stage finds nothing:
  // it starts as well from the coarse flight (Ipopt needs no feasible start), and on paper22's 40 SOM-Bezier
  // tours skipping the finer cuts changed no flight by more than 0.002 % and saved 0.2 s of the 0.75 s.
  const auto finer = [&] {
    if (best && coarse > options.tolerance)
      if (auto f = t.fly(best_visit, options.tolerance, programs, result.linear_programs); f && f->duration() < best->duration()) best = f;
  };
  if (!options.exact) {
    finer();
  } else {  // each leg's duration freed, from the best flight of equal pieces (exact_flight.hpp)
    // Where the cuts found no flight, the input's own trajectory at the input's joints (`visit`: no round moved
    // it) is the start: not a flight of constant-acceleration pieces, but Ipopt needs no feasible start. Where they
    // found only one slower than the input, the visits' timing is off and some legs hold too few pieces: each piece
    // is cut in four more first (from the flight as it was, Ipopt settled 3-5 % above the 4x finer flight on 2 of the
    // tiny set's 2 175 orders).
    std::vector<int> joints = best ? best_visit : visit;
    Flight start = best ? *best : sampled(trajectory, pieces);
    const bool slower_than_input = best && !(best->duration() < result.input_tte_s);
    const int split = slower_than_input ? std::min(4 * options.split, kMaxRefineSplit) : options.split;
    if (split > 1) start = split_pieces(start, joints, split);
    if (auto f = exact_flight(problem, input.sequence, start, joints, programs, result.exact_iterations);
        f && (!best || f->duration() < best->duration()))
      best = std::move(f), best_visit = std::move(joints);
    else
      finer();
  }
  if (!best) {
    result.message = "no flight in the input's order was found";
    return result;
  }
  if (hurried) result.input_tte_s = profiler.travel_time(input.path);
  Solution s = input;
  s.solver = input.solver + "+refine";
  s.path = flight_path(*best);
  s.waypoints.clear();
  for (std::size_t k = 0; k < n; ++k) s.waypoints.push_back(best->x[static_cast<std::size_t>(best_visit[k])]);
  const Trajectory flown = profiler.trajectory(s.path);  // timed once: its duration and its verification
  s.tte_s = flown.duration();
  s.length_m = s.path.length();
  s.energy_wh = joules_to_wh(trajectory_energy_j(flown));  // the input's was of another flight (verify_claims caught it)
  if (!(s.tte_s < result.input_tte_s)) {
    result.message = fmt::format("the refined flight takes {:.3f} s, not less than the input's {:.3f} s", s.tte_s,
                                 result.input_tte_s);
    return result;
  }
  const VerificationReport report = verify(problem, s, flown);
  if (!report.ok()) {
    result.message = fmt::format("the refined flight fails the verifier: {}", report.violations.front());
    return result;
  }
  result.solution = std::move(s);
  result.improved = true;
  return result;
}

}  // namespace survplan
