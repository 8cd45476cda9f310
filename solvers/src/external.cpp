#include "survplan/solvers/external.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "survplan/system/child_process.hpp"
#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/formats/json_fields.hpp"
#include "survplan/formats/solution_file.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan {
namespace fs = std::filesystem;
namespace {

// A fresh folder for one run of the program, removed with everything in it.
struct TemporaryFolder {
  fs::path path;
  // The environment's fault, not a bug, when it fails: said as bad input naming the folder (issue #24, finding 8).
  TemporaryFolder() {
    std::error_code error;
    const fs::path base = fs::temp_directory_path(error);
    if (error)
      throw InputError(fmt::format("external solver: no folder for temporary files ({}; set TMPDIR to one)",
                                   error.message()));
    std::string pattern = (base / "survplan-external-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw InputError(fmt::format("external solver: cannot create a temporary folder in {}: {}", base.string(),
                                   std::strerror(errno)));
    path = pattern;
    // The guard removes a folder only if it carries the mark of the harness that made it (system/src/guard.cpp).
    write_file_atomically((path / ".survplan-guard").string(), std::to_string(::getpid()) + "\n");
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
};

// Each "{name}" of `text` replaced by its value; throws InputError for an unknown name (with `values` empty, only
// checks the names).
std::string substitute(const std::string& text, const std::map<std::string, std::string>& values) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto open = text.find('{', i);
    if (open == std::string::npos) break;
    const auto close = text.find('}', open);
    if (close == std::string::npos) break;
    const std::string key = text.substr(open + 1, close - open - 1);
    const bool known = std::find(std::begin(kExternalPlaceholders), std::end(kExternalPlaceholders), key) !=
                       std::end(kExternalPlaceholders);
    if (!known)
      throw InputError(fmt::format("external solver: unknown placeholder '{{{}}}' in '{}' (known: {{instance}}, "
                                   "{{delta}}, {{limits}}, {{seed}}, {{time_limit}}, {{out}}, {{request}})",
                                   key, text));
    out += text.substr(i, open - i);
    const auto it = values.find(key);
    out += it != values.end() ? it->second : text.substr(open, close - open + 1);
    i = close + 1;
  }
  return out + text.substr(std::min(i, text.size()));
}

// `text` as valid UTF-8: each byte of an invalid sequence (or a control character) becomes "?", so that the
// program's words reach a results row, a JSON file and Python intact (issue #35: invalid UTF-8 lost its cause).
std::string printable_utf8(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    bool valid = n > 0 && i + n <= text.size() && !(n == 1 && c < 0x20 && c != '\t');
    for (std::size_t k = 1; valid && k < n; ++k) valid = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    if (valid && n == 2) valid = c >= 0xC2;  // no overlong forms
    if (valid) out.append(text, i, n), i += n;
    else out += '?', ++i;
  }
  return out;
}

// The last line of the log that is not blank, from its last 64 KiB only (a flooded log holds 256 MiB).
std::string last_line(const fs::path& log) {
  constexpr std::streamoff kTail = 64 * 1024;
  std::ifstream in(log, std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : 0;
  in.seekg(std::max<std::streamoff>(0, size - kTail));
  std::string line, last;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  if (!last.empty() && last.back() == '\r') last.pop_back();
  if (last.size() > 300) last = last.substr(0, 300) + "...";
  return printable_utf8(last);
}

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); }

}  // namespace

ExternalSolver::ExternalSolver(ExternalCommand command) : command_(std::move(command)) {
  if (command_.argv.empty() || command_.argv.front().empty())
    throw InputError("external solver: the command is empty (give the program and its arguments)");
  for (const auto& argument : command_.argv) (void)substitute(argument, {});
}

std::vector<std::string> split_command(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  std::string word;
  while (in >> word) out.push_back(word);
  return out;
}

namespace {

// The files of one run in its folder: the instance (every radius explicit, so that the program needs no rule for
// which radius applies where), the request, the program's solution and its output.
struct RunFiles {
  fs::path instance, out, request, log;
  explicit RunFiles(const fs::path& folder)
      : instance(folder / "instance.txt"), out(folder / "solution.json"), request(folder / "request.json"),
        log(folder / "output.log") {}
};

// Writes the instance and the request; returns the placeholders' values.
std::map<std::string, std::string> write_inputs(const PlanContext& context, const RunFiles& files) {
  const Problem& problem = context.problem;
  Instance instance = problem.instance;
  for (std::size_t i = 0; i < instance.size(); ++i) instance.locations[i].radius = problem.radius(i);
  write_instance(instance, files.instance.string(), "written by survplan for an external solver");
  const VehicleLimits& l = problem.limits;
  const std::string limits = fmt::format("{},{},{},{}", format_number(l.v_horiz), format_number(l.a_horiz),
                                         format_number(l.v_vert), format_number(l.a_vert));
  const bool limited = context.deadline.limited();
  const double budget = context.deadline.remaining_s();
  nlohmann::ordered_json request;
  request["instance"] = files.instance.string();
  request["delta"] = problem.delta;
  request["limits"] = {{"v_horiz", l.v_horiz}, {"a_horiz", l.a_horiz}, {"v_vert", l.v_vert}, {"a_vert", l.a_vert}};
  request["seed"] = context.seed;
  request["time_limit_s"] = limited ? nlohmann::ordered_json(budget) : nlohmann::ordered_json(nullptr);
  request["out"] = files.out.string();
  write_file_atomically(files.request.string(), request.dump(2) + "\n");
  return {{"instance", files.instance.string()}, {"delta", format_number(problem.delta)},
          {"limits", limits},                    {"seed", std::to_string(context.seed)},
          {"time_limit", limited ? format_number(budget) : "none"},
          {"out", files.out.string()},           {"request", files.request.string()}};
}

struct ProgramRun {
  int status = 0;
  double cpu_s = 0.0;
  bool killed = false;  // at the deadline
};

// Runs the program under survplan-guard (its parent and subreaper, which kills everything the program started
// when it ends, when it gets SIGTERM, or when this process dies, and then removes the run's folder), its stdin the
// request, its stdout and stderr the log.
constexpr auto kGuardGrace = std::chrono::milliseconds(500);

ProgramRun run_program(const std::vector<std::string>& program, const std::string& folder, const RunFiles& files,
                       const Deadline& deadline) {
  std::vector<std::string> arguments{guard_program(), std::to_string(::getpid()), files.log.parent_path().string(),
                                     "--"};
  arguments.insert(arguments.end(), program.begin(), program.end());
  std::vector<char*> argv;
  for (auto& a : arguments) argv.push_back(a.data());
  argv.push_back(nullptr);
  // Everything the child needs is ready before fork: it only redirects, and execs.
  const int in_fd = ::open(files.request.c_str(), O_RDONLY | O_CLOEXEC);
  const int log_fd = ::open(files.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (in_fd < 0 || log_fd < 0) {
    if (in_fd >= 0) ::close(in_fd);
    if (log_fd >= 0) ::close(log_fd);
    throw std::runtime_error(
        fmt::format("external solver: cannot open its files in {}", files.log.parent_path().string()));
  }
  ChildSetup setup;
  setup.own_group = true;  // a terminal's Ctrl-C reaches this process, whose handler stops the guard
  setup.folder = folder;
  setup.stdin_fd = in_fd, setup.stdout_fd = log_fd, setup.stderr_fd = log_fd;
  pid_t pid = -1;
  try {
    pid = spawn_child(setup, [&] {
      ::execv(argv[0], argv.data());
      const char* what = "survplan: cannot run survplan-guard: ";
      (void)!::write(2, what, std::strlen(what));
      (void)!::write(2, std::strerror(errno), std::strlen(std::strerror(errno)));
      (void)!::write(2, "\n", 1);
      return 127;
    });
  } catch (const std::runtime_error& e) {
    ::close(in_fd);
    ::close(log_fd);
    throw std::runtime_error(fmt::format("external solver: {}", e.what()));
  }
  ::close(in_fd);
  ::close(log_fd);
  register_guard(pid);
  struct Unregister {
    pid_t pid;
    ~Unregister() { unregister_guard(pid); }
  } unregister{pid};
  ProgramRun run;
  rusage usage{};
  // Ends the guard: SIGTERM (it kills everything below it, then ends) with SIGCONT should the program have stopped
  // it; if it has not ended within kGuardGrace, SIGKILL to it and its group (its PID namespace's init dies with it,
  // and the kernel ends the namespace). The harness never waits on a process that can be stopped.
  const auto end_guard = [&] {
    ::kill(pid, SIGTERM);
    ::kill(pid, SIGCONT);
    const auto until = std::chrono::steady_clock::now() + kGuardGrace;
    while (std::chrono::steady_clock::now() < until) {
      if (::wait4(pid, &run.status, WNOHANG, &usage) == pid) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ::kill(-pid, SIGKILL);
    ::kill(pid, SIGKILL);
    while (::wait4(pid, &run.status, 0, &usage) < 0 && errno == EINTR) {
    }
  };
  auto pause = std::chrono::microseconds(500);
  for (;;) {
    const pid_t done = ::wait4(pid, &run.status, WNOHANG, &usage);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) throw std::runtime_error(fmt::format("external solver: wait: {}", std::strerror(errno)));
    if (termination_signal() != 0) {  // the handler sent the guard SIGTERM; a stopped one is killed
      end_guard();
      break;
    }
    if (deadline.expired()) {
      end_guard();
      run.killed = true;
      break;
    }
    std::this_thread::sleep_for(std::min(pause, std::chrono::microseconds(static_cast<long>(
                                                    std::min(1e6 * deadline.remaining_s() + 100.0, 2e4)))));
    pause = std::min(pause * 2, std::chrono::microseconds(20'000));
  }
  // A signal's handler stopped the guard, so the wait ended: unwind, and the folder goes with the stack.
  if (termination_signal() != 0) throw Terminated();
  run.cpu_s = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  return run;
}

// What the harness keeps of the program's file (docs/python.md): its path, and its sequence and waypoints where
// given; the rest (limits, delta, a claimed TTE) is the harness's own, so a file need not carry it.
Solution route_of(const std::string& file) {
  const JsonFields r(file);
  const nlohmann::json j = r.parse(read_text_file(file, "the external program's solution file"));
  if (!j.is_object()) r.fail("path", "the file is not a JSON object");
  Solution s;
  read_route(r, j, "", s, false);
  return s;
}

// The plan from how the program ended and what it wrote.
void read_outcome(const ProgramRun& run, const std::string& program, const RunFiles& files, double budget,
                  Plan& plan) {
  if (run.killed) {
    plan.timed_out = true;
    plan.message = fmt::format("the external program {} ran past its time limit of {:.3g} s and was killed", program,
                               budget);
    return;
  }
  if (!WIFEXITED(run.status) || WEXITSTATUS(run.status) != 0) {
    const std::string why = WIFEXITED(run.status) ? last_line(files.log) : "";
    plan.message = fmt::format("the external program {} {}{}{}", program, describe_exit(run.status),
                               why.empty() ? "" : ": ", why);
    return;
  }
  if (!fs::exists(files.out)) {
    plan.message = fmt::format("the external program {} exited with status 0 but wrote no solution file ({{out}})",
                               program);
    return;
  }
  try {
    Solution s = route_of(files.out.string());
    if (s.path.empty()) {
      plan.message = fmt::format("the external program {} wrote a solution with an empty path", program);
      return;
    }
    plan.sequence = std::move(s.sequence);
    plan.waypoints = std::move(s.waypoints);
    plan.path = std::move(s.path);
  } catch (const InputError& e) {
    plan.message = fmt::format("the external program {} wrote a solution that cannot be read: {}", program, e.what());
  }
}

}  // namespace

Plan ExternalSolver::plan(const PlanContext& context) const {
  TemporaryFolder folder;
  const RunFiles files(folder.path);
  const double budget = context.deadline.remaining_s();
  const auto values = write_inputs(context, files);
  std::vector<std::string> arguments;
  for (const auto& a : command_.argv) arguments.push_back(substitute(a, values));
  const ProgramRun run = run_program(arguments, command_.folder, files, context.deadline);
  Plan plan;
  plan.child_cpu_s = run.cpu_s;
  read_outcome(run, fs::path(command_.argv.front()).filename().string(), files, budget, plan);
  return plan;
}

}  // namespace survplan
