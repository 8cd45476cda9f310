#include "survplan/core/child_process.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace survplan {

pid_t spawn_child(const ChildSetup& setup, const std::function<int()>& body) {
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(fmt::format("fork: {}", std::strerror(errno)));
  if (pid == 0) {
    if (setup.own_group) ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // it dies with the caller ...
    if (::getppid() != parent) ::_exit(127);  // ... who may have died before that took effect
    for (const int fd : setup.close_fds) ::close(fd);
    const auto fail = [](const char* what) {
      (void)!::write(2, what, std::strlen(what));
      ::_exit(127);
    };
    if (!setup.folder.empty() && ::chdir(setup.folder.c_str()) != 0) {
      if (setup.stderr_fd >= 0) ::dup2(setup.stderr_fd, 2);
      fail("survplan: cannot enter the child's folder\n");
    }
    if (setup.stdin_fd >= 0) ::dup2(setup.stdin_fd, 0);
    if (setup.stdout_fd >= 0) ::dup2(setup.stdout_fd, 1);
    if (setup.stderr_fd >= 0) ::dup2(setup.stderr_fd, 2);
    int code = 1;
    try {
      code = body();
    } catch (...) {
      code = 1;
    }
    ::_exit(code);
  }
  if (setup.own_group) ::setpgid(pid, pid);  // also here, so that a kill right after fork reaches the group
  return pid;
}

namespace {

// The groups a run of the command line must not leave behind, and the signal that ended it; touched by the
// handler, so lock-free atomics only.
constexpr int kMaxGroups = 64;
std::atomic<pid_t> groups[kMaxGroups];
std::atomic<int> ending_signal{0};

// The signal's own action: the process ends as if no handler had been there.
void die_by(int signal) {
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

// With no group to stop, the signal does what it did before the handler: it ends the process at once.
extern "C" void on_termination(int signal) {
  bool any = false;
  for (auto& g : groups)
    if (const pid_t pgid = g.load(); pgid > 0) ::kill(-pgid, SIGKILL), any = true;
  if (!any) return die_by(signal);
  ending_signal.store(signal);
}

}  // namespace

void install_termination_handlers() {
  struct sigaction action {};
  action.sa_handler = on_termination;
  sigemptyset(&action.sa_mask);
  for (const int s : {SIGTERM, SIGINT, SIGHUP}) ::sigaction(s, &action, nullptr);
}

int termination_signal() { return ending_signal.load(); }

void register_group(pid_t pgid) {
  for (auto& g : groups) {
    pid_t empty = 0;
    if (g.compare_exchange_strong(empty, pgid)) return;
  }
}

void unregister_group(pid_t pgid) {
  for (auto& g : groups) {
    pid_t mine = pgid;
    if (g.compare_exchange_strong(mine, 0)) return;
  }
}

void end_by_termination_signal() {
  if (const int s = termination_signal(); s != 0) die_by(s);
}

std::string describe_exit(int status) {
  if (WIFSIGNALED(status)) return fmt::format("was killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  return fmt::format("exited with status {}", WEXITSTATUS(status));
}

}  // namespace survplan
