// The backward and forward passes of the profile (docs/tte.md, "Passes") and the time they give.
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>

#include "stages.hpp"

namespace survplan::detail {
namespace {

using namespace profile;

// A pass's chain x_j = step(j, x_j-1), x_-1 = first, written to *out(j) for steps j = 0..count-1, in K chunks whose
// chains run interleaved, so that their square roots hide each other's latency. Each chunk but the first starts
// from a guess, guess(j0) (the value before the pass); once the chunk before it is final, a chunk whose guess was
// wrong is redone from the true value until a step gives the bits it gave before, from where on nothing changes.
// Inside a braking or accelerating stretch that crosses a chunk's start, the redo is the rest of the stretch; the
// result is the sequential chain's, bit for bit.
template <std::size_t K, class Out, class Step, class Guess>
[[gnu::always_inline]] inline void interleaved_chain(std::size_t count, double first, Out&& out, Step&& step,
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
// BM_TourTTE and BM_WindowTTE). 3D keeps one chain: interleaved, it measured 2x slower.
constexpr std::size_t kChainChunk = 16;

template <bool Interleave, class Out, class Step, class Guess>
[[gnu::always_inline]] inline void chain(std::size_t count, double first, Out&& out, Step&& step, Guess&& guess) {
  if (!Interleave) {
    for (std::size_t j = 0; j < count; ++j) *out(j) = first = step(j, first);
  } else if (count >= 32 * kChainChunk) {
    interleaved_chain<8>(count, first, out, step, guess);
  } else if (count >= 4 * kChainChunk) {
    interleaved_chain<4>(count, first, out, step, guess);
  } else if (count >= 2 * kChainChunk) {
    interleaved_chain<2>(count, first, out, step, guess);
  } else {
    for (std::size_t j = 0; j < count; ++j) *out(j) = first = step(j, first);
  }
}

}  // namespace

// Backward pass: the largest w_i from which the vehicle brakes to w_i+1 with the limits met at both samples.
// Forward pass: the largest w_i+1 reachable by accelerating from w_i with the limits met at both samples.
// Both are chains of square roots; where the input of a step is the value it was before the pass (the cap, or the
// backward result), the step's candidate was computed beforehand in a loop without that chain, so the chain is
// paid only inside braking and accelerating stretches. A joint (the zero-length step between two curves' copies of
// a sample) passes the smaller speed on. The backward pass reads w and writes `backward`; the forward pass reads
// `backward` and writes w.
template <bool Planar>
double run_passes(ProfileWorkspace& work, const VehicleLimits& limits, std::size_t m) {
  const Layout& layout = work.layout;
  const std::size_t n = layout.first[m];
  double* w = work.passes.w.data();
  double* wb = work.passes.backward.data();
  std::uint8_t* joint = work.passes.joint.data();
  const double* ahead = work.passes.candidate.data();
  const SampleArrays& s = work.samples;
  const double *cap = s.cap.data(), *hp = s.hp.data(), *hr = s.hr.data(), *zp = s.zp.data(), *zq = s.zq.data();
  const double* hq = Planar ? nullptr : s.hq.data();
  const IntervalArrays& iv = work.intervals;
  const double *ds = iv.ds.data(), *cc = iv.c.data();
  const double *fkq = iv.forward_kq.data(), *fkinv = iv.forward_kinv.data(), *fzinv = iv.forward_zinv.data();
  const double *bkq = iv.backward_kq.data(), *bkinv = iv.backward_kinv.data(), *bzinv = iv.backward_zinv.data();
  const double ah2 = limits.a_horiz * limits.a_horiz;
  std::fill_n(joint, n, std::uint8_t{0});
  for (std::size_t seg = 1; seg < m; ++seg) joint[layout.first[seg] - 1] = 1;
  // Largest w_i that brakes to wn over interval i; largest w_i+1 reached from wi over interval i.
  auto brake = [&](std::size_t i, double wn) {
    if constexpr (Planar) {
      return planar_brake(wn, cc[i], ds[i], hr[i], hr[i + 1], bkq[i], bkinv[i], ah2);
    } else {
      return spatial_brake(wn, cc[i], ds[i], hp[i], hp[i + 1], hq[i + 1], hr[i], hr[i + 1], zp[i + 1], zq[i],
                           zq[i + 1], bkq[i], bkinv[i], bzinv[i]);
    }
  };
  auto accelerate = [&](std::size_t i, double wi) {
    if constexpr (Planar) {
      return planar_accelerate(wi, cc[i], ds[i], hr[i], hr[i + 1], fkq[i], fkinv[i], ah2);
    } else {
      return spatial_accelerate(wi, cc[i], ds[i], hp[i], hp[i + 1], hq[i], hr[i], hr[i + 1], zp[i], zq[i], zq[i + 1],
                                fkq[i], fkinv[i], fzinv[i]);
    }
  };
  LoopJob job = loop_job(work, limits);
  job.lo = 0, job.hi = n - 1;
  const LoopEngine& engine = loop_engine();
  // Backward, step j on sample i = n - 2 - j from wn = w at i + 1.
  job.from = cap;
  engine.run(Planar ? Loop::kPlanarBrakeAhead : Loop::kBrakeAhead, job);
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
  job.from = wb;
  engine.run(Planar ? Loop::kPlanarAccelerateAhead : Loop::kAccelerateAhead, job);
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
  job.lo = 0, job.hi = n;
  engine.run(Loop::kRoots, job);
  const double* dt = work.passes.dt.data();
  double time = 0.0;
  for (std::size_t seg = 0; seg < m; ++seg) {
    job.lo = layout.first[seg], job.hi = layout.first[seg] + layout.intervals[seg];
    engine.run(Loop::kIntervalTimes, job);
    for (std::size_t i = job.lo; i < job.hi; ++i) time += dt[i];
  }
  return time;
}

template double run_passes<true>(ProfileWorkspace&, const VehicleLimits&, std::size_t);
template double run_passes<false>(ProfileWorkspace&, const VehicleLimits&, std::size_t);

}  // namespace survplan::detail
