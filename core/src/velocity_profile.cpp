// Time-optimal parameterisation of a path under the four limits of VehicleLimits; the model is in docs/tte.md.
#include "survplan/core/velocity_profile.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "survplan/core/error.hpp"

namespace survplan {
namespace {

// A finite stand-in for "unbounded": keeps w^2 * 0 and w * 0 free of NaN.
constexpr double kUnbounded = 1e150;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Tangent norms (m per unit parameter) below this count as vanishing: the vehicle stops there.
constexpr double kTinySpeed = 1e-10;
// Joints whose tangents differ by more than this angle [rad] are corners, where the vehicle has to stop. A smaller
// kink changes the velocity's direction by at most 2e-5 v, e.g. 1e-4 m/s at 5 m/s.
constexpr double kG1Tolerance = 2e-5;
// A dip of |dX/du| between two samples below this share of both samples' values is treated as a near-cusp.
constexpr double kCuspRatio = 0.9;
// ... and the samples that far on either side of the dip's interval get the sharpest point's bound.
constexpr std::size_t kCuspReach = 2;
// Refinement of near-cusp curves: samples across the dip's width.
constexpr double kCuspSamples = 8.0;

// The alpha-interval of the horizontal limit at w is -w hp -+ sqrt(hq - w^2 hr); of the vertical one -w zp -+ zq.
// g(w) = (smallest upper bound) - (largest lower bound): concave, positive at w = 0.
double interval_width(double w, double hp, double hq, double hr, double zp, double zq) {
  const double root = std::sqrt(std::max(0.0, hq - w * w * hr));
  return std::min(-w * hp + root, -w * zp + zq) - std::max(-w * hp - root, -w * zp - zq);
}

// Largest w <= cap at which the horizontal and vertical acceleration intervals still intersect (the coupled
// 3D bound): the smallest positive root of g, from the two closed-form crossings, polished by bisection.
double coupled_cap(double cap, double hp, double hq, double hr, double zp, double zq) {
  if (interval_width(cap, hp, hq, hr, zp, zq) >= 0.0) return cap;
  const double k = hp - zp;
  const double a = hr + k * k;
  double best = cap;
  if (a > 0.0) {
    for (const double sign : {1.0, -1.0}) {  // sqrt(hq - w^2 hr) = sign * w * k - zq
      const double bq = -2.0 * sign * k * zq, c = zq * zq - hq;
      const double disc = bq * bq - 4.0 * a * c;
      if (disc < 0.0) continue;
      const double s = std::sqrt(disc);
      for (const double r : {(-bq - s) / (2.0 * a), (-bq + s) / (2.0 * a)}) {
        if (r > 0.0 && r < best && sign * r * k - zq >= -1e-12 * (std::abs(r * k) + zq)) best = r;
      }
    }
  }
  // The closed-form root may land a rounding error beyond g = 0: step back by a few ulps first.
  for (double shrink = 1e-14; shrink < 1e-9 && interval_width(best, hp, hq, hr, zp, zq) < 0.0; shrink *= 10.0) {
    best *= 1.0 - shrink;
  }
  if (interval_width(best, hp, hq, hr, zp, zq) < 0.0) {  // g is concave with g(0) > 0: [0, w*] is feasible
    double lo = 0.0, hi = best;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (interval_width(mid, hp, hq, hr, zp, zq) >= 0.0 ? lo : hi) = mid;
    }
    best = lo;
  }
  return best;
}

double boundary_w(double speed) { return std::isinf(speed) ? kUnbounded : speed * speed; }

bool is_g1(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (na <= kTinySpeed || nb <= kTinySpeed) return false;
  return a.dot(b) > 0.0 && a.cross(b).norm() <= kG1Tolerance * na * nb;
}

// What one sample allows (docs/tte.md): a = alpha T + w kappa with alpha = dw/ds / 2, the horizontal limit
// alpha in -w hp -+ sqrt(hq - w^2 hr), the vertical one alpha in -w zp -+ zq, and w <= cap.
struct SampleLimits {
  double speed = 0.0;  ///< |dX/du|
  double cap = 0.0, hp = 0.0, hq = 0.0, hr = 0.0, zp = 0.0, zq = 0.0;
};

// The limits at one sample from d1 = dX/du and d2 = d2X/du2, through the unit tangent T = d1 / |d1| and the
// curvature vector kappa = (d2 - (d2.T) T) / |d1|^2 (docs/tte.md, "Limits at a sample").
SampleLimits sample_limits(const Vec3& d1, const Vec3& d2, const VehicleLimits& limits) {
  const double ah = limits.a_horiz, av = limits.a_vert;
  SampleLimits out;
  const double speed = d1.norm();
  out.speed = speed;
  if (speed <= kTinySpeed) {  // a cusp of the parameterisation: pass it at rest
    out.cap = 0.0, out.hp = 0.0, out.hq = kInf, out.hr = 0.0, out.zp = 0.0, out.zq = kInf;
    return out;
  }
  const Vec3 t = d1 / speed;
  const Vec3 kappa = (d2 - d2.dot(t) * t) / (speed * speed);
  const double b2 = t.x() * t.x() + t.y() * t.y();
  double cap = kUnbounded;
  if (b2 > 1e-20) {
    const double cross = kappa.x() * t.y() - kappa.y() * t.x();
    out.hp = (kappa.x() * t.x() + kappa.y() * t.y()) / b2;
    out.hq = ah * ah / b2;
    out.hr = cross * cross / (b2 * b2);
    cap = std::min(cap, limits.v_horiz * limits.v_horiz / b2);  // |v_xy| <= v_horiz
    if (cross != 0.0) cap = std::min(cap, ah * std::sqrt(b2) / std::abs(cross));  // eq. 8: w kappa_h <= a_horiz
  } else {  // vertical flight: the horizontal acceleration is w |kappa_xy| alone
    out.hp = 0.0, out.hq = kInf, out.hr = 0.0;
    const double k2 = std::hypot(kappa.x(), kappa.y());
    if (k2 > 0.0) cap = std::min(cap, ah / k2);
  }
  if (t.z() * t.z() > 1e-20) {
    out.zp = kappa.z() / t.z(), out.zq = av / std::abs(t.z());
    cap = std::min(cap, limits.v_vert * limits.v_vert / (t.z() * t.z()));  // |v_z| <= v_vert
    cap = coupled_cap(cap, out.hp, out.hq, out.hr, out.zp, out.zq);      // |a_xy| and |a_z| at once
  } else {
    out.zp = 0.0, out.zq = kInf;
    if (kappa.z() != 0.0) cap = std::min(cap, av / std::abs(kappa.z()));  // the vertical acceleration of a turn
  }
  out.cap = cap;
  return out;
}

// The Bernstein coefficients of a cubic's first derivative (d0, d1, d2: dX/du = sum of d_i times the quadratic
// basis) and of its second (e0, e1: linear), from which every sample's derivatives are formed.
struct Hodograph {
  Vec3 d0, d1, d2, e0, e1;
};
[[gnu::always_inline]] inline Hodograph hodograph(const CubicBezier& curve) {
  Hodograph h;
  h.d0 = 3.0 * (curve.b[1] - curve.b[0]), h.d1 = 3.0 * (curve.b[2] - curve.b[1]);
  h.d2 = 3.0 * (curve.b[3] - curve.b[2]);
  h.e0 = 2.0 * (h.d1 - h.d0), h.e1 = 2.0 * (h.d2 - h.d1);
  return h;
}

// The Bernstein weights of a refined curve's k + 1 samples, u_j = j / k (in 2D j * (1 / k), as the planar lanes
// form them), into `to`: u, then the three weights, k + 1 each.
void refined_weights(std::size_t k, bool planar, double* to) {
  const std::size_t count = k + 1;
  const double inv_k = 1.0 / static_cast<double>(k);
  for (std::size_t j = 0; j <= k; ++j) {
    const double t = planar ? static_cast<double>(j) * inv_k : static_cast<double>(j) / static_cast<double>(k);
    const double u = 1.0 - t;
    to[j] = t, to[count + j] = u * u, to[2 * count + j] = 2.0 * u * t, to[3 * count + j] = t * t;
  }
}

// The cusp guard for what refinement leaves: where |dX/du| dips well below both samples around it, the samples
// near the dip get the cap of its sharpest point, so that the intervals around it honour it too. speed(j) and
// cap(j) address sample j of the curve's k intervals, in the one-path layout or a lane's.
template <class SpeedAt, class CapAt>
[[gnu::always_inline]] inline void guard_cusps(const CubicBezier& curve, const CuspDips& dips, std::size_t k,
                                               const VehicleLimits& limits, SpeedAt&& speed, CapAt&& cap) {
  for (int d = 0; d < dips.count; ++d) {
    const auto j = std::min(static_cast<std::size_t>(dips.tau[d] * static_cast<double>(k)), k - 1);
    if (dips.speed[d] >= kCuspRatio * std::min(speed(j), speed(j + 1))) continue;
    const double sharp = sample_limits(curve.derivative(dips.tau[d]), curve.derivative2(dips.tau[d]), limits).cap;
    for (std::size_t q = j >= kCuspReach ? j - kCuspReach : 0; q <= std::min(k, j + 1 + kCuspReach); ++q) {
      cap(q) = std::min(cap(q), sharp);
    }
  }
}

// The planar kernels (docs/tte.md, "The planar case"), shared by the one-path passes and the SIMD lanes so that
// both compute the same numbers bit for bit. At constant altitude T is horizontal and kappa perpendicular to it:
// hp = 0, hq = a_horiz^2, hr = kappa^2 = cross^2 / |X'|^6 and the cap is min(v_horiz^2, a_horiz / kappa).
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
  return {sp, moving ? cross * cross / (sp3 * sp3) : 0.0, moving ? std::min(vh2, ah * sp3 / std::max(cross, 1e-300)) : 0.0};
}

// One planar interval from the speeds and hr at its two samples: ds, c = 1 / (2 ds), and K = hr + c^2 at the far
// end (accelerating) and at the near end (braking), as K a_horiz^2 and 1 / K.
struct PlanarInterval {
  double ds, c, fkq, fkinv, bkq, bkinv;
};
[[gnu::always_inline]] inline PlanarInterval planar_interval(double half_du, double speed0, double speed1, double hr0,
                                                             double hr1, double ah2) {
  const double d = std::max(half_du * (speed0 + speed1), 1e-300);
  const double c = 0.5 / d;
  const double kf = hr1 + c * c, kb = hr0 + c * c;
  return {d, c, kf * ah2, 1.0 / kf, kb * ah2, 1.0 / kb};
}

// Largest w_i that brakes to wn over a planar interval; largest w_i+1 reached from wi (docs/tte.md, "Both ends").
// `root` is eq. 9: the tangential acceleration the radial one leaves, a_tan^2 = a_horiz^2 - w^2 kappa_h^2 (w = v^2).
[[gnu::always_inline]] inline double planar_brake(double wn, double c, double ds, double hr0, double hr1, double bkq,
                                                  double bkinv, double ah2) {
  const double root = std::sqrt(std::max(0.0, ah2 - wn * wn * hr1));
  const double at_start = (wn * c * c + std::sqrt(std::max(0.0, bkq - hr0 * c * c * wn * wn))) * bkinv;
  return std::min(wn + 2.0 * ds * root, at_start);
}
[[gnu::always_inline]] inline double planar_accelerate(double wi, double c, double ds, double hr0, double hr1,
                                                       double fkq, double fkinv, double ah2) {
  const double root = std::sqrt(std::max(0.0, ah2 - wi * wi * hr0));
  const double at_end = (wi * c * c + std::sqrt(std::max(0.0, fkq - hr1 * c * c * wi * wi))) * fkinv;
  return std::min(wi + 2.0 * ds * root, at_end);
}

// The same for any path (docs/tte.md, "Both ends"): the horizontal and the vertical limit at both samples.
[[gnu::always_inline]] inline double spatial_brake(double wn, double c, double ds, double hp0, double hp1, double hq1,
                                                   double hr0, double hr1, double zp1, double zq0, double zq1,
                                                   double bkq, double bkinv, double bzinv) {
  const double root = std::sqrt(std::max(0.0, hq1 - wn * wn * hr1));
  const double lo = std::max(-wn * hp1 - root, -wn * zp1 - zq1);
  const double at_start_h = (wn * c * (c - hp0) + std::sqrt(std::max(0.0, bkq - hr0 * c * c * wn * wn))) * bkinv;
  const double at_start_z = (wn * c + zq0) * bzinv;
  return std::min(std::min(wn - 2.0 * ds * lo, at_start_h), at_start_z);
}
[[gnu::always_inline]] inline double spatial_accelerate(double wi, double c, double ds, double hp0, double hp1,
                                                        double hq0, double hr0, double hr1, double zp0, double zq0,
                                                        double zq1, double fkq, double fkinv, double fzinv) {
  const double root = std::sqrt(std::max(0.0, hq0 - wi * wi * hr0));
  const double hi = std::min(-wi * hp0 + root, -wi * zp0 + zq0);
  const double at_end_h = (wi * c * (c + hp1) + std::sqrt(std::max(0.0, fkq - hr1 * c * c * wi * wi))) * fkinv;
  const double at_end_z = (wi * c + zq1) * fzinv;
  return std::min(std::min(wi + 2.0 * ds * hi, at_end_h), at_end_z);
}

}  // namespace

namespace detail {
struct PathJob {
  std::size_t lo = 0, hi = 0;  // samples or intervals [lo, hi)
  double d0x = 0, d0y = 0, d0z = 0, d1x = 0, d1y = 0, d1z = 0, d2x = 0, d2y = 0, d2z = 0;  // hodograph
  double e0x = 0, e0y = 0, e0z = 0, e1x = 0, e1y = 0, e1z = 0;
  const double *tau = nullptr, *a0 = nullptr, *a1 = nullptr, *a2 = nullptr;  // Bernstein weights per sample
  double vh2 = 0, ah = 0, ah2 = 0, vv2 = 0, av = 0, half_du = 0;
  double *cap = nullptr, *hp = nullptr, *hq = nullptr, *hr = nullptr, *zp = nullptr, *zq = nullptr,
         *speed = nullptr, *special = nullptr;
  double *ds = nullptr, *c = nullptr, *fkq = nullptr, *fkinv = nullptr, *fzinv = nullptr, *bkq = nullptr,
         *bkinv = nullptr, *bzinv = nullptr;
  double *w = nullptr, *ahead = nullptr, *root = nullptr;
  const double* coupled_in = nullptr;  // path_coupled_caps' packed samples and results
  double* coupled_out = nullptr;
};
}  // namespace detail

namespace {

using detail::PathJob;

// The one-path planar profile's loops whose iterations are independent, compiled for each instruction set of the
// lanes and chosen with them (simd_engine()); the same kernels, so the same bits on every instruction set.
enum class PathLoop {
  kSamples, kIntervals, kBrakeAhead, kAccelerateAhead,              // planar
  kSamples3d, kCoupledCaps, kIntervals3d, kBrakeAhead3d, kAccelerateAhead3d,  // any path
  kRoots, kIntervalTimes
};

// The interval coefficients of samples lo..hi in a layout of L lanes (1: the one-path profile).
template <std::size_t L>
[[gnu::always_inline]] inline void lane_intervals(std::size_t lo, std::size_t hi, double half_du, double ah2,
                                                  const double* __restrict speed, const double* __restrict hr,
                                                  double* __restrict ds, double* __restrict cc, double* __restrict fkq,
                                                  double* __restrict fkinv, double* __restrict bkq,
                                                  double* __restrict bkinv) {
  for (std::size_t a = lo; a < hi; ++a) {
    const PlanarInterval v = planar_interval(half_du, speed[a], speed[a + L], hr[a], hr[a + L], ah2);
    ds[a] = v.ds, cc[a] = v.c, fkq[a] = v.fkq, fkinv[a] = v.fkinv, bkq[a] = v.bkq, bkinv[a] = v.bkinv;
  }
}

// The one-path loops as functions of restrict pointers, so that the compiler vectorises them.
[[gnu::always_inline]] inline void path_samples(std::size_t count, const PathJob& h, const double* __restrict tau,
                                                const double* __restrict a0, const double* __restrict a1,
                                                const double* __restrict a2, double* __restrict speed,
                                                double* __restrict hr, double* __restrict cap) {
  const double d0x = h.d0x, d0y = h.d0y, d1x = h.d1x, d1y = h.d1y, d2x = h.d2x, d2y = h.d2y, e0x = h.e0x,
               e0y = h.e0y, e1x = h.e1x, e1y = h.e1y, vh2 = h.vh2, ah = h.ah;
  for (std::size_t j = 0; j < count; ++j) {
    const PlanarSample v =
        planar_sample(tau[j], a0[j], a1[j], a2[j], d0x, d0y, d1x, d1y, d2x, d2y, e0x, e0y, e1x, e1y, vh2, ah);
    speed[j] = v.speed, hr[j] = v.hr, cap[j] = v.cap;
  }
}
// A planar pass's steps computed ahead of its chain, in a layout of L lanes (1: the one-path profile): braking to each
// next sample's cap (from = cap), or accelerating from each sample's w (from = w).
template <bool Brake, std::size_t L>
[[gnu::always_inline]] inline void lane_ahead(std::size_t lo, std::size_t hi, double ah2, const double* __restrict from,
                                              const double* __restrict cc, const double* __restrict ds,
                                              const double* __restrict hr, const double* __restrict kq,
                                              const double* __restrict kinv, double* __restrict ahead) {
  for (std::size_t i = lo; i < hi; ++i) {
    ahead[i] = Brake ? planar_brake(from[i + L], cc[i], ds[i], hr[i], hr[i + L], kq[i], kinv[i], ah2)
                     : planar_accelerate(from[i], cc[i], ds[i], hr[i], hr[i + L], kq[i], kinv[i], ah2);
  }
}
[[gnu::always_inline]] inline void path_roots(std::size_t lo, std::size_t hi, const double* __restrict w,
                                              double* __restrict root) {
  for (std::size_t i = lo; i < hi; ++i) root[i] = std::sqrt(w[i]);
}
// Each interval's time, 2 ds / (v_i + v_i+1).
[[gnu::always_inline]] inline void path_interval_times(std::size_t lo, std::size_t hi, const double* __restrict root,
                                                       const double* __restrict ds, double* __restrict dt) {
  for (std::size_t i = lo; i < hi; ++i) {
    const double v = root[i] + root[i + 1];
    dt[i] = v > 0.0 ? 2.0 * ds[i] / v : 0.0;
  }
}

// One sample of any path from the hodograph's Bernstein weights (a0..a2) and its derivative's (t): sample_limits'
// arithmetic, operation for operation, for the common sample; `special` is 1 where sample_limits' branches decide
// (at rest, vertical flight), 2 where the coupled horizontal/vertical bound lies below the cap (bitwise logic: no
// branches, so that the loops vectorise).
struct SpatialSample {
  double speed, cap, hp, hq, hr, zp, zq, special;
};
[[gnu::always_inline]] inline SpatialSample spatial_sample(double t, double a0, double a1, double a2, double d0x,
                                                           double d0y, double d0z, double d1x, double d1y,
                                                           double d1z, double d2x, double d2y, double d2z,
                                                           double e0x, double e0y, double e0z, double e1x,
                                                           double e1y, double e1z, double vh2, double ah, double vv2,
                                                           double av) {
  const double u = 1.0 - t;
  const double x = a0 * d0x + a1 * d1x + a2 * d2x, y = a0 * d0y + a1 * d1y + a2 * d2y,
               z = a0 * d0z + a1 * d1z + a2 * d2z;
  const double px = u * e0x + t * e1x, py = u * e0y + t * e1y, pz = u * e0z + t * e1z;
  const double sp = std::sqrt(x * x + y * y + z * z);
  const double tx = x / sp, ty = y / sp, tz = z / sp;
  const double along = px * tx + py * ty + pz * tz, sp2 = sp * sp;
  const double kx = (px - along * tx) / sp2, ky = (py - along * ty) / sp2, kz = (pz - along * tz) / sp2;
  const double b2 = tx * tx + ty * ty;
  const double cross = kx * ty - ky * tx;
  const double p = (kx * tx + ky * ty) / b2, q = ah * ah / b2, r = cross * cross / (b2 * b2);
  double c = std::min(kUnbounded, vh2 / b2);
  c = cross != 0.0 ? std::min(c, ah * std::sqrt(b2) / std::abs(cross)) : c;
  const bool vertical = tz * tz > 1e-20;
  const double zpj = vertical ? kz / tz : 0.0, zqj = vertical ? av / std::abs(tz) : kInf;
  c = vertical ? std::min(c, vv2 / (tz * tz)) : kz != 0.0 ? std::min(c, av / std::abs(kz)) : c;
  const double width = interval_width(c, p, q, r, zpj, zqj);
  const double special = ((sp <= kTinySpeed) | !(b2 > 1e-20)) ? 1.0 : ((vertical & (width < 0.0)) ? 2.0 : 0.0);
  return {sp, c, p, q, r, zpj, zqj, special};
}
[[gnu::always_inline]] inline void path_samples_3d(std::size_t count, const PathJob& h, const double* __restrict tau,
                                                   const double* __restrict a0, const double* __restrict a1,
                                                   const double* __restrict a2, double* __restrict speed,
                                                   double* __restrict cap, double* __restrict hp,
                                                   double* __restrict hq, double* __restrict hr,
                                                   double* __restrict zp, double* __restrict zq,
                                                   double* __restrict special) {
  const double d0x = h.d0x, d0y = h.d0y, d0z = h.d0z, d1x = h.d1x, d1y = h.d1y, d1z = h.d1z, d2x = h.d2x,
               d2y = h.d2y, d2z = h.d2z, e0x = h.e0x, e0y = h.e0y, e0z = h.e0z, e1x = h.e1x, e1y = h.e1y,
               e1z = h.e1z, vh2 = h.vh2, ah = h.ah, vv2 = h.vv2, av = h.av;
  for (std::size_t j = 0; j < count; ++j) {
    const SpatialSample v = spatial_sample(tau[j], a0[j], a1[j], a2[j], d0x, d0y, d0z, d1x, d1y, d1z, d2x, d2y, d2z,
                                           e0x, e0y, e0z, e1x, e1y, e1z, vh2, ah, vv2, av);
    speed[j] = v.speed, cap[j] = v.cap, hp[j] = v.hp, hq[j] = v.hq, hr[j] = v.hr, zp[j] = v.zp, zq[j] = v.zq;
    special[j] = v.special;
  }
}
// coupled_cap's closed form and its step back by a few ulps, operation for operation, on packed samples (in: count
// each of cap, hp, hq, hr, zp, zq, all with interval_width(cap) < 0); out: count bounds, then count flags, 1 where
// the bound still needs the bisection (sample_limits then redoes the sample).
constexpr int kShrinkSteps = [] {
  int n = 0;
  for (double shrink = 1e-14; shrink < 1e-9; shrink *= 10.0) ++n;
  return n;
}();
constexpr std::array<double, kShrinkSteps> kShrink = [] {
  std::array<double, kShrinkSteps> a{};
  double shrink = 1e-14;
  for (double& x : a) x = shrink, shrink *= 10.0;
  return a;
}();
struct CoupledBound {
  double bound, bisect;  // bisect: 1 where the bound still needs the bisection
};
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
[[gnu::always_inline]] inline void path_coupled_caps(std::size_t count, const double* __restrict in,
                                                     double* __restrict out) {
  for (std::size_t q = 0; q < count; ++q) {
    const CoupledBound b = coupled_bound(in[q], in[count + q], in[2 * count + q], in[3 * count + q],
                                         in[4 * count + q], in[5 * count + q]);
    out[q] = b.bound, out[count + q] = b.bisect;
  }
}

// set_intervals' coefficients of any path, for intervals lo..hi: the largest w_next with (w_next - w) / (2 ds)
// within the horizontal limit at the other sample is (w c k + sqrt(K hq - hr c^2 w^2)) / K with K = hr + k^2,
// k = c +- hp (docs/tte.md, "Both ends"), never binding for k <= 0 or an unbounded hq; the vertical one likewise.
template <std::size_t L>
[[gnu::always_inline]] inline void lane_intervals_3d(std::size_t lo, std::size_t hi, double half_du,
                                                     const double* __restrict speed, const double* __restrict hp,
                                                     const double* __restrict hq, const double* __restrict hr,
                                                     const double* __restrict zp, const double* __restrict zq,
                                                     double* __restrict ds, double* __restrict cc,
                                                     double* __restrict fkq, double* __restrict fkinv,
                                                     double* __restrict fzinv, double* __restrict bkq,
                                                     double* __restrict bkinv, double* __restrict bzinv) {
  for (std::size_t i = lo; i < hi; ++i) {
    const double d = std::max(half_du * (speed[i] + speed[i + L]), 1e-300);
    const double c = 0.5 / d;
    ds[i] = d, cc[i] = c;
    const double kf = c + hp[i + L], kb = c - hp[i];
    const bool free_f = (kf <= 0.0) | (hq[i + L] == kInf), free_b = (kb <= 0.0) | (hq[i] == kInf);
    const double big_f = hr[i + L] + kf * kf, big_b = hr[i] + kb * kb;
    fkq[i] = free_f ? kInf : big_f * hq[i + L], fkinv[i] = free_f ? 1.0 : 1.0 / big_f;
    bkq[i] = free_b ? kInf : big_b * hq[i], bkinv[i] = free_b ? 1.0 : 1.0 / big_b;
    fzinv[i] = ((zq[i + L] == kInf) | (c + zp[i + L] <= 0.0)) ? kInf : 1.0 / (c + zp[i + L]);
    bzinv[i] = ((zq[i] == kInf) | (c - zp[i] <= 0.0)) ? kInf : 1.0 / (c - zp[i]);
  }
}
template <bool Brake, std::size_t L>
[[gnu::always_inline]] inline void lane_ahead_3d(std::size_t lo, std::size_t hi, const double* __restrict from,
                                                 const double* __restrict cc, const double* __restrict ds,
                                                 const double* __restrict hp, const double* __restrict hq,
                                                 const double* __restrict hr, const double* __restrict zp,
                                                 const double* __restrict zq, const double* __restrict kq,
                                                 const double* __restrict kinv, const double* __restrict zinv,
                                                 double* __restrict ahead) {
  for (std::size_t i = lo; i < hi; ++i) {
    ahead[i] = Brake ? spatial_brake(from[i + L], cc[i], ds[i], hp[i], hp[i + L], hq[i + L], hr[i], hr[i + L],
                                     zp[i + L], zq[i], zq[i + L], kq[i], kinv[i], zinv[i])
                     : spatial_accelerate(from[i], cc[i], ds[i], hp[i], hp[i + L], hq[i], hr[i], hr[i + L], zp[i],
                                          zq[i], zq[i + L], kq[i], kinv[i], zinv[i]);
  }
}

template <PathLoop Loop>
[[gnu::always_inline]] inline void path_loop(const PathJob& j) {
  if constexpr (Loop == PathLoop::kSamples) {  // samples lo..hi of one curve; the weights indexed from 0
    path_samples(j.hi - j.lo, j, j.tau, j.a0, j.a1, j.a2, j.speed + j.lo, j.hr + j.lo, j.cap + j.lo);
  } else if constexpr (Loop == PathLoop::kIntervals) {  // the lanes' loop, one lane
    lane_intervals<1>(j.lo, j.hi, j.half_du, j.ah2, j.speed, j.hr, j.ds, j.c, j.fkq, j.fkinv, j.bkq, j.bkinv);
  } else if constexpr (Loop == PathLoop::kBrakeAhead) {
    lane_ahead<true, 1>(j.lo, j.hi, j.ah2, j.cap, j.c, j.ds, j.hr, j.bkq, j.bkinv, j.ahead);
  } else if constexpr (Loop == PathLoop::kAccelerateAhead) {
    lane_ahead<false, 1>(j.lo, j.hi, j.ah2, j.w, j.c, j.ds, j.hr, j.fkq, j.fkinv, j.ahead);
  } else if constexpr (Loop == PathLoop::kSamples3d) {
    path_samples_3d(j.hi - j.lo, j, j.tau, j.a0, j.a1, j.a2, j.speed + j.lo, j.cap + j.lo, j.hp + j.lo, j.hq + j.lo,
                    j.hr + j.lo, j.zp + j.lo, j.zq + j.lo, j.special + j.lo);
  } else if constexpr (Loop == PathLoop::kCoupledCaps) {
    path_coupled_caps(j.hi - j.lo, j.coupled_in, j.coupled_out);
  } else if constexpr (Loop == PathLoop::kIntervals3d) {
    lane_intervals_3d<1>(j.lo, j.hi, j.half_du, j.speed, j.hp, j.hq, j.hr, j.zp, j.zq, j.ds, j.c, j.fkq, j.fkinv,
                      j.fzinv, j.bkq, j.bkinv, j.bzinv);
  } else if constexpr (Loop == PathLoop::kBrakeAhead3d) {
    lane_ahead_3d<true, 1>(j.lo, j.hi, j.cap, j.c, j.ds, j.hp, j.hq, j.hr, j.zp, j.zq, j.bkq, j.bkinv, j.bzinv, j.ahead);
  } else if constexpr (Loop == PathLoop::kAccelerateAhead3d) {
    lane_ahead_3d<false, 1>(j.lo, j.hi, j.w, j.c, j.ds, j.hp, j.hq, j.hr, j.zp, j.zq, j.fkq, j.fkinv, j.fzinv, j.ahead);
  } else if constexpr (Loop == PathLoop::kRoots) {
    path_roots(j.lo, j.hi, j.w, j.root);
  } else {  // into ahead
    path_interval_times(j.lo, j.hi, j.root, j.ds, j.ahead);
  }
}

template <PathLoop Loop>
[[gnu::always_inline]] inline void path_loops(PathLoop loop, const PathJob& job) {
  if (loop == Loop) path_loop<Loop>(job);
  if constexpr (Loop != PathLoop::kIntervalTimes) {
    if (loop != Loop) path_loops<static_cast<PathLoop>(static_cast<int>(Loop) + 1)>(loop, job);
  }
}

struct LaneJob;
struct SimdEngine {
  void (*lanes)(const LaneJob&);   // eight lanes of planar windows
  void (*lanes4)(const LaneJob&);  // four
  void (*lanes3d)(const LaneJob&);   // eight of any windows
  void (*lanes3d_4)(const LaneJob&);
  void (*path)(PathLoop, const PathJob&);
  const char* isa;
};
const SimdEngine& simd_engine();

}  // namespace

VelocityProfiler::VelocityProfiler(const VehicleLimits& limits, const ProfileOptions& options)
    : limits_(limits), options_(options) {
  limits_.validate();
  if (options_.samples_per_segment < 2 || options_.samples_per_segment > 1'000'000) {
    throw InputError("samples per segment must be between 2 and 1000000, got " +
                     std::to_string(options_.samples_per_segment));
  }
  if (options_.max_refinement < 1 || options_.max_refinement > 4096) {
    throw InputError("maximal refinement must be between 1 and 4096, got " + std::to_string(options_.max_refinement));
  }
  const auto k = static_cast<std::size_t>(options_.samples_per_segment);
  w0_.resize(k + 1), w1_.resize(k + 1), w2_.resize(k + 1), tau_.resize(k + 1);
  for (std::size_t j = 0; j <= k; ++j) {
    const double t = static_cast<double>(j) / static_cast<double>(k), s = 1.0 - t;
    tau_[j] = t, w0_[j] = s * s, w1_[j] = 2.0 * s * t, w2_[j] = t * t;
  }
}

void VelocityProfiler::resize(std::size_t n, std::size_t segments) {
  if (cap_.size() < n) {
    for (auto* v : {&cap_, &hp_, &hq_, &hr_, &zp_, &zq_, &speed_, &ds_, &c_, &fkq_, &fkinv_, &fzinv_, &bkq_, &bkinv_,
                    &bzinv_, &w_, &ahead_, &root_, &special_})
      v->resize(n);
  }
  if (tangent_.size() < 2 * segments) tangent_.resize(2 * segments);
}

void VelocityProfiler::set_sample(std::size_t i, const Vec3& d1, const Vec3& d2) {
  const SampleLimits s = sample_limits(d1, d2, limits_);
  speed_[i] = s.speed, cap_[i] = s.cap, hp_[i] = s.hp, hq_[i] = s.hq, hr_[i] = s.hr, zp_[i] = s.zp, zq_[i] = s.zq;
}

PathJob VelocityProfiler::path_job() {
  PathJob job;
  job.vh2 = limits_.v_horiz * limits_.v_horiz, job.ah = limits_.a_horiz, job.ah2 = limits_.a_horiz * limits_.a_horiz;
  job.vv2 = limits_.v_vert * limits_.v_vert, job.av = limits_.a_vert;
  job.cap = cap_.data(), job.hp = hp_.data(), job.hq = hq_.data(), job.hr = hr_.data(), job.zp = zp_.data();
  job.zq = zq_.data(), job.speed = speed_.data(), job.special = special_.data();
  job.ds = ds_.data(), job.c = c_.data(), job.fkq = fkq_.data(), job.fkinv = fkinv_.data(), job.fzinv = fzinv_.data();
  job.bkq = bkq_.data(), job.bkinv = bkinv_.data(), job.bzinv = bzinv_.data();
  job.w = w_.data(), job.ahead = ahead_.data(), job.root = root_.data();
  return job;
}

// Intervals of one segment (samples first..first+count): arc length by the trapezoid rule on |dX/du|, c = 1/(2 ds),
// and the coefficients of the limits at the far ends of each interval (docs/tte.md, "Both ends").
void VelocityProfiler::set_intervals(std::size_t first, std::size_t count, bool planar) {
  PathJob job = path_job();
  job.lo = first, job.hi = first + count, job.half_du = 0.5 / static_cast<double>(count);
  // Planar: hp = 0, so K = hr + c^2 on both sides and hq = a_horiz^2.
  simd_engine().path(planar ? PathLoop::kIntervals : PathLoop::kIntervals3d, job);
}

// The interior local minima of |dX/du| of a cubic (its "dips"): the hodograph D(u) = P + Q u + R u^2 is quadratic,
// so (D . D')(u) = 2 R.R u^3 + 3 Q.R u^2 + (Q.Q + 2 P.R) u + P.Q is a cubic; its roots where it rises through zero
// are the minima. They are isolated between the cubic's critical points and polished by safeguarded Newton steps.
// At most two.
CuspDips find_dips(const CubicBezier& curve) {
  const Vec3 p = 3.0 * (curve.b[1] - curve.b[0]);
  const Vec3 q = 6.0 * (curve.b[2] - 2.0 * curve.b[1] + curve.b[0]);
  const Vec3 r = 3.0 * (curve.b[3] - 3.0 * curve.b[2] + 3.0 * curve.b[1] - curve.b[0]);
  const double a = 2.0 * r.dot(r), b = 3.0 * q.dot(r), c = q.dot(q) + 2.0 * p.dot(r), d = p.dot(q);
  auto f = [&](double u) { return ((a * u + b) * u + c) * u + d; };
  double breaks[4] = {0.0, 0.0, 0.0, 1.0};
  int nb = 1;
  // Critical points of f: 3a u^2 + 2b u + c = 0.
  const double qa = 3.0 * a, qb = 2.0 * b;
  if (std::abs(qa) > 1e-300) {
    const double disc = qb * qb - 4.0 * qa * c;
    if (disc > 0.0) {
      const double sq = std::sqrt(disc);
      double r1 = (-qb - sq) / (2.0 * qa), r2 = (-qb + sq) / (2.0 * qa);
      if (r1 > r2) std::swap(r1, r2);
      for (const double rr : {r1, r2})
        if (rr > 0.0 && rr < 1.0) breaks[nb++] = rr;
    }
  } else if (qb != 0.0) {
    const double rr = -c / qb;
    if (rr > 0.0 && rr < 1.0) breaks[nb++] = rr;
  }
  breaks[nb++] = 1.0;
  CuspDips dips;
  for (int k = 0; k + 1 < nb; ++k) {
    double lo = breaks[k], hi = breaks[k + 1];
    if (!(f(lo) < 0.0 && f(hi) > 0.0)) continue;  // f rises through zero only here: a minimum of |D|
    // f rises monotonically here: Newton steps from the middle, kept inside the shrinking bracket (a bisection
    // where a step would leave it), until a step is below 1e-12 in u, far finer than any sample spacing.
    double u = 0.5 * (lo + hi);
    for (int it = 0; it < 60; ++it) {
      const double fu = f(u);
      (fu < 0.0 ? lo : hi) = u;
      const double slope = (qa * u + qb) * u + c;
      double next = slope > 0.0 ? u - fu / slope : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const double moved = std::abs(next - u);
      u = next;
      if (moved < 1e-12 || hi - lo < 1e-12) break;
    }
    if (dips.count < 2) dips.tau[dips.count] = u, dips.speed[dips.count] = curve.derivative(u).norm(), ++dips.count;
  }
  return dips;
}

// Intervals for a curve: the default, or more where |dX/du| dips so sharply between samples (a near-cusp) that the
// curvature peak would fall between them. Near a dip |dX/du|^2 ~ m^2 + |X''|^2 (u - u*)^2, so the peak is about
// m / |X''| wide in u; the sharpest gets at least kCuspSamples samples, up to max_refinement times the default.
std::size_t VelocityProfiler::intervals_for(const CubicBezier& curve, CuspDips& dips) const {
  const std::size_t k = static_cast<std::size_t>(options_.samples_per_segment);
  dips = find_dips(curve);
  const double wanted = kCuspSamples / static_cast<double>(k);
  double factor = 1.0;
  auto consider = [&](double tau, double speed) {
    const double second = curve.derivative2(tau).norm();
    if (second <= 0.0 || speed >= wanted * second) return;
    const double width = speed / second;
    factor = std::max(factor, std::min(static_cast<double>(options_.max_refinement),
                                       std::ceil(wanted / std::max(width, 1e-300))));
  };
  for (int i = 0; i < dips.count; ++i) consider(dips.tau[i], dips.speed[i]);
  // A very short end tangent is a dip at the end: a hook the uniform samples would cut.
  consider(0.0, curve.derivative(0.0).norm());
  consider(1.0, curve.derivative(1.0).norm());
  return k * static_cast<std::size_t>(factor);
}

void VelocityProfiler::sample_bezier(const CubicBezier& curve, const CuspDips& dips, std::size_t first,
                                     std::size_t k, bool planar) {
  const Hodograph h = hodograph(curve);  // named, not a structured binding: clang 14 cannot capture those
  const Vec3 &d0 = h.d0, &d1 = h.d1, &d2 = h.d2, &e0 = h.e0, &e1 = h.e1;
  const bool uniform = k == static_cast<std::size_t>(options_.samples_per_segment);
  PathJob job = path_job();
  job.lo = first, job.hi = first + k + 1;
  job.d0x = d0.x(), job.d0y = d0.y(), job.d0z = d0.z(), job.d1x = d1.x(), job.d1y = d1.y(), job.d1z = d1.z();
  job.d2x = d2.x(), job.d2y = d2.y(), job.d2z = d2.z();
  job.e0x = e0.x(), job.e0y = e0.y(), job.e0z = e0.z(), job.e1x = e1.x(), job.e1y = e1.y(), job.e1z = e1.z();
  if (uniform) {  // precomputed Bernstein weights
    job.tau = tau_.data(), job.a0 = w0_.data(), job.a1 = w1_.data(), job.a2 = w2_.data();
  } else {
    weights_.resize(4 * (k + 1));
    refined_weights(k, planar, weights_.data());
    job.tau = weights_.data(), job.a0 = job.tau + k + 1, job.a1 = job.a0 + k + 1, job.a2 = job.a1 + k + 1;
  }
  if (planar) {
    simd_engine().path(PathLoop::kSamples, job);
  } else {
    simd_engine().path(PathLoop::kSamples3d, job);
    auto by_sample_limits = [&](std::size_t j) {  // what the vector loops leave to sample_limits' branches
      const double t = job.tau[j], u = 1.0 - t;
      set_sample(first + j, job.a0[j] * d0 + job.a1[j] * d1 + job.a2[j] * d2, u * e0 + t * e1);
    };
    coupled_index_.clear();
    for (std::size_t j = 0; j <= k; ++j) {
      if (special_[first + j] == 1.0) by_sample_limits(j);
      if (special_[first + j] == 2.0) coupled_index_.push_back(j);
    }
    if (!coupled_index_.empty()) {  // the climbing samples whose coupled bound lies below the cap
      const std::size_t count = coupled_index_.size();
      coupled_.resize(8 * count);
      double* packed = coupled_.data();
      for (std::size_t q = 0; q < count; ++q) {
        const std::size_t i = first + coupled_index_[q];
        std::size_t at = q;
        for (const double v : {cap_[i], hp_[i], hq_[i], hr_[i], zp_[i], zq_[i]}) packed[at] = v, at += count;
      }
      job.lo = 0, job.hi = count, job.coupled_in = packed, job.coupled_out = packed + 6 * count;
      simd_engine().path(PathLoop::kCoupledCaps, job);
      for (std::size_t q = 0; q < count; ++q) {
        const std::size_t j = coupled_index_[q];
        if (job.coupled_out[count + q] != 0.0) by_sample_limits(j);  // the bisection
        else cap_[first + j] = job.coupled_out[q];
      }
    }
  }
  guard_cusps(
      curve, dips, k, limits_, [&](std::size_t j) { return speed_[first + j]; },
      [&](std::size_t q) -> double& { return cap_[first + q]; });
}

void VelocityProfiler::sample_generic(const Segment& segment, std::size_t first) {
  const std::size_t k = static_cast<std::size_t>(options_.samples_per_segment);
  for (std::size_t j = 0; j <= k; ++j) {
    set_sample(first + j, derivative(segment, tau_[j]), derivative2(segment, tau_[j]));
  }
}

template <class SegmentAt>
double VelocityProfiler::run(std::size_t m, SegmentAt&& segment_at, BoundarySpeeds speeds) {
  const std::size_t k = static_cast<std::size_t>(options_.samples_per_segment);
  auto bezier_of = [&](std::size_t s) -> const CubicBezier* {
    const auto& seg = segment_at(s);
    if constexpr (std::is_same_v<std::decay_t<decltype(seg)>, CubicBezier>) return &seg;
    else return std::get_if<CubicBezier>(&seg);
  };
  // Layout: segment s has intervals_[s] intervals, its samples start at first_[s]; a joint's sample is duplicated.
  if (first_.size() < m + 1) first_.resize(m + 1), intervals_.resize(m), dips_.resize(m), sampled_.resize(m);
  // A curve identical to the one last sampled at the same position is not sampled again (local optimisation
  // changes one or two curves of a window at a time); the arrays still hold its samples.
  auto cached = [&](std::size_t s, const CubicBezier* c) { return c && sampled_[s].valid && sampled_[s].curve.b == c->b; };
  first_[0] = 0;
  for (std::size_t s = 0; s < m; ++s) {
    const CubicBezier* c = bezier_of(s);
    intervals_[s] = cached(s, c) ? sampled_[s].count : c ? intervals_for(*c, dips_[s]) : k;
    first_[s + 1] = first_[s] + intervals_[s] + 1;
  }
  if (first_[m] > kMaxProfileSamples) {
    // A long or cusp-ridden path: refine near-cusps less, so that memory and time stay bounded. Less refinement
    // is pessimistic, never optimistic (docs/tte.md, "Near-cusps").
    std::size_t cap = static_cast<std::size_t>(options_.max_refinement);
    auto total = [&](std::size_t c) {
      std::size_t sum = m;
      for (std::size_t s = 0; s < m; ++s) sum += std::min(intervals_[s], k * c);
      return sum;
    };
    while (cap > 1 && total(cap) > kMaxProfileSamples) cap /= 2;
    for (std::size_t s = 0; s < m; ++s) {
      if (intervals_[s] > k * cap) intervals_[s] = k * cap, sampled_[s].valid = false;
      first_[s + 1] = first_[s] + intervals_[s] + 1;
    }
  }
  resize(first_[m], m);
  // Constant altitude throughout: the horizontal-only kernels apply (docs/tte.md, "The planar case").
  bool planar = true;
  double z = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t s = 0; s < m && planar; ++s) {
    if (const CubicBezier* c = bezier_of(s)) {
      if (s == 0) z = c->b[0].z();
      for (const Vec3& p : c->b) planar = planar && p.z() == z;
    } else if constexpr (!std::is_same_v<std::decay_t<decltype(segment_at(s))>, CubicBezier>) {
      if (s == 0) z = start_point(segment_at(s)).z();
      planar = planar && derivative(segment_at(s), 0.0).z() == 0.0 && start_point(segment_at(s)).z() == z;
    }
  }
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t first = first_[s], count = intervals_[s];
    SampledCurve& record = sampled_[s];
    if (const CubicBezier* c = bezier_of(s)) {
      tangent_[2 * s] = 3.0 * (c->b[1] - c->b[0]);
      tangent_[2 * s + 1] = 3.0 * (c->b[3] - c->b[2]);
      if (cached(s, c) && record.first == first && record.planar == planar) {
        cap_[first] = record.cap_start, cap_[first + count] = record.cap_end;  // undo an earlier corner
        continue;
      }
      sample_bezier(*c, dips_[s], first, count, planar);
      set_intervals(first, count, planar);
      record = {*c, first, count, planar, true, cap_[first], cap_[first + count]};
    } else {
      if constexpr (!std::is_same_v<std::decay_t<decltype(segment_at(s))>, CubicBezier>) {
        sample_generic(segment_at(s), first);
        tangent_[2 * s] = derivative(segment_at(s), 0.0);
        tangent_[2 * s + 1] = derivative(segment_at(s), 1.0);
      }
      set_intervals(first, count, planar);
      record.valid = false;
    }
  }
  // Records of positions beyond this path whose samples lay where this call wrote are stale: a later path with
  // the same layout must not reuse them.
  for (std::size_t t = m; t < sampled_.size(); ++t) {
    if (sampled_[t].first < first_[m]) sampled_[t].valid = false;
  }
  // A corner (no common tangent) is passed at rest.
  for (std::size_t s = 0; s + 1 < m; ++s) {
    if (!is_g1(tangent_[2 * s + 1], tangent_[2 * s + 2])) cap_[first_[s + 1] - 1] = cap_[first_[s + 1]] = 0.0;
  }
  const std::size_t n = first_[m];
  std::copy_n(cap_.begin(), n, w_.begin());
  w_[0] = std::min(w_[0], boundary_w(speeds.entry));
  w_[n - 1] = std::min(w_[n - 1], boundary_w(speeds.exit));

  return planar ? passes<true>(m) : passes<false>(m);
}

namespace {

// A pass's chain x_j = step(j, x_j-1), x_-1 = first, written to *out(j) for steps j = 0..count-1, in K chunks whose
// chains run interleaved, so that their square roots hide each other's latency. Each chunk but the first starts
// from a guess, guess(j0) (the value before the pass); once the chunk before it is final, a chunk whose guess was
// wrong is redone from the true value until a step gives the bits it gave before, from where on nothing changes.
// Inside a braking or accelerating stretch that crosses a chunk's start, the redo is the rest of the stretch; the
// result is the sequential chain's, bit for bit.
template <std::size_t K, class Out, class Step, class Guess>
[[gnu::always_inline]] inline void speculative_chain(std::size_t count, double first, Out&& out, Step&& step,
                                                     Guess&& guess) {
  const auto same_bits = [](double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); };
  const std::size_t len = count / K;
  std::array<double, K> x{}, start{};
  x[0] = first;
  for (std::size_t k = 1; k < K; ++k) x[k] = guess(k * len);
  start = x;
  for (std::size_t t = 0; t < len; ++t) {
#pragma GCC unroll 8  // each chain's value stays in a register
    for (std::size_t k = 0; k < K; ++k) {
      const std::size_t j = k * len + t;
      x[k] = step(j, x[k]);
      *out(j) = x[k];
    }
  }
  for (std::size_t j = K * len; j < count; ++j) *out(j) = x[K - 1] = step(j, x[K - 1]);
  for (std::size_t k = 1; k < K; ++k) {
    const std::size_t j0 = k * len, end = k + 1 == K ? count : j0 + len;
    double value = *out(j0 - 1);
    if (same_bits(value, start[k])) continue;
    for (std::size_t j = j0; j < end; ++j) {
      value = step(j, value);
      if (same_bits(value, *out(j))) break;
      *out(j) = value;
    }
  }
}

// Chains of 2, 4 or 8 chunks from 2, 4 or 32 times this many steps; shorter chains in one (bench/bench_tte.cpp,
// BM_TourTTE and BM_WindowTTE).
constexpr std::size_t kChainChunk = 16;

template <bool Speculate, class Out, class Step, class Guess>
[[gnu::always_inline]] inline void chain(std::size_t count, double first, Out&& out, Step&& step, Guess&& guess) {
  if (!Speculate) {
    for (std::size_t j = 0; j < count; ++j) *out(j) = first = step(j, first);
  } else if (count >= 32 * kChainChunk) {
    speculative_chain<8>(count, first, out, step, guess);
  } else if (count >= 4 * kChainChunk) {
    speculative_chain<4>(count, first, out, step, guess);
  } else if (count >= 2 * kChainChunk) {
    speculative_chain<2>(count, first, out, step, guess);
  } else {
    for (std::size_t j = 0; j < count; ++j) *out(j) = first = step(j, first);
  }
}

}  // namespace

// Backward pass: the largest w_i from which the vehicle brakes to w_i+1 with the limits met at both samples.
// Forward pass: the largest w_i+1 reachable by accelerating from w_i with the limits met at both samples.
// Both are chains of square roots; where the input of a step is the value it was before the pass (the cap, or the
// backward result), the step's candidate was computed beforehand in a loop without that chain, so the chain is
// paid only inside braking and accelerating stretches, where the chains of several chunks of the path run
// interleaved (speculative_chain). A joint (the zero-length step between two curves' copies of a sample) passes
// the smaller speed on. The result is the same either way. The backward pass reads w_ and writes wb_; the forward
// pass reads wb_ and writes w_.
template <bool Planar>
double VelocityProfiler::passes(std::size_t m) {
  const std::size_t n = first_[m];
  if (wb_.size() < n) wb_.resize(n), joint_.resize(n);
  double* w = w_.data();
  double* wb = wb_.data();
  std::uint8_t* joint = joint_.data();
  const double* ahead = ahead_.data();
  const double *cap = cap_.data(), *hp = hp_.data(), *hr = hr_.data(), *zp = zp_.data(), *zq = zq_.data();
  const double* hq = Planar ? nullptr : hq_.data();
  const double *ds = ds_.data(), *cc = c_.data();
  const double *fkq = fkq_.data(), *fkinv = fkinv_.data(), *fzinv = fzinv_.data();
  const double *bkq = bkq_.data(), *bkinv = bkinv_.data(), *bzinv = bzinv_.data();
  const double ah2 = limits_.a_horiz * limits_.a_horiz;
  std::fill_n(joint, n, std::uint8_t{0});
  for (std::size_t s = 1; s < m; ++s) joint[first_[s] - 1] = 1;
  // Largest w_i that brakes to wn over interval i; largest w_i+1 reached from wi over interval i.
  auto brake = [&](std::size_t i, double wn) {
    const double c = cc[i];
    if constexpr (Planar) {
      return planar_brake(wn, c, ds[i], hr[i], hr[i + 1], bkq[i], bkinv[i], ah2);
    } else {
      return spatial_brake(wn, c, ds[i], hp[i], hp[i + 1], hq[i + 1], hr[i], hr[i + 1], zp[i + 1], zq[i], zq[i + 1],
                           bkq[i], bkinv[i], bzinv[i]);
    }
  };
  auto accelerate = [&](std::size_t i, double wi) {
    const double c = cc[i];
    if constexpr (Planar) {
      return planar_accelerate(wi, c, ds[i], hr[i], hr[i + 1], fkq[i], fkinv[i], ah2);
    } else {
      return spatial_accelerate(wi, c, ds[i], hp[i], hp[i + 1], hq[i], hr[i], hr[i + 1], zp[i], zq[i], zq[i + 1],
                                fkq[i], fkinv[i], fzinv[i]);
    }
  };
  PathJob job = path_job();
  job.lo = 0, job.hi = n - 1;
  const SimdEngine& simd = simd_engine();
  // Backward, step j on sample i = n - 2 - j from wn = w at i + 1.
  simd.path(Planar ? PathLoop::kBrakeAhead : PathLoop::kBrakeAhead3d, job);
  wb[n - 1] = w[n - 1];
  chain<Planar>(
      n - 1, w[n - 1], [&](std::size_t j) { return wb + (n - 2 - j); },
      [&](std::size_t j, double wn) {
        const std::size_t i = n - 2 - j;
        if (joint[i]) return std::min(w[i], wn);  // one speed on both sides of a joint
        const double candidate = wn == cap[i + 1] ? ahead[i] : brake(i, wn);
        return std::max(0.0, std::min(w[i], candidate));
      },
      [&](std::size_t j) { return w[n - 1 - j]; });
  // Forward, step j on sample i + 1 = j + 1 from wi = w at i; wi == wb[i] is the sample the pass has not lowered,
  // whose step was computed ahead.
  job.w = wb;
  simd.path(Planar ? PathLoop::kAccelerateAhead : PathLoop::kAccelerateAhead3d, job);
  w[0] = wb[0];
  chain<Planar>(
      n - 1, wb[0], [&](std::size_t i) { return w + i + 1; },
      [&](std::size_t i, double wi) {
        if (joint[i]) return wi < wb[i + 1] ? wi : wb[i + 1];
        const double candidate = wi == wb[i] ? ahead[i] : accelerate(i, wi);
        return std::max(0.0, std::min(wb[i + 1], candidate));
      },
      [&](std::size_t i) { return wb[i]; });
  // Time, off the passes' dependency chain: each interval's in a vector loop, then their sum in path order. A
  // joint's zero-length step contributes nothing.
  job.w = w;
  job.lo = 0, job.hi = n;
  simd.path(PathLoop::kRoots, job);
  double time = 0.0;
  for (std::size_t s = 0; s < m; ++s) {
    job.lo = first_[s], job.hi = first_[s] + intervals_[s];
    simd.path(PathLoop::kIntervalTimes, job);
    for (std::size_t i = job.lo; i < job.hi; ++i) time += ahead_[i];
  }
  return time;
}

namespace {

// The batched engine: kLanes windows of the same shape side by side, arrays indexed [sample * kLanes + lane], every
// step of the one-path planar passes applied to all lanes at once (the lane loops vectorise; the passes' square-root
// chains of different windows are independent, so they hide each other's latency). Same kernels, so the same bits.
constexpr std::size_t kLanes = 8;

struct LaneJob {
  std::array<const CubicBezier*, kLanes> curves{};  // each lane's first curve; m consecutive ones
  std::array<const CuspDips*, kLanes> dips{};
  std::array<double, kLanes> entry{}, exit{};  // boundary w
  std::size_t m = 0, k = 0;                     // curves; samples per segment without refinement
  const std::size_t* intervals = nullptr;       // per curve, the same in every lane
  const std::size_t* first = nullptr;           // per curve, index of its first sample; first[m] samples in all
  const double *w0 = nullptr, *w1 = nullptr, *w2 = nullptr, *tau = nullptr;
  const VehicleLimits* limits = nullptr;
  double *cap = nullptr, *hr = nullptr, *speed = nullptr, *ds = nullptr, *c = nullptr, *fkq = nullptr,
         *fkinv = nullptr, *bkq = nullptr, *bkinv = nullptr, *w = nullptr, *ahead = nullptr;
  double *hp = nullptr, *hq = nullptr, *zp = nullptr, *zq = nullptr, *special = nullptr, *fzinv = nullptr,
         *bzinv = nullptr;                 // any path's
  double* scratch = nullptr;             // lane_samples_3d's
  std::size_t* index = nullptr;
  double* times = nullptr;  // kLanes
};
constexpr std::size_t kLaneArrays = 18;

// The lanes' vector loops, each a function of restrict pointers so that the compiler vectorises it (and
// lane_intervals, lane_ahead and path_roots, above).
// One backward step of every lane over interval `at / L`: brake to the next sample's w (the planar kernel ignores
// hp, hq, zp, zq and the vertical coefficient).
template <bool Planar, std::size_t L>
[[gnu::always_inline]] inline void lane_brake(double* __restrict w, const double* __restrict cc,
                                              const double* __restrict ds, const double* __restrict hp,
                                              const double* __restrict hq, const double* __restrict hr,
                                              const double* __restrict zp, const double* __restrict zq,
                                              const double* __restrict kq, const double* __restrict kinv,
                                              const double* __restrict zinv, double ah2) {
  for (std::size_t l = 0; l < L; ++l) {
    const double candidate =
        Planar ? planar_brake(w[L + l], cc[l], ds[l], hr[l], hr[L + l], kq[l], kinv[l], ah2)
               : spatial_brake(w[L + l], cc[l], ds[l], hp[l], hp[L + l], hq[L + l], hr[l], hr[L + l], zp[L + l], zq[l],
                               zq[L + l], kq[l], kinv[l], zinv[l]);
    w[l] = std::max(0.0, std::min(w[l], candidate));
  }
}

// One forward step of every lane: accelerate from this sample's w; true if no lane's next w changed.
template <bool Planar, std::size_t L>
[[gnu::always_inline]] inline bool lane_accelerate(double* __restrict w, const double* __restrict cc,
                                                   const double* __restrict ds, const double* __restrict hp,
                                                   const double* __restrict hq, const double* __restrict hr,
                                                   const double* __restrict zp, const double* __restrict zq,
                                                   const double* __restrict kq, const double* __restrict kinv,
                                                   const double* __restrict zinv, double ah2) {
  std::int64_t changed = 0;  // an integer reduction, which vectorises where a bool one does not
  for (std::size_t l = 0; l < L; ++l) {
    const double candidate =
        Planar ? planar_accelerate(w[l], cc[l], ds[l], hr[l], hr[L + l], kq[l], kinv[l], ah2)
               : spatial_accelerate(w[l], cc[l], ds[l], hp[l], hp[L + l], hq[l], hr[l], hr[L + l], zp[l], zq[l],
                                    zq[L + l], kq[l], kinv[l], zinv[l]);
    const double next = std::max(0.0, std::min(w[L + l], candidate));
    changed |= next != w[L + l] ? 1 : 0;
    w[L + l] = next;
  }
  return changed == 0;
}

// The samples of curve s in every lane, any path, as sample_bezier forms them: each lane's in the one-path vector
// loop (over its samples; the lanes' loop over eight would stay scalar for a kernel this size), copied into the
// lane layout; then the coupled bound of the climbing samples of all lanes packed together, and what is left to
// sample_limits one sample at a time. `scratch` holds (4 + 8 L) (k + 1) doubles, `index` L (k + 1).
template <std::size_t L>
[[gnu::always_inline]] inline void lane_samples_3d(const LaneJob& job, std::size_t s) {
  const VehicleLimits& lim = *job.limits;
  const std::size_t first = job.first[s], k = job.intervals[s], count = k + 1;
  const bool uniform = k == job.k;
  double* const weights = job.scratch;
  double* const out = weights + 4 * count;
  if (!uniform) refined_weights(k, false, weights);
  const double* const tau = uniform ? job.tau : weights;
  const double* const a0 = uniform ? job.w0 : weights + count;
  const double* const a1 = uniform ? job.w1 : weights + 2 * count;
  const double* const a2 = uniform ? job.w2 : weights + 3 * count;
  PathJob h;
  h.vh2 = lim.v_horiz * lim.v_horiz, h.ah = lim.a_horiz, h.vv2 = lim.v_vert * lim.v_vert, h.av = lim.a_vert;
  double* const lane[8] = {job.speed, job.cap, job.hp, job.hq, job.hr, job.zp, job.zq, job.special};
  std::size_t climbing = 0;
  for (std::size_t l = 0; l < L; ++l) {
    const Hodograph g = hodograph(job.curves[l][s]);
    h.d0x = g.d0.x(), h.d0y = g.d0.y(), h.d0z = g.d0.z(), h.d1x = g.d1.x(), h.d1y = g.d1.y(), h.d1z = g.d1.z();
    h.d2x = g.d2.x(), h.d2y = g.d2.y(), h.d2z = g.d2.z();
    h.e0x = g.e0.x(), h.e0y = g.e0.y(), h.e0z = g.e0.z(), h.e1x = g.e1.x(), h.e1y = g.e1.y(), h.e1z = g.e1.z();
    double* const o = out + 8 * count * l;
    path_samples_3d(count, h, tau, a0, a1, a2, o, o + count, o + 2 * count, o + 3 * count, o + 4 * count,
                    o + 5 * count, o + 6 * count, o + 7 * count);
    for (std::size_t j = 0; j < count; ++j) {
      if (o[7 * count + j] == 2.0) job.index[climbing++] = (first + j) * L + l;
    }
  }
  for (std::size_t q = 0; q < 8; ++q) {  // into the lane layout: strided loads, whole rows stored
    double* __restrict to = lane[q] + first * L;
    const double* __restrict from = out + q * count;
    for (std::size_t j = 0; j < count; ++j) {
      for (std::size_t l = 0; l < L; ++l) to[j * L + l] = from[8 * count * l + j];
    }
  }
  if (climbing > 0) {
    double* const packed = out;  // 8 per climbing sample
    for (std::size_t q = 0; q < climbing; ++q) {
      const std::size_t i = job.index[q];
      std::size_t at = q;
      for (const double v : {job.cap[i], job.hp[i], job.hq[i], job.hr[i], job.zp[i], job.zq[i]}) {
        packed[at] = v, at += climbing;
      }
    }
    path_coupled_caps(climbing, packed, packed + 6 * climbing);
    for (std::size_t q = 0; q < climbing; ++q) {
      const std::size_t i = job.index[q];
      if (packed[7 * climbing + q] != 0.0) job.special[i] = 1.0;  // the bisection: sample_limits below
      else job.cap[i] = packed[6 * climbing + q];
    }
  }
  for (std::size_t j = 0; j <= k; ++j) {
    for (std::size_t l = 0; l < L; ++l) {
      const std::size_t i = (first + j) * L + l;
      if (job.special[i] != 1.0) continue;
      const double t = tau[j], u = 1.0 - t;
      const Hodograph g = hodograph(job.curves[l][s]);  // rare: at rest, vertical flight, the bisection
      const SampleLimits v = sample_limits(a0[j] * g.d0 + a1[j] * g.d1 + a2[j] * g.d2, u * g.e0 + t * g.e1, lim);
      job.speed[i] = v.speed, job.cap[i] = v.cap, job.hp[i] = v.hp, job.hq[i] = v.hq, job.hr[i] = v.hr;
      job.zp[i] = v.zp, job.zq[i] = v.zq;
    }
  }
}

template <bool Planar, std::size_t L>
[[gnu::always_inline]] inline void time_lanes(const LaneJob& job) {
  const std::size_t m = job.m, n = job.first[m];
  const VehicleLimits& lim = *job.limits;
  const double vh2 = lim.v_horiz * lim.v_horiz, ah = lim.a_horiz, ah2 = ah * ah;
  double* __restrict cap = job.cap;
  double* __restrict hr = job.hr;
  double* __restrict speed = job.speed;
  double* __restrict ds = job.ds;
  double* __restrict cc = job.c;
  double* __restrict fkq = job.fkq;
  double* __restrict fkinv = job.fkinv;
  double* __restrict bkq = job.bkq;
  double* __restrict bkinv = job.bkinv;
  double* __restrict w = job.w;
  double* __restrict ahead = job.ahead;
  double* __restrict hp = job.hp;
  double* __restrict hq = job.hq;
  double* __restrict zp = job.zp;
  double* __restrict zq = job.zq;
  double* __restrict fzinv = job.fzinv;
  double* __restrict bzinv = job.bzinv;
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t first = job.first[s], k = job.intervals[s];
    const double half_du = 0.5 / static_cast<double>(k);
    if constexpr (Planar) {
      double d0x[L], d0y[L], d1x[L], d1y[L], d2x[L], d2y[L], e0x[L], e0y[L], e1x[L], e1y[L];
      for (std::size_t l = 0; l < L; ++l) {
        const Hodograph h = hodograph(job.curves[l][s]);
        d0x[l] = h.d0.x(), d0y[l] = h.d0.y(), d1x[l] = h.d1.x(), d1y[l] = h.d1.y(), d2x[l] = h.d2.x(), d2y[l] = h.d2.y();
        e0x[l] = h.e0.x(), e0y[l] = h.e0.y(), e1x[l] = h.e1.x(), e1y[l] = h.e1.y();
      }
      const double inv_k = 1.0 / static_cast<double>(k);
      const bool uniform = k == job.k;
      for (std::size_t j = 0; j <= k; ++j) {  // the Bernstein weights exactly as sample_bezier has them
        const double t = uniform ? job.tau[j] : static_cast<double>(j) * inv_k, u = 1.0 - t;
        const double a0 = uniform ? job.w0[j] : u * u, a1 = uniform ? job.w1[j] : 2.0 * u * t,
                     a2 = uniform ? job.w2[j] : t * t;
        const std::size_t at = (first + j) * L;
        for (std::size_t l = 0; l < L; ++l) {
          const PlanarSample v = planar_sample(t, a0, a1, a2, d0x[l], d0y[l], d1x[l], d1y[l], d2x[l], d2y[l], e0x[l],
                                               e0y[l], e1x[l], e1y[l], vh2, ah);
          speed[at + l] = v.speed, hr[at + l] = v.hr, cap[at + l] = v.cap;
        }
      }
    } else {
      lane_samples_3d<L>(job, s);
    }
    for (std::size_t l = 0; l < L; ++l) {
      guard_cusps(
          job.curves[l][s], job.dips[l][s], k, lim, [&](std::size_t j) { return speed[(first + j) * L + l]; },
          [&](std::size_t q) -> double& { return cap[(first + q) * L + l]; });
    }
    if constexpr (Planar) {
      lane_intervals<L>(first * L, (first + k) * L, half_du, ah2, speed, hr, ds, cc, fkq, fkinv, bkq, bkinv);
    } else {
      lane_intervals_3d<L>(first * L, (first + k) * L, half_du, speed, hp, hq, hr, zp, zq, ds, cc, fkq, fkinv, fzinv,
                           bkq, bkinv, bzinv);
    }
  }
  for (std::size_t s = 0; s + 1 < m; ++s) {  // corners are passed at rest
    for (std::size_t l = 0; l < L; ++l) {
      const CubicBezier &from = job.curves[l][s], &to = job.curves[l][s + 1];
      if (!is_g1(3.0 * (from.b[3] - from.b[2]), 3.0 * (to.b[1] - to.b[0]))) {
        cap[(job.first[s + 1] - 1) * L + l] = cap[job.first[s + 1] * L + l] = 0.0;
      }
    }
  }
  for (std::size_t i = 0; i < n * L; ++i) w[i] = cap[i];
  for (std::size_t l = 0; l < L; ++l) {
    w[l] = std::min(w[l], job.entry[l]);
    w[(n - 1) * L + l] = std::min(w[(n - 1) * L + l], job.exit[l]);
  }
  // The passes as in passes<Planar>: each step's candidate from the value before the pass is computed ahead, off
  // the chain, and the chain is paid only where some lane brakes or accelerates (the lanes of similar windows
  // mostly do so together).
  if constexpr (Planar) {
    lane_ahead<true, L>(0, n * L - L, ah2, cap, cc, ds, hr, bkq, bkinv, ahead);
  } else {
    lane_ahead_3d<true, L>(0, n * L - L, cap, cc, ds, hp, hq, hr, zp, zq, bkq, bkinv, bzinv, ahead);
  }
  for (std::size_t s = m; s-- > 0;) {
    const std::size_t base = job.first[s];
    for (std::size_t i = base + job.intervals[s]; i-- > base;) {
      const std::size_t at = i * L;
      bool at_cap = true;
      for (std::size_t l = 0; l < L; ++l) at_cap &= w[at + L + l] == cap[at + L + l];
      if (at_cap) {
        for (std::size_t l = 0; l < L; ++l) w[at + l] = std::max(0.0, std::min(w[at + l], ahead[at + l]));
      } else {
        lane_brake<Planar, L>(w + at, cc + at, ds + at, hp + at, hq + at, hr + at, zp + at, zq + at, bkq + at,
                              bkinv + at, bzinv + at, ah2);
      }
    }
    if (s > 0) {
      for (std::size_t l = 0; l < L; ++l) w[(base - 1) * L + l] = std::min(w[(base - 1) * L + l], w[base * L + l]);
    }
  }
  if constexpr (Planar) {
    lane_ahead<false, L>(0, n * L - L, ah2, w, cc, ds, hr, fkq, fkinv, ahead);
  } else {
    lane_ahead_3d<false, L>(0, n * L - L, w, cc, ds, hp, hq, hr, zp, zq, fkq, fkinv, fzinv, ahead);
  }
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t base = job.first[s];
    bool untouched = true;  // every lane's w[i] still holds the value `ahead` was computed from
    if (s > 0) {
      for (std::size_t l = 0; l < L; ++l) {
        const double joint = std::min(w[base * L + l], w[(base - 1) * L + l]);
        untouched &= joint == w[base * L + l];
        w[base * L + l] = joint;
      }
    }
    for (std::size_t i = base; i < base + job.intervals[s]; ++i) {
      const std::size_t at = i * L;
      bool same = true;
      if (untouched) {
        for (std::size_t l = 0; l < L; ++l) {
          const double next = std::max(0.0, std::min(w[at + L + l], ahead[at + l]));
          same &= next == w[at + L + l];
          w[at + L + l] = next;
        }
      } else {
        same = lane_accelerate<Planar, L>(w + at, cc + at, ds + at, hp + at, hq + at, hr + at, zp + at, zq + at,
                                          fkq + at, fkinv + at, fzinv + at, ah2);
      }
      untouched = same;
    }
  }
  // Time, off the chains: each sample's speed once.
  path_roots(0, n * L, w, ahead);
  double time[L] = {};
  for (std::size_t s = 0; s < m; ++s) {
    for (std::size_t a = job.first[s] * L; a < (job.first[s] + job.intervals[s]) * L; a += L) {
      for (std::size_t l = 0; l < L; ++l) {
        const double v = ahead[a + l] + ahead[a + L + l];
        time[l] += v > 0.0 ? 2.0 * ds[a + l] / v : 0.0;
      }
    }
  }
  for (std::size_t l = 0; l < L; ++l) job.times[l] = time[l];
}

// Each instruction set with 8 lanes, with 4 for groups of up to four windows (half the work where 512-bit
// operations run as two 256-bit halves, as on this project's machine), and the one-path loops.
void time_lanes_baseline(const LaneJob& job) { time_lanes<true, kLanes>(job); }
void time_lanes_baseline4(const LaneJob& job) { time_lanes<true, kLanes / 2>(job); }
void time_lanes_3d_baseline(const LaneJob& job) { time_lanes<false, kLanes>(job); }
void time_lanes_3d_baseline4(const LaneJob& job) { time_lanes<false, kLanes / 2>(job); }
void path_loops_baseline(PathLoop loop, const PathJob& job) { path_loops<PathLoop::kSamples>(loop, job); }
#if defined(__x86_64__)
[[gnu::target("avx2")]] void time_lanes_avx2(const LaneJob& job) { time_lanes<true, kLanes>(job); }
[[gnu::target("avx2")]] void time_lanes_avx2_4(const LaneJob& job) { time_lanes<true, kLanes / 2>(job); }
[[gnu::target("avx2")]] void time_lanes_3d_avx2(const LaneJob& job) { time_lanes<false, kLanes>(job); }
[[gnu::target("avx2")]] void time_lanes_3d_avx2_4(const LaneJob& job) { time_lanes<false, kLanes / 2>(job); }
[[gnu::target("avx2")]] void path_loops_avx2(PathLoop loop, const PathJob& job) {
  path_loops<PathLoop::kSamples>(loop, job);
}
[[gnu::target("avx512f")]] void time_lanes_avx512(const LaneJob& job) { time_lanes<true, kLanes>(job); }
[[gnu::target("avx512f")]] void time_lanes_avx512_4(const LaneJob& job) { time_lanes<true, kLanes / 2>(job); }
[[gnu::target("avx512f")]] void time_lanes_3d_avx512(const LaneJob& job) { time_lanes<false, kLanes>(job); }
[[gnu::target("avx512f")]] void time_lanes_3d_avx512_4(const LaneJob& job) { time_lanes<false, kLanes / 2>(job); }
[[gnu::target("avx512f")]] void path_loops_avx512(PathLoop loop, const PathJob& job) {
  path_loops<PathLoop::kSamples>(loop, job);
}
#endif

// The widest instruction set this processor has, unless SURVPLAN_SIMD names a narrower one (for benchmarks).
const SimdEngine& simd_engine() {
  static const SimdEngine engine = [] {
    const char* forced = std::getenv("SURVPLAN_SIMD");
    const std::string want = forced ? forced : "";
#if defined(__x86_64__)
    if ((want.empty() || want == "avx512") && __builtin_cpu_supports("avx512f")) {
      return SimdEngine{time_lanes_avx512,    time_lanes_avx512_4, time_lanes_3d_avx512, time_lanes_3d_avx512_4,
                        path_loops_avx512, "avx512"};
    }
    if ((want.empty() || want == "avx512" || want == "avx2") && __builtin_cpu_supports("avx2")) {
      return SimdEngine{time_lanes_avx2,    time_lanes_avx2_4, time_lanes_3d_avx2, time_lanes_3d_avx2_4,
                        path_loops_avx2, "avx2"};
    }
#endif
    return SimdEngine{time_lanes_baseline,    time_lanes_baseline4, time_lanes_3d_baseline, time_lanes_3d_baseline4,
                      path_loops_baseline, "baseline"};
  }();
  return engine;
}

}  // namespace

const char* VelocityProfiler::lane_instruction_set() { return simd_engine().isa; }

bool VelocityProfiler::fits_lanes(std::span<const CubicBezier> curves) {
  if (curves.empty()) return false;
  std::size_t samples = 0;
  for (const CubicBezier& c : curves) {
    CuspDips d;
    const std::size_t count = intervals_for(c, d);
    lane_dips_.push_back(d);
    lane_intervals_.push_back(count);
    samples += count + 1;
  }
  return samples * kLanes <= kMaxProfileSamples;
}

void VelocityProfiler::travel_times(std::span<const ProfileWindow> windows, std::span<double> times) {
  if (times.size() != windows.size()) throw std::invalid_argument("travel_times: one time per window");
  // The windows that fit the lanes, grouped by shape (the interval count of each curve); the others one by one.
  batch_.clear();
  lane_dips_.clear();
  lane_intervals_.clear();
  for (std::size_t i = 0; i < windows.size(); ++i) {
    const std::size_t first = lane_dips_.size();
    if (fits_lanes(windows[i].curves)) {
      const auto curves = windows[i].curves;
      bool planar = true;
      for (const CubicBezier& c : curves) {
        for (const Vec3& p : c.b) planar = planar && p.z() == curves[0].b[0].z();
      }
      batch_.push_back({curves.size(), i, first, planar});
    } else {
      lane_dips_.resize(first), lane_intervals_.resize(first);
      times[i] = travel_time(windows[i].curves, windows[i].speeds);
    }
  }
  const auto shape = [&](const Pending& p) {
    return std::span<const std::size_t>(lane_intervals_.data() + p.first, p.m);
  };
  std::stable_sort(batch_.begin(), batch_.end(), [&](const Pending& a, const Pending& b) {
    if (a.planar != b.planar) return a.planar;
    const auto sa = shape(a), sb = shape(b);
    return std::lexicographical_compare(sa.begin(), sa.end(), sb.begin(), sb.end());
  });
  const SimdEngine& engine = simd_engine();
  double lane_times[kLanes];
  for (std::size_t g = 0; g < batch_.size();) {
    const auto intervals = shape(batch_[g]);
    std::size_t end = g + 1;
    const bool planar = batch_[g].planar;
    while (end < batch_.size() && end - g < kLanes && batch_[end].planar == planar &&
           std::ranges::equal(shape(batch_[end]), intervals)) {
      ++end;
    }
    const std::size_t m = intervals.size();
    lane_first_.resize(m + 1);
    lane_first_[0] = 0;
    for (std::size_t s = 0; s < m; ++s) lane_first_[s + 1] = lane_first_[s] + intervals[s] + 1;
    const std::size_t n = lane_first_[m];
    if (lanes_.size() < kLaneArrays * n * kLanes) lanes_.resize(kLaneArrays * n * kLanes);
    const bool half = end - g <= kLanes / 2;
    const std::size_t lanes = half ? kLanes / 2 : kLanes;
    LaneJob job;
    for (std::size_t l = 0; l < lanes; ++l) {  // a part-filled group repeats its last window
      const Pending& p = batch_[std::min(g + l, end - 1)];
      job.curves[l] = windows[p.window].curves.data();
      job.dips[l] = lane_dips_.data() + p.first;
      job.entry[l] = boundary_w(windows[p.window].speeds.entry);
      job.exit[l] = boundary_w(windows[p.window].speeds.exit);
    }
    job.m = m, job.k = static_cast<std::size_t>(options_.samples_per_segment);
    job.intervals = intervals.data(), job.first = lane_first_.data();
    job.w0 = w0_.data(), job.w1 = w1_.data(), job.w2 = w2_.data(), job.tau = tau_.data();
    job.limits = &limits_;
    double* at = lanes_.data();
    for (double** array : {&job.cap, &job.hr, &job.speed, &job.ds, &job.c, &job.fkq, &job.fkinv, &job.bkq,
                           &job.bkinv, &job.w, &job.ahead, &job.hp, &job.hq, &job.zp, &job.zq, &job.special,
                           &job.fzinv, &job.bzinv}) {
      *array = at, at += n * lanes;
    }
    if (!planar) {
      const std::size_t most = *std::max_element(intervals.begin(), intervals.end()) + 1;
      if (lane_scratch_.size() < (4 + 8 * kLanes) * most) lane_scratch_.resize((4 + 8 * kLanes) * most);
      if (lane_index_.size() < kLanes * most) lane_index_.resize(kLanes * most);
      job.scratch = lane_scratch_.data(), job.index = lane_index_.data();
    }
    job.times = lane_times;
    if (planar) (half ? engine.lanes4 : engine.lanes)(job);
    else (half ? engine.lanes3d_4 : engine.lanes3d)(job);
    for (std::size_t q = g; q < end; ++q) times[batch_[q].window] = lane_times[q - g];
    g = end;
  }
}

// Eq. 6, the objective of Problem 2.1: the TTE of the closed tour, one profile over all its curves (the sum of the
// curves' times, their joint speeds shared), at rest at the depot at both ends.
double VelocityProfiler::travel_time(const Path& path) {
  if (path.empty()) return 0.0;
  return run(path.size(), [&](std::size_t s) -> const Segment& { return path.segments[s]; }, {0.0, 0.0});
}

double VelocityProfiler::travel_time(std::span<const CubicBezier> curves, BoundarySpeeds speeds) {
  if (curves.empty()) return 0.0;
  return run(curves.size(), [&](std::size_t s) -> const CubicBezier& { return curves[s]; }, speeds);
}

Trajectory VelocityProfiler::trajectory(const Path& path) {
  if (path.empty()) return {};
  travel_time(path);
  std::vector<Trajectory::Knot> knots;
  knots.reserve(first_[path.size()]);
  double t = 0.0;
  for (std::size_t s = 0; s < path.size(); ++s) {
    double arc = 0.0;
    const std::size_t count = intervals_[s];
    for (std::size_t j = 0; j <= count; ++j) {
      const std::size_t i = first_[s] + j;
      if (j > 0) {
        const double v = std::sqrt(w_[i - 1]) + std::sqrt(w_[i]);
        if (v > 0.0) t += 2.0 * ds_[i - 1] / v;
        arc += ds_[i - 1];
      }
      knots.push_back({s, static_cast<double>(j) / static_cast<double>(count), arc, w_[i], t});
    }
  }
  return Trajectory(path, std::move(knots));
}

}  // namespace survplan
