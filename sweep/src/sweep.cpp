#include "survplan/sweep/sweep.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/sweep/bounds_file.hpp"
#include "survplan/sweep/process_pool.hpp"
#include "survplan/sweep/progress.hpp"
#include "survplan/sweep/results_file.hpp"
#include "survplan/sweep/trial_runner.hpp"

namespace survplan::sweep {
namespace fs = std::filesystem;

namespace {

// Resume: the keys of the trials already in the file, after dropping a line cut off mid-write. Returns whether the
// file needs its header.
bool read_done(const Experiment& e, const SweepOptions& o, std::set<std::string>& done) {
  const bool exists = fs::exists(o.out) && fs::file_size(o.out) > 0;
  if (exists && !o.resume)
    throw InputError(fmt::format("{}: exists; pass --resume to continue it, or choose another --out", o.out));
  if (!exists) return true;
  const ResultFile file = read_results(o.out);
  bool header = false;
  if (file.partial_tail) {
    fs::resize_file(o.out, file.complete_bytes);
    fmt::print(stderr, "survplan sweep: {}: dropped an incomplete last line (a trial cut off mid-write)\n", o.out);
    header = file.complete_bytes == 0;
  }
  if (file.legacy) {
    // A file of an earlier schema gets the current header and its rows the new (empty) columns before anything is
    // appended, replaced atomically: the same trials, nothing lost.
    std::string text = csv_header();
    for (const auto& r : file.records) text += csv_line(r);
    write_file_atomically(o.out, text);
    fmt::print(stderr, "survplan sweep: {}: rewrote its {} rows with the current columns (energy_wh)\n", o.out,
               file.records.size());
    header = false;
  }
  for (std::size_t i = 0; i < file.records.size(); ++i) {
    if (file.records[i].experiment != e.name)
      throw InputError(fmt::format("{}:{}: a row of experiment '{}', not '{}'", o.out, file.lines[i],
                                   file.records[i].experiment, e.name));
    done.insert(trial_key(file.records[i]));
  }
  return header;
}

// The bounds of every (instance, delta) of these trials that the bounds file lacks, each written as it is done; a
// row without the flight-time bound the experiment asks for gets it added.
void update_bounds(const Experiment& e, const std::vector<const Trial*>& trials, const std::string& out,
                   bool progress) {
  const std::string path = bounds_file_of(out);
  std::vector<BoundRecord> rows;
  if (fs::exists(path)) rows = read_bounds(path);
  const auto key = [](const std::string& instance, double delta, double limit) {
    return instance + '\x1f' + format_number(delta) + '\x1f' + format_number(limit);
  };
  std::map<std::string, std::size_t> have;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const BoundRecord& r = rows[i];
    if (r.experiment != e.name)
      throw InputError(fmt::format("{}: holds bounds of experiment '{}', not '{}'", path, r.experiment, e.name));
    have.emplace(key(r.instance, r.delta, r.time_limit_s), i);
  }
  const auto flight_time_missing = [&](const BoundRecord& b) {
    return e.bounds_flight_time_s && b.flight_time_limit_s != e.bounds_flight_time_s;
  };
  for (const Trial* t : trials) {
    const auto [at, added] = have.emplace(key(t->instance->name, t->delta, *e.bounds_time_limit_s), rows.size());
    if (added) rows.push_back(compute_bound(e, *t->instance, t->delta));
    else if (flight_time_missing(rows[at->second])) compute_flight_time_bound(e, *t->instance, rows[at->second]);
    else continue;
    write_bounds(rows, path);
    const BoundRecord& b = rows[at->second];
    if (!progress) continue;
    fmt::print(stderr, "survplan sweep: bounds of {} at delta {}: length >= {:.3f} m (best {:.3f} m), TTE >= {:.3f} s, "
               "{} in {:.1f} s", b.instance, format_number(b.delta), b.length_lb_m, b.length_ub_m, b.tte_lb_s,
               b.proven ? "proven" : "not proven", b.seconds);
    if (b.flight_time_lb_s)
      fmt::print(stderr, "; flight time >= {:.3f} s (fastest tour {:.3f} s) in {:g} s", *b.flight_time_lb_s,
                 *b.fastest_tour_s, *b.flight_time_limit_s);
    fmt::print(stderr, "\n");
  }
}

}  // namespace

SweepCounts run_sweep(const Experiment& e, const SweepOptions& o) {
  if (o.jobs < 1) throw InputError(fmt::format("--jobs: expected at least 1, got {}", o.jobs));
  const std::vector<Trial> all = expand_trials(e);
  if (!fs::path(o.out).parent_path().empty()) fs::create_directories(fs::path(o.out).parent_path());
  const ResultsLock lock(o.out);  // before reading: two resumed sweeps would both run what is missing
  std::set<std::string> done;
  const bool header = read_done(e, o, done);
  ResultsAppender out(o.out);
  if (header) out.append(csv_header());

  SweepCounts counts;
  std::vector<const Trial*> pending, mine;
  for (const auto& t : all) {
    if (o.shard && static_cast<int>(t.index % static_cast<std::size_t>(o.shard->second)) != o.shard->first - 1)
      continue;
    ++counts.total;
    mine.push_back(&t);
    if (done.count(trial_key(trial_record(e, t)))) {
      ++counts.skipped;
      continue;
    }
    pending.push_back(&t);
  }

  if (e.bounds_time_limit_s) update_bounds(e, mine, o.out, o.progress);
  const std::string results_dir = fs::path(o.out).parent_path().string();
  Progress progress(e.name, counts.total, counts.skipped, pending.size(), o.jobs, o.progress);
  progress.report();
  const auto work = [&](std::size_t k) {
    const Trial& t = *pending[k];
    const std::string keep = t.solver->keep_solutions ? kept_solution_name(o.out, t) : "";
    const std::string trace = t.solver->trace ? trace_name(o.out, t) : "";
    return nlohmann::json(to_fields(run_trial(e, t, results_dir, keep, trace))).dump() + "\n";
  };
  const auto finished = [&](const JobOutcome& outcome) {
    const Trial& t = *pending[outcome.job];
    TrialRecord row;
    try {
      if (!outcome.completed) throw std::runtime_error(outcome.failure);
      row = record_from_fields(nlohmann::json::parse(outcome.output).get<Fields>(), "trial process");
    } catch (const std::exception& err) {
      row = trial_record(e, t);
      row.status = "error";
      row.feasible = false;
      row.message = outcome.completed ? fmt::format("unreadable answer of the trial process: {}", err.what())
                                      : outcome.failure;
      row.wall_s = outcome.wall_s;
    }
    out.append(csv_line(row));
    ++counts.ran;
    const bool error = row.status == "error", infeasible = row.status == "infeasible";
    counts.errors += error ? 1 : 0;
    counts.infeasible += infeasible ? 1 : 0;
    progress.finished(outcome.wall_s, infeasible, error);
    if (error)
      progress.note(fmt::format("survplan sweep: {} {} delta {} trial {}: error: {}", row.instance, row.config,
                                row.delta, row.trial, row.message));
    progress.report();
  };
  run_in_processes(pending.size(), work, finished, {o.jobs, e.trial_timeout_s, [&] { progress.report(); }});
  progress.report(true);
  return counts;
}

}  // namespace survplan::sweep
