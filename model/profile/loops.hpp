#pragma once
// The profile's loops whose iterations are independent, written over restrict pointers so that the compiler
// vectorises them; instruction_sets.cpp compiles them for each instruction set and picks one at run time. The same
// kernels everywhere (sample_limits.hpp, steps.hpp), so the same bits on every instruction set.
#include <cstddef>

#include "sample_limits.hpp"
#include "steps.hpp"

namespace survplan::profile {

// The arguments of one loop: the samples or intervals [lo, hi), a curve's hodograph and its Bernstein weights, the
// limits, and the workspace's arrays.
struct LoopJob {
  std::size_t lo = 0, hi = 0;
  double d0x = 0, d0y = 0, d0z = 0, d1x = 0, d1y = 0, d1z = 0, d2x = 0, d2y = 0, d2z = 0;  // dX/du's weights
  double e0x = 0, e0y = 0, e0z = 0, e1x = 0, e1y = 0, e1z = 0;                             // d2X/du2's
  const double *tau = nullptr, *a0 = nullptr, *a1 = nullptr, *a2 = nullptr;  // per sample, indexed from 0
  double vh2 = 0, ah = 0, ah2 = 0, vv2 = 0, av = 0, half_du = 0;
  double *speed = nullptr, *cap = nullptr, *hp = nullptr, *hq = nullptr, *hr = nullptr, *zp = nullptr,
         *zq = nullptr, *kind = nullptr;
  double *ds = nullptr, *c = nullptr, *fkq = nullptr, *fkinv = nullptr, *fzinv = nullptr, *bkq = nullptr,
         *bkinv = nullptr, *bzinv = nullptr;
  const double* from = nullptr;  // the values a pass's steps are computed ahead from: the caps or the backward w
  double *candidate = nullptr, *w = nullptr, *root = nullptr, *dt = nullptr;
  const double* coupled_in = nullptr;  // kCoupledCaps: count each of cap, hp, hq, hr, zp, zq
  double* coupled_out = nullptr;       // count bounds, then count bisection flags
};

enum class Loop {
  kPlanarSamples, kPlanarIntervals, kPlanarBrakeAhead, kPlanarAccelerateAhead,
  kSamples, kCoupledCaps, kIntervals, kBrakeAhead, kAccelerateAhead,
  kRoots, kIntervalTimes
};

[[gnu::always_inline]] inline void planar_samples(std::size_t count, const LoopJob& h, const double* __restrict tau,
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

[[gnu::always_inline]] inline void planar_intervals(std::size_t lo, std::size_t hi, double half_du, double ah2,
                                                    const double* __restrict speed, const double* __restrict hr,
                                                    double* __restrict ds, double* __restrict cc,
                                                    double* __restrict fkq, double* __restrict fkinv,
                                                    double* __restrict bkq, double* __restrict bkinv) {
  for (std::size_t a = lo; a < hi; ++a) {
    const PlanarInterval v = planar_interval(half_du, speed[a], speed[a + 1], hr[a], hr[a + 1], ah2);
    ds[a] = v.ds, cc[a] = v.c, fkq[a] = v.forward_kq, fkinv[a] = v.forward_kinv, bkq[a] = v.backward_kq,
    bkinv[a] = v.backward_kinv;
  }
}

// A planar pass's steps computed ahead of its chain: braking to each next sample's cap (from = cap), or
// accelerating from each sample's backward w (from = that).
template <bool Brake>
[[gnu::always_inline]] inline void planar_ahead(std::size_t lo, std::size_t hi, double ah2,
                                                const double* __restrict from, const double* __restrict cc,
                                                const double* __restrict ds, const double* __restrict hr,
                                                const double* __restrict kq, const double* __restrict kinv,
                                                double* __restrict ahead) {
  for (std::size_t i = lo; i < hi; ++i) {
    ahead[i] = Brake ? planar_brake(from[i + 1], cc[i], ds[i], hr[i], hr[i + 1], kq[i], kinv[i], ah2)
                     : planar_accelerate(from[i], cc[i], ds[i], hr[i], hr[i + 1], kq[i], kinv[i], ah2);
  }
}

// Any path's samples from the hodograph's Bernstein weights (a0..a2) and its derivative's (t): spatial_limits.
[[gnu::always_inline]] inline void spatial_samples(std::size_t count, const LoopJob& h, const double* __restrict tau,
                                                   const double* __restrict a0, const double* __restrict a1,
                                                   const double* __restrict a2, double* __restrict speed,
                                                   double* __restrict cap, double* __restrict hp,
                                                   double* __restrict hq, double* __restrict hr,
                                                   double* __restrict zp, double* __restrict zq,
                                                   double* __restrict kind) {
  const double d0x = h.d0x, d0y = h.d0y, d0z = h.d0z, d1x = h.d1x, d1y = h.d1y, d1z = h.d1z, d2x = h.d2x,
               d2y = h.d2y, d2z = h.d2z, e0x = h.e0x, e0y = h.e0y, e0z = h.e0z, e1x = h.e1x, e1y = h.e1y,
               e1z = h.e1z, vh2 = h.vh2, ah = h.ah, vv2 = h.vv2, av = h.av;
  for (std::size_t j = 0; j < count; ++j) {
    const double t = tau[j], u = 1.0 - t;
    const SpatialSample v = spatial_limits(
        a0[j] * d0x + a1[j] * d1x + a2[j] * d2x, a0[j] * d0y + a1[j] * d1y + a2[j] * d2y,
        a0[j] * d0z + a1[j] * d1z + a2[j] * d2z, u * e0x + t * e1x, u * e0y + t * e1y, u * e0z + t * e1z, vh2, ah,
        vv2, av);
    speed[j] = v.limits.speed, cap[j] = v.limits.cap, hp[j] = v.limits.hp, hq[j] = v.limits.hq;
    hr[j] = v.limits.hr, zp[j] = v.limits.zp, zq[j] = v.limits.zq, kind[j] = v.kind;
  }
}

[[gnu::always_inline]] inline void coupled_caps(std::size_t count, const double* __restrict in,
                                                double* __restrict out) {
  for (std::size_t q = 0; q < count; ++q) {
    const CoupledBound b = coupled_bound(in[q], in[count + q], in[2 * count + q], in[3 * count + q],
                                         in[4 * count + q], in[5 * count + q]);
    out[q] = b.bound, out[count + q] = b.bisect;
  }
}

[[gnu::always_inline]] inline void spatial_intervals(std::size_t lo, std::size_t hi, double half_du,
                                                     const double* __restrict speed, const double* __restrict hp,
                                                     const double* __restrict hq, const double* __restrict hr,
                                                     const double* __restrict zp, const double* __restrict zq,
                                                     double* __restrict ds, double* __restrict cc,
                                                     double* __restrict fkq, double* __restrict fkinv,
                                                     double* __restrict fzinv, double* __restrict bkq,
                                                     double* __restrict bkinv, double* __restrict bzinv) {
  for (std::size_t i = lo; i < hi; ++i) {
    const SpatialInterval v = spatial_interval(half_du, speed[i], speed[i + 1], hp[i], hp[i + 1], hq[i], hq[i + 1],
                                               hr[i], hr[i + 1], zp[i], zp[i + 1], zq[i], zq[i + 1]);
    ds[i] = v.ds, cc[i] = v.c, fkq[i] = v.forward_kq, fkinv[i] = v.forward_kinv, fzinv[i] = v.forward_zinv;
    bkq[i] = v.backward_kq, bkinv[i] = v.backward_kinv, bzinv[i] = v.backward_zinv;
  }
}

template <bool Brake>
[[gnu::always_inline]] inline void spatial_ahead(std::size_t lo, std::size_t hi, const double* __restrict from,
                                                 const double* __restrict cc, const double* __restrict ds,
                                                 const double* __restrict hp, const double* __restrict hq,
                                                 const double* __restrict hr, const double* __restrict zp,
                                                 const double* __restrict zq, const double* __restrict kq,
                                                 const double* __restrict kinv, const double* __restrict zinv,
                                                 double* __restrict ahead) {
  for (std::size_t i = lo; i < hi; ++i) {
    ahead[i] = Brake ? spatial_brake(from[i + 1], cc[i], ds[i], hp[i], hp[i + 1], hq[i + 1], hr[i], hr[i + 1],
                                     zp[i + 1], zq[i], zq[i + 1], kq[i], kinv[i], zinv[i])
                     : spatial_accelerate(from[i], cc[i], ds[i], hp[i], hp[i + 1], hq[i], hr[i], hr[i + 1], zp[i],
                                          zq[i], zq[i + 1], kq[i], kinv[i], zinv[i]);
  }
}

[[gnu::always_inline]] inline void roots(std::size_t lo, std::size_t hi, const double* __restrict w,
                                         double* __restrict root) {
  for (std::size_t i = lo; i < hi; ++i) root[i] = std::sqrt(w[i]);
}

// Each interval's time, 2 ds / (v_i + v_i+1).
[[gnu::always_inline]] inline void interval_times(std::size_t lo, std::size_t hi, const double* __restrict root,
                                                  const double* __restrict ds, double* __restrict dt) {
  for (std::size_t i = lo; i < hi; ++i) {
    const double v = root[i] + root[i + 1];
    dt[i] = v > 0.0 ? 2.0 * ds[i] / v : 0.0;
  }
}

template <Loop L>
[[gnu::always_inline]] inline void run_loop(const LoopJob& j) {
  if constexpr (L == Loop::kPlanarSamples) {  // samples lo..hi of one curve; the weights indexed from 0
    planar_samples(j.hi - j.lo, j, j.tau, j.a0, j.a1, j.a2, j.speed + j.lo, j.hr + j.lo, j.cap + j.lo);
  } else if constexpr (L == Loop::kPlanarIntervals) {
    planar_intervals(j.lo, j.hi, j.half_du, j.ah2, j.speed, j.hr, j.ds, j.c, j.fkq, j.fkinv, j.bkq, j.bkinv);
  } else if constexpr (L == Loop::kPlanarBrakeAhead) {
    planar_ahead<true>(j.lo, j.hi, j.ah2, j.from, j.c, j.ds, j.hr, j.bkq, j.bkinv, j.candidate);
  } else if constexpr (L == Loop::kPlanarAccelerateAhead) {
    planar_ahead<false>(j.lo, j.hi, j.ah2, j.from, j.c, j.ds, j.hr, j.fkq, j.fkinv, j.candidate);
  } else if constexpr (L == Loop::kSamples) {
    spatial_samples(j.hi - j.lo, j, j.tau, j.a0, j.a1, j.a2, j.speed + j.lo, j.cap + j.lo, j.hp + j.lo, j.hq + j.lo,
                    j.hr + j.lo, j.zp + j.lo, j.zq + j.lo, j.kind + j.lo);
  } else if constexpr (L == Loop::kCoupledCaps) {
    coupled_caps(j.hi - j.lo, j.coupled_in, j.coupled_out);
  } else if constexpr (L == Loop::kIntervals) {
    spatial_intervals(j.lo, j.hi, j.half_du, j.speed, j.hp, j.hq, j.hr, j.zp, j.zq, j.ds, j.c, j.fkq, j.fkinv,
                      j.fzinv, j.bkq, j.bkinv, j.bzinv);
  } else if constexpr (L == Loop::kBrakeAhead) {
    spatial_ahead<true>(j.lo, j.hi, j.from, j.c, j.ds, j.hp, j.hq, j.hr, j.zp, j.zq, j.bkq, j.bkinv, j.bzinv,
                        j.candidate);
  } else if constexpr (L == Loop::kAccelerateAhead) {
    spatial_ahead<false>(j.lo, j.hi, j.from, j.c, j.ds, j.hp, j.hq, j.hr, j.zp, j.zq, j.fkq, j.fkinv, j.fzinv,
                         j.candidate);
  } else if constexpr (L == Loop::kRoots) {
    roots(j.lo, j.hi, j.w, j.root);
  } else {
    interval_times(j.lo, j.hi, j.root, j.ds, j.dt);
  }
}

// run_loop for the loop named at run time.
template <Loop L = Loop::kPlanarSamples>
[[gnu::always_inline]] inline void run_any_loop(Loop loop, const LoopJob& job) {
  if (loop == L) run_loop<L>(job);
  if constexpr (L != Loop::kIntervalTimes) {
    if (loop != L) run_any_loop<static_cast<Loop>(static_cast<int>(L) + 1)>(loop, job);
  }
}

// The loops compiled for the widest instruction set this processor has (instruction_sets.cpp).
struct LoopEngine {
  void (*run)(Loop, const LoopJob&);
  const char* isa;  // "avx512", "avx2" or "baseline"
};
const LoopEngine& loop_engine();

}  // namespace survplan::profile
