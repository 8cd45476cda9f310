#include "survplan/baselines/dubins.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include "survplan/system/error.hpp"

namespace survplan {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;

}  // namespace

struct DubinsGeometry::Ompl {
  explicit Ompl(double rho)
      : space(std::make_shared<ompl::base::DubinsStateSpace>(rho, false)), from(space), to(space) {}
  std::shared_ptr<ompl::base::DubinsStateSpace> space;
  ompl::base::ScopedState<ompl::base::SE2StateSpace> from, to;
};

DubinsGeometry::DubinsGeometry(double rho) : rho_(rho), ompl_(nullptr) {
  if (!std::isfinite(rho) || rho <= 0.0) throw InputError(fmt::format("turning radius rho must be positive, got {}", rho));
  ompl_ = new Ompl(rho);
}

DubinsGeometry::~DubinsGeometry() { delete ompl_; }

namespace {

/// The centre of the circle a vehicle at `p` turns on: side +1 left, -1 right.
Vec2 turning_centre(const Pose2& p, double side, double rho) {
  return {p.x - side * rho * std::sin(p.heading), p.y + side * rho * std::cos(p.heading)};
}

// A goal a rounding error away from the straight ray or a pure arc of `a`: the Dubins distance is discontinuous
// there (a goal a hair inside the turning circle needs a loop), and OMPL 1.5.2 can land on the wrong side of it.
// Returns true and the simple word when b is within tolerance of such a goal.
bool simple_word(const Pose2& a, const Pose2& b, double rho, DubinsWord& out) {
  const double tol_pos = 1e-7 * std::max(1.0, rho), tol_angle = 1e-7;
  const double ca = std::cos(a.heading), sa = std::sin(a.heading);
  const double dx = b.x - a.x, dy = b.y - a.y;
  if (std::abs(std::remainder(b.heading - a.heading, kTwoPi)) < tol_angle && std::abs(ca * dy - sa * dx) < tol_pos &&
      ca * dx + sa * dy >= 0.0) {
    out.kinds = {DubinsWord::Straight, DubinsWord::Straight, DubinsWord::Straight};
    out.lengths = {ca * dx + sa * dy, 0.0, 0.0};
    out.start_heading = a.heading;
    return true;
  }
  for (const double side : {1.0, -1.0}) {
    const Vec2 c = turning_centre(a, side, rho);
    const double cx = c.x(), cy = c.y();
    if (std::abs(std::hypot(b.x - cx, b.y - cy) - rho) >= tol_pos) continue;
    double phi = side * (std::atan2(b.y - cy, b.x - cx) - std::atan2(a.y - cy, a.x - cx));
    phi = std::fmod(std::fmod(phi, kTwoPi) + kTwoPi, kTwoPi);
    if (phi > kTwoPi - tol_angle) phi = 0.0;
    if (std::abs(std::remainder(b.heading - (a.heading + side * phi), kTwoPi)) >= tol_angle) continue;
    const auto kind = side > 0.0 ? DubinsWord::Left : DubinsWord::Right;
    out.kinds = {kind, DubinsWord::Straight, DubinsWord::Straight};
    out.lengths = {rho * phi, 0.0, 0.0};
    out.start_heading = a.heading;
    return true;
  }
  return false;
}

double mod_two_pi(double x) { return x - kTwoPi * std::floor(x / kTwoPi); }

// OMPL 1.5.2 computes all six words and asserts on each. Its angle reduction snaps values within 5e-7 of 2 pi to
// 0, so a word whose first or last turn is a hair short of a full circle fails an assertion (fixed 2e-6) once the
// straight part is longer than about 4 rho: the process aborts. This mirrors the first and last turns of the six
// words (Shkel & Lumelsky's formulas, as OMPL evaluates them) to see whether any lies in that window.
bool ompl_would_assert(const Pose2& a, const Pose2& b, double rho) {
  const double dx = b.x - a.x, dy = b.y - a.y, d = std::hypot(dx, dy) / rho, th = std::atan2(dy, dx);
  const double al = mod_two_pi(a.heading - th), be = mod_two_pi(b.heading - th);
  const double ca = std::cos(al), sa = std::sin(al), cb = std::cos(be), sb = std::sin(be);
  auto risky = [](double v) { return kTwoPi - mod_two_pi(v) < 1e-6; };
  bool bad = false;
  if (2.0 + d * d - 2.0 * (ca * cb + sa * sb - d * (sa - sb)) >= 0.0) {  // LSL
    const double theta = std::atan2(cb - ca, d + sa - sb);
    bad = bad || risky(-al + theta) || risky(be - theta);
  }
  if (2.0 + d * d - 2.0 * (ca * cb + sa * sb - d * (sb - sa)) >= 0.0) {  // RSR
    const double theta = std::atan2(ca - cb, d - sa + sb);
    bad = bad || risky(al - theta) || risky(-be + theta);
  }
  if (const double tmp = d * d - 2.0 + 2.0 * (ca * cb + sa * sb - d * (sa + sb)); tmp >= 0.0) {  // RSL
    const double theta = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, std::sqrt(tmp));
    bad = bad || risky(al - theta) || risky(be - theta);
  }
  if (const double tmp = -2.0 + d * d + 2.0 * (ca * cb + sa * sb + d * (sa + sb)); tmp >= 0.0) {  // LSR
    const double theta = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, std::sqrt(tmp));
    bad = bad || risky(-al + theta) || risky(-be + theta);
  }
  return bad;
}

// OMPL 1.5.2's lengths can miss the goal by a few 1e-6 rho (near-opposite headings; a goal a hair outside the
// turning circle, answered with a pure arc). The circle through the arc's start, tangent to it there, that passes
// through `goal` ends it on the goal exactly, with a radius within a relative 1e-5 of rho for such errors.
void end_arc_on(ArcSegment& arc, const Vec2& goal) {
  const double side = arc.sweep >= 0.0 ? 1.0 : -1.0;
  const Vec2 p = arc.center + arc.radius * Vec2(std::cos(arc.start_angle), std::sin(arc.start_angle));
  const Vec2 inward = (arc.center - p) / arc.radius;  // towards the centre, perpendicular to the start tangent
  const Vec2 d = goal - p;
  const double along = d.dot(inward);
  if (!(along > 0.0)) return;
  const double r = d.squaredNorm() / (2.0 * along);
  if (!(std::abs(r / arc.radius - 1.0) < 1e-4)) return;  // not a rounding error: leave it to the verifier
  const Vec2 c = p + r * inward;
  const double start = std::atan2(p.y() - c.y(), p.x() - c.x());
  double sweep = std::atan2(goal.y() - c.y(), goal.x() - c.x()) - start;
  sweep = arc.sweep + std::remainder(sweep - arc.sweep, kTwoPi);  // the same turn, give or take rounding
  // The arc's end heading moves by the change of its sweep: keep it far below the profile's 2e-5 rad corner tolerance.
  if (side * sweep < 0.0 || std::abs(sweep - arc.sweep) > 1e-5) return;
  arc.center = c, arc.radius = r, arc.start_angle = start, arc.sweep = sweep;
}

}  // namespace

DubinsWord DubinsGeometry::word(const Pose2& a, const Pose2& b) const {
  DubinsWord simple;
  if (simple_word(a, b, rho_, simple)) return simple;
  // Where OMPL would abort, ask it for both headings turned by a few microradians: the path then leaves and
  // reaches the poses with that kink (below the profile's 2e-5 rad corner tolerance), and is otherwise exact.
  Pose2 from = a, to = b;
  for (int k = 1; k <= 8 && ompl_would_assert(from, to, rho_); ++k) {
    const double turn = (k % 2 ? 1.0 : -1.0) * 1e-6 * ((k + 1) / 2);
    from.heading = a.heading + turn, to.heading = b.heading + turn;
  }
  ompl_->from->setXY(from.x, from.y);
  ompl_->from->setYaw(from.heading);
  ompl_->to->setXY(to.x, to.y);
  ompl_->to->setYaw(to.heading);
  const auto path = ompl_->space->dubins(ompl_->from.get(), ompl_->to.get());
  DubinsWord w;
  w.start_heading = from.heading;
  for (int i = 0; i < 3; ++i) {
    w.kinds[i] = static_cast<DubinsWord::Kind>(path.type_[i]);
    double normalised = path.length_[i];  // OMPL's lengths are in units of rho
    if (w.kinds[i] != DubinsWord::Straight && normalised > kTwoPi - 1e-9) normalised = std::max(0.0, normalised - kTwoPi);
    w.lengths[i] = normalised * rho_;
  }
  return w;
}

Pose2 DubinsGeometry::end_pose(const Pose2& a, const DubinsWord& w, double rho) {
  Pose2 p{a.x, a.y, w.start_heading};
  for (int i = 0; i < 3; ++i) {
    const double l = w.lengths[i];
    if (w.kinds[i] == DubinsWord::Straight) {
      p.x += l * std::cos(p.heading), p.y += l * std::sin(p.heading);
      continue;
    }
    const double turn = (w.kinds[i] == DubinsWord::Left ? 1.0 : -1.0) * l / rho;
    const double side = w.kinds[i] == DubinsWord::Left ? 1.0 : -1.0;
    const Vec2 c = turning_centre(p, side, rho);
    p.heading += turn;
    p.x = c.x() + side * rho * std::sin(p.heading), p.y = c.y() - side * rho * std::cos(p.heading);
  }
  return p;
}

std::vector<Segment> DubinsGeometry::segments(const Pose2& a, const Pose2& b, double z0, double z1) const {
  const DubinsWord w = word(a, b);
  const double total = w.length();
  std::vector<Segment> out;
  Pose2 p{a.x, a.y, w.start_heading};
  double done = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double l = w.lengths[i];
    if (l <= 1e-12) continue;
    const double za = total > 0.0 ? z0 + (z1 - z0) * done / total : z0;
    const double zb = total > 0.0 ? z0 + (z1 - z0) * (done + l) / total : z1;
    DubinsWord part;
    part.kinds = {w.kinds[i], DubinsWord::Straight, DubinsWord::Straight};
    part.lengths = {l, 0.0, 0.0};
    part.start_heading = p.heading;
    const Pose2 q = end_pose(p, part, rho_);
    if (w.kinds[i] == DubinsWord::Straight) {
      out.emplace_back(LineSegment{Vec3(p.x, p.y, za), Vec3(q.x, q.y, zb)});
    } else {
      const double side = w.kinds[i] == DubinsWord::Left ? 1.0 : -1.0;
      ArcSegment arc;
      arc.center = turning_centre(p, side, rho_);
      arc.radius = rho_;
      arc.start_angle = std::atan2(p.y - arc.center.y(), p.x - arc.center.x());
      arc.sweep = side * l / rho_;
      arc.z0 = za, arc.z1 = zb;
      out.emplace_back(arc);
    }
    p = q;
    done += l;
  }
  // The path ends exactly on the goal: one part absorbs the error - a line by moving its end, an arc by fitting its
  // circle - and the parts after it move along rigidly. The longest part goes first; an arc that cannot take the
  // error within its bounds (a short arc asked to move sideways) leaves it to the next.
  if (out.empty()) {  // a == b in the plane: straight up or down, or nothing to fly (issue #35, finding 9)
    if (z0 != z1) out.emplace_back(LineSegment{Vec3(a.x, a.y, z0), Vec3(b.x, b.y, z1)});
    return out;
  }
  std::vector<std::size_t> parts(out.size());
  for (std::size_t k = 0; k < parts.size(); ++k) parts[k] = k;
  std::sort(parts.begin(), parts.end(), [&](std::size_t x, std::size_t y) {
    return survplan::length(out[x]) > survplan::length(out[y]);
  });
  const Vec2 goal(b.x, b.y);
  for (const std::size_t j : parts) {
    const Vec3 end = end_point(out.back());
    if (std::hypot(end.x() - goal.x(), end.y() - goal.y()) < 1e-12 * std::max(1.0, rho_)) break;
    const Vec3 before = end_point(out[j]);
    const Vec2 target = goal - (end - before).head<2>();  // where part j must end for the path to end on the goal
    if (auto* line = std::get_if<LineSegment>(&out[j])) line->to = Vec3(target.x(), target.y(), line->to.z());
    if (auto* arc = std::get_if<ArcSegment>(&out[j])) end_arc_on(*arc, target);
    const Vec3 moved = end_point(out[j]) - before;
    for (std::size_t k = j + 1; k < out.size(); ++k) {
      if (auto* line = std::get_if<LineSegment>(&out[k])) line->from += moved, line->to += moved;
      if (auto* arc = std::get_if<ArcSegment>(&out[k])) arc->center += moved.head<2>();
    }
  }
  return out;
}

}  // namespace survplan
