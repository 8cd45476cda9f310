#include "survplan/team/team_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>

#include "survplan/baselines/flight_sketch.hpp"
#include "survplan/baselines/sequencing.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/model/team_verification.hpp"

namespace survplan {
namespace {

using Clock = std::chrono::steady_clock;

// The estimate's profile resolution: a quarter of the common profile's, enough to rank partitions.
constexpr int kEstimateSamples = 50;
// Moves and swaps consider the vehicles of each location's nearest neighbours only (what keeps a pass near-linear).
constexpr std::size_t kNeighbours = 8;

struct Costs {
  double max = 0.0, sum = 0.0;
};

Costs summarise(const std::vector<double>& cost) {
  Costs c;
  for (const double x : cost) c.max = std::max(c.max, x), c.sum += x;
  return c;
}

// Whether `a` is better than `b` under the objective: min-max by the largest, then by the sum.
bool better(const Costs& a, const Costs& b, TeamObjective objective) {
  const double eps = 1e-9 * std::max(1.0, b.sum);
  if (objective == TeamObjective::MinSum) return a.sum < b.sum - eps;
  if (a.max < b.max - eps) return true;
  if (a.max > b.max + eps) return false;
  return a.sum < b.sum - eps;
}

struct Partition {
  std::vector<std::vector<std::size_t>> rows;  // per vehicle, ascending
  std::vector<double> cost;                   // estimated_tte of each
};

void insert_sorted(std::vector<std::size_t>& v, std::size_t x) { v.insert(std::lower_bound(v.begin(), v.end(), x), x); }
void erase_sorted(std::vector<std::size_t>& v, std::size_t x) { v.erase(std::lower_bound(v.begin(), v.end(), x)); }

// Each location to its nearest depot among the first `m` vehicles; the vehicles sharing a depot split its
// locations into angular sectors around it of nearly equal counts, starting at the widest empty angle.
Partition initial_partition(const TeamProblem& p, std::size_t m) {
  Partition part;
  part.rows.assign(m, {});
  std::map<std::size_t, std::vector<std::size_t>> vehicles_at;  // depot row -> vehicles
  for (std::size_t k = 0; k < m; ++k) vehicles_at[p.depots[k]].push_back(k);
  std::map<std::size_t, std::vector<std::size_t>> near;  // depot row -> locations
  for (const auto row : p.locations()) {
    const Vec3& x = p.instance.locations[row].position;
    std::size_t best = vehicles_at.begin()->first;
    for (const auto& [depot, unused] : vehicles_at)
      if ((x - p.instance.locations[depot].position).norm() < (x - p.instance.locations[best].position).norm())
        best = depot;
    near[best].push_back(row);
  }
  for (auto& [depot, rows] : near) {
    const auto& group = vehicles_at[depot];
    const Vec3& d = p.instance.locations[depot].position;
    auto angle = [&](std::size_t r) {
      const Vec3& x = p.instance.locations[r].position;
      return std::atan2(x.y() - d.y(), x.x() - d.x());
    };
    std::sort(rows.begin(), rows.end(), [&](std::size_t a, std::size_t b) { return angle(a) < angle(b); });
    std::size_t start = 0;
    double widest = -1.0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const double next = i + 1 < rows.size() ? angle(rows[i + 1]) : angle(rows[0]) + 2.0 * std::numbers::pi;
      if (next - angle(rows[i]) > widest) widest = next - angle(rows[i]), start = (i + 1) % rows.size();
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::size_t k = group[i * group.size() / rows.size()];
      insert_sorted(part.rows[k], rows[(start + i) % rows.size()]);
    }
  }
  return part;
}

// First-improvement moves (a location to another vehicle) and swaps (two locations of two vehicles) among
// nearest neighbours, while the objective of the estimates falls and the deadline allows.
void improve(const TeamProblem& p, Partition& part, const Deadline& deadline, std::int64_t& evaluations) {
  const std::size_t m = part.rows.size();
  const auto locations = p.locations();
  std::map<std::size_t, std::vector<std::size_t>> neighbours;
  for (const auto a : locations) {
    std::vector<std::size_t> others;
    for (const auto b : locations)
      if (b != a) others.push_back(b);
    const Vec3& x = p.instance.locations[a].position;
    const std::size_t keep = std::min(kNeighbours, others.size());
    std::partial_sort(others.begin(), others.begin() + static_cast<std::ptrdiff_t>(keep), others.end(),
                      [&](std::size_t u, std::size_t v) {
                        return (p.instance.locations[u].position - x).norm() < (p.instance.locations[v].position - x).norm();
                      });
    others.resize(keep);
    neighbours[a] = std::move(others);
  }
  std::map<std::size_t, std::size_t> owner;
  for (std::size_t k = 0; k < m; ++k)
    for (const auto r : part.rows[k]) owner[r] = k;
  auto estimate = [&](std::size_t k, const std::vector<std::size_t>& rows) {
    ++evaluations;
    return estimated_tte(p, k, rows);
  };
  bool improved = true;
  while (improved && !deadline.expired()) {
    improved = false;
    std::vector<std::size_t> order(m);
    for (std::size_t k = 0; k < m; ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return part.cost[a] > part.cost[b]; });
    const Costs now = summarise(part.cost);
    for (const auto k : order) {
      for (const auto x : std::vector<std::size_t>(part.rows[k])) {
        if (deadline.expired()) return;
        std::vector<std::size_t> targets;
        for (const auto y : neighbours[x])
          if (owner[y] != k && std::find(targets.begin(), targets.end(), owner[y]) == targets.end())
            targets.push_back(owner[y]);
        for (std::size_t j = 0; j < m; ++j)  // an idle vehicle can always take a location
          if (j != k && part.rows[j].empty() && std::find(targets.begin(), targets.end(), j) == targets.end())
            targets.push_back(j);
        auto from = part.rows[k];
        erase_sorted(from, x);
        const double cost_from = estimate(k, from);
        for (const auto j : targets) {
          auto to = part.rows[j];
          insert_sorted(to, x);
          auto cost = part.cost;
          cost[k] = cost_from;
          cost[j] = estimate(j, to);
          if (better(summarise(cost), now, p.objective)) {
            part.rows[k] = from, part.rows[j] = to, part.cost = cost, owner[x] = j;
            improved = true;
            break;
          }
        }
        if (improved) break;
        for (const auto y : neighbours[x]) {
          const std::size_t j = owner[y];
          if (j == k) continue;
          auto a = part.rows[k], b = part.rows[j];
          erase_sorted(a, x), insert_sorted(a, y), erase_sorted(b, y), insert_sorted(b, x);
          auto cost = part.cost;
          cost[k] = estimate(k, a);
          cost[j] = estimate(j, b);
          if (better(summarise(cost), now, p.objective)) {
            part.rows[k] = a, part.rows[j] = b, part.cost = cost, owner[x] = j, owner[y] = k;
            improved = true;
            break;
          }
        }
        if (improved) break;
      }
      if (improved) break;
    }
  }
}

struct Candidate {
  TeamSolution solution;
  SolverStats stats;
  bool complete = false;  // every vehicle with locations got a tour its solver verified (feasible)
};

Deadline deadline_in(double seconds) { return std::isfinite(seconds) ? Deadline::after(seconds) : Deadline{}; }

// Plans with the first `m` vehicles (the rest stay at their depots).
Candidate plan_with(const Solver& method, const TeamProblem& p, std::size_t m, const SolverOptions& options,
                    const Deadline& deadline, std::int64_t& evaluations) {
  Partition part = initial_partition(p, m);
  for (std::size_t k = 0; k < m; ++k) part.cost.push_back(estimated_tte(p, k, part.rows[k]));
  improve(p, part, deadline.share(0.2), evaluations);

  Candidate c;
  c.complete = true;
  TeamSolution& s = c.solution;
  s.depots = p.depots;
  s.objective = p.objective;
  s.limits = p.limits;
  s.delta = p.delta;
  s.seed = options.seed;
  std::size_t left = 0;
  for (const auto& rows : part.rows) left += rows.size();
  for (std::size_t k = 0; k < p.depots.size(); ++k) {
    Solution v = vehicle_header(s);
    v.sequence = {p.depots[k]};
    if (k < m && !part.rows[k].empty()) {
      const auto& rows = part.rows[k];
      SolverOptions o = options;
      if (deadline.limited()) {
        const double share = deadline.remaining_s() * static_cast<double>(rows.size()) / static_cast<double>(left);
        o.time_limit_s = std::max(share, 1e-3);
      }
      left -= rows.size();
      SolverResult r = method.solve(p.vehicle_problem(k, rows), o);
      c.stats.epochs += r.stats.epochs;
      c.stats.tte_evaluations += r.stats.tte_evaluations;
      c.stats.timed_out = c.stats.timed_out || r.stats.timed_out;
      if (!r.stats.feasible && c.stats.message.empty())
        c.stats.message = fmt::format("vehicle {}: {}", k, r.stats.message);
      // A vehicle's tour counts only where its solver found it feasible (its verifier's verdict): a faster plan with
      // an infeasible vehicle must not beat a feasible one (issue #35, finding 9).
      if (r.solution.path.empty() || !r.stats.feasible) c.complete = false;
      if (!r.solution.path.empty()) {
        v = std::move(r.solution);
        for (auto& i : v.sequence) i = i == 0 ? p.depots[k] : rows[i - 1];
      }
      s.solver = v.solver.empty() ? method.name() : v.solver;
      s.parameters_json = v.parameters_json;
    }
    s.vehicles.push_back(std::move(v));
  }
  if (s.solver.empty()) s.solver = method.name();
  s.tte_s = s.total_tte_s = 0.0;
  for (const auto& v : s.vehicles) s.tte_s = std::max(s.tte_s, v.tte_s), s.total_tte_s += v.tte_s;
  return c;
}

}  // namespace

TeamOptions::Method parse_team_method(const std::string& text, const std::string& what) {
  if (text == "partition") return TeamOptions::Method::Partition;
  if (text == "rings") return TeamOptions::Method::Rings;
  throw InputError(fmt::format("{}: '{}' is not a team method (partition or rings)", what, text));
}

namespace {

// The ending of every team solve: the verifier's verdict, then the clocks.
void verify_into(const TeamProblem& p, const TeamSolution& s, SolverStats& stats) {
  const VerificationReport report = verify_team(p, s);
  stats.feasible = report.ok();
  stats.message = violation_message(report);
}

void stamp(const SolveClock& clock, TeamSolution& s, SolverStats& stats) {
  stats.cpu_s = s.cpu_time_s = clock.cpu_s();
  stats.wall_s = clock.wall_s();
}

// A method that plans the whole team itself (Solver::plans_teams): one plan per vehicle.
TeamResult solve_by_method(const Solver& method, const TeamProblem& p, const SolverOptions& options,
                           const TeamOptions& team, const SolveClock& clock) {
  const Parameters params = method.read_parameters(options.params);
  TeamResult r;
  SolverStats& stats = r.stats;
  const std::vector<Plan> plans =
      method.plan_team(TeamPlanContext{p, params, options.seed, team.ring_balance,
                                       clock.deadline(options.time_limit_s, p.instance.size()), stats.tte_evaluations});
  TeamSolution& s = r.solution;
  s.solver = method.name();
  s.parameters_json = params.json();
  s.limits = p.limits;
  s.delta = p.delta;
  s.seed = options.seed;
  s.objective = p.objective;
  s.depots = p.depots;
  bool any = false;
  for (std::size_t k = 0; k < plans.size(); ++k) {
    Solution v = vehicle_header(s);
    v.sequence = plans[k].sequence.empty() ? std::vector<std::size_t>{p.depots[k]} : plans[k].sequence;
    v.waypoints = plans[k].path.empty() ? std::vector<Vec3>{} : plans[k].waypoints;
    v.path = plans[k].path;
    any = any || !v.path.empty();
    stats.epochs = std::max(stats.epochs, plans[k].iterations);
    stats.timed_out = stats.timed_out || plans[k].timed_out;
    s.vehicles.push_back(std::move(v));
  }
  if (!any) {
    stats.message = options.time_limit_s ? fmt::format("no feasible plan within {} s", format_number(*options.time_limit_s))
                                         : "no plan found";
  } else {
    evaluate_team(s);
    stats.tte_evaluations += static_cast<std::int64_t>(plans.size());
    verify_into(p, s, stats);
  }
  stamp(clock, s, stats);
  return r;
}

}  // namespace

TeamOptions::Nesting parse_nesting(const std::string& text, const std::string& what) {
  if (text == "auto") return TeamOptions::Nesting::Auto;
  if (text == "always") return TeamOptions::Nesting::Always;
  if (text == "never") return TeamOptions::Nesting::Never;
  throw InputError(fmt::format("{}: '{}' is not a nesting (auto, always or never)", what, text));
}

double estimated_tte(const TeamProblem& p, std::size_t k, const std::vector<std::size_t>& rows) {
  if (rows.empty()) return 0.0;
  std::vector<Vec3> centres{p.instance.locations[p.depots[k]].position};
  for (const auto r : rows) centres.push_back(p.instance.locations[r].position);
  const auto order = local_search_tour(centres);  // 0, the depot, first
  std::vector<std::size_t> ordered;
  for (std::size_t i = 1; i < order.size(); ++i) ordered.push_back(rows[order[i] - 1]);
  const Problem vehicle = p.vehicle_problem(k, ordered);
  const std::size_t n = vehicle.instance.locations.size();
  std::vector<std::size_t> sequence(n);
  std::vector<Vec3> c, points;
  for (std::size_t i = 0; i < n; ++i) sequence[i] = i, c.push_back(vehicle.instance.locations[i].position);
  // The polygon: cheaper than the shortest one, and the partition was tuned with it (issue #36 measured the
  // shortest polygon's partitions 4 % slower on the three-depot instance): each vertex pulled four times towards its
  // neighbours' midpoint, within its radius.
  points = c;
  for (int pull = 0; pull < 4; ++pull)
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 target = 0.5 * (points[(i + n - 1) % n] + points[(i + 1) % n]) - c[i];
      const double norm = target.norm(), reach = vehicle.radius(i) * (1.0 - 1e-6);
      points[i] = c[i] + (norm > reach ? target * (reach / norm) : target);
    }
  const auto sketch = flight_sketch(vehicle, sequence, std::move(points));
  if (!sketch) return 0.0;  // every ball holds the depot: nothing to fly
  return VelocityProfiler(p.limits, {kEstimateSamples}).trajectory(sketch->path).duration();
}

void TeamOptions::validate(const Solver& solver) const {
  if (!(ring_balance >= 0.0 && ring_balance <= 1e3))
    throw InputError(fmt::format("balance: expected a number in [0, 1000], got {}", format_number(ring_balance)));
  if (method == Method::Rings && !solver.plans_teams())
    throw InputError(fmt::format("team method rings: {} plans teams by partition; rings needs a method that plans "
                                 "the whole team itself", solver.name()));
}

TeamResult solve_team(const Solver& method, const TeamProblem& p, const SolverOptions& options,
                      const TeamOptions& team) {
  const SolveClock clock;
  p.validate();
  method.read_parameters(options.params);
  check_time_limit(method.name(), options.time_limit_s);
  team.validate(method);
  if (team.method == TeamOptions::Method::Rings) return solve_by_method(method, p, options, team, clock);
  const std::size_t m = p.depots.size();
  const Deadline deadline = clock.deadline(options.time_limit_s, p.instance.size());

  std::int64_t estimates = 0;
  TeamResult best;
  bool have = false;
  SolverStats totals;
  bool shared = false;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) shared = shared || p.depots[a] == p.depots[b];
  const bool nested = team.nesting == TeamOptions::Nesting::Always ||
                      (team.nesting == TeamOptions::Nesting::Auto && shared);
  const std::size_t first = nested ? 1 : m;
  for (std::size_t active = first; active <= m; ++active) {
    // Each candidate gets an equal share of what is left.
    const Deadline share = deadline.limited() ? deadline_in(deadline.remaining_s() / static_cast<double>(m - active + 1))
                                              : Deadline{};
    Candidate c = plan_with(method, p, active, options, share, estimates);
    totals.epochs += c.stats.epochs;
    totals.tte_evaluations += c.stats.tte_evaluations;
    totals.timed_out = totals.timed_out || c.stats.timed_out;
    const bool wins = c.complete && (!have || better(Costs{c.solution.tte_s, c.solution.total_tte_s},
                                                    Costs{best.solution.tte_s, best.solution.total_tte_s}, p.objective));
    if (wins || !have) {
      best.solution = std::move(c.solution);
      best.stats.message = c.stats.message;
      have = c.complete || have;
    }
    if (deadline.expired()) break;
  }
  TeamSolution& s = best.solution;
  SolverStats& stats = best.stats;
  stats.epochs = totals.epochs;
  stats.tte_evaluations = totals.tte_evaluations + estimates;
  stats.timed_out = totals.timed_out;
  if (!have) {
    if (stats.message.empty()) stats.message = "no vehicle found a tour";
  } else {
    verify_into(p, s, stats);
  }
  stamp(clock, s, stats);
  return best;
}

}  // namespace survplan
