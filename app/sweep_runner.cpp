#include "sweep_runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "survplan/core/error.hpp"
#include "survplan/core/verification.hpp"
#include "survplan/solvers/solver.hpp"

#ifndef SURVPLAN_VERSION
#define SURVPLAN_VERSION "unknown"
#endif

namespace survplan::app {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

std::string project_version() { return SURVPLAN_VERSION; }

namespace {

std::string number(double v) { return fmt::format("{}", v); }

/// The row's fields that come from the trial's definition, before it runs.
ResultRow trial_row(const Experiment& e, const Trial& t) {
  ResultRow row;
  row.emplace("experiment", e.name);
  row.emplace("instance", t.instance->name);
  row.emplace("n", std::to_string(t.instance->instance.size()));
  row.emplace("solver", t.solver->solver);
  row.emplace("config", t.solver->config);
  row.emplace("rho", t.rho ? number(*t.rho) : "");
  row.emplace("delta", number(t.delta));
  row.emplace("altitude_lo", number(t.instance->altitude_lo));
  row.emplace("altitude_hi", number(t.instance->altitude_hi));
  row.emplace("time_limit_s", t.solver->time_limit_s ? number(*t.solver->time_limit_s) : "");
  row.emplace("trial", std::to_string(t.trial));
  row.emplace("seed", std::to_string(t.seed));
  row.emplace("host", host_name());
  row.emplace("version", project_version());
  return row;
}

void set_failure(ResultRow& row, const std::string& message) {
  row["status"] = "error";
  row["feasible"] = "false";
  row["message"] = message;
}

/// Where a kept solution goes: next to the CSV, in <stem>-solutions/<config>/.
std::string solution_name(const Trial& t) {
  std::string name = t.instance->name;
  if (t.rho) name += "_rho" + number(*t.rho);
  name += "_delta" + number(t.delta) + "_trial" + std::to_string(t.trial) + ".json";
  return fs::path(t.solver->config).append(name).string();
}

void write_all(int fd, const std::string& text, const std::string& what) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(fmt::format("{}: write failed: {}", what, std::strerror(errno)));
    done += static_cast<std::size_t>(n);
  }
}

std::string duration_text(double s) {
  const auto total = static_cast<long long>(s + 0.5);
  if (total >= 3600) return fmt::format("{}h{:02}m", total / 3600, total % 3600 / 60);
  if (total >= 60) return fmt::format("{}m{:02}s", total / 60, total % 60);
  return fmt::format("{}s", total);
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  const Trial* trial = nullptr;
  std::string output;
  Clock::time_point start;
  bool timed_out = false;
};

}  // namespace

ResultRow run_trial(const Experiment& e, const Trial& t, const std::string& solution_file,
                    const std::string& solution_file_in_row) {
  ResultRow row = trial_row(e, t);
  const auto start = Clock::now();
  try {
    Problem problem{t.instance->instance, t.delta, e.limits};
    problem.validate();
    SolverOptions options;
    options.seed = t.seed;
    options.time_limit_s = t.solver->time_limit_s;
    options.params = t.solver->params;
    if (t.rho) options.params["rho"] = number(*t.rho);
    const auto solver = make_solver(t.solver->solver);
    SolverResult r = solver->solve(problem, options);
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    // The sweep's own verdict: the verifier on what came back, whatever the solver claims.
    const VerificationReport report = verify(problem, r.solution);
    row["status"] = report.ok() ? "ok" : "infeasible";
    row["feasible"] = report.ok() ? "true" : "false";
    row["tte_s"] = number(r.solution.tte_s);
    row["length_m"] = number(r.solution.length_m);
    row["cpu_s"] = fmt::format("{:.4f}", r.stats.cpu_s);
    row["wall_s"] = fmt::format("{:.4f}", wall);
    row["epochs"] = std::to_string(r.stats.epochs);
    row["tte_evaluations"] = std::to_string(r.stats.tte_evaluations);
    if (!report.ok()) {
      std::string message = fmt::format("{} violations; first: {}", report.violations.size(), report.violations[0]);
      if (!r.stats.message.empty()) message += "; solver: " + r.stats.message;
      row["message"] = message;
    }
    if (!solution_file.empty()) {
      r.solution.instance = fs::relative(t.instance->path, fs::path(solution_file).parent_path()).generic_string();
      fs::create_directories(fs::path(solution_file).parent_path());
      write_solution(r.solution, solution_file);
      row["solution_file"] = solution_file_in_row;
    }
  } catch (const std::exception& err) {
    set_failure(row, err.what());
    row["wall_s"] = fmt::format("{:.4f}", std::chrono::duration<double>(Clock::now() - start).count());
  }
  return row;
}

SweepCounts run_sweep(const Experiment& e, const SweepOptions& o) {
  if (o.jobs < 1) throw InputError(fmt::format("--jobs: expected at least 1, got {}", o.jobs));
  const std::vector<Trial> all = expand_trials(e);
  SweepCounts counts;
  std::set<std::string> done;

  // The file: new with its header, or (--resume) the rows already there, minus a line cut off mid-write.
  const bool exists = fs::exists(o.out) && fs::file_size(o.out) > 0;
  if (exists && !o.resume)
    throw InputError(fmt::format("{}: exists; pass --resume to continue it, or choose another --out", o.out));
  bool write_header = !exists;
  if (exists) {
    ResultFile file = read_results(o.out);
    if (file.partial_tail) {
      fs::resize_file(o.out, file.complete_bytes);
      fmt::print(stderr, "survplan sweep: {}: dropped an incomplete last line (a trial cut off mid-write)\n", o.out);
      write_header = file.complete_bytes == 0;
    }
    for (std::size_t i = 0; i < file.rows.size(); ++i) {
      if (file.rows[i].at("experiment") != e.name)
        throw InputError(fmt::format("{}:{}: a row of experiment '{}', not '{}'", o.out, file.lines[i],
                                     file.rows[i].at("experiment"), e.name));
      done.insert(row_key(file.rows[i]));
    }
  }
  if (!fs::path(o.out).parent_path().empty()) fs::create_directories(fs::path(o.out).parent_path());
  const int out_fd = ::open(o.out.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (out_fd < 0) throw InputError(fmt::format("{}: cannot open for writing: {}", o.out, std::strerror(errno)));
  if (write_header) write_all(out_fd, csv_header(), o.out);

  std::vector<const Trial*> pending;
  for (const auto& t : all) {
    if (o.shard && static_cast<int>(t.index % static_cast<std::size_t>(o.shard->second)) != o.shard->first - 1)
      continue;
    ++counts.total;
    if (done.count(row_key(trial_row(e, t)))) {
      ++counts.skipped;
      continue;
    }
    pending.push_back(&t);
  }

  const fs::path out_dir = fs::path(o.out).parent_path();
  const fs::path solutions_dir = fs::path(fs::path(o.out).stem().string() + "-solutions");
  const bool tty = isatty(STDERR_FILENO) != 0;
  const auto sweep_start = Clock::now();
  auto last_report = sweep_start;
  double finished_wall = 0.0;
  auto progress = [&](bool final) {
    if (!o.progress) return;
    const auto now = Clock::now();
    if (!final && !tty && now - last_report < std::chrono::seconds(30)) return;
    last_report = now;
    const std::size_t finished = counts.skipped + counts.ran;
    const double elapsed = std::chrono::duration<double>(now - sweep_start).count();
    std::string left = "?";
    if (counts.ran > 0) left = duration_text(finished_wall / static_cast<double>(counts.ran) *
                                            static_cast<double>(pending.size() - counts.ran) / o.jobs);
    fmt::print(stderr, "{}sweep {}: {}/{} done ({} infeasible, {} errors), {} elapsed, ~{} left{}", tty ? "\r" : "",
               e.name, finished, counts.total, counts.infeasible, counts.errors, duration_text(elapsed),
               final ? "0s" : left, tty && !final ? "   " : "\n");
    std::fflush(stderr);
  };
  progress(false);

  std::map<int, Worker> workers;  // by pipe fd
  std::size_t next = 0;
  auto spawn = [&](const Trial* t) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(fmt::format("pipe: {}", std::strerror(errno)));
    std::fflush(stdout);
    std::fflush(stderr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(fmt::format("fork: {}", std::strerror(errno)));
    if (pid == 0) {
      // The trial's own process: it dies with the sweep, and only the parent writes the CSV.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(1);
      ::close(fds[0]);
      std::string keep, keep_in_row;
      if (t->solver->keep_solutions) {
        keep_in_row = (solutions_dir / solution_name(*t)).generic_string();
        keep = (out_dir / keep_in_row).string();
      }
      int code = 0;
      try {
        const nlohmann::json j(run_trial(e, *t, keep, keep_in_row));
        write_all(fds[1], j.dump() + "\n", "pipe");
      } catch (...) {
        code = 1;
      }
      ::_exit(code);
    }
    ::close(fds[1]);
    Worker w;
    w.pid = pid;
    w.fd = fds[0];
    w.trial = t;
    w.start = Clock::now();
    workers.emplace(w.fd, std::move(w));
  };
  auto finish = [&](Worker& w) {
    int status = 0;
    while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
    }
    ResultRow row = trial_row(e, *w.trial);
    try {
      const auto j = nlohmann::json::parse(w.output);
      row = j.get<ResultRow>();
    } catch (const std::exception&) {
      std::string why = WIFSIGNALED(status) ? fmt::format("trial process killed by signal {} ({})", WTERMSIG(status),
                                                          strsignal(WTERMSIG(status)))
                                            : fmt::format("trial process exited with code {}", WEXITSTATUS(status));
      if (w.timed_out) why = fmt::format("killed after the trial timeout of {} s", *e.trial_timeout_s);
      set_failure(row, why);
      row["wall_s"] = fmt::format("{:.4f}", std::chrono::duration<double>(Clock::now() - w.start).count());
    }
    write_all(out_fd, csv_line(row), o.out);
    ++counts.ran;
    finished_wall += std::chrono::duration<double>(Clock::now() - w.start).count();
    if (row["status"] == "error") {
      ++counts.errors;
      if (o.progress)
        fmt::print(stderr, "{}survplan sweep: {} {} delta {} trial {}: error: {}\n", tty ? "\n" : "",
                   row["instance"], row["config"], row["delta"], row["trial"], row["message"]);
    } else if (row["status"] == "infeasible") {
      ++counts.infeasible;
    }
    ::close(w.fd);
    progress(false);
  };

  while (next < pending.size() || !workers.empty()) {
    while (static_cast<int>(workers.size()) < o.jobs && next < pending.size()) spawn(pending[next++]);
    std::vector<pollfd> fds;
    for (const auto& [fd, w] : workers) fds.push_back({fd, POLLIN, 0});
    const int ready = ::poll(fds.data(), fds.size(), 1000);
    if (ready < 0 && errno != EINTR) throw std::runtime_error(fmt::format("poll: {}", std::strerror(errno)));
    for (const auto& p : fds) {
      if (!(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = workers.at(p.fd);
      char buffer[4096];
      const ssize_t n = ::read(p.fd, buffer, sizeof buffer);
      if (n > 0) {
        w.output.append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        finish(w);
        workers.erase(p.fd);
      }
    }
    if (e.trial_timeout_s)
      for (auto& [fd, w] : workers)
        if (!w.timed_out && std::chrono::duration<double>(Clock::now() - w.start).count() > *e.trial_timeout_s) {
          w.timed_out = true;
          ::kill(w.pid, SIGKILL);
        }
    progress(false);
  }
  ::close(out_fd);
  progress(true);
  return counts;
}

}  // namespace survplan::app
