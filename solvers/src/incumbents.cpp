#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "survplan/model/energy.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"
#include "survplan/solvers/solver.hpp"

namespace survplan {

std::string trace_csv(const std::vector<TracePoint>& trace,
                      const std::vector<std::pair<std::string, std::string>>& leading) {
  std::string head, values;
  for (const auto& [column, value] : leading) head += column + ',', values += value + ',';
  std::string out = head + "cpu_s,wall_s,tte_s,length_m\n";
  for (const auto& p : trace) out += values + fmt::format("{},{},{},{}\n", p.cpu_s, p.wall_s, p.tte_s, p.length_m);
  return out;
}

void PlanContext::offer(const std::vector<std::size_t>& sequence, const std::vector<Vec3>& waypoints,
                        const Path& path) const {
  if (incumbents) incumbents->offer(sequence, waypoints, path);
}

Incumbents::Incumbents(const Problem& problem, const SolveClock& clock, std::string solver, std::uint64_t seed)
    : problem_(problem), clock_(clock), solver_(std::move(solver)), seed_(seed) {}

void Incumbents::offer(const std::vector<std::size_t>& sequence, const std::vector<Vec3>& waypoints,
                       const Path& path) {
  if (path.empty() || sequence.size() != waypoints.size()) return;
  const Trajectory trajectory = VelocityProfiler(problem_.limits).trajectory(path);
  const double tte = trajectory.duration();
  if (!std::isfinite(tte) || (best_ && tte >= best_->tte_s)) return;  // not faster: not worth verifying
  Solution s;
  s.solver = solver_, s.limits = problem_.limits, s.delta = problem_.delta, s.seed = seed_;
  s.sequence = sequence, s.waypoints = waypoints, s.path = path;
  s.tte_s = tte, s.length_m = path.length();
  if (!verify(problem_, s, trajectory).ok()) return;
  s.energy_wh = joules_to_wh(trajectory_energy_j(trajectory));
  s.cpu_time_s = clock_.cpu_s();
  trace_.push_back({s.cpu_time_s, clock_.wall_s(), s.tte_s, s.length_m});
  best_ = std::move(s);
}

void Incumbents::final_tour(const Solution& solution) {
  if (trace_.empty() || solution.tte_s < trace_.back().tte_s)
    // At the CPU time the solve reports (its tour evaluated; the one verification it always runs not counted).
    trace_.push_back({std::max(solution.cpu_time_s, trace_.empty() ? 0.0 : trace_.back().cpu_s), clock_.wall_s(),
                      solution.tte_s, solution.length_m});
}

}  // namespace survplan
