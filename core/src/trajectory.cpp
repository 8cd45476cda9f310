#include "survplan/core/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "survplan/core/error.hpp"
#include "survplan/core/files.hpp"
#include "survplan/core/input_limits.hpp"
#include "survplan/core/numbers.hpp"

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

namespace {
// The states as CSV rows under `header`: t, then position, velocity and acceleration, each through `axes`.
template <class Axes>
std::string states_csv(const std::vector<TrajectoryState>& states, const char* header, const Axes& axes, int digits) {
  std::string out = header;
  for (const auto& s : states) {
    fmt::format_to(std::back_inserter(out), "{:.{}g}", s.t, digits);
    for (const Vec3* v : {&s.position, &s.velocity, &s.acceleration}) {
      const Vec3 w = axes(*v);
      for (int c = 0; c < 3; ++c) fmt::format_to(std::back_inserter(out), ",{:.{}g}", w[c], digits);
    }
    out += '\n';
  }
  return out;
}
}  // namespace

std::string trajectory_csv(const std::vector<TrajectoryState>& states, int digits) {
  return states_csv(states, "t,x,y,z,vx,vy,vz,ax,ay,az\n", [](const Vec3& v) { return v; }, digits);
}

void write_trajectory_csv(const std::vector<TrajectoryState>& states, const std::string& file, int digits) {
  write_file_atomically(file, trajectory_csv(states, digits));
}

SetpointFrame parse_setpoint_frame(const std::string& name) {
  if (name == "enu") return SetpointFrame::enu;
  if (name == "ned") return SetpointFrame::ned;
  throw InputError(fmt::format("unknown setpoint frame '{}' (enu or ned)", name));
}

Vec3 in_frame(const Vec3& v, SetpointFrame frame) {
  return frame == SetpointFrame::enu ? v : Vec3(v.y(), v.x(), -v.z());
}

std::string setpoint_csv(const Trajectory& trajectory, double rate_hz, SetpointFrame frame, int digits) {
  if (!(rate_hz >= 0.1 && rate_hz <= 1000.0))
    throw InputError(fmt::format("the setpoint rate must lie within [0.1, 1000] Hz, got {}", rate_hz));
  const char* header = frame == SetpointFrame::enu
                           ? "t,east,north,up,v_east,v_north,v_up,a_east,a_north,a_up\n"
                           : "t,north,east,down,v_north,v_east,v_down,a_north,a_east,a_down\n";
  std::vector<TrajectoryState> states = trajectory.sample(1.0 / rate_hz);
  // The last row holds the vehicle at rest at the depot: no velocity, and no braking acceleration left to command.
  if (!states.empty()) states.back().velocity = states.back().acceleration = Vec3::Zero();
  // + 0.0 turns a negative zero (a down axis at rest) into 0.
  return states_csv(states, header, [&](const Vec3& v) { return Vec3(in_frame(v, frame) + Vec3::Zero()); }, digits);
}

std::vector<TrajectoryState> read_trajectory_csv(const std::string& file) {
  std::istringstream in(read_text_file(file, "the trajectory file"));
  std::string line;
  if (!std::getline(in, line)) throw InputError(fmt::format("{}: empty trajectory file", file));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "t,x,y,z,vx,vy,vz,ax,ay,az") {
    throw InputError(fmt::format("{}:1: expected the header t,x,y,z,vx,vy,vz,ax,ay,az", file));
  }
  static constexpr const char* columns[] = {"t", "x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az"};
  std::vector<TrajectoryState> states;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    double v[10];
    std::stringstream row(line);
    std::string cell;
    int c = 0;
    while (std::getline(row, cell, ',')) {
      if (c >= 10) throw InputError(fmt::format("{}:{}: more than 10 columns", file, number));
      try {
        v[c] = parse_number(cell, "");
      } catch (const InputError&) {
        throw InputError(fmt::format("{}:{}: column {} is not a finite number: '{}'", file, number, columns[c], cell));
      }
      ++c;
    }
    if (c != 10) throw InputError(fmt::format("{}:{}: expected 10 columns, found {}", file, number, c));
    if (!states.empty() && !(v[0] > states.back().t)) {
      throw InputError(fmt::format("{}:{}: time {} does not increase", file, number, v[0]));
    }
    states.push_back({v[0], {v[1], v[2], v[3]}, {v[4], v[5], v[6]}, {v[7], v[8], v[9]}});
  }
  if (states.size() < 3) throw InputError(fmt::format("{}: a trajectory needs at least 3 rows", file));
  return states;
}

}  // namespace survplan
