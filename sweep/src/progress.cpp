#include "survplan/sweep/progress.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include <cstdio>

namespace survplan::sweep {

std::string duration_text(double s) {
  const auto total = static_cast<long long>(s + 0.5);
  if (total >= 3600) return fmt::format("{}h{:02}m", total / 3600, total % 3600 / 60);
  if (total >= 60) return fmt::format("{}m{:02}s", total / 60, total % 60);
  return fmt::format("{}s", total);
}

Progress::Progress(std::string name, std::size_t total, std::size_t skipped, std::size_t pending, int jobs,
                   bool enabled)
    : name_(std::move(name)),
      total_(total),
      skipped_(skipped),
      pending_(pending),
      jobs_(jobs),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      last_(start_) {}

void Progress::finished(double wall_s, bool infeasible, bool error) {
  ++ran_;
  finished_wall_ += wall_s;
  infeasible_ += infeasible ? 1 : 0;
  errors_ += error ? 1 : 0;
}

void Progress::report(bool final) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (!final && !tty_ && now - last_ < std::chrono::seconds(30)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string left =
      final ? std::string("0s")
      : ran_ > 0 ? duration_text(finished_wall_ / static_cast<double>(ran_) * static_cast<double>(pending_ - ran_) / jobs_)
                 : std::string("?");
  fmt::print(stderr, "{}sweep {}: {}/{} done ({} infeasible, {} errors), {} elapsed, ~{} left{}", tty_ ? "\r" : "",
             name_, skipped_ + ran_, total_, infeasible_, errors_, duration_text(elapsed), left,
             tty_ && !final ? "   " : "\n");
  std::fflush(stderr);
}

void Progress::note(const std::string& line) {
  if (!enabled_) return;
  fmt::print(stderr, "{}{}\n", tty_ ? "\n" : "", line);
}

}  // namespace survplan::sweep
