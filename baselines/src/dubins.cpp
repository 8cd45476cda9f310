#include "survplan/baselines/dubins.hpp"

#include <cmath>

#include <fmt/format.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include "survplan/core/error.hpp"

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
    return true;
  }
  for (const double side : {1.0, -1.0}) {
    const double cx = a.x - side * rho * sa, cy = a.y + side * rho * ca;
    if (std::abs(std::hypot(b.x - cx, b.y - cy) - rho) >= tol_pos) continue;
    double phi = side * (std::atan2(b.y - cy, b.x - cx) - std::atan2(a.y - cy, a.x - cx));
    phi = std::fmod(std::fmod(phi, kTwoPi) + kTwoPi, kTwoPi);
    if (phi > kTwoPi - tol_angle) phi = 0.0;
    if (std::abs(std::remainder(b.heading - (a.heading + side * phi), kTwoPi)) >= tol_angle) continue;
    const auto kind = side > 0.0 ? DubinsWord::Left : DubinsWord::Right;
    out.kinds = {kind, DubinsWord::Straight, DubinsWord::Straight};
    out.lengths = {rho * phi, 0.0, 0.0};
    return true;
  }
  return false;
}

}  // namespace

DubinsWord DubinsGeometry::word(const Pose2& a, const Pose2& b) const {
  DubinsWord simple;
  if (simple_word(a, b, rho_, simple)) return simple;
  ompl_->from->setXY(a.x, a.y);
  ompl_->from->setYaw(a.heading);
  ompl_->to->setXY(b.x, b.y);
  ompl_->to->setYaw(b.heading);
  const auto path = ompl_->space->dubins(ompl_->from.get(), ompl_->to.get());
  DubinsWord w;
  for (int i = 0; i < 3; ++i) {
    w.kinds[i] = static_cast<DubinsWord::Kind>(path.type_[i]);
    double normalised = path.length_[i];  // OMPL's lengths are in units of rho
    if (w.kinds[i] != DubinsWord::Straight && normalised > kTwoPi - 1e-9) normalised = std::max(0.0, normalised - kTwoPi);
    w.lengths[i] = normalised * rho_;
  }
  return w;
}

Pose2 DubinsGeometry::end_pose(const Pose2& a, const DubinsWord& w, double rho) {
  Pose2 p = a;
  for (int i = 0; i < 3; ++i) {
    const double l = w.lengths[i];
    if (w.kinds[i] == DubinsWord::Straight) {
      p.x += l * std::cos(p.heading), p.y += l * std::sin(p.heading);
      continue;
    }
    const double turn = (w.kinds[i] == DubinsWord::Left ? 1.0 : -1.0) * l / rho;
    const double side = w.kinds[i] == DubinsWord::Left ? 1.0 : -1.0;
    const double cx = p.x - side * rho * std::sin(p.heading), cy = p.y + side * rho * std::cos(p.heading);
    p.heading += turn;
    p.x = cx + side * rho * std::sin(p.heading), p.y = cy - side * rho * std::cos(p.heading);
  }
  return p;
}

std::vector<Segment> DubinsGeometry::segments(const Pose2& a, const Pose2& b, double z0, double z1) const {
  const DubinsWord w = word(a, b);
  const double total = w.length();
  std::vector<Segment> out;
  Pose2 p = a;
  double done = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double l = w.lengths[i];
    if (l <= 1e-12) continue;
    const double za = total > 0.0 ? z0 + (z1 - z0) * done / total : z0;
    const double zb = total > 0.0 ? z0 + (z1 - z0) * (done + l) / total : z1;
    DubinsWord part;
    part.kinds = {w.kinds[i], DubinsWord::Straight, DubinsWord::Straight};
    part.lengths = {l, 0.0, 0.0};
    const Pose2 q = end_pose(p, part, rho_);
    if (w.kinds[i] == DubinsWord::Straight) {
      out.emplace_back(LineSegment{Vec3(p.x, p.y, za), Vec3(q.x, q.y, zb)});
    } else {
      const double side = w.kinds[i] == DubinsWord::Left ? 1.0 : -1.0;
      ArcSegment arc;
      arc.center = Vec2(p.x - side * rho_ * std::sin(p.heading), p.y + side * rho_ * std::cos(p.heading));
      arc.radius = rho_;
      arc.start_angle = std::atan2(p.y - arc.center.y(), p.x - arc.center.x());
      arc.sweep = side * l / rho_;
      arc.z0 = za, arc.z1 = zb;
      out.emplace_back(arc);
    }
    p = q;
    done += l;
  }
  return out;
}

}  // namespace survplan
