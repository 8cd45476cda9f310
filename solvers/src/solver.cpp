#include "survplan/solvers/solver.hpp"

#include <atomic>
#include <exception>
#include <optional>
#include <thread>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "survplan/model/energy.hpp"
#include "survplan/system/error.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"

namespace survplan {
namespace {

ParameterSpec spec_of(std::string name, ParameterSpec::Type type, std::string value, std::string description) {
  ParameterSpec s;
  s.name = std::move(name);
  s.type = type;
  s.default_value = std::move(value);
  s.description = std::move(description);
  return s;
}

}  // namespace

ParameterSpec ParameterSpec::integer(std::string name, long long value, long long min, long long max,
                                     std::string description) {
  ParameterSpec s = spec_of(std::move(name), Type::Integer, std::to_string(value), std::move(description));
  s.min = static_cast<double>(min), s.max = static_cast<double>(max);
  return s;
}

ParameterSpec ParameterSpec::real(std::string name, double value, double min, double max, std::string description,
                                  bool min_open) {
  ParameterSpec s = spec_of(std::move(name), Type::Real, format_number(value), std::move(description));
  s.min = min, s.max = max, s.min_open = min_open;
  return s;
}

ParameterSpec ParameterSpec::boolean(std::string name, bool value, std::string description) {
  return spec_of(std::move(name), Type::Boolean, value ? "true" : "false", std::move(description));
}

ParameterSpec ParameterSpec::choice(std::string name, std::string value, std::vector<std::string> choices,
                                    std::string description) {
  ParameterSpec s = spec_of(std::move(name), Type::Choice, std::move(value), std::move(description));
  s.choices = std::move(choices);
  return s;
}

std::string ParameterSpec::range() const {
  switch (type) {
    case Type::Integer:
      return fmt::format("an integer in [{}, {}]", static_cast<long long>(min), static_cast<long long>(max));
    case Type::Real:
      return fmt::format("a number in {}{}, {}]", min_open ? "(" : "[", format_number(min), format_number(max));
    case Type::Boolean:
      return "true or false (or 1 or 0)";
    case Type::Choice: {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
      return "one of " + list;
    }
  }
  return {};
}

namespace {

ParameterValue parse_value(const std::string& solver, const ParameterSpec& spec, const std::string& text) {
  const auto refuse = [&]() -> ParameterValue {
    throw InputError(fmt::format("{}: parameter {}='{}': expected {}", solver, spec.name, text, spec.range()));
  };
  switch (spec.type) {
    case ParameterSpec::Type::Integer:
    case ParameterSpec::Type::Real: {
      double v = 0.0;
      try {
        v = parse_number(text, spec.name);
      } catch (const InputError&) {
        return refuse();
      }
      if (spec.type == ParameterSpec::Type::Integer && v != std::floor(v)) return refuse();
      if (v < spec.min || v > spec.max || (spec.min_open && v == spec.min)) return refuse();
      return v;
    }
    case ParameterSpec::Type::Boolean:
      if (text == "true" || text == "1") return 1.0;
      if (text == "false" || text == "0") return 0.0;
      return refuse();
    case ParameterSpec::Type::Choice:
      if (std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end()) return refuse();
      return text;
  }
  return refuse();
}

}  // namespace

Parameters::Parameters(const std::string& solver, const std::vector<ParameterSpec>& specs,
                       const std::map<std::string, std::string>& given)
    : solver_(solver), specs_(specs) {
  for (const auto& s : specs) values_[s.name] = parse_value(solver, s, s.default_value);
  for (const auto& [key, text] : given) {
    if (!values_.count(key)) {
      std::string known;
      for (const auto& s : specs) known += (known.empty() ? "" : ", ") + s.name;
      throw InputError(fmt::format("{}: unknown parameter '{}' (known: {})", solver, key, known));
    }
    values_[key] = parse_value(solver, spec(key), text);
    given_.insert(key);
  }
}

const ParameterSpec& Parameters::spec(const std::string& key) const {
  const auto it = std::find_if(specs_.begin(), specs_.end(), [&](const ParameterSpec& s) { return s.name == key; });
  if (it == specs_.end()) throw std::logic_error(fmt::format("{}: no parameter '{}'", solver_, key));
  return *it;
}

double Parameters::real(const std::string& key) const { return std::get<double>(values_.at(spec(key).name)); }
long long Parameters::integer(const std::string& key) const { return static_cast<long long>(real(key)); }
bool Parameters::boolean(const std::string& key) const { return real(key) != 0.0; }
const std::string& Parameters::choice(const std::string& key) const {
  return std::get<std::string>(values_.at(spec(key).name));
}

std::string Parameters::json() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [key, value] : values_) {
    const ParameterSpec& s = spec(key);
    switch (s.type) {
      case ParameterSpec::Type::Integer: j[key] = integer(key); break;
      case ParameterSpec::Type::Real: j[key] = real(key); break;
      case ParameterSpec::Type::Boolean: j[key] = boolean(key); break;
      case ParameterSpec::Type::Choice: j[key] = choice(key); break;
    }
  }
  return j.dump();
}

void parse_parameter(const std::string& text, std::map<std::string, std::string>& params) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(fmt::format("--param '{}': expected key=value", text));
  const std::string key = text.substr(0, eq);
  if (!params.emplace(key, text.substr(eq + 1)).second)
    throw InputError(fmt::format("--param {}: given twice", key));
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double epilogue_reserve_s(double time_limit_s, std::size_t locations) {
  // Measured here (docs/performance.md): the final profile and verification of a 500-location tour take 0.2-0.3 s
  // (at most kMaxVerifySamples trajectory samples), about 0.1 ms per location, and 0.45 s for a ring of near-cusps
  // that a deadline cut short (10^6 profile samples), which 0.8 ms per location covers on a busier machine.
  const double estimate = 0.02 * time_limit_s + 0.2 + 8e-4 * static_cast<double>(locations);
  return std::min(estimate, 0.5 * time_limit_s);
}

Parameters Solver::read_parameters(const std::map<std::string, std::string>& given) const {
  Parameters params(name(), parameters(), given);
  check(params);
  return params;
}

std::vector<Plan> Solver::plan_team(const TeamPlanContext&) const {
  throw std::logic_error(fmt::format("{} does not plan teams itself", name()));
}

SolveClock::SolveClock() : wall_start_(std::chrono::steady_clock::now()), cpu_start_(thread_cpu_seconds()) {}

Deadline SolveClock::deadline(std::optional<double> time_limit_s, std::size_t locations) const {
  if (!time_limit_s) return {};
  return Deadline::after(wall_start_, *time_limit_s - epilogue_reserve_s(*time_limit_s, locations));
}

double time_limit_grace_s(double time_limit_s) { return std::max(0.05 * time_limit_s, 0.2); }

Deadline SolveClock::hard_deadline(std::optional<double> time_limit_s, std::size_t segments,
                                   std::size_t locations) const {
  if (!time_limit_s) return {};
  // Writing the solution file, measured here: 10^5 locations and 10^5 lines in 0.26-0.35 s, with 2·10^5 Dubins
  // segments (56 MB) in 0.8 s.
  constexpr double kWritePerSegment = 2.5e-6, kWritePerLocation = 1.5e-6;
  const double writing = kWritePerSegment * static_cast<double>(segments) + kWritePerLocation * static_cast<double>(locations);
  return Deadline::after(wall_start_, *time_limit_s + 0.5 * time_limit_grace_s(*time_limit_s) - writing);
}

double SolveClock::cpu_s(double child_cpu_s) const { return thread_cpu_seconds() - cpu_start_ + child_cpu_s; }

double SolveClock::wall_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

void check_time_limit(const std::string& who, std::optional<double> time_limit_s) {
  if (time_limit_s && !(std::isfinite(*time_limit_s) && *time_limit_s > 0.0))
    throw InputError(fmt::format("{}: the time limit must be a positive number of seconds, got {}", who,
                                 format_number(*time_limit_s)));
}

std::string violation_message(const VerificationReport& report) {
  if (report.ok()) return {};
  return fmt::format("{} violations; first: {}", report.violations.size(), report.violations.front());
}

SolverResult Solver::solve(const Problem& problem, const SolverOptions& options) const {
  const SolveClock clock;
  problem.validate();
  check_time_limit(name(), options.time_limit_s);
  const Parameters params = read_parameters(options.params);
  const std::optional<double> limit = options.time_limit_s ? options.time_limit_s : default_time_limit(params);
  const Deadline deadline = clock.deadline(limit, problem.instance.size());

  SolverResult result;
  SolverStats& stats = result.stats;
  // One answer from every solver for an instance the depot covers alone (issue #35, finding 9): every location
  // within its radius of the depot leaves no tour to fly (SOM-Bezier looped 7.7 s on it, others said it their way).
  const Vec3& depot = problem.instance.locations.front().position;
  bool covered = true;
  for (std::size_t i = 1; i < problem.instance.size() && covered; ++i)
    covered = (problem.instance.locations[i].position - depot).norm() <= problem.radius(i);
  if (covered) {
    result.solution.solver = name();
    result.solution.limits = problem.limits, result.solution.delta = problem.delta, result.solution.seed = options.seed;
    stats.message = "every location is within its radius of the depot: there is no tour to fly";
    stats.cpu_s = result.solution.cpu_time_s = clock.cpu_s(0.0);
    stats.wall_s = clock.wall_s();
    return result;
  }
  std::optional<Incumbents> incumbents;
  if (options.trace) incumbents.emplace(problem, clock, name(), options.seed);
  Plan plan = this->plan(PlanContext{problem, params, options.seed, deadline, stats.tte_evaluations,
                                     incumbents ? &*incumbents : nullptr});
  stats.epochs = plan.iterations;
  stats.timed_out = plan.timed_out;

  Solution& s = result.solution;
  s.solver = name();
  s.parameters_json = params.json();
  s.limits = problem.limits;
  s.delta = problem.delta;
  s.seed = options.seed;
  s.sequence = std::move(plan.sequence);
  s.waypoints = std::move(plan.waypoints);
  s.path = std::move(plan.path);
  // The tour is evaluated and verified by the limit and half its grace (docs/reliability.md, "Time limits"); a
  // tour whose evaluation cannot end by then is not returned: at 10^5 locations that is what the limit allows.
  const Deadline hard = clock.hard_deadline(limit, s.path.size(), problem.instance.size());
  const auto too_late = [&] {
    if (!hard.expired()) return false;
    stats.message = fmt::format("no feasible tour within {} s: the tour found by then ({} segments) could not be "
                                "evaluated and verified in time",
                                format_number(*limit), s.path.size());
    s.path = {}, s.sequence.clear(), s.waypoints.clear(), s.tte_s = 0.0, s.length_m = 0.0, s.energy_wh.reset();
    stats.cpu_s = s.cpu_time_s = clock.cpu_s(plan.child_cpu_s);
    stats.wall_s = clock.wall_s();
    return true;
  };
  std::optional<Trajectory> trajectory;  // one profile: its duration is the TTE, its samples are verified
  if (!s.path.empty()) {
    if (too_late()) return result;
    trajectory = VelocityProfiler(problem.limits).trajectory(s.path);
    s.tte_s = trajectory->duration();
    s.length_m = s.path.length();
    ++stats.tte_evaluations;
    if (too_late()) return result;
  }
  stats.cpu_s = s.cpu_time_s = clock.cpu_s(plan.child_cpu_s);
  if (trajectory && std::isfinite(s.tte_s)) s.energy_wh = joules_to_wh(trajectory_energy_j(*trajectory));
  if (!s.path.empty() && too_late()) return result;
  if (!s.path.empty() && !(std::isfinite(s.tte_s) && std::isfinite(s.length_m))) {
    stats.message = fmt::format("the tour's TTE ({} s) or length ({} m) is not finite", s.tte_s, s.length_m);
  } else if (s.path.empty()) {
    stats.message = !plan.message.empty() ? plan.message
                    : limit             ? fmt::format("no feasible tour within {} s", format_number(*limit))
                                        : "no tour found";
  } else {
    const VerificationReport report = verify(problem, s, *trajectory);
    if (too_late()) return result;
    stats.feasible = report.ok();
    stats.message = violation_message(report);
  }
  if (incumbents) {
    // A traced solve returns the best verified tour it saw, so that its trace ends at the TTE it reports.
    const auto& best = incumbents->best();
    if (best && (!stats.feasible || best->tte_s < s.tte_s)) {
      Solution kept = *best;
      kept.parameters_json = s.parameters_json, kept.instance = s.instance, kept.origin = s.origin;
      kept.cpu_time_s = s.cpu_time_s;
      s = std::move(kept);
      stats.feasible = true;
      stats.message.clear();
    } else if (stats.feasible) {
      incumbents->final_tour(s);
    }
    result.trace = incumbents->trace();
  }
  stats.wall_s = clock.wall_s();
  return result;
}

}  // namespace survplan

namespace survplan {

void check_restarts(int restarts, int threads) {
  if (restarts < 1 || restarts > 10000) throw InputError(fmt::format("restarts: expected 1 to 10000, got {}", restarts));
  if (threads < 1 || threads > 10000) throw InputError(fmt::format("threads: expected 1 to 10000, got {}", threads));
}

SolverResult solve_restarts(const Solver& solver, const Problem& problem, const SolverOptions& options, int restarts,
                            int threads) {
  check_restarts(restarts, threads);
  using Clock = std::chrono::steady_clock;
  const auto wall_start = Clock::now();
  (void)solver.read_parameters(options.params);  // a bad parameter fails once, before any thread starts
  problem.validate();
  const auto count = static_cast<std::size_t>(restarts);
  const int workers = std::min(threads, restarts);
  // Under a time limit each seed gets an equal share of the rounds the threads make, but never less than it needs
  // to return a tour (kShortestRun), and no seed starts once the whole budget is spent: the seeds after it are not
  // run. So the solve ends by the limit (and its grace) however many restarts were asked.
  constexpr double kShortestRun = 0.1;
  const Deadline whole = options.time_limit_s ? SolveClock().deadline(options.time_limit_s, problem.instance.size())
                                              : Deadline{};
  std::optional<double> share;
  if (options.time_limit_s) {
    const int rounds = (restarts + workers - 1) / workers;
    share = std::min(*options.time_limit_s, std::max(*options.time_limit_s / static_cast<double>(rounds), kShortestRun));
  }
  std::vector<std::optional<SolverResult>> results(count);
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      if (i > 0 && whole.expired()) continue;  // seed options.seed itself always runs
      SolverOptions o = options;
      o.seed = options.seed + i;
      if (share) o.time_limit_s = std::max(std::min(*share, whole.remaining_s()), 1e-3);
      try {
        results[i] = solver.solve(problem, o);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  std::size_t best = 0, ran = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (!results[i]) continue;
    ++ran;
    const SolverResult& a = *results[i];
    const SolverResult& b = *results[best];
    const bool a_ok = a.stats.feasible, b_ok = b.stats.feasible;
    if (i > 0 && ((a_ok && !b_ok) || (a_ok == b_ok && !a.solution.path.empty() &&
                                      (b.solution.path.empty() || a.solution.tte_s < b.solution.tte_s))))
      best = i;
  }
  SolverResult out = std::move(*results[best]);
  double cpu = 0.0;
  std::int64_t evaluations = 0;
  for (const auto& r : results)
    if (r) cpu += r->stats.cpu_s, evaluations += r->stats.tte_evaluations;
  out.stats.cpu_s = cpu;
  out.stats.tte_evaluations = evaluations;
  out.stats.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  const std::string untried = ran < count ? fmt::format(" ({} of {} run: the time limit left no room for the others)",
                                                        ran, restarts)
                                          : "";
  if (restarts > 1 && out.stats.feasible)
    out.stats.message = fmt::format("best of {} seeds: seed {}{}", ran, options.seed + best, untried);
  else if (out.solution.path.empty() && options.time_limit_s)
    out.stats.message = fmt::format("no feasible tour within {} s{}", format_number(*options.time_limit_s), untried);
  return out;
}

}  // namespace survplan
