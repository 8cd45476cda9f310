#pragma once
// One interval of the passes (docs/tte.md, "Both ends"): its coefficients from the limits at its two samples, and
// the brake and accelerate steps of the backward and forward passes. The chain of each pass (passes.cpp) and the
// loops that compute its steps ahead (loops.hpp) call these same functions, so they give the same bits.
#include <algorithm>
#include <cmath>

#include "sample_limits.hpp"

namespace survplan::profile {

// A planar interval from the speeds and hr at its two samples: ds, c = 1 / (2 ds), and K = hr + c^2 at the far end
// (accelerating) and at the near end (braking), as K a_horiz^2 and 1 / K.
struct PlanarInterval {
  double ds, c, forward_kq, forward_kinv, backward_kq, backward_kinv;
};
[[gnu::always_inline]] inline PlanarInterval planar_interval(double half_du, double speed0, double speed1, double hr0,
                                                             double hr1, double ah2) {
  const double d = std::max(half_du * (speed0 + speed1), 1e-300);
  const double c = 0.5 / d;
  const double kf = hr1 + c * c, kb = hr0 + c * c;
  return {d, c, kf * ah2, 1.0 / kf, kb * ah2, 1.0 / kb};
}

// Any interval: the largest w_next with (w_next - w) / (2 ds) within the horizontal limit at the other sample is
// (w c k + sqrt(K hq - hr c^2 w^2)) / K with K = hr + k^2, k = c +- hp, never binding for k <= 0 or an unbounded
// hq; the vertical one likewise, (w c + zq) / (c +- zp).
struct SpatialInterval {
  double ds, c, forward_kq, forward_kinv, forward_zinv, backward_kq, backward_kinv, backward_zinv;
};
[[gnu::always_inline]] inline SpatialInterval spatial_interval(double half_du, double speed0, double speed1,
                                                               double hp0, double hp1, double hq0, double hq1,
                                                               double hr0, double hr1, double zp0, double zp1,
                                                               double zq0, double zq1) {
  const double d = std::max(half_du * (speed0 + speed1), 1e-300);
  const double c = 0.5 / d;
  const double kf = c + hp1, kb = c - hp0;
  const bool free_f = (kf <= 0.0) | (hq1 == kInf), free_b = (kb <= 0.0) | (hq0 == kInf);
  const double big_f = hr1 + kf * kf, big_b = hr0 + kb * kb;
  return {d,
          c,
          free_f ? kInf : big_f * hq1,
          free_f ? 1.0 : 1.0 / big_f,
          ((zq1 == kInf) | (c + zp1 <= 0.0)) ? kInf : 1.0 / (c + zp1),
          free_b ? kInf : big_b * hq0,
          free_b ? 1.0 : 1.0 / big_b,
          ((zq0 == kInf) | (c - zp0 <= 0.0)) ? kInf : 1.0 / (c - zp0)};
}

// Largest w_i that brakes to wn over a planar interval; largest w_i+1 reached from wi. `root` is eq. 9: the
// tangential acceleration the radial one leaves, a_tan^2 = a_horiz^2 - w^2 kappa_h^2 (w = v^2).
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

// The same for any path: the horizontal and the vertical limit at both samples.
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

}  // namespace survplan::profile
