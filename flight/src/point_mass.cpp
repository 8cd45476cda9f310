// The point-mass estimate (point_mass.hpp). On one axis with |a| <= A, |v| <= V, the farthest reach in time T from
// v0 to v1 is accelerate-then-brake through the peak speed p = (A T + v0 + v1) / 2, cruising at V once p would pass
// it; its derivative in T is min(p, V), increasing, so the reach is convex in T and the times at which it falls
// short of a distance form one interval. The nearest reach is the same for (-v0, -v1, -d). An axis can take exactly
// T wherever neither falls short (the reachable set is an interval: blend the two extreme profiles), so a leg's
// time is the least T outside every axis's short intervals.
#include "survplan/flight/point_mass.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "flight.hpp"

namespace survplan {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The farthest displacement in time T from v0 to v1 (T at least |v1 - v0| / A).
double farthest(double T, double v0, double v1, const AxisLimits& l) {
  const double a = l.accel, V = l.speed;
  const double peak = 0.5 * (a * T + v0 + v1);
  if (peak <= V) return (2.0 * peak * peak - v0 * v0 - v1 * v1) / (2.0 * a);
  return (2.0 * V * V - v0 * v0 - v1 * v1) / (2.0 * a) + V * (T - (2.0 * V - v0 - v1) / a);
}

struct Interval {
  double lo = 0.0, hi = 0.0;  // [lo, hi); empty when lo >= hi
};

// The times T >= |v1 - v0| / A at which the farthest reach from v0 to v1 is short of d, in closed form in the
// peak speed p: the uncapped reach (2 p^2 - v0^2 - v1^2) / 2A is short for |p| < s, s^2 = (2 A d + v0^2 + v1^2) / 2;
// past V the reach grows by 2 V / A per unit of p.
Interval short_of(double d, double v0, double v1, const AxisLimits& l) {
  const double a = l.accel, V = l.speed;
  const double s2 = 0.5 * (2.0 * a * d + v0 * v0 + v1 * v1);
  if (s2 <= 0.0) return {};
  const double s = std::sqrt(s2);
  const double lowest = std::max(v0, v1);  // p at the least T
  double hi = s;
  if (s > V) hi = V + (d - (2.0 * V * V - v0 * v0 - v1 * v1) / (2.0 * a)) * a / (2.0 * V);
  const double lo = std::max(lowest, -s);
  if (lo >= hi) return {};
  const auto time = [&](double p) { return (2.0 * p - v0 - v1) / a; };
  // Short from the least time on: open below, so that T0 computed with other rounding cannot slip under it.
  return {lo == lowest ? -kInf : time(lo), time(hi)};
}

// The least T >= from outside every interval.
double earliest_outside(double from, const Interval* gaps, std::size_t count) {
  double t = from;
  for (bool moved = true; moved;) {
    moved = false;
    for (std::size_t k = 0; k < count; ++k)
      if (gaps[k].lo < gaps[k].hi && gaps[k].lo <= t && t < gaps[k].hi) t = gaps[k].hi, moved = true;
  }
  return t;
}

// One axis's profile over exactly T: the blend of the farthest and the nearest profile that covers d, as
// (acceleration, until) phases. Both profiles keep the bounds, so their blend does.
struct Phase {
  double accel, until;
};
std::vector<Phase> axis_profile(double T, double d, double v0, double v1, const AxisLimits& l) {
  if (!(l.accel > 0.0)) return {Phase{0.0, T}};  // a split that leaves the axis no budget: its speed is kept
  const double a = l.accel, V = l.speed;
  // The farthest profile's phases for (v0, v1), with sign -1 the nearest's (that of (-v0, -v1), negated).
  const auto extreme = [&](double sign) {
    const double w0 = sign * v0, w1 = sign * v1;
    const double peak = std::min(V, 0.5 * (a * T + w0 + w1));
    const double up = (peak - w0) / a, down = (peak - w1) / a;
    return std::array<Phase, 3>{Phase{sign * a, up}, Phase{0.0, T - down}, Phase{-sign * a, T}};
  };
  const double far = farthest(T, v0, v1, l), near = -farthest(T, -v0, -v1, l);
  const double lambda = far - near > 1e-12 ? std::clamp((d - near) / (far - near), 0.0, 1.0) : 1.0;
  const auto f = extreme(1.0), n = extreme(-1.0);
  std::vector<double> cuts{0.0, T};
  for (int k = 0; k < 2; ++k) cuts.push_back(f[k].until), cuts.push_back(n[k].until);
  std::sort(cuts.begin(), cuts.end());
  const auto accel_at = [](const std::array<Phase, 3>& p, double t) {
    for (const Phase& q : p)
      if (t < q.until) return q.accel;
    return p[2].accel;
  };
  std::vector<Phase> out;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    if (!(cuts[k + 1] > cuts[k])) continue;
    const double mid = 0.5 * (cuts[k] + cuts[k + 1]);
    out.push_back({lambda * accel_at(f, mid) + (1.0 - lambda) * accel_at(n, mid), cuts[k + 1]});
  }
  return out;
}

// A leg's frame: along its horizontal direction, across it, and up; its horizontal budget split by the angles
// (accel, speed): cos to the along axis, sin across, so the norm limits hold whatever the split.
struct LegFrame {
  Vec3 along, across;
  double accel_split, speed_split;
  std::array<AxisLimits, 3> axes(const VehicleLimits& l) const {
    return {AxisLimits{l.a_horiz * std::cos(accel_split), l.v_horiz * std::cos(speed_split)},
            AxisLimits{l.a_horiz * std::sin(accel_split), l.v_horiz * std::sin(speed_split)},
            AxisLimits{l.a_vert, l.v_vert}};
  }
  Vec3 local(const Vec3& w) const { return {w.dot(along), w.dot(across), w.z()}; }
  Vec3 world(const Vec3& l) const { return l.x() * along + l.y() * across + Vec3(0.0, 0.0, l.z()); }
};

LegFrame frame_of(const Vec3& leg) {
  Vec3 along(leg.x(), leg.y(), 0.0);
  along = along.norm() > 1e-9 ? Vec3(along.normalized()) : Vec3(1.0, 0.0, 0.0);
  return {along, Vec3(-along.y(), along.x(), 0.0), 0.35, 0.35};
}

}  // namespace

double axis_min_time(double distance, double v0, double v1, const AxisLimits& limits) {
  const Interval gaps[2] = {short_of(distance, v0, v1, limits), short_of(-distance, -v0, -v1, limits)};
  return earliest_outside(std::abs(v1 - v0) / limits.accel, gaps, 2);
}

double leg_time(const Vec3& leg, const Vec3& v0, const Vec3& v1, const std::array<AxisLimits, 3>& axes) {
  Interval gaps[6];
  double from = 0.0;
  for (int d = 0; d < 3; ++d) {
    from = std::max(from, std::abs(v1[d] - v0[d]) / axes[d].accel);
    gaps[2 * d] = short_of(leg[d], v0[d], v1[d], axes[d]);
    gaps[2 * d + 1] = short_of(-leg[d], -v0[d], -v1[d], axes[d]);
  }
  return earliest_outside(from, gaps, 6);
}

PointMassFlight point_mass_flight(const std::vector<Vec3>& waypoints, const VehicleLimits& limits, bool with_path) {
  return point_mass_flight(waypoints, VisitBalls{waypoints, std::vector<double>(waypoints.size(), 0.0), true}, limits,
                           with_path);
}

PointMassFlight point_mass_flight(const std::vector<Vec3>& start, const VisitBalls& balls, const VehicleLimits& limits,
                                  bool with_path) {
  if (balls.centre.size() != start.size() || balls.radius.size() != start.size())
    throw std::invalid_argument("point_mass_flight: one ball per waypoint");
  const std::vector<Vec3>& centres = balls.centre;
  const std::vector<double>& radii = balls.radius;
  const bool planar = balls.planar;
  constexpr double kFinestStep = 1e-3;  // [relative] the search's last step, of the speeds and of the split angles
  constexpr int kMostSweeps = 400;
  PointMassFlight out;
  const std::size_t n = start.size();
  if (n < 2) return out;
  out.waypoints = start;
  std::vector<Vec3>& waypoints = out.waypoints;
  std::vector<LegFrame> frame;
  for (std::size_t k = 0; k < n; ++k) frame.push_back(frame_of(waypoints[(k + 1) % n] - waypoints[k]));
  // Leg k's frame turned to its legs' new direction, its splits kept.
  const auto turn = [&](std::size_t k) {
    LegFrame f = frame_of(waypoints[(k + 1) % n] - waypoints[k]);
    f.accel_split = frame[k].accel_split, f.speed_split = frame[k].speed_split;
    frame[k] = f;
  };
  std::vector<Vec3>& v = out.velocity;
  v.assign(n, Vec3::Zero());
  // Leg k's least time, infinite where a waypoint's velocity breaks the leg's split of the speed.
  const auto leg = [&](std::size_t k) {
    const auto axes = frame[k].axes(limits);
    const Vec3 a = frame[k].local(v[k]), b = frame[k].local(v[(k + 1) % n]);
    for (int d = 0; d < 3; ++d)
      if (std::abs(a[d]) > axes[d].speed * (1.0 + 1e-12) || std::abs(b[d]) > axes[d].speed * (1.0 + 1e-12)) return kInf;
    return leg_time(frame[k].local(waypoints[(k + 1) % n] - waypoints[k]), a, b, axes);
  };
  // A start: 30 % of the speeds along the bisector of the legs in and out, or at rest (feasible in every frame)
  // where that breaks a leg's split.
  for (std::size_t i = 1; i < n; ++i) {
    const Vec3 in = waypoints[i] - waypoints[i - 1], next = waypoints[(i + 1) % n] - waypoints[i];
    Vec3 u = (in.norm() > 0.0 ? Vec3(in.normalized()) : Vec3::Zero()) +
             (next.norm() > 0.0 ? Vec3(next.normalized()) : Vec3::Zero());
    if (u.norm() > 0.0) u.normalize();
    v[i] = Vec3(0.3 * limits.v_horiz * u.x(), 0.3 * limits.v_horiz * u.y(), 0.3 * limits.v_vert * u.z());
    if (!std::isfinite(leg(i - 1)) || !std::isfinite(leg(i))) v[i] = Vec3::Zero();
  }
  std::vector<double>& T = out.leg_s;
  T.resize(n);
  for (std::size_t k = 0; k < n; ++k) T[k] = leg(k);
  const double speed[3] = {limits.v_horiz, limits.v_horiz, limits.v_vert};
  double step = 0.5;
  // Tries x +- step * scale in [lo, hi] for the legs `first` and `first + 1` (mod n) that it changes.
  const auto search = [&](double& x, double scale, double lo, double hi, std::size_t first, std::size_t count) {
    for (const double sign : {1.0, -1.0}) {
      const double old = x;
      x = std::clamp(old + sign * step * scale, lo, hi);
      double was = 0.0, now = 0.0, t[2];
      for (std::size_t c = 0; c < count; ++c) was += T[(first + c) % n], now += t[c] = leg((first + c) % n);
      if (now < was - 1e-12) {
        for (std::size_t c = 0; c < count; ++c) T[(first + c) % n] = t[c];
        return true;
      }
      x = old;
    }
    return false;
  };
  // Tries visit point i moved by +- step * its radius along axis d, kept in its ball: legs i - 1 and i turn.
  const auto move = [&](std::size_t i, int d) {
    for (const double sign : {1.0, -1.0}) {
      const Vec3 old = waypoints[i];
      const LegFrame before = frame[i - 1], after = frame[i];
      waypoints[i][d] += sign * step * radii[i];
      const Vec3 off = waypoints[i] - centres[i];
      if (off.norm() > radii[i]) waypoints[i] = centres[i] + off * (radii[i] / off.norm());
      turn(i - 1), turn(i);
      const double was = T[i - 1] + T[i], into = leg(i - 1), from = leg(i);
      if (into + from < was - 1e-12) {
        T[i - 1] = into, T[i] = from;
        return true;
      }
      waypoints[i] = old, frame[i - 1] = before, frame[i] = after;
    }
    return false;
  };
  constexpr double kQuarter = 1.5707963267948966;
  while (step >= kFinestStep && out.sweeps < kMostSweeps) {
    ++out.sweeps;
    bool improved = false;
    for (std::size_t i = 1; i < n; ++i)
      for (int d = 0; d < 3; ++d) improved |= search(v[i][d], speed[d], -speed[d], speed[d], i - 1, 2);
    for (std::size_t i = 1; i < n; ++i)
      if (radii[i] > 0.0)
        for (int d = 0; d < (planar ? 2 : 3); ++d) improved |= move(i, d);
    for (std::size_t k = 0; k < n; ++k) {
      improved |= search(frame[k].accel_split, kQuarter, 0.0, kQuarter, k, 1);
      improved |= search(frame[k].speed_split, kQuarter, 0.0, kQuarter, k, 1);
    }
    if (!improved) step *= 0.5;
  }
  for (const double t : T) out.duration_s += t;
  if (!with_path) return out;
  // The pieces: on each leg, the union of every axis's phase ends, the acceleration constant between them.
  Flight f;
  f.x.push_back(waypoints[0]);
  f.v.push_back(v[0]);
  for (std::size_t k = 0; k < n; ++k) {
    const auto axes = frame[k].axes(limits);
    const Vec3 d = frame[k].local(waypoints[(k + 1) % n] - waypoints[k]);
    const Vec3 v0 = frame[k].local(v[k]), v1 = frame[k].local(v[(k + 1) % n]);
    std::array<std::vector<Phase>, 3> profile;
    std::vector<double> cuts{T[k]};
    for (int a = 0; a < 3; ++a) {
      profile[a] = axis_profile(T[k], d[a], v0[a], v1[a], axes[a]);
      for (const Phase& p : profile[a]) cuts.push_back(p.until);
    }
    std::sort(cuts.begin(), cuts.end());
    double t = 0.0;
    for (const double c : cuts) {
      if (!(c > t + 1e-12)) continue;
      const double mid = 0.5 * (t + c), h = c - t;
      Vec3 acc;
      for (int a = 0; a < 3; ++a) {
        acc[a] = profile[a].back().accel;
        for (const Phase& p : profile[a])
          if (mid < p.until) {
            acc[a] = p.accel;
            break;
          }
      }
      acc = frame[k].world(acc);
      f.a.push_back(acc);
      f.h.push_back(h);
      f.x.push_back(f.x.back() + f.v.back() * h + 0.5 * h * h * acc);
      f.v.push_back(f.v.back() + h * acc);
      t = c;
    }
    f.x.back() = waypoints[(k + 1) % n];  // the integration's rounding (the joint is the waypoint)
    f.v.back() = v[(k + 1) % n];
  }
  out.path = flight_path(f);
  out.piece_s = f.h;
  return out;
}

}  // namespace survplan
