#pragma once
// Cubic Bézier curves (paper eq. 1) and the neuron parameterisation of a G1 chain (eqs. 12-14).
#include <array>
#include <utility>

#include "survplan/model/vec.hpp"

namespace survplan {

struct CubicBezier {
  std::array<Vec3, 4> b;  ///< control points B0..B3

  Vec3 position(double tau) const;      ///< X(tau), eq. 1
  Vec3 derivative(double tau) const;    ///< dX/dtau
  Vec3 derivative2(double tau) const;   ///< d^2X/dtau^2
  /// Horizontal curvature kappa_h of eq. 7 from the closed-form derivatives; 0 where the xy-tangent vanishes.
  double horizontal_curvature(double tau) const;
  /// de Casteljau split at tau: the two curves together trace this one.
  std::pair<CubicBezier, CubicBezier> split(double tau) const;
  /// Arc length, by adaptive Gauss-Legendre quadrature to a relative 1e-12.
  double length() const;
  const Vec3& start() const { return b[0]; }
  const Vec3& end() const { return b[3]; }
};

struct ClosestPoint {
  double tau = 0.0;        ///< curve parameter of the closest point
  double distance = 0.0;   ///< its Euclidean distance to the query
  Vec3 point = Vec3::Zero();
};

/// The exact closest point of the curve to q: the roots of (X(tau) - q) . X'(tau), a quintic in Bernstein form,
/// isolated by subdivision (Descartes' rule of signs) and polished by safeguarded Newton steps; the endpoints are
/// candidates too. Accurate to about 1e-12 in tau.
ClosestPoint closest_point(const CubicBezier& curve, const Vec3& q);
/// A lower bound of the distance from q to any point of the curve (box of the control polygon).
double distance_lower_bound(const CubicBezier& curve, const Vec3& q);

/// Unit direction of heading theta and climb angle psi (eq. 12).
Vec3 heading_direction(double theta, double psi);

/// A waypoint of the chain with its tangent: a SOM neuron (Sec. III).
struct Neuron {
  Vec3 position;
  double theta = 0.0;  ///< heading [rad]
  double psi = 0.0;    ///< climb angle [rad]
  double l_a = 0.0;    ///< tangent length of the curve that leaves this neuron (eq. 14)
  double l_b = 0.0;    ///< tangent length of the curve that arrives at it (eq. 13)
};

/// The curve from neuron `from` to neuron `to`: B1 = from + t_a (eq. 14), B2 = to - t_b (eq. 13); G1 by construction.
CubicBezier curve_between(const Neuron& from, const Neuron& to);
/// The same with the neurons' heading directions given (heading_direction of each one's theta and psi), for callers
/// that form many curves of a chain whose headings do not change meanwhile.
CubicBezier curve_between(const Neuron& from, const Vec3& from_heading, const Neuron& to, const Vec3& to_heading);

}  // namespace survplan
