#include "survplan/sweep/process_pool.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <map>
#include <stdexcept>
#include <vector>

#include "survplan/system/child_process.hpp"

namespace survplan::sweep {
namespace {

using Clock = std::chrono::steady_clock;

struct Child {
  pid_t pid = -1;
  int fd = -1;
  std::size_t job = 0;
  std::string output;
  Clock::time_point start;
  bool timed_out = false;
};

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(fmt::format("pipe: write failed: {}", std::strerror(errno)));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

void run_in_processes(std::size_t count, const std::function<std::string(std::size_t)>& work,
                      const std::function<void(const JobOutcome&)>& done, const PoolOptions& options) {
  std::map<int, Child> children;  // by pipe fd
  std::size_t next = 0;
  auto spawn = [&](std::size_t job) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(fmt::format("pipe: {}", std::strerror(errno)));
    ChildSetup setup;  // the child dies with the parent, and writes only to its pipe
    setup.close_fds = {fds[0]};
    const pid_t pid = spawn_child(setup, [&] {
      write_all(fds[1], work(job));
      return 0;
    });
    ::close(fds[1]);
    Child c;
    c.pid = pid;
    c.fd = fds[0];
    c.job = job;
    c.start = Clock::now();
    children.emplace(c.fd, std::move(c));
  };
  auto finish = [&](Child& c) {
    int status = 0;
    while (::waitpid(c.pid, &status, 0) < 0 && errno == EINTR) {
    }
    ::close(c.fd);
    JobOutcome o;
    o.job = c.job;
    o.output = std::move(c.output);
    o.timed_out = c.timed_out;
    o.completed = !c.timed_out && WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (c.timed_out) {
      o.failure = fmt::format("killed after the trial timeout of {} s", *options.timeout_s);
    } else if (!o.completed) {
      o.failure = "trial process " + describe_exit(status);
    }
    o.wall_s = std::chrono::duration<double>(Clock::now() - c.start).count();
    done(o);
  };

  while (next < count || !children.empty()) {
    while (static_cast<int>(children.size()) < options.jobs && next < count) spawn(next++);
    std::vector<pollfd> fds;
    for (const auto& [fd, c] : children) fds.push_back({fd, POLLIN, 0});
    const int ready = ::poll(fds.data(), fds.size(), 1000);
    if (ready < 0 && errno != EINTR) throw std::runtime_error(fmt::format("poll: {}", std::strerror(errno)));
    for (const auto& p : fds) {
      if (!(p.revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Child& c = children.at(p.fd);
      char buffer[4096];
      const ssize_t n = ::read(p.fd, buffer, sizeof buffer);
      if (n > 0) {
        c.output.append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        finish(c);
        children.erase(p.fd);
      }
    }
    if (options.timeout_s)
      for (auto& [fd, c] : children)
        if (!c.timed_out && std::chrono::duration<double>(Clock::now() - c.start).count() > *options.timeout_s) {
          c.timed_out = true;
          ::kill(c.pid, SIGKILL);
        }
    if (options.tick) options.tick();
  }
}

}  // namespace survplan::sweep
