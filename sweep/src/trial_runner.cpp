#include "survplan/sweep/trial_runner.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "survplan/core/numbers.hpp"
#include "survplan/core/solution.hpp"
#include "survplan/core/velocity_profile.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/team/team_solver.hpp"

#include <algorithm>

#ifndef SURVPLAN_VERSION
#define SURVPLAN_VERSION "unknown"
#endif

namespace survplan::sweep {
namespace fs = std::filesystem;

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string project_version() { return SURVPLAN_VERSION; }

TrialRecord trial_record(const Experiment& e, const Trial& t) {
  TrialRecord r;
  r.experiment = e.name;
  r.instance = t.instance->name;
  r.n = t.instance->instance.size();
  r.solver = t.solver->solver;
  r.config = t.config;
  r.rho = t.rho;
  r.delta = t.delta;
  r.altitude_lo = t.instance->altitude_lo;
  r.altitude_hi = t.instance->altitude_hi;
  r.time_limit_s = t.solver->time_limit_s;
  r.trial = t.trial;
  r.seed = t.seed;
  r.host = host_name();
  r.version = project_version();
  return r;
}

std::string kept_solution_name(const std::string& results_csv, const Trial& t) {
  std::string name = t.instance->name;
  if (t.rho) name += "_rho" + format_number(*t.rho);
  name += "_delta" + format_number(t.delta) + "_trial" + std::to_string(t.trial) + ".json";
  return (fs::path(fs::path(results_csv).stem().string() + "-solutions") / t.config / name).generic_string();
}

KeptFiles kept_files(const std::string& solution_file) {
  const fs::path p(solution_file);
  const fs::path stem = p.parent_path() / p.stem();
  return {solution_file, stem.string() + ".trajectory.csv", stem.string() + ".path.csv"};
}

void write_kept_files(const Solution& solution, const KeptFiles& files) {
  VelocityProfiler profiler(solution.limits);
  write_trajectory_csv(profiler.trajectory(solution.path).sample(kTrajectoryDt), files.trajectory, kTrajectoryDigits);
  write_path_csv(solution.path, kPathSamples, files.path);
}

void write_kept_files(const TeamSolution& solution, const KeptFiles& files) {
  write_team_trajectory_csv(solution, kTrajectoryDt, files.trajectory, kTrajectoryDigits);
  write_team_path_csv(solution, kPathSamples, files.path);
}

namespace {

// The calling process's peak resident memory [MB] (a sweep runs each trial in its own process).
double peak_rss_mb() {
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports kilobytes
}

}  // namespace

TrialRecord run_trial(const Experiment& e, const Trial& t, const std::string& results_dir, const std::string& keep_as) {
  using Clock = std::chrono::steady_clock;
  TrialRecord row = trial_record(e, t);
  const auto start = Clock::now();
  try {
    const Problem problem{t.instance->instance, t.delta, e.limits};
    SolverOptions options;
    options.seed = t.seed;
    options.time_limit_s = t.solver->time_limit_s;
    options.params = t.params;
    const auto solver = require_solver(t.solver->solver, t.config, t.solver->command);
    if (t.vehicles > 0 || !t.instance->depots.empty()) {
      TeamProblem team = t.vehicles > 0 ? TeamProblem::from_first_row(problem.instance, t.delta, e.limits, t.vehicles)
                                        : TeamProblem{problem.instance, t.delta, e.limits, t.instance->depots};
      TeamResult r = solve_team(*solver, team, options, t.solver->team);
      const bool any = std::any_of(r.solution.vehicles.begin(), r.solution.vehicles.end(),
                                   [](const Solution& v) { return !v.path.empty(); });
      row.status = r.stats.feasible ? "ok" : "infeasible";
      row.feasible = r.stats.feasible;
      if (any) {
        row.tte_s = r.solution.tte_s;
        row.length_m = r.solution.length_m();
      }
      row.cpu_s = r.stats.cpu_s;
      row.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
      row.epochs = r.stats.epochs;
      row.tte_evaluations = r.stats.tte_evaluations;
      row.message = r.stats.message;
      row.peak_rss_mb = peak_rss_mb();
      if (!keep_as.empty() && any) {
        const KeptFiles files = kept_files((fs::path(results_dir) / keep_as).string());
        r.solution.instance = fs::relative(t.instance->path, fs::path(files.solution).parent_path()).generic_string();
        fs::create_directories(fs::path(files.solution).parent_path());
        write_team_solution(r.solution, files.solution);
        write_kept_files(r.solution, files);
        row.solution_file = keep_as;
      }
      return row;
    }
    const SolverResult r = solver->solve(problem, options);
    // The solve flow verified the returned solution once; its verdict is the row's.
    row.status = r.stats.feasible ? "ok" : "infeasible";
    row.feasible = r.stats.feasible;
    if (!r.solution.path.empty()) {
      row.tte_s = r.solution.tte_s;
      row.length_m = r.solution.length_m;
    }
    row.cpu_s = r.stats.cpu_s;
    row.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    row.epochs = r.stats.epochs;
    row.tte_evaluations = r.stats.tte_evaluations;
    row.message = r.stats.message;
    row.peak_rss_mb = peak_rss_mb();
    if (!keep_as.empty() && !r.solution.path.empty()) {
      const KeptFiles files = kept_files((fs::path(results_dir) / keep_as).string());
      Solution s = r.solution;
      s.instance = fs::relative(t.instance->path, fs::path(files.solution).parent_path()).generic_string();
      fs::create_directories(fs::path(files.solution).parent_path());
      write_solution(s, files.solution);
      write_kept_files(s, files);
      row.solution_file = keep_as;
    }
  } catch (const std::exception& err) {
    row.status = "error";
    row.feasible = false;
    row.message = err.what();
    row.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  }
  return row;
}

}  // namespace survplan::sweep
