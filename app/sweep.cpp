// `survplan sweep`, `survplan merge` and `survplan summary`: experiments in, tidy CSV out, tables and checks.
#include <unistd.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "commands.hpp"
#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/sweep/experiment.hpp"
#include "survplan/sweep/ompl_log.hpp"
#include "survplan/sweep/results_file.hpp"
#include "survplan/sweep/summary.hpp"
#include "survplan/sweep/sweep.hpp"
#include "survplan/sweep/trial_runner.hpp"

namespace survplan::app {
using namespace survplan::sweep;
namespace {

void report_logs(const std::vector<std::string>& files) {
  if (files.empty()) return;
  fmt::print("OMPL benchmark log{}: {}{}\n", files.size() > 1 ? "s" : "", files.front(),
             files.size() > 1 ? fmt::format(" ... {} ({} files)", files.back(), files.size()) : "");
}

}  // namespace

Action add_sweep(CLI::App& app) {
  struct Options {
    std::string experiment, out, shard, ompl_log;
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    bool resume = false, quiet = false, list = false;
  };
  auto o = std::make_shared<Options>();
  app.add_option("EXPERIMENT", o->experiment, "Experiment file (JSON; bench/experiments/README.md)")->required();
  app.add_option("--out", o->out, "Results CSV (results/README.md); one row per trial, appended as each ends");
  app.add_option("--jobs", o->jobs, "Trials at once, each in its own process (default: all cores)")
      ->check(positive());
  app.add_flag("--resume", o->resume, "Continue the file: skip the trials already in it");
  app.add_option("--shard", o->shard, "K/N: run only the trials whose index mod N is K-1 (e.g. a Slurm array)");
  app.add_option("--ompl-log", o->ompl_log, "Also write OMPL benchmark logs of the whole file (one per grid point; replaced if they exist)");
  app.add_flag("--quiet", o->quiet, "No progress line");
  app.add_flag("--list", o->list, "Print the number of trials and the settings, run nothing");
  return [o] {
    const Experiment e = read_experiment(o->experiment);
    SweepOptions options;
    options.out = o->out;
    options.jobs = o->jobs;
    options.resume = o->resume;
    options.progress = !o->quiet;
    if (!o->shard.empty()) options.shard = parse_shard(o->shard);
    if (o->list) {
      const auto trials = expand_trials(e);
      if (options.shard) {  // issue #35, finding 10: the shard's own count, not the whole experiment's
        std::size_t mine = 0;
        for (const Trial& t : trials)
          mine += static_cast<int>(t.index % static_cast<std::size_t>(options.shard->second)) == options.shard->first - 1;
        fmt::print("{}: shard {}: {} of {} trials\n", e.name, o->shard, mine, trials.size());
        return kOk;
      }
      fmt::print("{}: {} trials, {} instances x {} delta x solvers [", e.name, trials.size(), e.instances.size(),
                 e.delta.size());
      for (std::size_t i = 0; i < e.solvers.size(); ++i) fmt::print("{}{}", i ? ", " : "", e.solvers[i].config);
      fmt::print("]");
      for (const auto& axis : e.axes) fmt::print(" x {} {}", axis.values.size(), axis.parameter);
      fmt::print("\n");
      return kOk;
    }
    if (o->out.empty()) throw InputError("--out: required (the results CSV)");
    if (std::filesystem::exists(o->out) && !std::filesystem::is_regular_file(o->out))
      throw InputError(fmt::format("--out {}: not a regular file; the results are appended to a CSV file", o->out));
    std::vector<std::pair<std::string, std::string>> read{{"EXPERIMENT", o->experiment}};
    for (const auto& i : e.instances) read.push_back({"instance", i.path});
    refuse_same_paths(read, {{"--out", o->out}, {"--ompl-log", o->ompl_log}});
    const SweepCounts c = run_sweep(e, options);
    fmt::print("{}: {} trials in {}{}: {} run now, {} already there; {} infeasible, {} errors\n", e.name, c.total,
               o->out, options.shard ? fmt::format(" (shard {})", o->shard) : "", c.ran, c.skipped, c.infeasible,
               c.errors);
    if (!o->ompl_log.empty()) {
      // No log over what the sweep read, the numbered ones included (issue #24, finding 7).
      read.push_back({"--out", o->out});
      report_logs(write_ompl_logs(read_results(o->out).records, o->ompl_log, [&](const std::string& file) {
        refuse_same_paths(read, {{"--ompl-log", file}});
      }));
    }
    return c.infeasible + c.errors == 0 ? kOk : kInfeasible;
  };
}

namespace {

// Issue #35, finding 10: the experiment's trials that `rows` lack, said on stderr; whether none is missing.
bool every_trial_there(const std::string& experiment, const std::vector<TrialRecord>& rows, const char* command) {
  const Experiment e = read_experiment(experiment);
  std::set<std::string> present;
  for (const TrialRecord& r : rows) present.insert(trial_key(r));
  std::size_t missing = 0, total = 0;
  std::string first;
  for (const Trial& t : expand_trials(e)) {
    ++total;
    const std::string key = trial_key(trial_record(e, t));
    if (present.count(key)) continue;
    if (missing++ == 0) first = fmt::format("{} {} delta={} trial {}", t.instance->name, t.config, t.delta, t.trial);
  }
  if (missing > 0)
    fmt::print(stderr, "survplan {}: {} of the {} trials of {} are missing (the first: {})\n", command, missing, total,
               experiment, first);
  return missing == 0;
}

}  // namespace

Action add_merge(CLI::App& app) {
  struct Options {
    std::vector<std::string> inputs;
    std::string out, ompl_log, experiment;
  };
  auto o = std::make_shared<Options>();
  app.add_option("CSV", o->inputs, "Results files of the same schema, e.g. the shards of one sweep")->required();
  app.add_option("--experiment", o->experiment,
                 "The experiment the files are of: exit 1, naming the first, when any of its trials is missing");
  app.add_option("--out", o->out, "The merged file (replaced if it exists)")->required();
  app.add_option("--ompl-log", o->ompl_log, "Also write OMPL benchmark logs of the merged rows (replaced if they exist)");
  return [o] {
    std::vector<std::pair<std::string, std::string>> inputs;
    for (const auto& in : o->inputs) inputs.emplace_back("CSV", in);
    inputs.emplace_back("--experiment", o->experiment);
    refuse_same_paths(inputs, {{"--out", o->out}, {"--ompl-log", o->ompl_log}});
    std::map<std::string, std::pair<std::string, TrialRecord>> seen;  // key -> (where, record)
    std::string text = csv_header();
    std::size_t duplicates = 0;
    std::vector<TrialRecord> merged;
    for (const auto& in : o->inputs) {
      const ResultFile file = read_results(in);
      if (file.partial_tail) fmt::print(stderr, "survplan merge: {}: ignoring an incomplete last line\n", in);
      for (std::size_t i = 0; i < file.records.size(); ++i) {
        const TrialRecord& r = file.records[i];
        const std::string where = fmt::format("{}:{}", in, file.lines[i]);
        const auto [it, added] = seen.emplace(trial_key(r), std::make_pair(where, r));
        if (!added) {
          // The same trial twice: fine if it is a copy (machine and timings aside), an error if the results differ.
          if (!same_result(r, it->second.second))
            throw InputError(fmt::format("{}: the same trial as {} with a different result", where, it->second.first));
          ++duplicates;
          continue;
        }
        text += csv_line(r);
        merged.push_back(r);
      }
    }
    write_file_atomically(o->out, text);
    fmt::print("{}: {} rows from {} files ({} duplicates dropped)\n", o->out, merged.size(), o->inputs.size(),
               duplicates);
    if (!o->ompl_log.empty())
      report_logs(write_ompl_logs(merged, o->ompl_log, [&](const std::string& file) {
        refuse_same_paths(inputs, {{"--ompl-log", file}});
      }));
    if (!o->experiment.empty() && !every_trial_there(o->experiment, merged, "merge")) return kInfeasible;
    return kOk;
  };
}

Action add_summary(CLI::App& app) {
  struct Options {
    std::vector<std::string> inputs;
    std::string thresholds, write_thresholds, experiment, versus, csv, versus_csv;
    double tolerance = 0.02;
  };
  auto o = std::make_shared<Options>();
  app.add_option("CSV", o->inputs, "Results files")->required();
  app.add_option("--experiment", o->experiment,
                 "The experiment the files are of: exit 1, naming the first, when any of its trials is missing");
  app.add_option("--thresholds", o->thresholds,
                 "Fail (exit 1) when a setting of this file is missing, not all feasible, or its mean TTE is worse "
                 "than the threshold by more than --tolerance");
  app.add_option("--tolerance", o->tolerance, "Relative slack of --thresholds (default 0.02)");
  app.add_option("--write-thresholds", o->write_thresholds, "Write the settings' mean TTE as a thresholds file (replaced if it exists)");
  app.add_option("--versus", o->versus,
                 "Compare every other setting with this solver or configuration, seed by seed: paired differences, "
                 "Wilcoxon signed-rank tests with Holm's correction, win/tie/loss (docs/statistics.md)");
  app.add_option("--csv", o->csv, "Also write the table as CSV at full precision here (replaced if it exists)");
  app.add_option("--versus-csv", o->versus_csv, "With --versus: write the comparisons as CSV here (replaced if it exists)");
  return [o] {
    std::vector<std::pair<std::string, std::string>> inputs{{"--thresholds", o->thresholds},
                                                             {"--experiment", o->experiment}};
    for (const auto& in : o->inputs) inputs.emplace_back("CSV", in);
    refuse_same_paths(inputs, {{"--write-thresholds", o->write_thresholds}, {"--csv", o->csv},
                               {"--versus-csv", o->versus_csv}});
    if (!o->versus_csv.empty() && o->versus.empty()) throw InputError("--versus-csv: needs --versus");
    if (!(std::isfinite(o->tolerance) && o->tolerance >= 0.0))
      throw InputError(fmt::format("--tolerance: expected a finite non-negative number, got {}", o->tolerance));
    const std::vector<TrialRecord> rows = read_all_results(o->inputs, "summary");
    const bool complete = o->experiment.empty() || every_trial_there(o->experiment, rows, "summary");
    auto settings = summarise(rows);
    std::vector<BoundRecord> bounds;  // the bounds file beside each results file, where the sweep wrote one
    for (const auto& in : o->inputs)
      if (const std::string b = bounds_file_of(in); std::filesystem::exists(b))
        for (auto& r : read_bounds(b)) bounds.push_back(std::move(r));
    attach_bounds(settings, bounds);
    fmt::print("{}", format_summary(settings));
    if (!o->csv.empty()) write_file_atomically(o->csv, format_summary_csv(settings));
    if (!o->versus.empty()) {
      const auto comparisons = compare_versus(rows, settings, o->versus);
      fmt::print("\n{}", format_comparisons(comparisons));
      if (!o->versus_csv.empty()) write_file_atomically(o->versus_csv, format_comparisons_csv(comparisons));
    }
    for (const auto& s : settings)
      if (s.duplicates > 0)
        fmt::print(stderr, "survplan summary: warning: {} {} rho={} delta={}: {} trials appear more than once (counted "
                           "once; were two sweeps writing one file?)\n",
                   s.instance, s.config, s.rho.empty() ? "-" : s.rho, s.delta, s.duplicates);
    bool ok = complete;
    for (const auto& s : settings)
      if (s.feasible < s.trials) ok = false;
    if (!o->write_thresholds.empty()) write_file_atomically(o->write_thresholds, format_thresholds(settings));
    if (!o->thresholds.empty()) {
      const auto regressions = check_thresholds(settings, o->thresholds, o->tolerance);
      for (const auto& r : regressions) fmt::print("REGRESSION {}\n", r);
      if (regressions.empty()) fmt::print("thresholds of {}: all met (tolerance {} %)\n", o->thresholds, 100.0 * o->tolerance);
      ok = ok && regressions.empty();
    }
    return ok ? kOk : kInfeasible;
  };
}

}  // namespace survplan::app
