// A team's evaluation and verification: every vehicle as verify() checks one, and every location seen by some.
#include "survplan/model/team_verification.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "survplan/system/error.hpp"
#include "survplan/model/velocity_profile.hpp"

namespace survplan {

void evaluate_team(TeamSolution& s) {
  s.tte_s = s.total_tte_s = 0.0;
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    Solution& v = s.vehicles[k];
    v.tte_s = v.length_m = 0.0;
    if (v.path.empty()) continue;
    v.tte_s = VelocityProfiler(s.limits).trajectory(v.path).duration();
    v.length_m = v.path.length();
    if (!std::isfinite(v.tte_s) || !std::isfinite(v.length_m))
      throw InputError(fmt::format("vehicle {}: the path's TTE ({} s) or length ({} m) is not finite", k, v.tte_s,
                                   v.length_m));
    s.tte_s = std::max(s.tte_s, v.tte_s);
    s.total_tte_s += v.tte_s;
  }
}

VerificationReport verify_team(const TeamProblem& problem, const TeamSolution& s, double dt) {
  VerificationReport report;
  auto& out = report.violations;
  if (s.vehicles.size() != problem.depots.size()) {
    out.push_back(fmt::format("{} vehicles for {} depots", s.vehicles.size(), problem.depots.size()));
    return report;
  }
  const std::vector<std::size_t> locations = problem.locations();
  std::vector<bool> is_location(problem.instance.size(), false);
  for (const auto r : locations) is_location[r] = true;
  double longest = 0.0;
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    const Solution& v = s.vehicles[k];
    const std::string who = fmt::format("vehicle {}: ", k);
    std::vector<std::size_t> rows;
    bool valid_sequence = true;
    if (!v.sequence.empty()) {
      if (v.sequence.front() != problem.depots[k]) {
        out.push_back(fmt::format("{}sequence starts at row {}, not at its depot row {}", who, v.sequence.front(),
                                  problem.depots[k]));
        valid_sequence = false;
      }
      for (std::size_t i = 1; i < v.sequence.size(); ++i) {
        const auto r = v.sequence[i];
        if (r >= is_location.size() || !is_location[r]) {
          out.push_back(fmt::format("{}sequence[{}] = {} is not a location row", who, i, r));
          valid_sequence = false;
        } else {
          rows.push_back(r);
        }
      }
    }
    if (v.path.empty()) {
      if (!rows.empty()) out.push_back(fmt::format("{}{} locations in its sequence but no path", who, rows.size()));
      if (v.tte_s != 0.0) out.push_back(fmt::format("{}no path but a TTE of {} s", who, v.tte_s));
      continue;
    }
    longest = std::max(longest, v.tte_s);
    Solution own = v;
    own.limits = s.limits;
    own.delta = s.delta;
    own.sequence.clear();
    if (valid_sequence && !v.sequence.empty())
      for (std::size_t i = 0; i <= rows.size(); ++i) own.sequence.push_back(i);
    else
      own.waypoints.clear();
    const VerificationReport r = verify(problem.vehicle_problem(k, rows), own, nullptr, dt);
    for (const auto& line : r.violations) out.push_back(who + line);
    report.max_speed_horiz = std::max(report.max_speed_horiz, r.max_speed_horiz);
    report.max_speed_vert = std::max(report.max_speed_vert, r.max_speed_vert);
    report.max_accel_horiz = std::max(report.max_accel_horiz, r.max_accel_horiz);
    report.max_accel_vert = std::max(report.max_accel_vert, r.max_accel_vert);
  }
  // Every location seen by some vehicle, whichever sequence names it.
  const VerificationTolerances tol;
  for (const auto row : locations) {
    const Vec3& p = problem.instance.locations[row].position;
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& v : s.vehicles)
      if (!v.path.empty()) nearest = std::min(nearest, v.path.closest_point(p).closest.distance);
    const double r = problem.radius(row);
    if (!(nearest <= r + tol.position_m))
      out.push_back(fmt::format("location {} at ({:.6g}, {:.6g}, {:.6g}) is {:.6g} m from the nearest vehicle's path, "
                                "beyond its radius {:.6g} m",
                                row, p.x(), p.y(), p.z(), nearest, r));
  }
  if (std::abs(s.tte_s - longest) > 1e-9 * std::max(1.0, longest))
    out.push_back(fmt::format("mission tte_s {} s is not the longest vehicle's TTE {} s", s.tte_s, longest));
  return report;
}

}  // namespace survplan
