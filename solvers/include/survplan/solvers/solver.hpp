#pragma once
// The interface every method of the project implements: SOM-Bézier and the Dubins baselines alike. Solver::solve is
// the one solve flow (validate, read the typed parameters, start the clock and the deadline, plan, evaluate with the
// common profile, verify once); a method only implements plan().
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "survplan/system/deadline.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/model/team.hpp"
#include "survplan/model/verification.hpp"

namespace survplan {

struct SolverOptions {
  std::uint64_t seed = 1;
  std::optional<double> time_limit_s;         ///< wall-clock budget of the whole solve, verification included
  std::map<std::string, std::string> params;  ///< the solver's parameters as text, key=value (rho among them)
  /// Record every improvement of the best verified tour (SolverResult::trace). The solve then returns the best
  /// verified tour it saw, so the trace ends at the reported TTE; without it, nothing a method offers is timed.
  bool trace = false;
};

/// One improvement of a solve's best verified tour: when (CPU and wall time since the solve began) and how good.
struct TracePoint {
  double cpu_s = 0.0, wall_s = 0.0, tte_s = 0.0, length_m = 0.0;
};
/// The trace as CSV: the header cpu_s,wall_s,tte_s,length_m and a line per point, numbers at full precision; each
/// of `leading` (column, value) first on every line (a sweep's trial key).
std::string trace_csv(const std::vector<TracePoint>& trace,
                      const std::vector<std::pair<std::string, std::string>>& leading = {});

struct SolverStats {
  int epochs = 0;                    ///< learning epochs or iterations
  std::int64_t tte_evaluations = 0;  ///< travel time evaluations (windows and tours)
  double wall_s = 0.0, cpu_s = 0.0;
  bool feasible = false;    ///< the returned solution passed the verifier
  bool timed_out = false;   ///< the deadline stopped the method before it finished
  std::string message;      ///< why it is infeasible, or empty
};

struct SolverResult {
  Solution solution;
  SolverStats stats;
  std::vector<TracePoint> trace;  ///< with SolverOptions::trace: each improvement, the last the solution's TTE
};

/// A documented, typed parameter of a solver: its type, default and allowed range.
struct ParameterSpec {
  enum class Type { Integer, Real, Boolean, Choice };
  std::string name;
  Type type = Type::Real;
  std::string default_value;  ///< as text, in the parameter's own type
  std::string description;
  double min = 0.0, max = 0.0;  ///< Integer and Real: the closed range, but for `min_open`
  bool min_open = false;        ///< Real: the range excludes `min` (a positive number)
  std::vector<std::string> choices;  ///< Choice: the allowed values

  static ParameterSpec integer(std::string name, long long value, long long min, long long max, std::string description);
  static ParameterSpec real(std::string name, double value, double min, double max, std::string description,
                            bool min_open = false);
  static ParameterSpec boolean(std::string name, bool value, std::string description);
  static ParameterSpec choice(std::string name, std::string value, std::vector<std::string> choices,
                              std::string description);
  /// "integer in [1, 1000]", "real in (0, 1]", "true or false", "one of a, b".
  std::string range() const;
};

/// A parameter's value: a number (Integer, Real, Boolean as 0/1) or a choice.
using ParameterValue = std::variant<double, std::string>;

/// A solver's parameters, each parsed by its type and checked against its range. Throws InputError
/// "<solver>: parameter <name>='<text>': expected <range>" or names the unknown key and the known ones.
class Parameters {
public:
  Parameters(const std::string& solver, const std::vector<ParameterSpec>& specs,
             const std::map<std::string, std::string>& given);
  double real(const std::string& key) const;
  long long integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  const std::string& choice(const std::string& key) const;
  bool has(const std::string& key) const { return values_.count(key) != 0; }
  /// Whether the caller set this parameter (not its default): a work limit the caller chose, say.
  bool given(const std::string& key) const { return given_.count(key) != 0; }
  /// Each parameter with its typed value, as a JSON object (for the solution file).
  std::string json() const;
  const std::string& solver() const { return solver_; }

private:
  const ParameterSpec& spec(const std::string& key) const;
  std::string solver_;
  std::vector<ParameterSpec> specs_;
  std::map<std::string, ParameterValue> values_;
  std::set<std::string> given_;
};

/// Parses "key=value" into `params`; throws InputError on a missing '=' or a key given twice.
void parse_parameter(const std::string& text, std::map<std::string, std::string>& params);

/// What a method's planning step returns: a closed tour from the depot (waypoints in visiting order and the path
/// through them), or an empty path and why none was found.
struct Plan {
  std::vector<std::size_t> sequence;  ///< location indices, depot first
  std::vector<Vec3> waypoints;        ///< where each location of `sequence` is seen
  Path path;
  int iterations = 0;         ///< epochs, passes or generations made
  bool timed_out = false;     ///< the deadline cut the search short
  std::string message;        ///< with an empty path: why
  double child_cpu_s = 0.0;   ///< CPU time of the processes the method ran (an external program), added to cpu_s
};

class Incumbents;

/// What solve() hands the method's plan(): the problem, its parameters, the seed, the deadline every long loop
/// checks, the counter of travel time evaluations, and where it offers each new best tour (a no-op unless the solve
/// is traced).
struct PlanContext {
  const Problem& problem;
  const Parameters& params;
  std::uint64_t seed;
  Deadline deadline;
  std::int64_t& tte_evaluations;
  Incumbents* incumbents = nullptr;

  /// Whether offers are recorded: a method may skip building a tour it would only offer.
  bool tracing() const { return incumbents != nullptr; }
  /// The tour the method now holds as its best (a closed tour from the depot, as Plan has it).
  void offer(const std::vector<std::size_t>& sequence, const std::vector<Vec3>& waypoints, const Path& path) const;
};

/// What solve_team hands a method that plans a whole team itself (Solver::plans_teams): the team problem, the
/// parameters, the seed, the balance of the vehicles' shares, the deadline and the evaluation counter.
struct TeamPlanContext {
  const TeamProblem& problem;
  const Parameters& params;
  std::uint64_t seed;
  double balance;
  Deadline deadline;
  std::int64_t& tte_evaluations;
};

class Solver {
public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  virtual std::vector<ParameterSpec> parameters() const = 0;

  /// The one solve flow. Same problem, options and build give the same solution when no time limit cuts it short.
  /// Throws InputError for a bad problem, time limit or parameter. With a time limit T it returns within
  /// max(5 %, 0.2 s) of T, with the best tour found so far or stats.message "no feasible tour within T s".
  SolverResult solve(const Problem& problem, const SolverOptions& options) const;

  /// The parameters of `given`, typed and checked, cross-checks of the method included (what `solve` and the
  /// experiment reader refuse before anything runs).
  Parameters read_parameters(const std::map<std::string, std::string>& given) const;

  /// Whether the method plans a whole team at once (docs/team.md, the `rings` team method); SOM-Bézier does.
  virtual bool plans_teams() const { return false; }
  /// One plan per vehicle of context.problem, sequences in instance rows (an empty path: the vehicle stays). Called
  /// by solve_team only when plans_teams(); the default throws std::logic_error.
  virtual std::vector<Plan> plan_team(const TeamPlanContext& context) const;

protected:
  /// The method itself. It checks `context.deadline` in every loop that can run long and returns its best tour
  /// when it passes.
  virtual Plan plan(const PlanContext& context) const = 0;
  /// Checks between parameters beyond each one's range (e.g. tangent_min < tangent_max); throws InputError.
  virtual void check(const Parameters&) const {}
  /// The time limit of a method that always needs one (the memetic algorithm) when the caller gives none.
  virtual std::optional<double> default_time_limit(const Parameters&) const { return std::nullopt; }
};

/// The best of `restarts` solves with the seeds options.seed, options.seed + 1, ..., run on `threads` threads: the
/// feasible solution with the lowest TTE (the lowest seed among equals), so the same for any number of threads when
/// no time limit cuts a run short. A time limit T bounds the whole: each run gets T / ceil(restarts / threads), but
/// at least 0.1 s (or T), and no seed after the first starts once T (less the epilogue) is spent, so the solve ends
/// within T and its grace; stats.message then says how many ran. stats.cpu_s and tte_evaluations are summed over
/// the runs, wall_s is the whole; stats.message names the best seed. Throws InputError for restarts or threads
/// outside [1, 10000] (and what solve() throws).
/// Throws InputError unless restarts and threads are in [1, 10000] (what solve_restarts and a solve request check).
void check_restarts(int restarts, int threads);

SolverResult solve_restarts(const Solver& solver, const Problem& problem, const SolverOptions& options, int restarts,
                            int threads);

/// CPU time of the calling thread [s].
double thread_cpu_seconds();

/// The clocks of one solve and the deadline its method runs to: what Solver::solve and solve_team share. Started
/// when made.
/// What a time limit of T promises beyond T: the command returns by T + max(5 % of T, 0.2 s).
double time_limit_grace_s(double time_limit_s);

class SolveClock {
public:
  SolveClock();
  /// The deadline of a solve with this time limit (none: unlimited): the limit less epilogue_reserve_s, from the
  /// clock's start.
  Deadline deadline(std::optional<double> time_limit_s, std::size_t locations) const;
  /// The limit plus half its grace (time_limit_grace_s), less the time writing a solution of this many path
  /// segments and locations takes: the last moment the tour's evaluation and verification may end, so that the
  /// command returns within the limit and its grace.
  Deadline hard_deadline(std::optional<double> time_limit_s, std::size_t segments, std::size_t locations) const;
  /// This thread's CPU time since the start plus `child_cpu_s` (what the method's programs used) [s].
  double cpu_s(double child_cpu_s = 0.0) const;
  /// Wall time since the start [s].
  double wall_s() const;

private:
  std::chrono::steady_clock::time_point wall_start_;
  double cpu_start_;
};

/// The best verified tour a traced solve has seen, and its trace: each tour a method offers is timed by the common
/// profile and, when faster than every earlier one, verified; a verified one becomes the best and a trace point.
class Incumbents {
public:
  Incumbents(const Problem& problem, const SolveClock& clock, std::string solver, std::uint64_t seed);
  void offer(const std::vector<std::size_t>& sequence, const std::vector<Vec3>& waypoints, const Path& path);
  /// The solve's own final tour, timed and verified and no slower than best(): a trace point when it is faster
  /// than the last.
  void final_tour(const Solution& solution);
  const std::optional<Solution>& best() const { return best_; }
  const std::vector<TracePoint>& trace() const { return trace_; }

private:
  const Problem& problem_;
  const SolveClock& clock_;
  std::string solver_;
  std::uint64_t seed_;
  std::optional<Solution> best_;
  std::vector<TracePoint> trace_;
};

/// Throws InputError naming `who` unless the time limit is absent or a positive finite number of seconds.
void check_time_limit(const std::string& who, std::optional<double> time_limit_s);

/// "N violations; first: ..." for stats.message, or empty for a report without violations.
std::string violation_message(const VerificationReport& report);

/// The time a solve keeps back from its limit for the common evaluation and verification of what the method
/// returns: 2 % of the limit plus an estimate for a tour of n locations (docs/performance.md).
double epilogue_reserve_s(double time_limit_s, std::size_t locations);

}  // namespace survplan
