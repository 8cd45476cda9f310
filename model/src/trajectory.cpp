#include "survplan/model/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/model/input_limits.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan {

Trajectory::Trajectory(Path path, std::vector<Knot> knots) : path_(std::move(path)), knots_(std::move(knots)) {}

namespace {

// Arc length of a segment over [a, b] by 3-point Gauss-Legendre: over one profile interval (1/200 of a curve by
// default) its error, of order h^7 in the interval's width, is far below the verifier's tolerances.
double arc_length(const Segment& seg, double a, double b) {
  static constexpr double x[3] = {0.0, -0.7745966692414834, 0.7745966692414834};
  static constexpr double w[3] = {0.8888888888888889, 0.5555555555555556, 0.5555555555555556};
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) sum += w[i] * derivative(seg, m + h * x[i]).norm();
  return h * sum;
}

// The parameter in [a, b] at which the arc length from a is the fraction f of the arc length of [a, b].
double parameter_at_fraction(const Segment& seg, double a, double b, double f) {
  const double total = arc_length(seg, a, b);
  if (!(total > 0.0)) return a + f * (b - a);
  const double target = f * total;
  double u = a + f * (b - a);
  for (int it = 0; it < 8; ++it) {
    const double speed = derivative(seg, u).norm();
    if (!(speed > 0.0)) break;
    const double step = (arc_length(seg, a, u) - target) / speed;
    u = std::clamp(u - step, a, b);
    if (std::abs(step) < 1e-14 * (1.0 + std::abs(u))) break;
  }
  return u;
}

}  // namespace

TrajectoryState Trajectory::at_time(double t) const {
  TrajectoryState state;
  if (knots_.empty()) return state;
  t = std::clamp(t, 0.0, duration());
  state.t = t;
  // The last knot with knot.t <= t; a joint's two knots share one time, so this lands on the later segment.
  auto it = std::upper_bound(knots_.begin(), knots_.end(), t, [](double v, const Knot& k) { return v < k.t; });
  std::size_t i = static_cast<std::size_t>(std::distance(knots_.begin(), it));
  i = i == 0 ? 0 : i - 1;
  if (i + 1 >= knots_.size()) i = knots_.size() - 2;
  const Knot& a = knots_[i];
  const Knot& b = knots_[i + 1];
  const Segment& seg = path_.segments[a.segment];
  const double ds = b.s - a.s;
  if (b.segment != a.segment || !(ds > 0.0)) {
    state.position = position(seg, a.u);
    return state;
  }
  const double accel = (b.w - a.w) / (2.0 * ds);  // along the path, uniform on the interval
  const double tau = std::min(t - a.t, b.t - a.t);
  const double v0 = std::sqrt(a.w);
  const double dist = std::clamp(v0 * tau + 0.5 * accel * tau * tau, 0.0, ds);
  const double speed = std::max(0.0, v0 + accel * tau);
  const double u = parameter_at_fraction(seg, a.u, b.u, dist / ds);
  state.position = position(seg, u);
  const Vec3 d1 = derivative(seg, u), d2 = derivative2(seg, u);
  const double rate = d1.norm();
  if (rate > 0.0) {
    const Vec3 tangent = d1 / rate;
    const Vec3 kappa = (d2 - d2.dot(tangent) * tangent) / (rate * rate);
    state.velocity = tangent * speed;
    state.acceleration = tangent * accel + kappa * speed * speed;
  }
  return state;
}

std::vector<TrajectoryState> Trajectory::sample(double dt) const {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw InputError(fmt::format("time step must be positive, got {}", dt));
  std::vector<TrajectoryState> states;
  const double total = duration();
  if (!std::isfinite(total)) throw InputError(fmt::format("the trajectory's duration is not finite ({} s)", total));
  if (total / dt > static_cast<double>(kMaxTrajectorySamples))
    throw InputError(fmt::format("a trajectory of {:.6g} s sampled every {:g} s would have {:.3g} states, more than "
                                 "the {} the program writes; choose a larger time step",
                                 total, dt, total / dt, kMaxTrajectorySamples));
  const auto steps = static_cast<std::size_t>(std::floor(total / dt));
  states.reserve(steps + 2);
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (k > 0 && t > total - 1e-9 * dt) break;
    states.push_back(at_time(t));
  }
  states.push_back(at_time(total));
  return states;
}

}  // namespace survplan
