// Time-optimal parameterisation of a path under the four limits of VehicleLimits; the model is in docs/tte.md.
#include "survplan/core/velocity_profile.hpp"

#include <algorithm>
#include <cmath>

#include "survplan/core/error.hpp"

namespace survplan {
namespace {

// A finite stand-in for "unbounded": keeps x^2 * 0 and x * 0 free of NaN.
constexpr double kUnbounded = 1e150;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Squared tangent norms below this (m^2 per unit parameter^2) count as a vanishing tangent.
constexpr double kTinyTangent2 = 1e-20;
// Joints whose tangents differ by more than this angle [rad] are corners, where the vehicle has to stop.
constexpr double kG1Tolerance = 1e-6;

// The b-interval of the horizontal limit at x is -x hp -+ sqrt(hq - x^2 hr); of the vertical one -x zp -+ zq.
// g(x) = (smallest upper bound) - (largest lower bound): concave, positive at x = 0.
double interval_width(double x, double hp, double hq, double hr, double zp, double zq) {
  const double root = std::sqrt(std::max(0.0, hq - x * x * hr));
  const double hi = std::min(-x * hp + root, -x * zp + zq);
  const double lo = std::max(-x * hp - root, -x * zp - zq);
  return hi - lo;
}

// Largest x <= cap at which the horizontal and vertical acceleration intervals still intersect (the coupled
// 3D bound): the smallest positive root of g, from the two closed-form crossings, else bisection.
double coupled_cap(double cap, double hp, double hq, double hr, double zp, double zq) {
  if (interval_width(cap, hp, hq, hr, zp, zq) >= 0.0) return cap;
  const double k = hp - zp;
  const double a = hr + k * k;
  double best = cap;
  for (const double sign : {1.0, -1.0}) {  // sqrt(hq - x^2 hr) = sign * x * k - zq
    const double bq = -2.0 * sign * k * zq, c = zq * zq - hq;
    if (a <= 0.0) continue;
    const double disc = bq * bq - 4.0 * a * c;
    if (disc < 0.0) continue;
    const double s = std::sqrt(disc);
    for (const double r : {(-bq - s) / (2.0 * a), (-bq + s) / (2.0 * a)}) {
      if (r > 0.0 && r < best && sign * r * k - zq >= -1e-12 * (std::abs(r * k) + zq)) best = r;
    }
  }
  // Polish: g is concave with g(0) > 0, so [0, x*] is feasible; shrink until g(best) >= 0 holds in floating point.
  if (interval_width(best, hp, hq, hr, zp, zq) < 0.0) {
    double lo = 0.0, hi = best;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (interval_width(mid, hp, hq, hr, zp, zq) >= 0.0 ? lo : hi) = mid;
    }
    best = lo;
  }
  return best;
}

double speed_to_rate2(double speed, double speed2) {
  if (speed == 0.0) return 0.0;
  if (std::isinf(speed) || speed2 <= kTinyTangent2) return kUnbounded;
  return speed * speed / speed2;
}

bool is_g1(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (na * na <= kTinyTangent2 || nb * nb <= kTinyTangent2) return false;
  return a.dot(b) > 0.0 && a.cross(b).norm() <= kG1Tolerance * na * nb;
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

void VelocityProfiler::resize(std::size_t segments) {
  const std::size_t n = segments * (static_cast<std::size_t>(options_.samples_per_segment) + 1);
  if (mvc_.size() < n) {
    for (auto* v : {&mvc_, &hp_, &hq_, &hr_, &zp_, &zq_, &fk_, &fkq_, &fkinv_, &bk_, &bkq_, &bkinv_, &zfinv_,
                    &zbinv_, &speed2_, &x_})
      v->resize(n);
  }
  if (tangent_.size() < 2 * segments) tangent_.resize(2 * segments);
}

// Coefficients of sample i from the derivatives d1 = dX/du and d2 = d2X/du2 (docs/tte.md, "Constraints").
void VelocityProfiler::set_sample(std::size_t i, const Vec3& d1, const Vec3& d2) {
  const double ah = limits_.a_horiz, av = limits_.a_vert;
  const double b2 = d1.x() * d1.x() + d1.y() * d1.y();
  double cap = kUnbounded;
  if (b2 > kTinyTangent2) {
    const double cross = d2.x() * d1.y() - d2.y() * d1.x();
    hp_[i] = (d2.x() * d1.x() + d2.y() * d1.y()) / b2;
    hq_[i] = ah * ah / b2;
    hr_[i] = cross * cross / (b2 * b2);
    cap = std::min(cap, limits_.v_horiz * limits_.v_horiz / b2);        // |v_xy| <= v_horiz
    if (cross != 0.0) cap = std::min(cap, ah * std::sqrt(b2) / std::abs(cross));  // eq. 8: v^2 kappa_h <= a_horiz
  } else {
    hp_[i] = 0.0, hq_[i] = kInf, hr_[i] = 0.0;
    const double a2 = std::hypot(d2.x(), d2.y());
    if (a2 > 0.0) cap = std::min(cap, ah / a2);
  }
  const double bz = d1.z(), az = d2.z();
  if (bz * bz > kTinyTangent2) {
    zp_[i] = az / bz, zq_[i] = av / std::abs(bz);
    cap = std::min(cap, limits_.v_vert * limits_.v_vert / (bz * bz));  // |v_z| <= v_vert
    cap = coupled_cap(cap, hp_[i], hq_[i], hr_[i], zp_[i], zq_[i]);  // |a_xy| and |a_z| at once
  } else {
    zp_[i] = 0.0, zq_[i] = kInf;
    if (az != 0.0) cap = std::min(cap, av / std::abs(az));  // the vertical acceleration of vertical curvature
  }
  mvc_[i] = cap;
  speed2_[i] = d1.squaredNorm();
  // The same limits checked at the other end of an interval (docs/tte.md, "Both ends"): closed-form largest x.
  const double c = 0.5 * static_cast<double>(options_.samples_per_segment);  // 1 / (2 du)
  auto implicit = [&](double k, double& kq, double& kinv) {
    if (k <= 0.0 || std::isinf(hq_[i])) {
      kq = kInf, kinv = 1.0;  // never binding
    } else {
      const double big_k = hr_[i] + k * k;
      kq = big_k * hq_[i], kinv = 1.0 / big_k;
    }
  };
  implicit(hp_[i] + c, fkq_[i], fkinv_[i]);
  implicit(c - hp_[i], bkq_[i], bkinv_[i]);
  fk_[i] = hp_[i] + c, bk_[i] = c - hp_[i];
  zfinv_[i] = std::isinf(zq_[i]) || c + zp_[i] <= 0.0 ? kInf : 1.0 / (c + zp_[i]);
  zbinv_[i] = std::isinf(zq_[i]) || c - zp_[i] <= 0.0 ? kInf : 1.0 / (c - zp_[i]);
}

void VelocityProfiler::sample_bezier(const CubicBezier& curve, std::size_t first) {
  const Vec3 d0 = 3.0 * (curve.b[1] - curve.b[0]), d1 = 3.0 * (curve.b[2] - curve.b[1]),
             d2 = 3.0 * (curve.b[3] - curve.b[2]);
  const Vec3 e0 = 2.0 * (d1 - d0), e1 = 2.0 * (d2 - d1);
  const std::size_t k = static_cast<std::size_t>(options_.samples_per_segment);
  for (std::size_t j = 0; j <= k; ++j) {
    const Vec3 r1 = w0_[j] * d0 + w1_[j] * d1 + w2_[j] * d2;
    const Vec3 r2 = (1.0 - tau_[j]) * e0 + tau_[j] * e1;
    set_sample(first + j, r1, r2);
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
  const std::size_t k = static_cast<std::size_t>(options_.samples_per_segment), stride = k + 1;
  resize(m);
  for (std::size_t s = 0; s < m; ++s) {
    const auto& seg = segment_at(s);
    using T = std::decay_t<decltype(seg)>;
    if constexpr (std::is_same_v<T, CubicBezier>) {
      sample_bezier(seg, s * stride);
      tangent_[2 * s] = 3.0 * (seg.b[1] - seg.b[0]);
      tangent_[2 * s + 1] = 3.0 * (seg.b[3] - seg.b[2]);
    } else if (const auto* bezier = std::get_if<CubicBezier>(&seg)) {
      sample_bezier(*bezier, s * stride);
      tangent_[2 * s] = 3.0 * (bezier->b[1] - bezier->b[0]);
      tangent_[2 * s + 1] = 3.0 * (bezier->b[3] - bezier->b[2]);
    } else {
      sample_generic(seg, s * stride);
      tangent_[2 * s] = derivative(seg, 0.0);
      tangent_[2 * s + 1] = derivative(seg, 1.0);
    }
  }
  // A corner (no common tangent) is passed at rest.
  for (std::size_t s = 0; s + 1 < m; ++s) {
    if (!is_g1(tangent_[2 * s + 1], tangent_[2 * s + 2])) mvc_[s * stride + k] = mvc_[(s + 1) * stride] = 0.0;
  }
  const std::size_t n = m * stride;
  std::copy_n(mvc_.begin(), n, x_.begin());
  x_[0] = std::min(x_[0], speed_to_rate2(speeds.entry, speed2_[0]));
  x_[n - 1] = std::min(x_[n - 1], speed_to_rate2(speeds.exit, speed2_[n - 1]));

  const double two_du = 2.0 / static_cast<double>(k), c = 0.5 * static_cast<double>(k), c2 = c * c;
  double* x = x_.data();
  const double *hp = hp_.data(), *hq = hq_.data(), *hr = hr_.data(), *zp = zp_.data(), *zq = zq_.data();
  const double *fk = fk_.data(), *fkq = fkq_.data(), *fkinv = fkinv_.data(), *zfinv = zfinv_.data();
  const double *bk = bk_.data(), *bkq = bkq_.data(), *bkinv = bkinv_.data(), *zbinv = zbinv_.data();
  // Backward pass: the largest x_i from which the vehicle brakes to x_i+1 with the limits met at both samples.
  for (std::size_t s = m; s-- > 0;) {
    const std::size_t base = s * stride;
    for (std::size_t i = base + k; i-- > base;) {
      const double xn = x[i + 1];
      const double root = std::sqrt(std::max(0.0, hq[i + 1] - xn * xn * hr[i + 1]));
      const double lo = std::max(-xn * hp[i + 1] - root, -xn * zp[i + 1] - zq[i + 1]);
      const double at_start_h = (xn * c * bk[i] + std::sqrt(std::max(0.0, bkq[i] - hr[i] * c2 * xn * xn))) * bkinv[i];
      const double at_start_z = (xn * c + zq[i]) * zbinv[i];
      x[i] = std::min({x[i], xn - two_du * lo, at_start_h, at_start_z});
    }
    if (s > 0 && mvc_[base] > 0.0) {  // same speed on both sides of the joint
      x[base - 1] = std::min(x[base - 1], x[base] * speed2_[base] / speed2_[base - 1]);
    }
  }
  // Forward pass: the largest x_i+1 reachable by accelerating from x_i with the limits met at both samples; time
  // by the exact interval time of uniform parameter acceleration, 2 du / (sqrt(x_i) + sqrt(x_i+1)).
  double time = 0.0;
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t base = s * stride;
    if (s > 0 && mvc_[base] > 0.0) {
      x[base] = std::min(x[base], x[base - 1] * speed2_[base - 1] / speed2_[base]);
    }
    double xi = x[base], ri = std::sqrt(xi);
    for (std::size_t i = base; i < base + k; ++i) {
      const double root = std::sqrt(std::max(0.0, hq[i] - xi * xi * hr[i]));
      const double hi = std::min(-xi * hp[i] + root, -xi * zp[i] + zq[i]);
      const double at_end_h =
          (xi * c * fk[i + 1] + std::sqrt(std::max(0.0, fkq[i + 1] - hr[i + 1] * c2 * xi * xi))) * fkinv[i + 1];
      const double at_end_z = (xi * c + zq[i + 1]) * zfinv[i + 1];
      const double xn = std::min({x[i + 1], xi + two_du * hi, at_end_h, at_end_z});
      const double rn = std::sqrt(xn);
      x[i + 1] = xn;
      time += two_du / (ri + rn);
      xi = xn, ri = rn;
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
  const std::size_t k = static_cast<std::size_t>(options_.samples_per_segment), stride = k + 1;
  const double two_du = 2.0 / static_cast<double>(k);
  std::vector<Trajectory::Knot> knots;
  knots.reserve(path.size() * stride);
  double t = 0.0;
  for (std::size_t s = 0; s < path.size(); ++s) {
    for (std::size_t j = 0; j <= k; ++j) {
      const std::size_t i = s * stride + j;
      if (j > 0) t += two_du / (std::sqrt(x_[i - 1]) + std::sqrt(x_[i]));
      knots.push_back({s, tau_[j], x_[i], t});
    }
  }
  return Trajectory(path, std::move(knots));
}

}  // namespace survplan
