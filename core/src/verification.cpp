#include "survplan/core/verification.hpp"

#include "survplan/core/energy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "survplan/core/velocity_profile.hpp"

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

// The sampled trajectory as a polyline in chunks of consecutive samples, each with its bounding box, so that a
// distance query skips every chunk whose box is farther than the best so far: O(chunks) instead of O(samples).
class Polyline {
public:
  explicit Polyline(const std::vector<TrajectoryState>& states) : states_(states) {
    for (std::size_t first = 0; first + 1 < states.size(); first += kChunk) {
      const std::size_t last = std::min(first + kChunk, states.size() - 1);
      Vec3 lo = states[first].position, hi = lo;
      for (std::size_t k = first; k <= last; ++k) lo = lo.cwiseMin(states[k].position), hi = hi.cwiseMax(states[k].position);
      chunks_.push_back({first, last, lo, hi});
    }
    index();
  }
  // The distance from q to the polyline where it is at most `reach`; otherwise (or the same) the exact distance.
  // Only the chunks in the plane cells within reach of q are looked at first (10^5 locations looked at every
  // chunk's box; issue #35, finding 7).
  double distance_within(const Vec3& q, double reach) const {
    if (cells_.empty() || !(reach >= 0.0) || !(reach / cell_ < 64.0)) return distance(q);
    const auto cx = [&](double x) { return std::min(nx_ - 1, static_cast<std::size_t>(std::max(0.0, (x - x0_) / cell_))); };
    const auto cy = [&](double y) { return std::min(ny_ - 1, static_cast<std::size_t>(std::max(0.0, (y - y0_) / cell_))); };
    ++stamp_;
    double best = std::numeric_limits<double>::infinity();
    const auto look = [&](std::size_t c) {
      if (seen_[c] == stamp_) return;
      seen_[c] = stamp_;
      const Chunk& chunk = chunks_[c];
      if ((chunk.lo - q).cwiseMax(q - chunk.hi).cwiseMax(Vec3::Zero()).norm() < best) scan(chunk, q, best);
    };
    for (const std::size_t c : everywhere_) look(c);
    for (std::size_t y = cy(q.y() - reach); y <= cy(q.y() + reach); ++y)
      for (std::size_t x = cx(q.x() - reach); x <= cx(q.x() + reach); ++x)
        for (const std::size_t c : cells_[y * nx_ + x]) look(c);
    return best <= reach ? best : distance(q);
  }
  // The chunk whose box is nearest first: its distance prunes nearly every other chunk (20 000 queries on 50 000
  // samples scanned most chunks in path order; issue #35, finding 7).
  double distance(const Vec3& q) const {
    box_.resize(chunks_.size());
    std::size_t nearest = 0;
    for (std::size_t c = 0; c < chunks_.size(); ++c) {
      box_[c] = (chunks_[c].lo - q).cwiseMax(q - chunks_[c].hi).cwiseMax(Vec3::Zero()).squaredNorm();
      if (box_[c] < box_[nearest]) nearest = c;
    }
    double best = std::numeric_limits<double>::infinity();
    if (chunks_.empty()) return best;
    scan(chunks_[nearest], q, best);
    for (std::size_t c = 0; c < chunks_.size(); ++c)
      if (c != nearest && box_[c] < best * best) scan(chunks_[c], q, best);
    return best;
  }

private:
  static constexpr std::size_t kChunk = 64;
  struct Chunk {
    std::size_t first, last;  // samples first..last, last shared with the next chunk
    Vec3 lo, hi;
  };
  void scan(const Chunk& c, const Vec3& q, double& best) const {
    for (std::size_t k = c.first; k < c.last; ++k) {
      const Vec3& a = states_[k].position;
      const Vec3 d = states_[k + 1].position - a;
      const double len2 = d.squaredNorm();
      const double u = len2 > 0.0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
      best = std::min(best, (a + u * d - q).norm());
    }
  }
  mutable std::vector<double> box_;  // per chunk: the squared distance of q to its box

  // About one plane cell per chunk over the polyline's box; a chunk goes into every cell its box covers, or where
  // that is more than kMaxCellsPerChunk, into `everywhere_`.
  void index() {
    if (chunks_.size() < 64) return;  // a short polyline: every box is looked at
    constexpr std::size_t kMaxCellsPerChunk = 64;
    double x1 = chunks_[0].hi.x(), y1 = chunks_[0].hi.y();
    x0_ = chunks_[0].lo.x(), y0_ = chunks_[0].lo.y();
    for (const Chunk& c : chunks_)
      x0_ = std::min(x0_, c.lo.x()), y0_ = std::min(y0_, c.lo.y()), x1 = std::max(x1, c.hi.x()), y1 = std::max(y1, c.hi.y());
    const double w = std::max(x1 - x0_, 1e-9), h = std::max(y1 - y0_, 1e-9);
    cell_ = std::max({std::sqrt(w * h / static_cast<double>(chunks_.size())), w / 1024.0, h / 1024.0, 1e-9});
    nx_ = static_cast<std::size_t>(w / cell_) + 1, ny_ = static_cast<std::size_t>(h / cell_) + 1;
    cells_.assign(nx_ * ny_, {});
    seen_.assign(chunks_.size(), 0);
    for (std::size_t i = 0; i < chunks_.size(); ++i) {
      const auto a = static_cast<std::size_t>((chunks_[i].lo.x() - x0_) / cell_), b = static_cast<std::size_t>((chunks_[i].hi.x() - x0_) / cell_);
      const auto c = static_cast<std::size_t>((chunks_[i].lo.y() - y0_) / cell_), d = static_cast<std::size_t>((chunks_[i].hi.y() - y0_) / cell_);
      if ((b - a + 1) * (d - c + 1) > kMaxCellsPerChunk) {
        everywhere_.push_back(i);
        continue;
      }
      for (std::size_t y = c; y <= std::min(d, ny_ - 1); ++y)
        for (std::size_t x = a; x <= std::min(b, nx_ - 1); ++x) cells_[y * nx_ + x].push_back(i);
    }
  }
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  std::size_t nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> cells_;
  std::vector<std::size_t> everywhere_;
  mutable std::vector<std::size_t> seen_;
  mutable std::size_t stamp_ = 0;
  const std::vector<TrajectoryState>& states_;
  std::vector<Chunk> chunks_;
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
  const Polyline polyline(states);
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
