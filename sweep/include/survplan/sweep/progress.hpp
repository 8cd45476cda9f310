#pragma once
// The sweep's progress line on stderr: done, infeasible and failed trials, elapsed time and an estimate of what is
// left. Redrawn in place on a terminal; a line every 30 s otherwise (a batch log).
#include <chrono>
#include <string>

namespace survplan::sweep {

class Progress {
public:
  Progress(std::string name, std::size_t total, std::size_t skipped, std::size_t pending, int jobs, bool enabled);
  /// One trial finished after `wall_s` seconds.
  void finished(double wall_s, bool infeasible, bool error);
  /// Redraws if due (always when `final`).
  void report(bool final = false);
  /// A message on its own line, without breaking the progress line.
  void note(const std::string& line);

private:
  using Clock = std::chrono::steady_clock;
  std::string name_;
  std::size_t total_, skipped_, pending_, ran_ = 0, infeasible_ = 0, errors_ = 0;
  int jobs_;
  bool enabled_, tty_;
  double finished_wall_ = 0.0;
  Clock::time_point start_, last_;
};

/// "1h02m", "3m05s", "42s".
std::string duration_text(double seconds);

}  // namespace survplan::sweep
