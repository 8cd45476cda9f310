// survplan-guard: the parent of an external solver's program, so that nothing it starts outlives the harness
// (issue #24, finding 4; docs/reliability.md). The harness runs
//
//   survplan-guard PARENT FOLDER -- PROGRAM [ARGUMENT...]
//
// and the guard, a subreaper (every orphan below it becomes its child), runs PROGRAM and ends when it ends, or
// when it gets SIGTERM, SIGINT or SIGHUP, or when PARENT dies (its death signal). In every case it first kills
// everything below it, also what left the group or the session (setsid), and waits until nothing is left. When
// PARENT died it also removes FOLDER (the run's temporary folder; "-" for none), which PARENT can no longer do, but
// only a folder PARENT marked as its own (kMarker holding PARENT's pid): nothing else, whatever the arguments say.
// Its exit is the program's (the same code, or death by the same signal); 128 + the signal when a signal ended it.
// The program's files are capped at kMaxFileBytes each (a program that floods its log is killed by SIGXFSZ), and
// what the program and everything below it write, anywhere, at kMaxFileBytes together: the guard counts the bytes
// of their write calls (wchar of /proc/PID/io; a reaped process's count goes to its reaper's, the guard's at last)
// every kWriteCheckNs, and past the cap ends the program and exits kWrittenTooMuchExit.
//
// Where the machine allows it (root, or a user namespace's), the program runs in a PID namespace of its own, below
// a small init: the program cannot see the guard, so it can neither stop nor kill it (issue #35, findings 3 and 6),
// and when the init dies, by the guard's SIGKILL or by its own parent-death signal, the kernel kills everything in
// the namespace. Elsewhere the guard is the subreaper alone, and the harness kills it and its group at the deadline
// if it does not end by itself (solvers/src/external.cpp).
//
// Single-threaded and small on purpose: it runs between fork and the program, where the harness (multi-threaded)
// can do nothing but exec.
#include <dirent.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

constexpr rlim_t kMaxFileBytes = rlim_t{256} << 20;
constexpr const char* kMarker = ".survplan-guard";  // the harness's mark on the folders it made
constexpr int kWrittenTooMuchExit = 125;
constexpr long kWriteCheckNs = 50'000'000;  // at 2 GB/s a program passes the cap by 100 MB at most

// Whether `folder` is one the harness with pid `parent` made for this run: its marker holds that pid.
bool marked_by(const std::string& folder, pid_t parent) {
  std::FILE* f = std::fopen((folder + "/" + kMarker).c_str(), "re");
  if (f == nullptr) return false;
  long pid = 0;
  const bool ok = std::fscanf(f, "%ld", &pid) == 1 && pid == parent;
  std::fclose(f);
  return ok;
}

// Runs the program (never returns).
[[noreturn]] void exec_program(char** argv, const sigset_t& before) {
  ::sigprocmask(SIG_SETMASK, &before, nullptr);
  const rlimit cap{kMaxFileBytes, kMaxFileBytes};
  ::setrlimit(RLIMIT_FSIZE, &cap);
  ::execvp(argv[0], argv);
  std::fprintf(stderr, "survplan: cannot run the external program: %s\n", std::strerror(errno));
  std::_Exit(127);
}

// The init of the program's PID namespace (pid 1 there): runs the program, reaps every orphan of the namespace,
// and when the program ends kills what is left (kill(-1) reaches every process of the namespace but itself), then
// reports the program's wait status through `report` and exits.
[[noreturn]] void namespace_init(char** argv, const sigset_t& before, int report) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // the guard's death ends the namespace
  const pid_t program = ::fork();
  if (program < 0) std::_Exit(127);
  if (program == 0) exec_program(argv, before);
  int program_status = 0;
  for (;;) {
    int status = 0;
    const pid_t reaped = ::waitpid(-1, &status, 0);
    if (reaped == program) {
      program_status = status;
      break;
    }
    if (reaped < 0 && errno != EINTR) break;
  }
  ::kill(-1, SIGKILL);
  while (::waitpid(-1, nullptr, 0) > 0 || errno == EINTR) {
  }
  (void)!::write(report, &program_status, sizeof program_status);
  std::_Exit(0);
}

// The parent of process `pid` from /proc/PID/stat (its fourth field, after the name in parentheses, which may
// hold anything); -1 if it is gone.
pid_t parent_of(const char* pid) {
  char path[300];
  std::snprintf(path, sizeof path, "/proc/%s/stat", pid);
  std::FILE* f = std::fopen(path, "re");
  if (f == nullptr) return -1;
  char text[1024];
  const std::size_t n = std::fread(text, 1, sizeof text - 1, f);
  std::fclose(f);
  text[n] = '\0';
  const char* close = std::strrchr(text, ')');
  char state = 0;
  int ppid = -1;
  if (close == nullptr || std::sscanf(close + 1, " %c %d", &state, &ppid) != 2) return -1;
  return ppid;
}

// Every living process below `root`.
std::vector<pid_t> descendants(pid_t root) {
  std::multimap<pid_t, pid_t> children;
  if (DIR* proc = ::opendir("/proc")) {
    while (const dirent* e = ::readdir(proc)) {
      if (e->d_name[0] < '1' || e->d_name[0] > '9') continue;
      if (const pid_t ppid = parent_of(e->d_name); ppid > 0) children.emplace(ppid, std::atoi(e->d_name));
    }
    ::closedir(proc);
  }
  std::vector<pid_t> out{root};
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto [first, last] = children.equal_range(out[i]);
    for (auto it = first; it != last; ++it) out.push_back(it->second);
  }
  out.erase(out.begin());
  return out;
}

// The bytes written by the guard's process tree: the guard's count (its own and every process it or a descendant
// reaped) and each living descendant's. A process reaped between the two reads may count twice: never less.
unsigned long long written_bytes(pid_t guard) {
  const auto wchar = [](pid_t pid) -> unsigned long long {
    char path[64];
    std::snprintf(path, sizeof path, "/proc/%d/io", static_cast<int>(pid));
    std::FILE* f = std::fopen(path, "re");
    if (f == nullptr) return 0;
    char line[128];
    unsigned long long bytes = 0;
    while (std::fgets(line, sizeof line, f) != nullptr)
      if (std::sscanf(line, "wchar: %llu", &bytes) == 1) break;
    std::fclose(f);
    return bytes;
  };
  unsigned long long total = 0;
  for (const pid_t p : descendants(guard)) total += wchar(p);
  return total + wchar(guard);
}

// Kills all below the guard until it has no child left (an orphan of a killed process becomes the guard's child,
// and is found in the next round); `program`'s status is kept if it is reaped here.
void kill_everything(pid_t program, int& program_status, bool& program_done) {
  for (;;) {
    for (const pid_t p : descendants(::getpid())) ::kill(p, SIGKILL);
    int status = 0;
    pid_t reaped = 0;
    while ((reaped = ::waitpid(-1, &status, WNOHANG)) > 0)
      if (reaped == program && !program_done) program_status = status, program_done = true;
    if (reaped < 0 && errno == ECHILD) return;
    ::usleep(1000);
  }
}

[[noreturn]] void exit_as(int status) {
  if (WIFEXITED(status)) std::_Exit(WEXITSTATUS(status));
  const int s = WTERMSIG(status);
  const rlimit no_core{0, 0};
  ::setrlimit(RLIMIT_CORE, &no_core);
  ::signal(s, SIG_DFL);
  sigset_t one;
  sigemptyset(&one);
  sigaddset(&one, s);
  ::sigprocmask(SIG_UNBLOCK, &one, nullptr);
  ::raise(s);
  std::_Exit(128 + s);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5 || std::strcmp(argv[3], "--") != 0) {
    std::fprintf(stderr, "usage: survplan-guard PARENT FOLDER -- PROGRAM [ARGUMENT...] (run by survplan)\n");
    return 127;
  }
  const pid_t parent = static_cast<pid_t>(std::atol(argv[1]));
  const std::string folder = argv[2];
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  sigset_t watched, before;
  sigemptyset(&watched);
  for (const int s : {SIGTERM, SIGINT, SIGHUP, SIGCHLD}) sigaddset(&watched, s);
  ::sigprocmask(SIG_BLOCK, &watched, &before);
  ::prctl(PR_SET_PDEATHSIG, SIGTERM);

  int program_status = 0, ending_signal = 0;
  bool program_done = false;
  pid_t program = -1;
  int report[2] = {-1, -1};  // the namespace's init reports the program's status here
  const bool was_child = ::getppid() == parent;
  if (!was_child) {
    ending_signal = SIGTERM;  // the parent died before the death signal was set, or PARENT was never the parent
  } else {
    const bool isolated = ::pipe2(report, O_CLOEXEC) == 0 && ::unshare(CLONE_NEWPID) == 0;
    program = ::fork();
    if (program < 0) {
      std::fprintf(stderr, "survplan-guard: fork: %s\n", std::strerror(errno));
      return 127;
    }
    if (program == 0) {
      if (isolated) namespace_init(argv + 4, before, report[1]);
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // should the guard itself be killed
      exec_program(argv + 4, before);
    }
    if (report[1] >= 0) ::close(report[1]);
    if (!isolated && report[0] >= 0) ::close(report[0]), report[0] = -1;
  }
  bool wrote_too_much = false;
  const timespec check{0, kWriteCheckNs};
  const unsigned long long written_before = written_bytes(::getpid());
  while (!program_done && ending_signal == 0) {
    siginfo_t info{};
    if (::sigtimedwait(&watched, &info, &check) < 0) {
      if (errno == EAGAIN && written_bytes(::getpid()) - written_before > kMaxFileBytes) {
        wrote_too_much = true;
        break;
      }
      continue;
    }
    if (info.si_signo != SIGCHLD) {
      ending_signal = info.si_signo;
      break;
    }
    int status = 0;
    pid_t reaped = 0;
    while ((reaped = ::waitpid(-1, &status, WNOHANG)) > 0)
      if (reaped == program) program_status = status, program_done = true;
  }
  if (report[0] >= 0) {
    // The init's status is 0; the program's came through the pipe (none if the init was killed: the deadline).
    if (!program_done && program > 0) ::kill(program, SIGKILL);
    int status = 0;
    while (::waitpid(program, &status, 0) < 0 && errno == EINTR) {
    }
    int reported = 0;
    if (::read(report[0], &reported, sizeof reported) == static_cast<ssize_t>(sizeof reported)) program_status = reported;
  }
  kill_everything(program, program_status, program_done);
  // The folder goes only when PARENT is gone (it cannot remove it any more: the guard was its child and is an
  // orphan now, or no process has its pid) and marked it as its own.
  const bool parent_gone = (was_child && ::getppid() != parent) || (::kill(parent, 0) != 0 && errno == ESRCH);
  if (parent_gone && folder != "-" && marked_by(folder, parent)) {
    std::error_code ignored;
    std::filesystem::remove_all(folder, ignored);
  }
  if (wrote_too_much) {
    std::fprintf(stderr, "survplan-guard: the program and its children wrote more than %llu MiB; they were killed\n",
                 static_cast<unsigned long long>(kMaxFileBytes >> 20));
    std::_Exit(kWrittenTooMuchExit);
  }
  if (ending_signal != 0) std::_Exit(128 + ending_signal);
  exit_as(program_status);
}
