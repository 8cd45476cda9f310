#pragma once
// Runs an experiment's trials in parallel worker processes and appends one CSV row per finished trial.
#include <optional>
#include <string>
#include <utility>

#include "experiment.hpp"
#include "results_table.hpp"

namespace survplan::app {

struct SweepOptions {
  std::string out;  ///< the results CSV
  int jobs = 1;     ///< trials at once, each in its own process
  bool resume = false;
  std::optional<std::pair<int, int>> shard;  ///< K/N: only trials whose index mod N is K-1
  bool progress = true;
};

struct SweepCounts {
  std::size_t total = 0;    ///< trials of the experiment (of this shard)
  std::size_t skipped = 0;  ///< already in the file (--resume)
  std::size_t ran = 0, infeasible = 0, errors = 0;
};

/// Runs one trial in this process: solve, verify the returned solution with the project's verifier, keep the
/// solution file when `solution_file` is not empty. Exceptions become a row with status "error".
ResultRow run_trial(const Experiment& experiment, const Trial& trial, const std::string& solution_file,
                    const std::string& solution_file_in_row);

/// The whole sweep. Throws InputError for an existing file without --resume, a file of another experiment or
/// schema; trial failures are rows, not exceptions.
SweepCounts run_sweep(const Experiment& experiment, const SweepOptions& options);

/// This machine's name, and the project's version, as the rows record them.
std::string host_name();
std::string project_version();

}  // namespace survplan::app
