#include "survplan/sweep/trial_runner.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

#include "survplan/system/files.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/formats/team_file.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/request/solve_request.hpp"
#include "survplan/formats/path_csv.hpp"
#include "survplan/formats/trajectory_csv.hpp"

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

namespace {

std::string trial_file_name(const Trial& t) {
  std::string name = t.instance->name;
  if (t.rho) name += "_rho" + format_number(*t.rho);
  return name + "_delta" + format_number(t.delta) + "_trial" + std::to_string(t.trial);
}

}  // namespace

std::string kept_solution_name(const std::string& results_csv, const Trial& t) {
  return (fs::path(fs::path(results_csv).stem().string() + "-solutions") / t.config / (trial_file_name(t) + ".json"))
      .generic_string();
}

std::string trace_name(const std::string& results_csv, const Trial& t) {
  return (fs::path(fs::path(results_csv).stem().string() + "-traces") / t.config / (trial_file_name(t) + ".csv"))
      .generic_string();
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

// The request of a trial: the experiment's limits, the trial's solver, instance, delta, seed and team.
SolveRequest trial_request(const Experiment& e, const Trial& t) {
  SolveRequest r;
  r.solver = t.solver->solver;
  r.command = t.solver->command;
  r.instance = t.instance->instance;
  r.delta = t.delta;
  r.limits = e.limits;
  r.options.seed = t.seed;
  r.options.time_limit_s = t.solver->time_limit_s;
  r.options.params = t.params;
  r.options.trace = t.solver->trace;
  if (t.vehicles > 0) r.vehicles = t.vehicles;
  r.depots = t.instance->depots;
  r.team = t.solver->team;
  return r;
}

TrialRecord run_trial(const Experiment& e, const Trial& t, const std::string& results_dir, const std::string& keep_as,
                      const std::string& trace_as) {
  using Clock = std::chrono::steady_clock;
  TrialRecord row = trial_record(e, t);
  const auto start = Clock::now();
  try {
    SolveOutcome outcome = run_request(trial_request(e, t));
    // The solve flow verified the returned solution once; its verdict is the row's.
    const SolverStats& stats = outcome.stats();
    row.status = stats.feasible ? "ok" : "infeasible";
    row.feasible = stats.feasible;
    if (outcome.has_tour()) {
      row.tte_s = outcome.tte_s();
      row.length_m = outcome.length_m();
      row.energy_wh = outcome.energy_wh();
    }
    row.cpu_s = stats.cpu_s;
    row.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    row.epochs = stats.epochs;
    row.tte_evaluations = stats.tte_evaluations;
    row.message = stats.message;
    row.peak_rss_mb = peak_rss_mb();
    if (!keep_as.empty() && outcome.has_tour()) {
      const KeptFiles files = kept_files((fs::path(results_dir) / keep_as).string());
      const std::string instance =
          fs::relative(t.instance->path, fs::path(files.solution).parent_path()).generic_string();
      fs::create_directories(fs::path(files.solution).parent_path());
      if (outcome.team) {
        outcome.team->solution.instance = instance;
        write_team_solution(outcome.team->solution, files.solution);
        write_kept_files(outcome.team->solution, files);
      } else {
        outcome.single->solution.instance = instance;
        write_solution(outcome.single->solution, files.solution);
        write_kept_files(outcome.single->solution, files);
      }
      row.solution_file = keep_as;
    }
    if (!trace_as.empty() && outcome.single) {
      const Fields f = to_fields(row);
      std::vector<std::pair<std::string, std::string>> key;
      for (const char* c : {"experiment", "instance", "config", "rho", "delta", "trial", "seed"})
        key.emplace_back(c, f.at(c));
      const fs::path file = fs::path(results_dir) / trace_as;
      fs::create_directories(file.parent_path());
      write_file_atomically(file.string(), trace_csv(outcome.single->trace, key));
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
