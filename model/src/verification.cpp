#include "survplan/model/verification.hpp"

#include "survplan/model/energy.hpp"
#include "survplan/model/polyline_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "survplan/model/velocity_profile.hpp"

namespace survplan {
namespace {

std::string xyz(const Vec3& p) { return fmt::format("({:.3f}, {:.3f}, {:.3f})", p.x(), p.y(), p.z()); }

// The worst excess of one limit over a trajectory, reported as one line.
struct LimitWatch {
  const char* name;
  const char* unit;
  double limit, tolerance;
  double worst = 0.0, worst_t = 0.0;
  std::size_t count = 0;

  void see(double value, double t) {
    if (value > worst) worst = value, worst_t = t;
    if (value > limit * (1.0 + tolerance)) ++count;
  }
  void report(std::vector<std::string>& out) const {
    if (count == 0) return;
    out.push_back(fmt::format("{} exceeds {} {} by {:.2f} % (tolerance {:.1f} %): worst {:.4f} {} at t = {:.3f} s, "
                              "{} samples over",
                              name, limit, unit, 100.0 * (worst / limit - 1.0), 100.0 * tolerance, worst, unit,
                              worst_t, count));
  }
};

}  // namespace

void verify_path(const Problem& problem, const Solution& solution, VerificationReport& report,
                 const VerificationTolerances& tol) {
  auto& out = report.violations;
  const Path& path = solution.path;
  if (path.empty()) {
    out.push_back("path: no segments");
    return;
  }
  // The tour starts and ends at the same point, at the depot (within the depot's own radius, if it has one).
  const Vec3& depot = problem.instance.depot();
  const double depot_reach = problem.radius(0) + tol.position_m;
  if (const double d = (path.start() - depot).norm(); d > depot_reach) {
    out.push_back(fmt::format("path starts at {}, {:.6g} m from the depot {}", xyz(path.start()), d, xyz(depot)));
  }
  if (const double d = (path.end() - depot).norm(); d > depot_reach) {
    out.push_back(fmt::format("path ends at {}, {:.6g} m from the depot {}", xyz(path.end()), d, xyz(depot)));
  }
  if (const double d = (path.end() - path.start()).norm(); d > tol.gap_m) {
    out.push_back(fmt::format("path is not closed: it ends {:.6g} m from where it starts", d));
  }
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const Segment& a = path.segments[k];
    const Segment& b = path.segments[k + 1];
    // Eq. 2: each curve ends where the next starts.
    if (const double gap = (end_point(a) - start_point(b)).norm(); gap > tol.gap_m) {
      out.push_back(fmt::format("gap of {:.6g} m between path[{}] and path[{}] at {}", gap, k, k + 1,
                                xyz(end_point(a))));
    }
    if (std::holds_alternative<CubicBezier>(a) && std::holds_alternative<CubicBezier>(b)) {
      // Eqs. 3-5: the arriving tangent t_b = B3 - B2 and the leaving t_a = B1 - B0 (eq. 3) of lengths l_b, l_a
      // (eq. 4) point the same way, l_a t_b = l_b t_a (eq. 5); dX/dtau is 3 t at the ends.
      const Vec3 ta = derivative(a, 1.0), tb = derivative(b, 0.0);
      const double angle = std::atan2(ta.cross(tb).norm(), ta.dot(tb));
      if (ta.norm() == 0.0 || tb.norm() == 0.0 || angle > tol.g1_rad) {
        out.push_back(fmt::format("not G1 between path[{}] and path[{}] at {}: tangents differ by {:.6g} rad", k,
                                  k + 1, xyz(end_point(a)), angle));
      }
    }
  }
  const auto n = problem.instance.size();
  const PathIndex index(path);  // n queries near the path: a few segments each, not all of them
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& s = problem.instance.locations[i].position;
    const double r = problem.radius(i);
    const PathPoint p = index.closest_within(s, r + tol.position_m);
    if (p.closest.distance > r + tol.position_m) {
      out.push_back(fmt::format("location {} at {} is {:.6g} m from the path, beyond its radius {:.6g} m by {:.6g} m",
                                i, xyz(s), p.closest.distance, r, p.closest.distance - r));
    }
  }
  const auto& seq = solution.sequence;
  if (!seq.empty()) {
    std::vector<int> seen(n, 0);
    bool valid = seq.size() == n && seq.front() == 0;
    for (const auto i : seq) valid = valid && i < n && seen[i]++ == 0;
    if (!valid) {
      out.push_back(fmt::format("sequence is not a permutation of the {} locations starting at the depot 0", n));
    } else if (!solution.waypoints.empty()) {
      if (solution.waypoints.size() != seq.size()) {
        out.push_back(fmt::format("{} waypoints for a sequence of {}", solution.waypoints.size(), seq.size()));
      } else {
        for (std::size_t k = 0; k < seq.size(); ++k) {
          const Vec3& w = solution.waypoints[k];
          const double to_location = (w - problem.instance.locations[seq[k]].position).norm();
          const double r = problem.radius(seq[k]);
          if (to_location > r + tol.position_m) {
            out.push_back(fmt::format("waypoints[{}] {} is {:.6g} m from location {}, beyond its radius {:.6g} m", k,
                                      xyz(w), to_location, seq[k], r));
          }
          const double off_path = index.closest_within(w, tol.position_m).closest.distance;
          if (off_path > tol.position_m) {
            out.push_back(fmt::format("waypoints[{}] {} is {:.6g} m off the path", k, xyz(w), off_path));
          }
        }
      }
    }
  }
}

void verify_trajectory(const Problem& problem, const Solution& solution, const std::vector<TrajectoryState>& states,
                       VerificationReport& report, const VerificationTolerances& tol) {
  auto& out = report.violations;
  if (states.size() < 3) {
    out.push_back(fmt::format("trajectory: {} rows, at least 3 are needed", states.size()));
    return;
  }
  const Vec3& depot = problem.instance.depot();
  for (const auto* s : {&states.front(), &states.back()}) {
    const char* which = s == &states.front() ? "first" : "last";
    if (const double d = (s->position - depot).norm(); d > problem.radius(0) + tol.position_m) {
      out.push_back(fmt::format("trajectory's {} row (t = {:.3f} s) is {:.6g} m from the depot", which, s->t, d));
    }
    if (const double v = s->velocity.norm(); v > tol.rest_speed) {
      out.push_back(fmt::format("trajectory's {} row (t = {:.3f} s) is not at rest: speed {:.6g} m/s", which, s->t, v));
    }
  }
  if (const double d = (states.back().position - states.front().position).norm(); d > tol.gap_m) {
    out.push_back(fmt::format("trajectory is not closed: its last row is {:.6g} m from its first", d));
  }
  const VehicleLimits& lim = problem.limits;
  LimitWatch vh{"horizontal speed", "m/s", lim.v_horiz, tol.speed};
  LimitWatch vv{"vertical speed", "m/s", lim.v_vert, tol.speed};
  LimitWatch ah{"horizontal acceleration", "m/s^2", lim.a_horiz, tol.acceleration};
  LimitWatch av{"vertical acceleration", "m/s^2", lim.a_vert, tol.acceleration};
  for (std::size_t k = 1; k + 1 < states.size(); ++k) {
    const auto &p0 = states[k - 1], &p1 = states[k], &p2 = states[k + 1];
    const double h0 = p1.t - p0.t, h1 = p2.t - p1.t;
    const Vec3 v0 = (p1.position - p0.position) / h0, v1 = (p2.position - p1.position) / h1;
    const Vec3 v = (p2.position - p0.position) / (h0 + h1);
    const Vec3 a = 2.0 * (v1 - v0) / (h0 + h1);
    vh.see(std::hypot(v.x(), v.y()), p1.t);
    vv.see(std::abs(v.z()), p1.t);
    ah.see(std::hypot(a.x(), a.y()), p1.t);
    av.see(std::abs(a.z()), p1.t);
  }
  for (const auto* w : {&vh, &vv, &ah, &av}) w->report(out);
  report.max_speed_horiz = vh.worst, report.max_speed_vert = vv.worst;
  report.max_accel_horiz = ah.worst, report.max_accel_vert = av.worst;

  const double duration = states.back().t - states.front().t;
  if (solution.tte_s > 0.0 && std::abs(duration - solution.tte_s) > tol.duration * solution.tte_s) {
    out.push_back(fmt::format("trajectory lasts {:.4f} s but tte_s is {:.4f} s: {:.3f} % apart (tolerance {:.1f} %)",
                              duration, solution.tte_s, 100.0 * std::abs(duration / solution.tte_s - 1.0),
                              100.0 * tol.duration));
  }
  // Between two samples dt apart the vehicle strays at most a dt^2 / 8 from their chord (a: its acceleration
  // bound), so a coarse sampling widens the slack by that much.
  double dt_max = 0.0;
  for (std::size_t k = 0; k + 1 < states.size(); ++k) dt_max = std::max(dt_max, states[k + 1].t - states[k].t);
  const double a_max = std::hypot(lim.a_horiz, lim.a_vert) * (1.0 + tol.acceleration);
  const double reach = std::max(tol.trajectory_reach_m, a_max * dt_max * dt_max / 8.0);
  const PolylineIndex polyline(states);
  for (std::size_t i = 0; i < problem.instance.size(); ++i) {
    const Vec3& s = problem.instance.locations[i].position;
    const double r = problem.radius(i);
    const double d = polyline.distance_within(s, r + reach);
    if (d > r + reach) {
      out.push_back(fmt::format("trajectory passes location {} at {} at {:.6g} m, beyond its radius {:.6g} m", i,
                                xyz(s), d, r));
    }
  }
}

void verify_claims(const Solution& solution, VerificationReport& report, const VerificationTolerances& tol,
                   const std::string& name) {
  if (solution.path.empty()) return;
  auto& out = report.violations;
  const Trajectory flown = VelocityProfiler(solution.limits).trajectory(solution.path);  // one profile for both claims
  const double tte = flown.duration();
  if (!(std::abs(solution.tte_s - tte) <= tol.duration * tte))
    out.push_back(fmt::format("{}tte_s is {:.6g} s but the path flies in {:.6g} s under the solution's limits", name,
                              solution.tte_s, tte));
  const double length = solution.path.length();
  if (!(std::abs(solution.length_m - length) <= 1e-6 * std::max(1.0, length)))
    out.push_back(fmt::format("{}length_m is {:.9g} m but the path is {:.9g} m long", name, solution.length_m, length));
  if (solution.energy_wh && std::isfinite(tte)) {
    const double wh = joules_to_wh(trajectory_energy_j(flown));  // the steps the solvers' own claims were made at
    if (!(std::abs(*solution.energy_wh - wh) <= 5e-3 * std::max(wh, 1e-9)))
      out.push_back(fmt::format("{}energy_wh is {:.6g} Wh but the flight takes {:.6g} Wh (docs/energy.md's model)", name,
                                *solution.energy_wh, wh));
  }
}

double verification_dt(double duration, double dt) {
  return std::max(dt, duration / static_cast<double>(kMaxVerifySamples));
}

VerificationReport verify(const Problem& problem, const Solution& solution, const Trajectory& trajectory, double dt,
                          const VerificationTolerances& tol) {
  const auto sampled = trajectory.sample(verification_dt(trajectory.duration(), dt));
  return verify(problem, solution, &sampled, dt, tol);
}

VerificationReport verify(const Problem& problem, const Solution& solution, const std::vector<TrajectoryState>* states,
                          double dt, const VerificationTolerances& tol) {
  if (!states && !solution.path.empty())
    return verify(problem, solution, VelocityProfiler(problem.limits).trajectory(solution.path), dt, tol);
  VerificationReport report;
  verify_path(problem, solution, report, tol);
  if (states) verify_trajectory(problem, solution, *states, report, tol);
  return report;
}

}  // namespace survplan
