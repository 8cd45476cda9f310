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
// Joints whose tangents differ by more than this angle [rad] are corners, where the vehicle has to stop.
constexpr double kG1Tolerance = 1e-6;
// A dip of |dX/du| between two samples below this share of both samples' values is treated as a near-cusp.
constexpr double kCuspRatio = 0.9;
// ... and the samples that far on either side of the dip's interval get the sharpest point's bound.
constexpr std::size_t kCuspReach = 2;
// Refinement of near-cusp curves: samples across the dip's width, and the most intervals as a multiple of the default.
constexpr double kCuspSamples = 8.0;
constexpr std::size_t kMaxRefinement = 256;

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
  const auto k = static_cast<std::size_t>(options_.samples_per_segment);
  w0_.resize(k + 1), w1_.resize(k + 1), w2_.resize(k + 1), tau_.resize(k + 1);
  for (std::size_t j = 0; j <= k; ++j) {
    const double t = static_cast<double>(j) / static_cast<double>(k), s = 1.0 - t;
    tau_[j] = t, w0_[j] = s * s, w1_[j] = 2.0 * s * t, w2_[j] = t * t;
  }
}

void VelocityProfiler::resize(std::size_t n, std::size_t segments) {
  if (cap_.size() < n) {
    for (auto* v : {&cap_, &hp_, &hq_, &hr_, &zp_, &zq_, &speed_, &ds_, &fkq_, &fkinv_, &fzinv_, &bkq_, &bkinv_,
                    &bzinv_, &w_})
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

// Interval i between samples i and i+1 of one segment: arc length by the trapezoid rule on |dX/du|, and the
// coefficients of the limits at its far ends.
void VelocityProfiler::set_interval(std::size_t i, double du) {
  const double ds = std::max(0.5 * du * (speed_[i] + speed_[i + 1]), 1e-300);
  ds_[i] = ds;
  const double c = 0.5 / ds;
  other_end(c + hp_[i + 1], hq_[i + 1], hr_[i + 1], fkq_[i], fkinv_[i]);
  other_end(c - hp_[i], hq_[i], hr_[i], bkq_[i], bkinv_[i]);
  fzinv_[i] = std::isinf(zq_[i + 1]) || c + zp_[i + 1] <= 0.0 ? kInf : 1.0 / (c + zp_[i + 1]);
  bzinv_[i] = std::isinf(zq_[i]) || c - zp_[i] <= 0.0 ? kInf : 1.0 / (c - zp_[i]);
}

// Intervals for a curve: the default, or more where |dX/du| dips so sharply between samples (a near-cusp) that the
// curvature peak would fall between them. Near the dip |dX/du|^2 ~ m^2 + |X''|^2 (u - u*)^2, so the peak is about
// m / |X''| wide in u; it gets at least kCuspSamples samples, up to kMaxRefinement times the default count.
std::size_t VelocityProfiler::intervals_for(const CubicBezier& curve) const {
  const std::size_t k = static_cast<std::size_t>(options_.samples_per_segment);
  const Vec3 d0 = 3.0 * (curve.b[1] - curve.b[0]), d1 = 3.0 * (curve.b[2] - curve.b[1]),
             d2 = 3.0 * (curve.b[3] - curve.b[2]);
  const double max_second = 2.0 * std::max((d1 - d0).norm(), (d2 - d1).norm());
  const CubicBezier hodograph{{d0, (d0 + 2.0 * d1) / 3.0, (2.0 * d1 + d2) / 3.0, d2}};
  const double wanted = kCuspSamples / static_cast<double>(k);
  if (distance_lower_bound(hodograph, Vec3::Zero()) >= wanted * max_second) return k;  // no sharp dip possible
  const ClosestPoint dip = closest_point(hodograph, Vec3::Zero());
  const double second = curve.derivative2(dip.tau).norm();
  if (second <= 0.0 || dip.distance >= wanted * second) return k;
  const double width = dip.distance / second;
  const double factor = std::min(static_cast<double>(kMaxRefinement), std::ceil(wanted / std::max(width, 1e-300)));
  return k * static_cast<std::size_t>(factor);
}

void VelocityProfiler::sample_bezier(const CubicBezier& curve, std::size_t first, std::size_t k) {
  const Vec3 d0 = 3.0 * (curve.b[1] - curve.b[0]), d1 = 3.0 * (curve.b[2] - curve.b[1]),
             d2 = 3.0 * (curve.b[3] - curve.b[2]);
  const Vec3 e0 = 2.0 * (d1 - d0), e1 = 2.0 * (d2 - d1);
  if (k == static_cast<std::size_t>(options_.samples_per_segment)) {
    for (std::size_t j = 0; j <= k; ++j) {
      set_sample(first + j, w0_[j] * d0 + w1_[j] * d1 + w2_[j] * d2, (1.0 - tau_[j]) * e0 + tau_[j] * e1);
    }
  } else {
    for (std::size_t j = 0; j <= k; ++j) {
      const double t = static_cast<double>(j) / static_cast<double>(k), u = 1.0 - t;
      set_sample(first + j, u * u * d0 + 2.0 * u * t * d1 + t * t * d2, u * e0 + t * e1);
    }
  }
  // Cusp guard for what refinement leaves: the samples around the dip of |dX/du| get the bound of the sharpest
  // point, so that the intervals around it honour it too.
  const CubicBezier hodograph{{d0, (d0 + 2.0 * d1) / 3.0, (2.0 * d1 + d2) / 3.0, d2}};
  if (distance_lower_bound(hodograph, Vec3::Zero()) >= kCuspRatio * std::min(speed_[first], speed_[first + k])) {
    return;  // |dX/du| cannot dip below the ratio of either end
  }
  const ClosestPoint dip = closest_point(hodograph, Vec3::Zero());
  const auto j = std::min(static_cast<std::size_t>(dip.tau * static_cast<double>(k)), k - 1);
  if (dip.distance < kCuspRatio * std::min(speed_[first + j], speed_[first + j + 1])) {
    const std::size_t i = first + j;
    const double saved[] = {speed_[i], hp_[i], hq_[i], hr_[i], zp_[i], zq_[i], cap_[i]};
    set_sample(i, curve.derivative(dip.tau), curve.derivative2(dip.tau));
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
  if (first_.size() < m + 1) first_.resize(m + 1), intervals_.resize(m);
  first_[0] = 0;
  for (std::size_t s = 0; s < m; ++s) {
    const CubicBezier* c = bezier_of(s);
    intervals_[s] = c ? intervals_for(*c) : k;
    first_[s + 1] = first_[s] + intervals_[s] + 1;
  }
  resize(first_[m], m);
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t first = first_[s], count = intervals_[s];
    if (const CubicBezier* c = bezier_of(s)) {
      sample_bezier(*c, first, count);
      tangent_[2 * s] = 3.0 * (c->b[1] - c->b[0]);
      tangent_[2 * s + 1] = 3.0 * (c->b[3] - c->b[2]);
    } else {
      if constexpr (!std::is_same_v<std::decay_t<decltype(segment_at(s))>, CubicBezier>) {
        sample_generic(segment_at(s), first);
        tangent_[2 * s] = derivative(segment_at(s), 0.0);
        tangent_[2 * s + 1] = derivative(segment_at(s), 1.0);
      }
    }
    const double du = 1.0 / static_cast<double>(count);
    for (std::size_t i = first; i < first + count; ++i) set_interval(i, du);
  }
  // A corner (no common tangent) is passed at rest.
  for (std::size_t s = 0; s + 1 < m; ++s) {
    if (!is_g1(tangent_[2 * s + 1], tangent_[2 * s + 2])) cap_[first_[s + 1] - 1] = cap_[first_[s + 1]] = 0.0;
  }
  const std::size_t n = first_[m];
  std::copy_n(cap_.begin(), n, w_.begin());
  w_[0] = std::min(w_[0], boundary_w(speeds.entry));
  w_[n - 1] = std::min(w_[n - 1], boundary_w(speeds.exit));

  double* w = w_.data();
  const double *hp = hp_.data(), *hq = hq_.data(), *hr = hr_.data(), *zp = zp_.data(), *zq = zq_.data();
  const double* ds = ds_.data();
  const double *fkq = fkq_.data(), *fkinv = fkinv_.data(), *fzinv = fzinv_.data();
  const double *bkq = bkq_.data(), *bkinv = bkinv_.data(), *bzinv = bzinv_.data();
  // Backward pass: the largest w_i from which the vehicle brakes to w_i+1 with the limits met at both samples.
  for (std::size_t s = m; s-- > 0;) {
    const std::size_t base = first_[s];
    for (std::size_t i = base + intervals_[s]; i-- > base;) {
      const double wn = w[i + 1], c = 0.5 / ds[i];
      const double root = std::sqrt(std::max(0.0, hq[i + 1] - wn * wn * hr[i + 1]));
      const double lo = std::max(-wn * hp[i + 1] - root, -wn * zp[i + 1] - zq[i + 1]);
      const double at_start_h =
          (wn * c * (c - hp[i]) + std::sqrt(std::max(0.0, bkq[i] - hr[i] * c * c * wn * wn))) * bkinv[i];
      const double at_start_z = (wn * c + zq[i]) * bzinv[i];
      w[i] = std::max(0.0, std::min({w[i], wn - 2.0 * ds[i] * lo, at_start_h, at_start_z}));
    }
    if (s > 0) w[base - 1] = std::min(w[base - 1], w[base]);  // one speed on both sides of a joint
  }
  // Forward pass: the largest w_i+1 reachable by accelerating from w_i with the limits met at both samples; time
  // by the exact interval time of uniform acceleration along the path, 2 ds / (v_i + v_i+1).
  double time = 0.0;
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t base = first_[s];
    if (s > 0) w[base] = std::min(w[base], w[base - 1]);
    double wi = w[base], vi = std::sqrt(wi);
    for (std::size_t i = base; i < base + intervals_[s]; ++i) {
      const double c = 0.5 / ds[i];
      const double root = std::sqrt(std::max(0.0, hq[i] - wi * wi * hr[i]));
      const double hi = std::min(-wi * hp[i] + root, -wi * zp[i] + zq[i]);
      const double at_end_h =
          (wi * c * (c + hp[i + 1]) + std::sqrt(std::max(0.0, fkq[i] - hr[i + 1] * c * c * wi * wi))) * fkinv[i];
      const double at_end_z = (wi * c + zq[i + 1]) * fzinv[i];
      const double wn = std::max(0.0, std::min({w[i + 1], wi + 2.0 * ds[i] * hi, at_end_h, at_end_z}));
      const double vn = std::sqrt(wn);
      w[i + 1] = wn;
      if (vi + vn > 0.0) time += 2.0 * ds[i] / (vi + vn);
      wi = wn, vi = vn;
    }
  }
  return time;
}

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
