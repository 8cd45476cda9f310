#pragma once
// Starting a child process the one way the project does (the external solver's program, a sweep's trial): it
// dies with the caller, optionally leads its own process group (so that it can be killed with what it started),
// runs in a folder with its standard streams redirected.
#include <sys/types.h>

#include <exception>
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

/// The guard program (system/src/guard.cpp, `survplan-guard`), which runs an external program as its parent and
/// subreaper so that nothing the program starts outlives the harness, whichever way the harness ends (issue #24,
/// finding 4). Looked for as $SURVPLAN_GUARD, then beside the running executable, beside the shared object this
/// code is in (the Python module), in the build tree, in the install's bin folder. Throws InputError naming where
/// it looked when it is in none.
std::string guard_program();

/// Ending the command line by a signal without leaving children behind: after install_termination_handlers(),
/// SIGTERM, SIGINT and SIGHUP send SIGTERM to every registered guard (which kills everything below it) and are
/// kept (with none registered they end the process as before). A loop that waits on a guard sees
/// termination_signal() != 0, throws Terminated, and the unwinding removes what the run made (temporary folders);
/// main then calls end_by_termination_signal(), which dies by that signal. Without the handlers (the Python
/// module) a signal ends the process, and each guard, whose parent died, cleans up on its own.
struct Terminated : std::exception {
  const char* what() const noexcept override { return "ended by a signal"; }
};
void install_termination_handlers();
int termination_signal();
void register_guard(pid_t guard);
void unregister_guard(pid_t guard);
void end_by_termination_signal();

/// A waitpid status in words: "exited with status N" or "was killed by signal N (NAME)".
std::string describe_exit(int status);

}  // namespace survplan
