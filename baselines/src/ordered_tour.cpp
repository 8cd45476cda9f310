#include "survplan/baselines/ordered_tour.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace survplan {

double closed_polygon_length(const std::vector<Vec3>& points) {
  double length = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) length += (points[(i + 1) % points.size()] - points[i]).norm();
  return length;
}

SegmentPoint closest_on_segment(const Vec3& q, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return {u, (a + u * ab - q).norm()};
}

double ordered_tour_dual_bound(const std::vector<Ball>& balls, std::vector<Vec3> u) {
  const std::size_t k = balls.size();
  for (auto& x : u)
    if (const double n = x.norm(); n > 1.0) x /= n;
  // L = sum_k |p_{k+1} - p_k| >= sum_k u_k.(p_{k+1} - p_k) = sum_k p_k.w_k, w_k = u_{k-1} - u_k, and over the
  // ball of p_k, p_k.w_k >= c_k.w_k - r_k |w_k|.
  double bound = 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    const Vec3 w = u[(i + k - 1) % k] - u[i];
    bound += balls[i].centre.dot(w) - balls[i].radius * w.norm();
  }
  return bound;
}

namespace {

// The barrier method on  min sum_k s_k  s.t. |p_{k+1} - p_k| <= s_k, |p_k - c_k| <= r_k. For a fixed barrier
// weight t, each s_k is eliminated in closed form: the smallest of t s - log(s^2 - |d|^2) is at
// s = (1 + sqrt(1 + t^2 |d|^2)) / t, which leaves a smooth convex function of the leg d = p_{k+1} - p_k whose
// gradient is t d / s; u_k = d / s (|u_k| < 1) is then a dual point for the certificate.
template <int D>
class Barrier {
public:
  using V = Eigen::Matrix<double, D, 1>;
  using M = Eigen::Matrix<double, D, D>;

  Barrier(const std::vector<Ball>& balls, const OrderedTourOptions& options) : options_(options) {
    const std::size_t k = balls.size();
    c_.resize(k), r_.resize(k), p_.resize(k), index_.assign(k, -1);
    for (std::size_t i = 0; i < k; ++i) {
      c_[i] = balls[i].centre.template head<D>();
      r_[i] = balls[i].radius;
      p_[i] = c_[i];
      if (r_[i] > 0.0) index_[i] = static_cast<int>(free_++);
    }
    diag_.resize(free_), off_.resize(free_);
    for (std::size_t i = 0; i < k; ++i) {
      const int a = index_[i], b = index_[(i + 1) % k];
      wrap_ = wrap_ || (a >= 0 && b >= 0 && a != b && std::abs(a - b) != 1);
    }
  }

  int solve(const std::vector<Ball>& balls, OrderedTour& out) {
    const std::size_t k = c_.size();
    std::vector<Vec3> u(k, Vec3::Zero());
    const double length0 = length();
    if (free_ == 0 || length0 == 0.0) {
      // Nothing to move (or every ball holds the others' centres' polygon of length 0): the polygon is optimal
      // and its unit leg directions certify it.
      for (std::size_t i = 0; i < k; ++i) {
        const V d = leg(i);
        if (const double n = d.norm(); n > 0.0) u[i].template head<D>() = d / n;
      }
      finish(balls, u, out, 0);
      return 0;
    }
    const double barriers = static_cast<double>(2 * k + 2 * free_);  // the cones' barrier parameters
    double t = barriers / length0;
    int steps = 0;
    while (steps < options_.max_newton_steps && !options_.deadline.expired()) {
      steps += centre(t, options_.max_newton_steps - steps);
      for (std::size_t i = 0; i < k; ++i) {
        const V d = leg(i);
        u[i].setZero();
        u[i].template head<D>() = d / s_of(d.norm(), t);
      }
      const double upper = length(), lower = ordered_tour_dual_bound(balls, u);
      if (upper - lower <= options_.relative_gap * upper) break;
      t *= 16.0;
    }
    finish(balls, u, out, steps);
    return steps;
  }

private:
  static double s_of(double norm, double t) { return (1.0 + std::sqrt(1.0 + t * t * norm * norm)) / t; }

  V leg(std::size_t i) const { return p_[(i + 1) % p_.size()] - p_[i]; }
  double length() const {
    double l = 0.0;
    for (std::size_t i = 0; i < p_.size(); ++i) l += leg(i).norm();
    return l;
  }

  // The barrier objective at points q; infinity outside a ball.
  double value(const std::vector<V>& q, double t) const {
    const std::size_t k = q.size();
    double f = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      if (index_[i] >= 0) {
        const double g = r_[i] * r_[i] - (q[i] - c_[i]).squaredNorm();
        if (!(g > 0.0)) return std::numeric_limits<double>::infinity();
        f -= std::log(g);
      }
      const double n = (q[(i + 1) % k] - q[i]).norm(), x = t * n, root = std::sqrt(1.0 + x * x);
      const double s = (1.0 + root) / t, gap = (1.0 + 1.0 / (root + x)) / t;  // s and s - |d|, without cancelling
      f += t * s - std::log(gap * (s + n));
    }
    return f;
  }

  // The Newton system H x = -g. H is block tridiagonal in the order of the free points (a fixed point between two
  // free ones only removes a coupling), but for the closing coupling of the last free point with the first, which
  // exists when the depot's ball has a radius: then a dense factorisation.
  bool newton_step(const Eigen::VectorXd& g, Eigen::VectorXd& step) {
    const std::size_t m = free_;
    if (wrap_) {
      Eigen::MatrixXd h = Eigen::MatrixXd::Zero(D * m, D * m);
      for (std::size_t a = 0; a < m; ++a) {
        h.template block<D, D>(D * a, D * a) = diag_[a];
        if (a + 1 < m) {
          h.template block<D, D>(D * (a + 1), D * a) = off_[a];
          h.template block<D, D>(D * a, D * (a + 1)) = off_[a].transpose();
        }
      }
      h.template block<D, D>(D * (m - 1), 0) += wrap_block_;
      h.template block<D, D>(0, D * (m - 1)) += wrap_block_.transpose();
      const Eigen::LLT<Eigen::MatrixXd> llt(h);
      if (llt.info() != Eigen::Success) return false;
      step = -llt.solve(g);
      return true;
    }
    // Block Cholesky: L_a L_a^T = H_aa - E_a E_a^T with E_a = H_{a,a-1} L_{a-1}^{-T}.
    factor_.resize(m), below_.resize(m);
    for (std::size_t a = 0; a < m; ++a) {
      M s = diag_[a];
      if (a > 0) {
        below_[a] = factor_[a - 1].matrixL().solve(off_[a - 1].transpose()).transpose();
        s -= below_[a] * below_[a].transpose();
      }
      factor_[a].compute(s);
      if (factor_[a].info() != Eigen::Success) return false;
    }
    std::vector<V> y(m);
    for (std::size_t a = 0; a < m; ++a) {
      V b = -g.template segment<D>(D * a);
      if (a > 0) b -= below_[a] * y[a - 1];
      y[a] = factor_[a].matrixL().solve(b);
    }
    for (std::size_t a = m; a-- > 0;) {
      V b = y[a];
      if (a + 1 < m) b -= below_[a + 1].transpose() * step.template segment<D>(D * (a + 1));
      step.template segment<D>(D * a) = factor_[a].matrixU().solve(b);
    }
    return true;
  }

  // Newton's method on the barrier objective at weight t; returns the steps made.
  int centre(double t, int budget) {
    const std::size_t k = p_.size(), n = D * free_;
    Eigen::VectorXd g(n), step(n);
    std::vector<V> trial(k);
    int steps = 0;
    while (steps < budget && !options_.deadline.expired()) {
      g.setZero();
      for (auto& b : diag_) b.setZero();
      for (auto& b : off_) b.setZero();
      wrap_block_.setZero();
      for (std::size_t i = 0; i < k; ++i) {
        if (const int a = index_[i]; a >= 0) {
          const V q = p_[i] - c_[i];
          const double b = r_[i] * r_[i] - q.squaredNorm();
          g.template segment<D>(D * a) += 2.0 * q / b;
          diag_[a] += 2.0 / b * M::Identity() + 4.0 / (b * b) * q * q.transpose();
        }
        const std::size_t j = (i + 1) % k;
        const V d = leg(i);
        const double norm = d.norm(), x = t * norm, root = std::sqrt(1.0 + x * x), s = (1.0 + root) / t;
        const V grad = t / s * d;
        const M hess = t / s * (M::Identity() - t / (s * root) * d * d.transpose());
        const int a = index_[i], b = index_[j];
        if (b >= 0) g.template segment<D>(D * b) += grad, diag_[b] += hess;
        if (a >= 0) g.template segment<D>(D * a) -= grad, diag_[a] += hess;
        if (a >= 0 && b >= 0 && a != b) {
          const int lo = std::min(a, b), hi = std::max(a, b);
          if (hi == lo + 1) off_[lo] -= hess;  // symmetric: the block of (lo + 1, lo)
          else wrap_block_ -= hess;            // (last, first)
        }
      }
      if (!newton_step(g, step)) break;
      const double decrement = -g.dot(step);
      ++steps;
      if (!(decrement > 1e-10)) break;  // centred (or no descent left in floating point)
      const double f0 = value(p_, t);
      double alpha = 1.0;
      bool accepted = false;
      for (int halvings = 0; halvings < 60 && !accepted; ++halvings, alpha *= 0.5) {
        for (std::size_t i = 0; i < k; ++i)
          trial[i] = index_[i] >= 0 ? V(p_[i] + alpha * step.template segment<D>(D * index_[i])) : p_[i];
        // Armijo, with the rounding of f allowed for: near the centre differences drown in |f| * eps.
        accepted = value(trial, t) <= f0 - 0.25 * alpha * decrement + 1e-13 * std::abs(f0);
      }
      if (!accepted) break;
      p_.swap(trial);
      if (decrement < 1e-9) break;
    }
    return steps;
  }

  void finish(const std::vector<Ball>& balls, const std::vector<Vec3>& u, OrderedTour& out, int steps) const {
    const std::size_t k = p_.size();
    out.points.resize(k);
    for (std::size_t i = 0; i < k; ++i) {
      out.points[i] = balls[i].centre;
      out.points[i].template head<D>() = p_[i];
    }
    out.length = closed_polygon_length(out.points);
    // A certificate from rounding-free input: never above the polygon the solve found.
    out.lower_bound = std::min(ordered_tour_dual_bound(balls, u), out.length);
    out.newton_steps = steps;
  }

  OrderedTourOptions options_;
  std::vector<V> c_, p_;
  std::vector<double> r_;
  std::vector<int> index_;  // place of a ball's point among the free variables; -1 for radius 0
  std::size_t free_ = 0;
  bool wrap_ = false;                        // the last free point is coupled with the first
  std::vector<M> diag_, off_;                // Hessian blocks (a, a) and (a + 1, a)
  M wrap_block_ = M::Zero();                 // Hessian block (last, first)
  std::vector<Eigen::LLT<M>> factor_;
  std::vector<M> below_;
};

}  // namespace

OrderedTour shortest_ordered_tour(const std::vector<Ball>& balls, const OrderedTourOptions& options) {
  OrderedTour out;
  if (balls.empty()) return out;
  const bool planar = std::all_of(balls.begin(), balls.end(),
                                  [&](const Ball& b) { return b.centre.z() == balls.front().centre.z(); });
  if (planar) {
    Barrier<2> barrier(balls, options);
    barrier.solve(balls, out);
  } else {
    Barrier<3> barrier(balls, options);
    barrier.solve(balls, out);
  }
  return out;
}

}  // namespace survplan
