#pragma once
// The one deadline every long-running loop of the project checks: SOM epochs and local optimisation, LIO passes,
// the memetic generations, the TSP's branch-and-cut. Copyable and cheap to ask (one steady_clock read).
#include <chrono>
#include <limits>
#include <optional>

namespace survplan {

class Deadline {
public:
  using Clock = std::chrono::steady_clock;

  /// No deadline: expired() is always false.
  Deadline() = default;
  /// Budgets at or beyond this are no deadline (the clock's nanoseconds would overflow near 292 years).
  static constexpr double kLongest = 1e9;
  static Deadline at(Clock::time_point when) { return Deadline(when); }
  /// `seconds` after `start`, saturating: at or beyond kLongest (or NaN) none, at or below 0 `start` itself.
  static Deadline after(Clock::time_point start, double seconds) {
    if (!(seconds < kLongest)) return {};
    if (!(seconds > 0.0)) return Deadline(start);
    return Deadline(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
  }
  static Deadline after(double seconds) { return after(Clock::now(), seconds); }

  bool limited() const { return when_.has_value(); }
  bool expired() const { return when_ && Clock::now() >= *when_; }
  /// Seconds left (0 once passed); infinity without a deadline.
  double remaining_s() const {
    if (!when_) return std::numeric_limits<double>::infinity();
    const double left = std::chrono::duration<double>(*when_ - Clock::now()).count();
    return left > 0.0 ? left : 0.0;
  }
  /// A deadline at `share` of the time left (share in (0, 1]): a stage that must leave room for the next.
  Deadline share(double share) const {
    if (!when_) return {};
    const auto now = Clock::now();
    if (*when_ <= now) return *this;
    return Deadline(now + std::chrono::duration_cast<Clock::duration>((*when_ - now) * share));
  }

private:
  explicit Deadline(Clock::time_point when) : when_(when) {}
  std::optional<Clock::time_point> when_;
};

}  // namespace survplan
