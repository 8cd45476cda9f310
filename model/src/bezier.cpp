#include "survplan/model/bezier.hpp"

#include <algorithm>
#include <cmath>

namespace survplan {

Vec3 CubicBezier::position(double t) const {
  const double s = 1.0 - t;
  return s * s * s * b[0] + 3.0 * t * s * s * b[1] + 3.0 * t * t * s * b[2] + t * t * t * b[3];
}

Vec3 CubicBezier::derivative(double t) const {
  const double s = 1.0 - t;
  return 3.0 * (s * s * (b[1] - b[0]) + 2.0 * s * t * (b[2] - b[1]) + t * t * (b[3] - b[2]));
}

Vec3 CubicBezier::derivative2(double t) const {
  return 6.0 * ((1.0 - t) * (b[2] - 2.0 * b[1] + b[0]) + t * (b[3] - 2.0 * b[2] + b[1]));
}

double CubicBezier::horizontal_curvature(double t) const {
  const Vec3 d1 = derivative(t), d2 = derivative2(t);
  const double speed2 = d1.x() * d1.x() + d1.y() * d1.y();
  if (speed2 <= 1e-20) return 0.0;
  return std::abs(d1.x() * d2.y() - d1.y() * d2.x()) / (speed2 * std::sqrt(speed2));  // eq. 7
}

std::pair<CubicBezier, CubicBezier> CubicBezier::split(double t) const {
  const Vec3 p01 = b[0] + t * (b[1] - b[0]), p12 = b[1] + t * (b[2] - b[1]), p23 = b[2] + t * (b[3] - b[2]);
  const Vec3 p012 = p01 + t * (p12 - p01), p123 = p12 + t * (p23 - p12);
  const Vec3 mid = p012 + t * (p123 - p012);
  return {CubicBezier{{b[0], p01, p012, mid}}, CubicBezier{{mid, p123, p23, b[3]}}};
}

namespace {

// 7-point Gauss-Legendre rule on [a, b] for the speed |X'|.
double gauss7(const CubicBezier& c, double a, double b) {
  static constexpr double x[7] = {0.0, 0.4058451513773972, -0.4058451513773972, 0.7415311855993945,
                                  -0.7415311855993945, 0.9491079123427585, -0.9491079123427585};
  static constexpr double w[7] = {0.4179591836734694, 0.3818300505051189, 0.3818300505051189,
                                  0.2797053914892766, 0.2797053914892766, 0.1294849661688697,
                                  0.1294849661688697};
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < 7; ++i) sum += w[i] * c.derivative(m + h * x[i]).norm();
  return h * sum;
}

double adaptive_length(const CubicBezier& c, double a, double b, double whole, int depth) {
  const double m = 0.5 * (a + b);
  const double left = gauss7(c, a, m), right = gauss7(c, m, b);
  if (depth >= 30 || std::abs(left + right - whole) <= 1e-12 * std::max(1.0, std::abs(whole))) return left + right;
  return adaptive_length(c, a, m, left, depth + 1) + adaptive_length(c, m, b, right, depth + 1);
}

constexpr int kQuinticDegree = 5;

// de Casteljau on Bernstein coefficients: the halves [0, 1/2] and [1/2, 1].
void halve(const double (&c)[6], double (&left)[6], double (&right)[6]) {
  double w[6];
  std::copy(std::begin(c), std::end(c), w);
  for (int r = 0; r <= kQuinticDegree; ++r) {
    left[r] = w[0];
    right[kQuinticDegree - r] = w[kQuinticDegree - r];
    for (int i = 0; i < kQuinticDegree - r; ++i) w[i] = 0.5 * (w[i] + w[i + 1]);
  }
}

int sign_changes(const double (&c)[6]) {
  int changes = 0;
  double last = 0.0;
  for (const double v : c) {
    if (v == 0.0) continue;
    if (last != 0.0 && (v > 0.0) != (last > 0.0)) ++changes;
    last = v;
  }
  return changes;
}

struct Quintic {
  double p[6];  // power basis, p[0] + p[1] t + ... + p[5] t^5
  double value(double t) const {
    double v = p[5];
    for (int i = 4; i >= 0; --i) v = v * t + p[i];
    return v;
  }
  double slope(double t) const {
    double v = 5.0 * p[5];
    for (int i = 4; i >= 1; --i) v = v * t + i * p[i];
    return v;
  }
};

// The root of f in [a, b] where f(a) and f(b) differ in sign: Newton steps kept inside the bracket.
double polish_root(const Quintic& f, double a, double b) {
  double fa = f.value(a);
  double t = 0.5 * (a + b);
  for (int it = 0; it < 100 && b - a > 1e-15; ++it) {
    const double ft = f.value(t);
    if (ft == 0.0) return t;
    if ((ft > 0.0) == (fa > 0.0)) a = t, fa = ft; else b = t;
    const double d = f.slope(t);
    double next = d != 0.0 ? t - ft / d : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - t) <= 1e-16) return next;
    t = next;
  }
  return t;
}

void isolate(const double (&c)[6], double a, double b, int depth, const Quintic& f, double* roots, int& count) {
  const int changes = sign_changes(c);
  if (changes == 0 || count >= 5) return;
  if (changes == 1 && c[0] != 0.0 && c[5] != 0.0) {
    roots[count++] = polish_root(f, a, b);
    return;
  }
  if (depth >= 40) {  // an interval of width 2^-40: any point of it is exact enough
    roots[count++] = 0.5 * (a + b);
    return;
  }
  double left[6], right[6];
  halve(c, left, right);
  const double m = 0.5 * (a + b);
  isolate(left, a, m, depth + 1, f, roots, count);
  isolate(right, m, b, depth + 1, f, roots, count);
}

}  // namespace

double CubicBezier::length() const {
  const double whole = gauss7(*this, 0.0, 1.0);
  return adaptive_length(*this, 0.0, 1.0, whole, 0);
}

double distance_lower_bound(const CubicBezier& curve, const Vec3& q) {
  Vec3 lo = curve.b[0], hi = curve.b[0];
  for (const Vec3& p : curve.b) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec3 outside = (lo - q).cwiseMax(q - hi).cwiseMax(Vec3::Zero());
  return outside.norm();
}

ClosestPoint closest_point(const CubicBezier& curve, const Vec3& q) {
  // f(t) = (X(t) - q) . X'(t): degree 3 times degree 2 Bernstein products give the quintic's coefficients.
  Vec3 e[4], d[3];
  for (int i = 0; i < 4; ++i) e[i] = curve.b[i] - q;
  for (int j = 0; j < 3; ++j) d[j] = 3.0 * (curve.b[j + 1] - curve.b[j]);
  static constexpr double binom3[4] = {1, 3, 3, 1}, binom2[3] = {1, 2, 1}, binom5[6] = {1, 5, 10, 10, 5, 1};
  double c[6] = {0, 0, 0, 0, 0, 0};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 3; ++j) c[i + j] += binom3[i] * binom2[j] * e[i].dot(d[j]);
  for (int m = 0; m < 6; ++m) c[m] /= binom5[m];
  // The same polynomial in the power basis, for Newton steps: sum_m c_m C(5,m) t^m (1-t)^(5-m).
  Quintic f{};
  for (int m = 0; m <= 5; ++m) {
    // t^m (1-t)^(5-m) = sum_k C(5-m, k) (-1)^k t^(m+k)
    double binom = 1.0;
    for (int k = 0; k <= 5 - m; ++k) {
      f.p[m + k] += c[m] * binom5[m] * binom * ((k % 2) ? -1.0 : 1.0);
      binom = binom * (5 - m - k) / (k + 1);
    }
  }
  double roots[5];
  int count = 0;
  isolate(c, 0.0, 1.0, 0, f, roots, count);

  ClosestPoint best;
  best.distance = std::numeric_limits<double>::infinity();
  auto consider = [&](double t) {
    const Vec3 p = curve.position(t);
    const double dist = (p - q).norm();
    if (dist < best.distance) best = {t, dist, p};
  };
  consider(0.0);
  consider(1.0);
  for (int i = 0; i < count; ++i) consider(roots[i]);
  return best;
}

Vec3 heading_direction(double theta, double psi) {
  return {std::cos(theta) * std::cos(psi), std::sin(theta) * std::cos(psi), std::sin(psi)};
}

// Eqs. 13-14 give both tangents of a neuron one direction, so consecutive curves meet eq. 5 by construction.
CubicBezier curve_between(const Neuron& from, const Neuron& to) {
  return curve_between(from, heading_direction(from.theta, from.psi), to, heading_direction(to.theta, to.psi));
}

CubicBezier curve_between(const Neuron& from, const Vec3& from_heading, const Neuron& to, const Vec3& to_heading) {
  return CubicBezier{{from.position, from.position + from.l_a * from_heading, to.position - to.l_b * to_heading,
                      to.position}};
}

}  // namespace survplan
