#pragma once
// Starting a child process the one way the project does (the external solver's program, a sweep's trial): it
// dies with the caller, optionally leads its own process group (so that it can be killed with what it started),
// runs in a folder with its standard streams redirected.
#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace survplan {

struct ChildSetup {
  bool own_group = false;       ///< the child leads a new process group (kill(-pid, ...) reaches its descendants)
  std::string folder;           ///< the child's working folder; empty: the caller's
  int stdin_fd = -1, stdout_fd = -1, stderr_fd = -1;  ///< put on 0, 1, 2 where given
  std::vector<int> close_fds;   ///< closed in the child before `body` runs
};

/// Flushes stdout and stderr, forks, and in the child applies `setup` and returns `body()` as its exit code (127,
/// with a line on its stderr, if the setup fails). Returns the child's pid; throws std::runtime_error if fork fails.
pid_t spawn_child(const ChildSetup& setup, const std::function<int()>& body);

/// A waitpid status in words: "exited with status N" or "was killed by signal N (NAME)".
std::string describe_exit(int status);

}  // namespace survplan
