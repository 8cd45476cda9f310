#pragma once
// Sweep rows as OMPL benchmark logs (the grammar of OMPL's "Benchmark log file format"), so that
// `ompl_benchmark_statistics` builds its SQLite database and Planner Arena plots it.
#include <functional>
#include <string>
#include <vector>

#include "survplan/sweep/trial_record.hpp"

namespace survplan::sweep {

/// One log per grid point (instance, rho, delta): its variables are the experiment properties, each solver
/// configuration a planner, each trial a run. One point: `path` itself; more: `path` with "-<k>" before the
/// extension, k = 1, 2, ... `check` sees every file's name before any is written and may throw (an output that
/// would replace an input). Returns the files written.
std::vector<std::string> write_ompl_logs(const std::vector<TrialRecord>& records, const std::string& path,
                                         const std::function<void(const std::string&)>& check = {});

}  // namespace survplan::sweep
