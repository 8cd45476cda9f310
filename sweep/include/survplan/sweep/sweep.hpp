#pragma once
// The whole sweep: the experiment's trials (of one shard), the ones already in the file skipped (resume), the rest
// run in worker processes (process_pool.hpp), one CSV row appended per finished trial, progress on stderr.
#include <optional>
#include <string>
#include <utility>

#include "survplan/sweep/experiment.hpp"

namespace survplan::sweep {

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

/// Throws InputError for an existing file without --resume, a file of another experiment or schema, or a file
/// another sweep is writing (the lock); trial failures are rows, not exceptions.
SweepCounts run_sweep(const Experiment& experiment, const SweepOptions& options);

}  // namespace survplan::sweep
