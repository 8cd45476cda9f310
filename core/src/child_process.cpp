#include "survplan/core/child_process.hpp"

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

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

std::string describe_exit(int status) {
  if (WIFSIGNALED(status)) return fmt::format("was killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  return fmt::format("exited with status {}", WEXITSTATUS(status));
}

}  // namespace survplan
