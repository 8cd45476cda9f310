#pragma once
// What one sample of a path allows (docs/tte.md, "Model"): the cap on the squared speed w and the coefficients of
// the horizontal and vertical acceleration intervals, a = alpha T + w kappa with alpha = dw/ds / 2.
//
// The one definition of the per-sample limits is `spatial_limits`. The vector loops run it as it is (no branches,
// so that they vectorise) and leave the rare samples it flags to `sample_limits`, which is the same function with
// those cases decided by branches. `planar_sample` is its specialisation at constant altitude (docs/tte.md, "The
// planar case"); tests/model/test_sample_limits.cpp holds the two to each other.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "survplan/model/limits.hpp"
#include "survplan/model/vec.hpp"

namespace survplan::profile {

// A finite stand-in for "unbounded": keeps w^2 * 0 and w * 0 free of NaN.
inline constexpr double kUnbounded = 1e150;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
// Tangent norms (m per unit parameter) below this count as vanishing: the vehicle stops there.
inline constexpr double kTinySpeed = 1e-10;

struct SampleLimits {
  double speed = 0.0;  ///< |dX/du|
  double cap = 0.0;    ///< the largest w the speed and acceleration limits allow
  double hp = 0.0, hq = 0.0, hr = 0.0;  ///< horizontal: alpha in -w hp -+ sqrt(hq - w^2 hr)
  double zp = 0.0, zq = 0.0;            ///< vertical: alpha in -w zp -+ zq
};

// What spatial_limits leaves undecided at a sample. Doubles, not an enum: the vector loop stores them next to the
// limits, lane for lane.
inline constexpr double kDecided = 0.0;  // the limits are final
inline constexpr double kAtRestOrVertical = 1.0;  // |X'| vanishes or the tangent is vertical: sample_limits decides
inline constexpr double kCoupled = 2.0;  // climbing, and the coupled bound lies below the cap (coupled_bound)

// The alpha-interval of the horizontal limit at w is -w hp -+ sqrt(hq - w^2 hr); of the vertical one -w zp -+ zq.
// g(w) = (smallest upper bound) - (largest lower bound): concave, positive at w = 0.
[[gnu::always_inline]] inline double interval_width(double w, double hp, double hq, double hr, double zp, double zq) {
  const double root = std::sqrt(std::max(0.0, hq - w * w * hr));
  return std::min(-w * hp + root, -w * zp + zq) - std::max(-w * hp - root, -w * zp - zq);
}

// The steps back of the coupled bound's closed form, a few ulps each time.
inline constexpr int kShrinkSteps = [] {
  int n = 0;
  for (double shrink = 1e-14; shrink < 1e-9; shrink *= 10.0) ++n;
  return n;
}();
inline constexpr std::array<double, kShrinkSteps> kShrink = [] {
  std::array<double, kShrinkSteps> a{};
  double shrink = 1e-14;
  for (double& x : a) x = shrink, shrink *= 10.0;
  return a;
}();

struct CoupledBound {
  double bound;   // the largest w <= cap found where both acceleration intervals intersect
  double bisect;  // 1 where rounding left g(bound) < 0: coupled_cap bisects
};

// The largest w <= cap at which the horizontal and vertical acceleration intervals still intersect, in closed
// form: the smallest positive crossing of sqrt(hq - w^2 hr) = +-w (hp - zp) - zq, then stepped back by a few ulps
// while rounding leaves it beyond g = 0. Branch-free, for the vector loops; for a sample with g(cap) < 0.
[[gnu::always_inline]] inline CoupledBound coupled_bound(double cap, double hp, double hq, double hr, double zp,
                                                         double zq) {
  const double k = hp - zp;
  const double a = hr + k * k;
  double best = cap;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    const double bq = -2.0 * sign * k * zq, c = zq * zq - hq;
    const double disc = bq * bq - 4.0 * a * c;
    const double root = std::sqrt(disc);
    const bool real = (a > 0.0) & !(disc < 0.0);
    const double r1 = (-bq - root) / (2.0 * a), r2 = (-bq + root) / (2.0 * a);
    const bool take_r1 = real & (r1 > 0.0) & (r1 < best) & (sign * r1 * k - zq >= -1e-12 * (std::abs(r1 * k) + zq));
    best = take_r1 ? r1 : best;
    const bool take_r2 = real & (r2 > 0.0) & (r2 < best) & (sign * r2 * k - zq >= -1e-12 * (std::abs(r2 * k) + zq));
    best = take_r2 ? r2 : best;
  }
  bool stepping = true;
  for (int t = 0; t < kShrinkSteps; ++t) {
    stepping = stepping & (interval_width(best, hp, hq, hr, zp, zq) < 0.0);
    best = stepping ? best * (1.0 - kShrink[t]) : best;
  }
  return {best, interval_width(best, hp, hq, hr, zp, zq) < 0.0 ? 1.0 : 0.0};
}

// The coupled 3D bound at any sample: cap itself where the intervals intersect there, else coupled_bound, polished
// by bisection where rounding needs it (g is concave with g(0) > 0, so [0, w*] is feasible).
inline double coupled_cap(double cap, double hp, double hq, double hr, double zp, double zq) {
  if (interval_width(cap, hp, hq, hr, zp, zq) >= 0.0) return cap;
  const CoupledBound b = coupled_bound(cap, hp, hq, hr, zp, zq);
  if (b.bisect == 0.0) return b.bound;
  double lo = 0.0, hi = b.bound;
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (interval_width(mid, hp, hq, hr, zp, zq) >= 0.0 ? lo : hi) = mid;
  }
  return lo;
}

// The vertical part of a sample from the unit tangent's and the curvature's z: a climbing sample (T_z != 0) gets the
// vertical interval and |v_z| <= v_vert; a level one only the vertical acceleration of a turn, w |kappa_z| <= a_vert.
struct VerticalLimits {
  double zp, zq, cap;
  bool climbing;
};
[[gnu::always_inline]] inline VerticalLimits vertical_limits(double tz, double kz, double cap, double vv2, double av) {
  const bool climbing = tz * tz > 1e-20;
  return {climbing ? kz / tz : 0.0, climbing ? av / std::abs(tz) : kInf,
          climbing ? std::min(cap, vv2 / (tz * tz)) : kz != 0.0 ? std::min(cap, av / std::abs(kz)) : cap, climbing};
}

struct SpatialSample {
  SampleLimits limits;
  double kind;  // kDecided, kAtRestOrVertical or kCoupled
};

// THE per-sample limits, from X' = (x, y, z) and X'' = (px, py, pz): the unit tangent T = X' / |X'|, the curvature
// vector kappa = (X'' - (X''.T) T) / |X'|^2, the horizontal interval (hp, hq, hr), the vertical one (zp, zq) and
// the cap: |v_xy| <= v_horiz, eq. 8 (w kappa_h <= a_horiz), and the vertical limits. `kind` says what is left.
[[gnu::always_inline]] inline SpatialSample spatial_limits(double x, double y, double z, double px, double py,
                                                           double pz, double vh2, double ah, double vv2, double av) {
  const double sp = std::sqrt(x * x + y * y + z * z);
  const double tx = x / sp, ty = y / sp, tz = z / sp;
  const double along = px * tx + py * ty + pz * tz, sp2 = sp * sp;
  const double kx = (px - along * tx) / sp2, ky = (py - along * ty) / sp2, kz = (pz - along * tz) / sp2;
  const double b2 = tx * tx + ty * ty;
  const double cross = kx * ty - ky * tx;
  const double p = (kx * tx + ky * ty) / b2, q = ah * ah / b2, r = cross * cross / (b2 * b2);
  double c = std::min(kUnbounded, vh2 / b2);
  c = cross != 0.0 ? std::min(c, ah * std::sqrt(b2) / std::abs(cross)) : c;
  const VerticalLimits v = vertical_limits(tz, kz, c, vv2, av);
  const double width = interval_width(v.cap, p, q, r, v.zp, v.zq);
  const double kind = ((sp <= kTinySpeed) | !(b2 > 1e-20)) ? kAtRestOrVertical
                      : (v.climbing & (width < 0.0))       ? kCoupled
                                                           : kDecided;
  return {{sp, v.cap, p, q, r, v.zp, v.zq}, kind};
}

// The limits at one sample from d1 = dX/du and d2 = d2X/du2: spatial_limits, with what it leaves decided here.
inline SampleLimits sample_limits(const Vec3& d1, const Vec3& d2, const VehicleLimits& limits) {
  const double ah = limits.a_horiz, vv2 = limits.v_vert * limits.v_vert, av = limits.a_vert;
  const SpatialSample s = spatial_limits(d1.x(), d1.y(), d1.z(), d2.x(), d2.y(), d2.z(),
                                         limits.v_horiz * limits.v_horiz, ah, vv2, av);
  SampleLimits out = s.limits;
  if (s.kind == kCoupled) {
    out.cap = coupled_cap(out.cap, out.hp, out.hq, out.hr, out.zp, out.zq);
  } else if (s.kind == kAtRestOrVertical) {
    if (out.speed <= kTinySpeed) return {out.speed, 0.0, 0.0, kInf, 0.0, 0.0, kInf};  // a cusp: passed at rest
    // Vertical flight: the horizontal acceleration is w |kappa_xy| alone.
    const Vec3 t = d1 / out.speed;
    const Vec3 kappa = (d2 - d2.dot(t) * t) / (out.speed * out.speed);
    out.hp = 0.0, out.hq = kInf, out.hr = 0.0;
    const double k2 = std::hypot(kappa.x(), kappa.y());
    const VerticalLimits v = vertical_limits(t.z(), kappa.z(), k2 > 0.0 ? std::min(kUnbounded, ah / k2) : kUnbounded,
                                             vv2, av);
    out.zp = v.zp, out.zq = v.zq;
    out.cap = v.climbing ? coupled_cap(v.cap, out.hp, out.hq, out.hr, out.zp, out.zq) : v.cap;
  }
  return out;
}

// The planar kernel: at constant altitude T is horizontal and kappa perpendicular to it, so hp = 0, hq = a_horiz^2,
// hr = kappa^2 = cross^2 / |X'|^6 and the cap is min(v_horiz^2, a_horiz / kappa) (eqs. 7-8). From the hodograph's
// Bernstein weights a0..a2 and its derivative's parameter t.
struct PlanarSample {
  double speed, hr, cap;
};
[[gnu::always_inline]] inline PlanarSample planar_sample(double t, double a0, double a1, double a2, double d0x,
                                                         double d0y, double d1x, double d1y, double d2x, double d2y,
                                                         double e0x, double e0y, double e1x, double e1y, double vh2,
                                                         double ah) {
  const double r1x = a0 * d0x + a1 * d1x + a2 * d2x;
  const double r1y = a0 * d0y + a1 * d1y + a2 * d2y;
  const double r2x = e0x + t * (e1x - e0x), r2y = e0y + t * (e1y - e0y);
  const double sp2 = r1x * r1x + r1y * r1y;
  const double sp = std::sqrt(sp2);
  const double cross = std::abs(r1x * r2y - r1y * r2x);
  const double sp3 = sp2 * sp;
  const bool moving = sp > kTinySpeed;
  return {sp, moving ? cross * cross / (sp3 * sp3) : 0.0,
          moving ? std::min(vh2, ah * sp3 / std::max(cross, 1e-300)) : 0.0};
}

}  // namespace survplan::profile
