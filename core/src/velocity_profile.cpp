// Time-optimal parameterisation of a path under the four limits of VehicleLimits; the model is in docs/tte.md.
#include "survplan/core/velocity_profile.hpp"

#include <algorithm>
#include <cmath>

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

// Largest w_next with (w_next - w) / (2 ds) within the horizontal limit at the other sample (docs/tte.md):
// (w c k + sqrt(K hq - hr c^2 w^2)) / K with K = hr + k^2, c = 1 / (2 ds), k = c +- hp.
void other_end(double k, double hq, double hr, double& kq, double& kinv) {
  if (k <= 0.0 || std::isinf(hq)) {
    kq = kInf, kinv = 1.0;  // never binding
  } else {
    const double big_k = hr + k * k;
    kq = big_k * hq, kinv = 1.0 / big_k;
  }
}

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
                    &bzinv_, &w_, &ahead_})
      v->resize(n);
  }
  if (tangent_.size() < 2 * segments) tangent_.resize(2 * segments);
}

// Coefficients of sample i from d1 = dX/du and d2 = d2X/du2, through the unit tangent T = d1 / |d1| and the
// curvature vector kappa = (d2 - (d2.T) T) / |d1|^2 (docs/tte.md, "Limits at a sample").
void VelocityProfiler::set_sample(std::size_t i, const Vec3& d1, const Vec3& d2) {
  const double ah = limits_.a_horiz, av = limits_.a_vert;
  const double speed = d1.norm();
  speed_[i] = speed;
  if (speed <= kTinySpeed) {  // a cusp of the parameterisation: pass it at rest
    cap_[i] = 0.0, hp_[i] = 0.0, hq_[i] = kInf, hr_[i] = 0.0, zp_[i] = 0.0, zq_[i] = kInf;
    return;
  }
  const Vec3 t = d1 / speed;
  const Vec3 kappa = (d2 - d2.dot(t) * t) / (speed * speed);
  const double b2 = t.x() * t.x() + t.y() * t.y();
  double cap = kUnbounded;
  if (b2 > 1e-20) {
    const double cross = kappa.x() * t.y() - kappa.y() * t.x();
    hp_[i] = (kappa.x() * t.x() + kappa.y() * t.y()) / b2;
    hq_[i] = ah * ah / b2;
    hr_[i] = cross * cross / (b2 * b2);
    cap = std::min(cap, limits_.v_horiz * limits_.v_horiz / b2);  // |v_xy| <= v_horiz
    if (cross != 0.0) cap = std::min(cap, ah * std::sqrt(b2) / std::abs(cross));  // eq. 8: w kappa_h <= a_horiz
  } else {  // vertical flight: the horizontal acceleration is w |kappa_xy| alone
    hp_[i] = 0.0, hq_[i] = kInf, hr_[i] = 0.0;
    const double k2 = std::hypot(kappa.x(), kappa.y());
    if (k2 > 0.0) cap = std::min(cap, ah / k2);
  }
  if (t.z() * t.z() > 1e-20) {
    zp_[i] = kappa.z() / t.z(), zq_[i] = av / std::abs(t.z());
    cap = std::min(cap, limits_.v_vert * limits_.v_vert / (t.z() * t.z()));  // |v_z| <= v_vert
    cap = coupled_cap(cap, hp_[i], hq_[i], hr_[i], zp_[i], zq_[i]);        // |a_xy| and |a_z| at once
  } else {
    zp_[i] = 0.0, zq_[i] = kInf;
    if (kappa.z() != 0.0) cap = std::min(cap, av / std::abs(kappa.z()));  // the vertical acceleration of a turn
  }
  cap_[i] = cap;
}

// Intervals of one segment (samples first..first+count): arc length by the trapezoid rule on |dX/du|, c = 1/(2 ds),
// and the coefficients of the limits at the far ends of each interval (docs/tte.md, "Both ends").
void VelocityProfiler::set_intervals(std::size_t first, std::size_t count, bool planar) {
  const double half_du = 0.5 / static_cast<double>(count);
  const double ah2 = limits_.a_horiz * limits_.a_horiz;
  double *ds = ds_.data(), *cc = c_.data(), *fkq = fkq_.data(), *fkinv = fkinv_.data(), *bkq = bkq_.data(),
         *bkinv = bkinv_.data();
  const double *speed = speed_.data(), *hr = hr_.data();
  if (planar) {  // hp = 0: K = hr + c^2 on both sides, hq = a_horiz^2
    for (std::size_t i = first; i < first + count; ++i) {
      const double d = std::max(half_du * (speed[i] + speed[i + 1]), 1e-300);
      const double c = 0.5 / d;
      const double kf = hr[i + 1] + c * c, kb = hr[i] + c * c;
      ds[i] = d, cc[i] = c;
      fkq[i] = kf * ah2, fkinv[i] = 1.0 / kf, bkq[i] = kb * ah2, bkinv[i] = 1.0 / kb;
    }
    return;
  }
  for (std::size_t i = first; i < first + count; ++i) {
    const double d = std::max(half_du * (speed[i] + speed[i + 1]), 1e-300);
    const double c = 0.5 / d;
    ds[i] = d, cc[i] = c;
    other_end(c + hp_[i + 1], hq_[i + 1], hr[i + 1], fkq[i], fkinv[i]);
    other_end(c - hp_[i], hq_[i], hr[i], bkq[i], bkinv[i]);
    fzinv_[i] = std::isinf(zq_[i + 1]) || c + zp_[i + 1] <= 0.0 ? kInf : 1.0 / (c + zp_[i + 1]);
    bzinv_[i] = std::isinf(zq_[i]) || c - zp_[i] <= 0.0 ? kInf : 1.0 / (c - zp_[i]);
  }
}

// The interior local minima of |dX/du| of a cubic (its "dips"): the hodograph D(u) = P + Q u + R u^2 is quadratic,
// so (D . D')(u) = 2 R.R u^3 + 3 Q.R u^2 + (Q.Q + 2 P.R) u + P.Q is a cubic; its roots where it rises through zero
// are the minima. They are isolated between the cubic's critical points and found by bisection. At most two.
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
    for (int it = 0; it < 34 && hi - lo > 1e-10; ++it) {  // 2^-34 in u: far finer than any sample spacing
      const double mid = 0.5 * (lo + hi);
      (f(mid) < 0.0 ? lo : hi) = mid;
    }
    const double u = 0.5 * (lo + hi);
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
  const Vec3 d0 = 3.0 * (curve.b[1] - curve.b[0]), d1 = 3.0 * (curve.b[2] - curve.b[1]),
             d2 = 3.0 * (curve.b[3] - curve.b[2]);
  const Vec3 e0 = 2.0 * (d1 - d0), e1 = 2.0 * (d2 - d1);
  const bool uniform = k == static_cast<std::size_t>(options_.samples_per_segment);
  if (planar) {
    // Constant altitude: T is horizontal, kappa is perpendicular to it, so hp = 0 and hq = a_horiz^2 for every
    // sample, hr = kappa^2 = cross^2 / |X'|^6, and the cap is min(v_horiz^2, a_horiz / kappa). Branch-free.
    const double vh2 = limits_.v_horiz * limits_.v_horiz, ah = limits_.a_horiz;
    double* cap = cap_.data() + first;
    double* hr = hr_.data() + first;
    double* speed = speed_.data() + first;
    auto kernel = [&](std::size_t j, double t, double a0, double a1, double a2) {
      const double r1x = a0 * d0.x() + a1 * d1.x() + a2 * d2.x();
      const double r1y = a0 * d0.y() + a1 * d1.y() + a2 * d2.y();
      const double r2x = e0.x() + t * (e1.x() - e0.x()), r2y = e0.y() + t * (e1.y() - e0.y());
      const double sp2 = r1x * r1x + r1y * r1y;
      const double sp = std::sqrt(sp2);
      const double cross = std::abs(r1x * r2y - r1y * r2x);
      const double sp3 = sp2 * sp;
      const bool moving = sp > kTinySpeed;
      speed[j] = sp;
      hr[j] = moving ? cross * cross / (sp3 * sp3) : 0.0;
      cap[j] = moving ? std::min(vh2, ah * sp3 / std::max(cross, 1e-300)) : 0.0;
    };
    if (uniform) {  // precomputed Bernstein weights; a separate loop so that it vectorises
      const double *w0 = w0_.data(), *w1 = w1_.data(), *w2 = w2_.data(), *tau = tau_.data();
      for (std::size_t j = 0; j <= k; ++j) kernel(j, tau[j], w0[j], w1[j], w2[j]);
    } else {
      const double inv_k = 1.0 / static_cast<double>(k);
      for (std::size_t j = 0; j <= k; ++j) {
        const double t = static_cast<double>(j) * inv_k, u = 1.0 - t;
        kernel(j, t, u * u, 2.0 * u * t, t * t);
      }
    }
  } else if (uniform) {
    for (std::size_t j = 0; j <= k; ++j) {
      set_sample(first + j, w0_[j] * d0 + w1_[j] * d1 + w2_[j] * d2, (1.0 - tau_[j]) * e0 + tau_[j] * e1);
    }
  } else {
    for (std::size_t j = 0; j <= k; ++j) {
      const double t = static_cast<double>(j) / static_cast<double>(k), u = 1.0 - t;
      set_sample(first + j, u * u * d0 + 2.0 * u * t * d1 + t * t * d2, u * e0 + t * e1);
    }
  }
  // Cusp guard for what refinement leaves: the samples around a dip of |dX/du| get the bound of its sharpest
  // point, so that the intervals around it honour it too.
  for (int d = 0; d < dips.count; ++d) {
    const auto j = std::min(static_cast<std::size_t>(dips.tau[d] * static_cast<double>(k)), k - 1);
    if (dips.speed[d] >= kCuspRatio * std::min(speed_[first + j], speed_[first + j + 1])) continue;
    const std::size_t i = first + j;
    const double saved[] = {speed_[i], hp_[i], hq_[i], hr_[i], zp_[i], zq_[i], cap_[i]};
    set_sample(i, curve.derivative(dips.tau[d]), curve.derivative2(dips.tau[d]));
    const double sharp = cap_[i];
    speed_[i] = saved[0], hp_[i] = saved[1], hq_[i] = saved[2], hr_[i] = saved[3], zp_[i] = saved[4];
    zq_[i] = saved[5], cap_[i] = saved[6];
    for (std::size_t q = first + (j >= kCuspReach ? j - kCuspReach : 0); q <= first + std::min(k, j + 1 + kCuspReach);
         ++q) {
      cap_[q] = std::min(cap_[q], sharp);
    }
  }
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

// Backward pass: the largest w_i from which the vehicle brakes to w_i+1 with the limits met at both samples.
// Forward pass: the largest w_i+1 reachable by accelerating from w_i with the limits met at both samples.
// Both are chains of square roots; where the input of a step is the value it was before the pass (the cap, or the
// backward result), the step's candidate was computed beforehand in a loop without that chain, so the chain is
// paid only inside braking and accelerating stretches. The result is the same either way.
template <bool Planar>
double VelocityProfiler::passes(std::size_t m) {
  double* w = w_.data();
  double* ahead = ahead_.data();
  const double *cap = cap_.data(), *hp = hp_.data(), *hr = hr_.data(), *zp = zp_.data(), *zq = zq_.data();
  const double* hq = Planar ? nullptr : hq_.data();
  const double *ds = ds_.data(), *cc = c_.data();
  const double *fkq = fkq_.data(), *fkinv = fkinv_.data(), *fzinv = fzinv_.data();
  const double *bkq = bkq_.data(), *bkinv = bkinv_.data(), *bzinv = bzinv_.data();
  const double ah2 = limits_.a_horiz * limits_.a_horiz;
  // Largest w_i that brakes to wn over interval i; largest w_i+1 reached from wi over interval i.
  // `root` is eq. 9: the tangential acceleration the radial one leaves, a_tan^2 = a_horiz^2 - w^2 kappa_h^2 (w = v^2).
  auto brake = [&](std::size_t i, double wn) {
    const double c = cc[i];
    if constexpr (Planar) {
      const double root = std::sqrt(std::max(0.0, ah2 - wn * wn * hr[i + 1]));
      const double at_start = (wn * c * c + std::sqrt(std::max(0.0, bkq[i] - hr[i] * c * c * wn * wn))) * bkinv[i];
      return std::min(wn + 2.0 * ds[i] * root, at_start);
    } else {
      const double root = std::sqrt(std::max(0.0, hq[i + 1] - wn * wn * hr[i + 1]));
      const double lo = std::max(-wn * hp[i + 1] - root, -wn * zp[i + 1] - zq[i + 1]);
      const double at_start_h =
          (wn * c * (c - hp[i]) + std::sqrt(std::max(0.0, bkq[i] - hr[i] * c * c * wn * wn))) * bkinv[i];
      const double at_start_z = (wn * c + zq[i]) * bzinv[i];
      return std::min({wn - 2.0 * ds[i] * lo, at_start_h, at_start_z});
    }
  };
  auto accelerate = [&](std::size_t i, double wi) {
    const double c = cc[i];
    if constexpr (Planar) {
      const double root = std::sqrt(std::max(0.0, ah2 - wi * wi * hr[i]));
      const double at_end = (wi * c * c + std::sqrt(std::max(0.0, fkq[i] - hr[i + 1] * c * c * wi * wi))) * fkinv[i];
      return std::min(wi + 2.0 * ds[i] * root, at_end);
    } else {
      const double root = std::sqrt(std::max(0.0, hq[i] - wi * wi * hr[i]));
      const double hi = std::min(-wi * hp[i] + root, -wi * zp[i] + zq[i]);
      const double at_end_h =
          (wi * c * (c + hp[i + 1]) + std::sqrt(std::max(0.0, fkq[i] - hr[i + 1] * c * c * wi * wi))) * fkinv[i];
      const double at_end_z = (wi * c + zq[i + 1]) * fzinv[i];
      return std::min({wi + 2.0 * ds[i] * hi, at_end_h, at_end_z});
    }
  };
  const std::size_t n = first_[m];
  for (std::size_t i = 0; i + 1 < n; ++i) ahead[i] = brake(i, cap[i + 1]);
  for (std::size_t s = m; s-- > 0;) {
    const std::size_t base = first_[s];
    for (std::size_t i = base + intervals_[s]; i-- > base;) {
      const double wn = w[i + 1];
      const double candidate = wn == cap[i + 1] ? ahead[i] : brake(i, wn);
      w[i] = std::max(0.0, std::min(w[i], candidate));
    }
    if (s > 0) w[base - 1] = std::min(w[base - 1], w[base]);  // one speed on both sides of a joint
  }
  for (std::size_t i = 0; i + 1 < n; ++i) ahead[i] = accelerate(i, w[i]);
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t base = first_[s];
    bool untouched = true;  // w[i] still holds the value `ahead` was computed from
    if (s > 0 && w[base - 1] < w[base]) w[base] = w[base - 1], untouched = false;
    double wi = w[base];
    for (std::size_t i = base; i < base + intervals_[s]; ++i) {
      const double candidate = untouched ? ahead[i] : accelerate(i, wi);
      const double next = std::max(0.0, std::min(w[i + 1], candidate));
      untouched = next == w[i + 1];
      wi = w[i + 1] = next;
    }
  }
  // Time, off the passes' dependency chain. A joint's zero-length step contributes nothing.
  double time = 0.0;
  for (std::size_t s = 0; s < m; ++s) {
    for (std::size_t i = first_[s]; i < first_[s] + intervals_[s]; ++i) {
      const double v = std::sqrt(w[i]) + std::sqrt(w[i + 1]);
      time += v > 0.0 ? 2.0 * ds[i] / v : 0.0;
    }
  }
  return time;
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
