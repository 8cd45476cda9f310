#pragma once
// Runs jobs, each in a forked child process, at most `jobs` at once. A child's answer is the text it writes to
// its pipe; a child that crashes, exits early or outlives its timeout is reported, never fatal to the pool.
#include <functional>
#include <optional>
#include <string>

namespace survplan::sweep {

struct JobOutcome {
  std::size_t job = 0;
  std::string output;        ///< what the child wrote
  bool completed = false;    ///< it exited with code 0
  bool timed_out = false;    ///< killed after the timeout
  std::string failure;       ///< why not completed: the signal or exit code
  double wall_s = 0.0;
};

struct PoolOptions {
  int jobs = 1;
  std::optional<double> timeout_s;  ///< a child running longer is killed (SIGKILL)
  /// Called about once a second while children run (progress reports).
  std::function<void()> tick;
};

/// Runs work(0) ... work(count - 1), each in its own child; done() is called in the parent, one outcome at a
/// time, as each child ends. The children die with the parent.
void run_in_processes(std::size_t count, const std::function<std::string(std::size_t)>& work,
                      const std::function<void(const JobOutcome&)>& done, const PoolOptions& options);

}  // namespace survplan::sweep
