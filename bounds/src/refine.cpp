#include "survplan/bounds/refine.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "survplan/core/error.hpp"
#include "survplan/core/velocity_profile.hpp"
#include "survplan/core/verification.hpp"

namespace survplan {

namespace {

// A flight of N pieces of constant acceleration, each h long: positions x_j and velocities v_j at the joints
// (j = 0..N), accelerations a_j of the pieces.
struct Flight {
  double h = 0.0;
  std::vector<Vec3> x, v, a;
  double duration() const { return h * static_cast<double>(a.size()); }
};

// The transcription in scaled variables (docs/bounds.md): w_j = h v_j and b_j = h^2 a_j make the dynamics
// x_{j+1} = x_j + w_j + b_j / 2, w_{j+1} = w_j + b_j independent of h; the limits become |b| <= A mu and
// |w| <= V sqrt(mu) with mu = h^2. sqrt is replaced by its chord over [mu_lo, mu_hi], which lies below it, so
// every solution of the linear program is feasible for the true limits; the program minimises mu.
class Transcription {
public:
  // In 3D, location k is seen inside a prism of its ball around the height `seen_z[k]` (docs/bounds.md).
  Transcription(const Problem& problem, const std::vector<std::size_t>& sequence, std::vector<int> visit,
                std::vector<double> seen_z, int pieces, int sides, bool planar)
      : problem_(problem), sequence_(sequence), visit_(std::move(visit)), seen_z_(std::move(seen_z)), n_(pieces),
        sides_(sides), dims_(planar ? 2 : 3), z_(problem.instance.depot().z()) {}

  // The fastest flight with mu in [mu_lo, mu_hi], or none.
  std::optional<Flight> solve(double mu_lo, double mu_hi, double seconds) {
    glp_prob* lp = glp_create_prob();
    glp_set_obj_dir(lp, GLP_MIN);
    const int columns = mu_col();
    glp_add_cols(lp, columns);
    for (int c = 1; c <= columns; ++c) glp_set_col_bnds(lp, c, GLP_FR, 0.0, 0.0);
    glp_set_col_bnds(lp, mu_col(), GLP_DB, mu_lo, mu_hi);
    glp_set_obj_coef(lp, mu_col(), 1.0);
    const Vec3& depot = problem_.instance.depot();
    const bool depot_point = problem_.radius(0) == 0.0;
    for (int d = 0; d < dims_; ++d) {
      glp_set_col_bnds(lp, w_col(0, d), GLP_FX, 0.0, 0.0);
      glp_set_col_bnds(lp, w_col(n_, d), GLP_FX, 0.0, 0.0);
      if (depot_point) {
        glp_set_col_bnds(lp, x_col(0, d), GLP_FX, depot[d], depot[d]);
        glp_set_col_bnds(lp, x_col(n_, d), GLP_FX, depot[d], depot[d]);
      }
    }
    rows_.clear(), ia_.assign(1, 0), ja_.assign(1, 0), ar_.assign(1, 0.0);
    const double c = std::cos(std::numbers::pi / sides_);
    const auto& l = problem_.limits;
    const double beta = 1.0 / (std::sqrt(mu_hi) + std::sqrt(mu_lo)), alpha = std::sqrt(mu_lo) - beta * mu_lo;
    for (int j = 0; j < n_; ++j) {
      for (int d = 0; d < dims_; ++d) {
        row({{x_col(j + 1, d), 1.0}, {x_col(j, d), -1.0}, {w_col(j, d), -1.0}, {b_col(j, d), -0.5}}, GLP_FX, 0.0);
        row({{w_col(j + 1, d), 1.0}, {w_col(j, d), -1.0}, {b_col(j, d), -1.0}}, GLP_FX, 0.0);
      }
      for (int m = 0; m < sides_; ++m) {
        const auto [nx, ny] = normal(m);
        row({{b_col(j, 0), nx}, {b_col(j, 1), ny}, {mu_col(), -l.a_horiz * c}}, GLP_UP, 0.0);
      }
      if (dims_ == 3)
        for (const double s : {1.0, -1.0}) row({{b_col(j, 2), s}, {mu_col(), -l.a_vert}}, GLP_UP, 0.0);
    }
    // Velocity is linear along a piece, so its limits at the joints hold throughout.
    for (int j = 1; j < n_; ++j) {
      for (int m = 0; m < sides_; ++m) {
        const auto [nx, ny] = normal(m);
        row({{w_col(j, 0), nx}, {w_col(j, 1), ny}, {mu_col(), -l.v_horiz * c * beta}}, GLP_UP, l.v_horiz * c * alpha);
      }
      if (dims_ == 3)
        for (const double s : {1.0, -1.0})
          row({{w_col(j, 2), s}, {mu_col(), -l.v_vert * beta}}, GLP_UP, l.v_vert * alpha);
    }
    if (!depot_point)
      for (int d = 0; d < dims_; ++d) row({{x_col(n_, d), 1.0}, {x_col(0, d), -1.0}}, GLP_FX, 0.0);
    for (std::size_t k = 0; k < sequence_.size(); ++k) inside(sequence_[k], visit_[k], seen_z_[k], c);
    glp_add_rows(lp, static_cast<int>(rows_.size()));
    for (std::size_t r = 0; r < rows_.size(); ++r)
      glp_set_row_bnds(lp, static_cast<int>(r) + 1, rows_[r].first, rows_[r].second, rows_[r].second);
    glp_load_matrix(lp, static_cast<int>(ia_.size()) - 1, ia_.data(), ja_.data(), ar_.data());
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.presolve = GLP_OFF;  // the time limit holds only for the simplex itself
    parm.meth = GLP_DUALP;
    parm.tm_lim = static_cast<int>(std::clamp(seconds * 1000.0, 1.0, 1e9));
    std::optional<Flight> out;
    if (glp_simplex(lp, &parm) == 0 && glp_get_status(lp) == GLP_OPT) {
      Flight f;
      const double mu = glp_get_col_prim(lp, mu_col());
      f.h = std::sqrt(mu);
      for (int j = 0; j <= n_; ++j) {
        Vec3 x(0.0, 0.0, z_), w = Vec3::Zero(), b = Vec3::Zero();
        for (int d = 0; d < dims_; ++d) {
          x[d] = glp_get_col_prim(lp, x_col(j, d));
          w[d] = glp_get_col_prim(lp, w_col(j, d));
          if (j < n_) b[d] = glp_get_col_prim(lp, b_col(j, d));
        }
        f.x.push_back(x), f.v.push_back(w / f.h);
        if (j < n_) f.a.push_back(b / mu);
      }
      out = std::move(f);
    }
    glp_delete_prob(lp);
    return out;
  }

  const std::vector<int>& visit() const { return visit_; }

private:
  using Entries = std::vector<std::pair<int, double>>;
  int x_col(int j, int d) const { return 1 + j * dims_ + d; }
  int w_col(int j, int d) const { return 1 + (n_ + 1) * dims_ + j * dims_ + d; }
  int b_col(int j, int d) const { return 1 + 2 * (n_ + 1) * dims_ + j * dims_ + d; }
  int mu_col() const { return 1 + 2 * (n_ + 1) * dims_ + n_ * dims_; }
  std::pair<double, double> normal(int m) const {
    const double theta = 2.0 * std::numbers::pi * (m + 0.5) / sides_;
    return {std::cos(theta), std::sin(theta)};
  }
  void row(const Entries& entries, int type, double bound) {
    const int r = static_cast<int>(rows_.size()) + 1;
    rows_.emplace_back(type, bound);
    for (const auto& [col, value] : entries) ia_.push_back(r), ja_.push_back(col), ar_.push_back(value);
  }
  // The joint `j` inside an inscribed polygon of the location's disk; in 3D inside a polygonal prism of its ball:
  // heights within 0.1 r of `seen_z` (moved into the ball), the horizontal radius what the ball leaves there.
  void inside(std::size_t location, int j, double seen_z, double c) {
    const Vec3& centre = problem_.instance.locations[location].position;
    const double r = problem_.radius(location);
    if (location == 0 && r == 0.0) return;  // the start itself
    double rh = r;
    if (dims_ == 3) {
      const double e = 0.1 * r, dz = std::clamp(seen_z - centre.z(), -(r - e), r - e);
      rh = std::sqrt(std::max(0.0, r * r - (std::abs(dz) + e) * (std::abs(dz) + e)));
      row({{x_col(j, 2), 1.0}}, GLP_UP, centre.z() + dz + e);
      row({{x_col(j, 2), -1.0}}, GLP_UP, -(centre.z() + dz - e));
    }
    for (int m = 0; m < sides_; ++m) {
      const auto [nx, ny] = normal(m);
      row({{x_col(j, 0), nx}, {x_col(j, 1), ny}}, GLP_UP, nx * centre.x() + ny * centre.y() + rh * c);
    }
  }

  const Problem& problem_;
  const std::vector<std::size_t>& sequence_;
  std::vector<int> visit_;  // the joint at which each location of the sequence is seen
  std::vector<double> seen_z_;
  int n_, sides_, dims_;
  double z_;
  std::vector<std::pair<int, double>> rows_;
  std::vector<int> ia_, ja_;
  std::vector<double> ar_;
};

// The piece j as a cubic Bézier curve: the parabola x_j + v_j t + a_j t^2 / 2 (its quadratic control points x_j,
// x_j + v_j h / 2, x_{j+1}) raised to degree 3.
Path flight_path(const Flight& f) {
  Path path;
  for (std::size_t j = 0; j + 1 < f.x.size(); ++j) {
    const Vec3 q1 = f.x[j] + f.v[j] * (f.h / 2.0);
    path.segments.push_back(CubicBezier{f.x[j], f.x[j] + (2.0 / 3.0) * (q1 - f.x[j]),
                                        f.x[j + 1] + (2.0 / 3.0) * (q1 - f.x[j + 1]), f.x[j + 1]});
  }
  return path;
}

// The joint at which the input's trajectory passes each waypoint, in order.
std::vector<int> input_timing(const Solution& s, const Trajectory& trajectory, int pieces) {
  const double duration = trajectory.duration();
  const auto states = trajectory.sample(duration / (8.0 * pieces));
  std::vector<int> visit;
  std::size_t from = 0;
  for (std::size_t k = 0; k < s.sequence.size(); ++k) {
    if (k == 0) {
      visit.push_back(0);
      continue;
    }
    std::size_t best = from;
    for (std::size_t i = from; i < states.size(); ++i)
      if ((states[i].position - s.waypoints[k]).norm() < (states[best].position - s.waypoints[k]).norm()) best = i;
    from = best;
    const int j = static_cast<int>(std::lround(states[best].t / duration * pieces));
    visit.push_back(std::clamp(j, std::max(1, visit.back()), pieces - 1));
  }
  return visit;
}

// Each location seen where a flight comes closest to its centre, between its neighbours' joints.
std::vector<int> flight_timing(const Problem& problem, const std::vector<std::size_t>& sequence, const Flight& f,
                               const std::vector<int>& previous) {
  std::vector<int> visit{0};
  const int pieces = static_cast<int>(f.a.size());
  for (std::size_t k = 1; k < sequence.size(); ++k) {
    const int hi = k + 1 < sequence.size() ? previous[k + 1] : pieces - 1;
    const Vec3& c = problem.instance.locations[sequence[k]].position;
    int best = std::max(visit.back(), 1);
    for (int j = best; j <= std::max(hi, best); ++j)
      if ((f.x[j] - c).norm() < (f.x[best] - c).norm()) best = j;
    visit.push_back(std::min(best, pieces - 1));
  }
  return visit;
}

}  // namespace

RefineResult refine(const Problem& problem, const Solution& input, const RefineOptions& options) {
  problem.validate();
  if (input.path.empty()) throw InputError("refine: the solution has no path");
  const std::size_t n = problem.instance.size();
  if (input.sequence.size() != n || input.sequence.front() != 0 || input.waypoints.size() != n)
    throw InputError(fmt::format("refine: the solution needs its sequence of all {} locations from the depot and "
                                 "their waypoints",
                                 n));
  if (!(options.step_s > 0.0 && options.sides >= 4 && options.rounds >= 1))
    throw InputError("refine: the step must be positive, the polygons need at least 4 sides and 1 round");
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
  const int pieces = static_cast<int>(std::clamp(std::ceil(result.input_tte_s / options.step_s), 8.0, 1500.0));
  const bool planar = problem.instance.planar();
  std::vector<int> visit = input_timing(input, trajectory, pieces);
  std::optional<Flight> best;
  std::vector<int> best_visit;
  // The programs get half of the time left: the flight's profile and verification, and the input's exact profile,
  // come after them.
  const Deadline programs = options.deadline.share(0.5);
  const auto left = [&] { return std::min(programs.remaining_s(), 1e6); };
  std::vector<double> seen_z;
  for (const auto& w : input.waypoints) seen_z.push_back(w.z());
  for (int round = 0; round < options.rounds && !programs.expired(); ++round) {
    Transcription t(problem, input.sequence, visit, seen_z, pieces, options.sides, planar);
    // A bracket of the step that holds a solution, then two programs on ever tighter chords.
    double h = (best ? best->h : result.input_tte_s / pieces), lo = 0.3 * h, hi = 1.1 * h;
    std::optional<Flight> f;
    for (int widen = 0; widen < 6 && !f && !programs.expired(); ++widen, lo = hi, hi *= 3.0) {
      f = t.solve(lo * lo, hi * hi, left());
      ++result.linear_programs;
    }
    for (int tighten = 0; tighten < 2 && f && !programs.expired(); ++tighten) {
      if (auto g = t.solve(0.97 * 0.97 * f->h * f->h, f->h * f->h, left()); g && g->h <= f->h) f = std::move(g);
      ++result.linear_programs;
    }
    if (!f) break;
    if (!best || f->h < best->h) best = f, best_visit = visit;
    for (std::size_t k = 0; k < n; ++k) seen_z[k] = f->x[static_cast<std::size_t>(visit[k])].z();
    visit = flight_timing(problem, input.sequence, *f, visit);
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
