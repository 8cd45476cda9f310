// Sampling a path for the profile: where near-cusps need more samples, the limits at every sample, and the
// intervals between them.
#include <algorithm>
#include <cmath>

#include "stages.hpp"

namespace survplan {

using namespace profile;

namespace {

// A dip of |dX/du| between two samples below this share of both samples' values is treated as a near-cusp.
constexpr double kCuspRatio = 0.9;
// ... and the samples that far on either side of the dip's interval get the sharpest point's bound.
constexpr std::size_t kCuspReach = 2;
// Refinement of near-cusp curves: samples across the dip's width.
constexpr double kCuspSamples = 8.0;

// The Bernstein coefficients of a cubic's first derivative (d0, d1, d2: dX/du = sum of d_i times the quadratic
// basis) and of its second (e0, e1: linear), from which every sample's derivatives are formed.
struct Hodograph {
  Vec3 d0, d1, d2, e0, e1;
};
Hodograph hodograph(const CubicBezier& curve) {
  Hodograph h;
  h.d0 = 3.0 * (curve.b[1] - curve.b[0]), h.d1 = 3.0 * (curve.b[2] - curve.b[1]);
  h.d2 = 3.0 * (curve.b[3] - curve.b[2]);
  h.e0 = 2.0 * (h.d1 - h.d0), h.e1 = 2.0 * (h.d2 - h.d1);
  return h;
}

// The Bernstein weights of a refined curve's k + 1 samples, u_j = j / k (in 2D j * (1 / k)), into `to`: u, then
// the three weights, k + 1 each.
void refined_weights(std::size_t k, bool planar, double* to) {
  const std::size_t count = k + 1;
  const double inv_k = 1.0 / static_cast<double>(k);
  for (std::size_t j = 0; j <= k; ++j) {
    const double t = planar ? static_cast<double>(j) * inv_k : static_cast<double>(j) / static_cast<double>(k);
    const double u = 1.0 - t;
    to[j] = t, to[count + j] = u * u, to[2 * count + j] = 2.0 * u * t, to[3 * count + j] = t * t;
  }
}

void store(detail::SampleArrays& a, std::size_t i, const SampleLimits& s) {
  a.speed[i] = s.speed, a.cap[i] = s.cap, a.hp[i] = s.hp, a.hq[i] = s.hq, a.hr[i] = s.hr, a.zp[i] = s.zp;
  a.zq[i] = s.zq;
}

// The cusp guard for what refinement leaves: where |dX/du| dips well below both samples around it, the samples
// near the dip get the cap of its sharpest point, so that the intervals around it honour it too.
void guard_cusps(const CubicBezier& curve, const CuspDips& dips, std::size_t k, const VehicleLimits& limits,
                 const double* speed, double* cap) {
  for (int d = 0; d < dips.count; ++d) {
    const auto j = std::min(static_cast<std::size_t>(dips.tau[d] * static_cast<double>(k)), k - 1);
    if (dips.speed[d] >= kCuspRatio * std::min(speed[j], speed[j + 1])) continue;
    const double sharp = sample_limits(curve.derivative(dips.tau[d]), curve.derivative2(dips.tau[d]), limits).cap;
    for (std::size_t q = j >= kCuspReach ? j - kCuspReach : 0; q <= std::min(k, j + 1 + kCuspReach); ++q) {
      cap[q] = std::min(cap[q], sharp);
    }
  }
}

}  // namespace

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

namespace detail {

void ProfileWorkspace::resize(std::size_t n, std::size_t segments) {
  if (samples.cap.size() < n) {
    SampleArrays& s = samples;
    IntervalArrays& i = intervals;
    PassArrays& p = passes;
    for (auto* v : {&s.speed, &s.cap, &s.hp, &s.hq, &s.hr, &s.zp, &s.zq, &s.kind, &i.ds, &i.c, &i.forward_kq,
                    &i.forward_kinv, &i.forward_zinv, &i.backward_kq, &i.backward_kinv, &i.backward_zinv, &p.w,
                    &p.backward, &p.candidate, &p.root, &p.dt})
      v->resize(n);
    p.joint.resize(n);
  }
  if (layout.tangent.size() < 2 * segments) layout.tangent.resize(2 * segments);
}

LoopJob loop_job(ProfileWorkspace& work, const VehicleLimits& limits) {
  LoopJob job;
  job.vh2 = limits.v_horiz * limits.v_horiz, job.ah = limits.a_horiz, job.ah2 = limits.a_horiz * limits.a_horiz;
  job.vv2 = limits.v_vert * limits.v_vert, job.av = limits.a_vert;
  SampleArrays& s = work.samples;
  job.speed = s.speed.data(), job.cap = s.cap.data(), job.hp = s.hp.data(), job.hq = s.hq.data();
  job.hr = s.hr.data(), job.zp = s.zp.data(), job.zq = s.zq.data(), job.kind = s.kind.data();
  IntervalArrays& i = work.intervals;
  job.ds = i.ds.data(), job.c = i.c.data(), job.fkq = i.forward_kq.data(), job.fkinv = i.forward_kinv.data();
  job.fzinv = i.forward_zinv.data(), job.bkq = i.backward_kq.data(), job.bkinv = i.backward_kinv.data();
  job.bzinv = i.backward_zinv.data();
  PassArrays& p = work.passes;
  job.w = p.w.data(), job.candidate = p.candidate.data(), job.root = p.root.data(), job.dt = p.dt.data();
  return job;
}

// Near a dip |dX/du|^2 ~ m^2 + |X''|^2 (u - u*)^2, so the curvature peak is about m / |X''| wide in u; the
// sharpest gets at least kCuspSamples samples, up to max_refinement times the default.
std::size_t intervals_for(const CubicBezier& curve, CuspDips& dips, const ProfileOptions& options) {
  const std::size_t k = static_cast<std::size_t>(options.samples_per_segment);
  dips = find_dips(curve);
  const double wanted = kCuspSamples / static_cast<double>(k);
  double factor = 1.0;
  auto consider = [&](double tau, double speed) {
    const double second = curve.derivative2(tau).norm();
    if (second <= 0.0 || speed >= wanted * second) return;
    const double width = speed / second;
    factor = std::max(factor, std::min(static_cast<double>(options.max_refinement),
                                       std::ceil(wanted / std::max(width, 1e-300))));
  };
  for (int i = 0; i < dips.count; ++i) consider(dips.tau[i], dips.speed[i]);
  // A very short end tangent is a dip at the end: a hook the uniform samples would cut.
  consider(0.0, curve.derivative(0.0).norm());
  consider(1.0, curve.derivative(1.0).norm());
  return k * static_cast<std::size_t>(factor);
}

void sample_bezier(ProfileWorkspace& work, const VehicleLimits& limits, const ProfileOptions& options,
                   const CubicBezier& curve, const CuspDips& dips, std::size_t first, std::size_t k, bool planar) {
  const Hodograph h = hodograph(curve);  // named, not a structured binding: clang 14 cannot capture those
  const Vec3 &d0 = h.d0, &d1 = h.d1, &d2 = h.d2, &e0 = h.e0, &e1 = h.e1;
  LoopJob job = loop_job(work, limits);
  job.lo = first, job.hi = first + k + 1;
  job.d0x = d0.x(), job.d0y = d0.y(), job.d0z = d0.z(), job.d1x = d1.x(), job.d1y = d1.y(), job.d1z = d1.z();
  job.d2x = d2.x(), job.d2y = d2.y(), job.d2z = d2.z();
  job.e0x = e0.x(), job.e0y = e0.y(), job.e0z = e0.z(), job.e1x = e1.x(), job.e1y = e1.y(), job.e1z = e1.z();
  Weights& weights = work.weights;
  if (k == static_cast<std::size_t>(options.samples_per_segment)) {  // the precomputed uniform weights
    job.tau = weights.tau.data(), job.a0 = weights.w0.data(), job.a1 = weights.w1.data(), job.a2 = weights.w2.data();
  } else {
    weights.refined.resize(4 * (k + 1));
    refined_weights(k, planar, weights.refined.data());
    job.tau = weights.refined.data(), job.a0 = job.tau + k + 1, job.a1 = job.a0 + k + 1, job.a2 = job.a1 + k + 1;
  }
  const LoopEngine& engine = loop_engine();
  SampleArrays& s = work.samples;
  if (planar) {
    engine.run(Loop::kPlanarSamples, job);
  } else {
    engine.run(Loop::kSamples, job);
    auto decide = [&](std::size_t j) {  // what the vector loop leaves to sample_limits' branches
      const double t = job.tau[j], u = 1.0 - t;
      store(s, first + j, sample_limits(job.a0[j] * d0 + job.a1[j] * d1 + job.a2[j] * d2, u * e0 + t * e1, limits));
    };
    std::vector<std::size_t>& coupled = work.coupled.index;
    coupled.clear();
    for (std::size_t j = 0; j <= k; ++j) {
      if (s.kind[first + j] == kAtRestOrVertical) decide(j);
      if (s.kind[first + j] == kCoupled) coupled.push_back(j);
    }
    if (!coupled.empty()) {  // the climbing samples whose coupled bound lies below the cap, in a vector loop
      const std::size_t count = coupled.size();
      work.coupled.packed.resize(8 * count);
      double* packed = work.coupled.packed.data();
      for (std::size_t q = 0; q < count; ++q) {
        const std::size_t i = first + coupled[q];
        std::size_t at = q;
        for (const double v : {s.cap[i], s.hp[i], s.hq[i], s.hr[i], s.zp[i], s.zq[i]}) packed[at] = v, at += count;
      }
      job.lo = 0, job.hi = count, job.coupled_in = packed, job.coupled_out = packed + 6 * count;
      engine.run(Loop::kCoupledCaps, job);
      for (std::size_t q = 0; q < count; ++q) {
        const std::size_t j = coupled[q];
        if (job.coupled_out[count + q] != 0.0) decide(j);  // the bisection
        else s.cap[first + j] = job.coupled_out[q];
      }
    }
  }
  guard_cusps(curve, dips, k, limits, s.speed.data() + first, s.cap.data() + first);
}

void sample_segment(ProfileWorkspace& work, const VehicleLimits& limits, const Segment& segment, std::size_t first,
                    std::size_t count) {
  for (std::size_t j = 0; j <= count; ++j) {
    const double u = static_cast<double>(j) / static_cast<double>(count);  // at the usual count, the weights' tau bits
    store(work.samples, first + j, sample_limits(derivative(segment, u), derivative2(segment, u), limits));
  }
}

void set_intervals(ProfileWorkspace& work, const VehicleLimits& limits, std::size_t first, std::size_t count,
                   bool planar) {
  LoopJob job = loop_job(work, limits);
  job.lo = first, job.hi = first + count, job.half_du = 0.5 / static_cast<double>(count);
  // Planar: hp = 0, so K = hr + c^2 on both sides and hq = a_horiz^2.
  loop_engine().run(planar ? Loop::kPlanarIntervals : Loop::kIntervals, job);
}

}  // namespace detail
}  // namespace survplan
