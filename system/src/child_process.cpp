#include "survplan/system/child_process.hpp"

#include <dlfcn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "survplan/system/error.hpp"

namespace survplan {
namespace fs = std::filesystem;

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

std::string guard_program() {
  std::vector<fs::path> places;
  if (const char* given = std::getenv("SURVPLAN_GUARD"); given != nullptr && *given != '\0') {
    if (::access(given, X_OK) == 0) return given;
    throw InputError(fmt::format("SURVPLAN_GUARD={} is not an executable program (it names survplan-guard)", given));
  }
  std::error_code error;
  if (const fs::path self = fs::read_symlink("/proc/self/exe", error); !error)
    places.push_back(self.parent_path() / "survplan-guard");
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&guard_program), &info) != 0 && info.dli_fname != nullptr &&
      *info.dli_fname != '\0')
    places.push_back(fs::absolute(info.dli_fname, error).parent_path() / "survplan-guard");
  places.emplace_back(SURVPLAN_GUARD_BUILT);
  places.emplace_back(SURVPLAN_GUARD_INSTALLED);
  for (const auto& p : places)
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  std::string looked;
  for (const auto& p : places) looked += (looked.empty() ? "" : ", ") + p.string();
  throw InputError(fmt::format("external solver: its guard program survplan-guard is in none of {} (build it, or "
                               "set SURVPLAN_GUARD to it)", looked));
}

namespace {

// The guards of a run of the command line, and the signal that ended it; touched by the handler, so lock-free
// atomics only.
constexpr int kMaxGuards = 10'000;  // --threads allows 10 000 solves at once, each with its guard
std::atomic<pid_t> guards[kMaxGuards];
std::atomic<int> ending_signal{0};

// The signal's own action: the process ends as if no handler had been there.
void die_by(int signal) {
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

// With no guard to stop, the signal does what it did before the handler: it ends the process at once.
// A stopped guard gets SIGCONT too, so that it can act on the SIGTERM; errno is the interrupted code's.
extern "C" void on_termination(int signal) {
  const int saved = errno;
  bool any = false;
  for (auto& g : guards)
    if (const pid_t pid = g.load(); pid > 0) ::kill(pid, SIGTERM), ::kill(pid, SIGCONT), any = true;
  if (!any) return die_by(signal);
  ending_signal.store(signal);
  errno = saved;
}

}  // namespace

void install_termination_handlers() {
  struct sigaction action {};
  action.sa_handler = on_termination;
  sigemptyset(&action.sa_mask);
  for (const int s : {SIGTERM, SIGINT, SIGHUP}) ::sigaction(s, &action, nullptr);
}

int termination_signal() { return ending_signal.load(); }

void register_guard(pid_t guard) {
  for (auto& g : guards) {
    pid_t empty = 0;
    if (g.compare_exchange_strong(empty, guard)) return;
  }
}

void unregister_guard(pid_t guard) {
  for (auto& g : guards) {
    pid_t mine = guard;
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
