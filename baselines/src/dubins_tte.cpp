#include "survplan/baselines/dubins_tte.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "survplan/system/error.hpp"

namespace survplan {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;

// I(a, b) = integral of sin(phi)^(-1/2) over [a, b] in [0, pi/2], with phi = x^2 to remove the singularity at 0.
double inverse_sqrt_sine(double a, double b) {
  if (b <= a) return 0.0;
  static constexpr double x[10] = {0.0765265211334973, 0.2277858511416451, 0.3737060887154195, 0.5108670019508271,
                                   0.6360536807265150, 0.7463319064601508, 0.8391169718222188, 0.9122344282513259,
                                   0.9639719272779138, 0.9931285991850949};
  static constexpr double w[10] = {0.1527533871307258, 0.1491729864726037, 0.1420961093183820, 0.1316886384491766,
                                   0.1181945319615184, 0.1019301198172404, 0.0832767415767048, 0.0626720483341091,
                                   0.0406014298003869, 0.0176140071391521};
  // Composite over 8 panels in x for 1e-12 accuracy.
  const double xa = std::sqrt(a), xb = std::sqrt(b);
  double sum = 0.0;
  const int panels = 8;
  for (int k = 0; k < panels; ++k) {
    const double lo = xa + (xb - xa) * k / panels, hi = xa + (xb - xa) * (k + 1) / panels;
    const double h = 0.5 * (hi - lo), m = 0.5 * (hi + lo);
    for (int i = 0; i < 10; ++i) {
      for (const double sgn : {-1.0, 1.0}) {
        const double xx = m + sgn * h * x[i];
        const double s = std::sin(xx * xx);
        sum += w[i] * h * (s > 0.0 ? 2.0 * xx / std::sqrt(s) : 2.0);
      }
    }
  }
  return sum;
}

struct Piece {
  bool arc;
  double length, rho;  // rho only for arcs
};

}  // namespace

double dubins_travel_time(const Path& path, const VehicleLimits& lim) {
  lim.validate();
  const double a = lim.a_horiz, vh2 = lim.v_horiz * lim.v_horiz;
  std::vector<Piece> pieces;
  for (const auto& s : path.segments) {
    if (const auto* l = std::get_if<LineSegment>(&s)) {
      if (l->from.z() != l->to.z()) throw InputError("dubins_travel_time: the closed form is planar; a line climbs");
      pieces.push_back({false, l->length(), 0.0});
    } else if (const auto* c = std::get_if<ArcSegment>(&s)) {
      if (c->z0 != c->z1) throw InputError("dubins_travel_time: the closed form is planar; an arc climbs");
      pieces.push_back({true, c->radius * std::abs(c->sweep), c->radius});
    } else {
      throw InputError("dubins_travel_time: only lines and arcs have the closed form");
    }
  }
  const std::size_t m = pieces.size();
  if (m == 0) return 0.0;
  auto cap = [&](const Piece& p) { return p.arc ? std::min(vh2, a * p.rho) : vh2; };
  // Largest squared speed at the far end of a piece entered with w.
  auto reach = [&](const Piece& p, double w) {
    if (!p.arc) return std::min(cap(p), w + 2.0 * a * p.length);
    const double phi = std::min(kHalfPi, std::asin(std::min(1.0, w / (a * p.rho))) + 2.0 * p.length / p.rho);
    return std::min(cap(p), a * p.rho * std::sin(phi));
  };
  // Squared speeds at the joints: capped by both neighbours, at rest at the ends, reachable both ways.
  std::vector<double> w(m + 1);
  w[0] = w[m] = 0.0;
  for (std::size_t j = 1; j < m; ++j) w[j] = std::min(cap(pieces[j - 1]), cap(pieces[j]));
  for (std::size_t j = 0; j < m; ++j) w[j + 1] = std::min(w[j + 1], reach(pieces[j], w[j]));
  for (std::size_t j = m; j-- > 0;) w[j] = std::min(w[j], reach(pieces[j], w[j + 1]));

  double time = 0.0;
  for (std::size_t j = 0; j < m; ++j) {
    const Piece& p = pieces[j];
    const double c = cap(p), w_in = w[j], w_out = w[j + 1];
    if (!p.arc) {
      const double s_up = (c - w_in) / (2.0 * a), s_down = (c - w_out) / (2.0 * a);
      if (s_up + s_down <= p.length) {
        time += (std::sqrt(c) - std::sqrt(w_in)) / a + (std::sqrt(c) - std::sqrt(w_out)) / a +
                (p.length - s_up - s_down) / std::sqrt(c);
      } else {
        const double peak = 0.5 * (w_in + w_out) + a * p.length;
        time += (2.0 * std::sqrt(peak) - std::sqrt(w_in) - std::sqrt(w_out)) / a;
      }
      continue;
    }
    // On an arc: w = a rho sin(phi), phi advancing by 2 ds / rho while accelerating; dt = sqrt(rho/a)/2 dphi/sqrt(sin).
    const double ar = a * p.rho, scale = 0.5 * std::sqrt(p.rho / a);
    const double phi_in = std::asin(std::min(1.0, w_in / ar)), phi_out = std::asin(std::min(1.0, w_out / ar));
    const double phi_cap = std::asin(std::min(1.0, c / ar));
    const double s_up = 0.5 * p.rho * (phi_cap - phi_in), s_down = 0.5 * p.rho * (phi_cap - phi_out);
    if (s_up + s_down <= p.length) {
      time += scale * (inverse_sqrt_sine(phi_in, phi_cap) + inverse_sqrt_sine(phi_out, phi_cap)) +
              (p.length - s_up - s_down) / std::sqrt(c);
    } else {
      const double phi_peak = 0.5 * (phi_in + phi_out) + p.length / p.rho;
      time += scale * (inverse_sqrt_sine(phi_in, phi_peak) + inverse_sqrt_sine(phi_out, phi_peak));
    }
  }
  return time;
}

}  // namespace survplan
