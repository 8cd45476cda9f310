#include "exact_flight.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

namespace survplan {

namespace {

constexpr double kInf = 1e20;           // Ipopt's infinity (nlp_upper_bound_inf)
constexpr double kVisitMargin = 1e-6;   // the neighbourhoods are this much (relative) smaller in the program

// The program's variables: the legs' durations T_k first, then each joint's position and velocity, then each
// piece's acceleration; its rows: the dynamics, the horizontal limits, the neighbourhoods, a depot's closing.
class LegTiming final : public Ipopt::TNLP {
public:
  LegTiming(const Problem& problem, const std::vector<std::size_t>& sequence, const Flight& start,
            const std::vector<int>& visit, const Deadline& deadline)
      : problem_(problem), sequence_(sequence), start_(start), visit_(visit), deadline_(deadline),
        legs_(static_cast<int>(sequence.size())), pieces_(static_cast<int>(start.a.size())),
        dims_(problem.instance.planar() ? 2 : 3) {
    visit_.push_back(pieces_);
    for (int k = 0; k < legs_; ++k)
      for (int p = visit_[k]; p < visit_[k + 1]; ++p) leg_of_.push_back(k);
    for (int k = 1; k < legs_; ++k)
      if (radius(k) > 0.0) balls_.push_back(k);
    if (radius(0) > 0.0) balls_.insert(balls_.begin(), 0);
    structure();
  }

  std::optional<Flight> result;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = variables(), m = rows(), nnz_jac = static_cast<Ipopt::Index>(jac_rows_.size());
    nnz_h = static_cast<Ipopt::Index>(hess_rows_.size());
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* lo, Ipopt::Number* hi, Ipopt::Index m, Ipopt::Number* glo,
                       Ipopt::Number* ghi) override {
    std::fill(lo, lo + n, -kInf), std::fill(hi, hi + n, kInf);
    const auto& l = problem_.limits;
    for (int k = 0; k < legs_; ++k) lo[k] = 1e-3 * leg_duration(k);
    const Vec3& depot = problem_.instance.depot();
    for (int d = 0; d < dims_; ++d) {
      lo[V(0, d)] = hi[V(0, d)] = lo[V(pieces_, d)] = hi[V(pieces_, d)] = 0.0;  // at rest at both ends
      if (radius(0) == 0.0) lo[X(0, d)] = hi[X(0, d)] = lo[X(pieces_, d)] = hi[X(pieces_, d)] = depot[d];
    }
    for (int k = 1; k < legs_; ++k)
      if (radius(k) == 0.0)
        for (int d = 0; d < dims_; ++d) lo[X(visit_[k], d)] = hi[X(visit_[k], d)] = centre(k)[d];
    if (dims_ == 3) {
      for (int j = 0; j <= pieces_; ++j)
        if (j > 0 && j < pieces_) lo[V(j, 2)] = -l.v_vert, hi[V(j, 2)] = l.v_vert;
      for (int p = 0; p < pieces_; ++p) lo[A(p, 2)] = -l.a_vert, hi[A(p, 2)] = l.a_vert;
    }
    std::fill(glo, glo + m, 0.0), std::fill(ghi, ghi + m, 0.0);  // the dynamics and the closing
    const double a2 = l.a_horiz * l.a_horiz, v2 = l.v_horiz * l.v_horiz;
    for (int p = 0; p < pieces_; ++p) glo[acc_row(p)] = -kInf, ghi[acc_row(p)] = a2;
    for (int j = 1; j < pieces_; ++j) glo[speed_row(j)] = -kInf, ghi[speed_row(j)] = v2;
    for (std::size_t b = 0; b < balls_.size(); ++b) {
      const double r = radius(balls_[b]) * (1.0 - kVisitMargin);
      glo[ball_row(b)] = -kInf, ghi[ball_row(b)] = r * r;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    for (int k = 0; k < legs_; ++k) x[k] = leg_duration(k);
    for (int j = 0; j <= pieces_; ++j)
      for (int d = 0; d < dims_; ++d) x[X(j, d)] = start_.x[j][d], x[V(j, d)] = start_.v[j][d];
    for (int p = 0; p < pieces_; ++p)
      for (int d = 0; d < dims_; ++d) x[A(p, d)] = start_.a[p][d];
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0.0;
    for (int k = 0; k < legs_; ++k) f += x[k];
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number*, bool, Ipopt::Number* g) override {
    std::fill(g, g + n, 0.0);
    std::fill(g, g + legs_, 1.0);
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    for (int p = 0; p < pieces_; ++p) {
      const double h = x[leg_of_[p]] / pieces_in(leg_of_[p]);
      for (int d = 0; d < dims_; ++d) {
        g[pos_row(p, d)] = x[X(p + 1, d)] - x[X(p, d)] - h * x[V(p, d)] - 0.5 * h * h * x[A(p, d)];
        g[vel_row(p, d)] = x[V(p + 1, d)] - x[V(p, d)] - h * x[A(p, d)];
      }
      g[acc_row(p)] = x[A(p, 0)] * x[A(p, 0)] + x[A(p, 1)] * x[A(p, 1)];
    }
    for (int j = 1; j < pieces_; ++j) g[speed_row(j)] = x[V(j, 0)] * x[V(j, 0)] + x[V(j, 1)] * x[V(j, 1)];
    for (std::size_t b = 0; b < balls_.size(); ++b) {
      double s = 0.0;
      for (int d = 0; d < dims_; ++d) s += std::pow(x[X(visit_[balls_[b]], d)] - centre(balls_[b])[d], 2);
      g[ball_row(b)] = s;
    }
    if (radius(0) > 0.0)
      for (int d = 0; d < dims_; ++d) g[close_row(d)] = x[X(pieces_, d)] - x[X(0, d)];
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index n, Ipopt::Index* rows,
                  Ipopt::Index* cols, Ipopt::Number* values) override {
    if (!values) {
      std::copy(jac_rows_.begin(), jac_rows_.end(), rows), std::copy(jac_cols_.begin(), jac_cols_.end(), cols);
      return true;
    }
    std::fill(values, values + n, 0.0);
    int e = 0;
    jacobian(x, [&](double v) { values[e++] = v; });
    return true;
  }

  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number, Ipopt::Index, const Ipopt::Number* lambda,
              bool, Ipopt::Index n, Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (!values) {
      std::copy(hess_rows_.begin(), hess_rows_.end(), rows), std::copy(hess_cols_.begin(), hess_cols_.end(), cols);
      return true;
    }
    std::fill(values, values + n, 0.0);
    hessian(x, lambda, [&](int i, int j, double v) { values[hess_index_.at(key(i, j))] += v; });
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iteration, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations = iteration;
    return !deadline_.expired();
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (status != Ipopt::SUCCESS && status != Ipopt::STOP_AT_ACCEPTABLE_POINT) return;
    result = slowed(x);
  }

  int iterations = 0;

private:
  // Variables and rows.
  int X(int j, int d) const { return legs_ + j * 2 * dims_ + d; }
  int V(int j, int d) const { return X(j, d) + dims_; }
  int A(int p, int d) const { return legs_ + (pieces_ + 1) * 2 * dims_ + p * dims_ + d; }
  int variables() const { return A(pieces_, 0); }
  int pos_row(int p, int d) const { return p * 2 * dims_ + d; }
  int vel_row(int p, int d) const { return pos_row(p, d) + dims_; }
  int acc_row(int p) const { return pieces_ * 2 * dims_ + p; }
  int speed_row(int j) const { return acc_row(pieces_) + j - 1; }
  int ball_row(std::size_t b) const { return speed_row(pieces_) + static_cast<int>(b); }
  int close_row(int d) const { return ball_row(balls_.size()) + d; }
  int rows() const { return close_row(radius(0) > 0.0 ? dims_ : 0); }

  double radius(int k) const { return problem_.radius(sequence_[static_cast<std::size_t>(k)]); }
  const Vec3& centre(int k) const { return problem_.instance.locations[sequence_[static_cast<std::size_t>(k)]].position; }
  double pieces_in(int k) const { return static_cast<double>(visit_[k + 1] - visit_[k]); }
  double leg_duration(int k) const {
    double t = 0.0;
    for (int p = visit_[k]; p < visit_[k + 1]; ++p) t += start_.h[p];
    return t;
  }

  // The Jacobian's entries, always in the same order; `emit` gets each value (the structure is set up once).
  template <class Emit>
  void jacobian(const double* x, Emit&& emit) const {
    for (int p = 0; p < pieces_; ++p) {
      const int k = leg_of_[p];
      const double m = pieces_in(k), h = x[k] / m;
      for (int d = 0; d < dims_; ++d) {
        emit(1.0), emit(-1.0), emit(-h), emit(-0.5 * h * h);                        // x_{p+1}, x_p, v_p, a_p
        emit(-x[V(p, d)] / m - h * x[A(p, d)] / m);                                   // T_k
        emit(1.0), emit(-1.0), emit(-h), emit(-x[A(p, d)] / m);                       // v_{p+1}, v_p, a_p, T_k
      }
      emit(2.0 * x[A(p, 0)]), emit(2.0 * x[A(p, 1)]);
    }
    for (int j = 1; j < pieces_; ++j) emit(2.0 * x[V(j, 0)]), emit(2.0 * x[V(j, 1)]);
    for (const int k : balls_)
      for (int d = 0; d < dims_; ++d) emit(2.0 * (x[X(visit_[k], d)] - centre(k)[d]));
    if (radius(0) > 0.0)
      for (int d = 0; d < dims_; ++d) emit(1.0), emit(-1.0);
  }

  // The Hessian of the Lagrangian (the objective is linear): each term (i >= j) passed to `add`.
  template <class Add>
  void hessian(const double* x, const double* lambda, Add&& add) const {
    for (int p = 0; p < pieces_; ++p) {
      const int k = leg_of_[p];
      const double m = pieces_in(k);
      for (int d = 0; d < dims_; ++d) {
        const double lp = lambda[pos_row(p, d)], lv = lambda[vel_row(p, d)];
        add(k, k, -lp * x[A(p, d)] / (m * m));
        add(V(p, d), k, -lp / m);
        add(A(p, d), k, -lp * x[k] / (m * m) - lv / m);
      }
      add(A(p, 0), A(p, 0), 2.0 * lambda[acc_row(p)]), add(A(p, 1), A(p, 1), 2.0 * lambda[acc_row(p)]);
    }
    for (int j = 1; j < pieces_; ++j)
      add(V(j, 0), V(j, 0), 2.0 * lambda[speed_row(j)]), add(V(j, 1), V(j, 1), 2.0 * lambda[speed_row(j)]);
    for (std::size_t b = 0; b < balls_.size(); ++b)
      for (int d = 0; d < dims_; ++d) add(X(visit_[balls_[b]], d), X(visit_[balls_[b]], d), 2.0 * lambda[ball_row(b)]);
  }

  static long long key(int i, int j) { return static_cast<long long>(i) << 32 | static_cast<unsigned>(j); }

  void structure() {
    auto entry = [&](int row, int col) { jac_rows_.push_back(row), jac_cols_.push_back(col); };
    for (int p = 0; p < pieces_; ++p) {
      const int k = leg_of_[p];
      for (int d = 0; d < dims_; ++d) {
        const int r = pos_row(p, d), s = vel_row(p, d);
        entry(r, X(p + 1, d)), entry(r, X(p, d)), entry(r, V(p, d)), entry(r, A(p, d)), entry(r, k);
        entry(s, V(p + 1, d)), entry(s, V(p, d)), entry(s, A(p, d)), entry(s, k);
      }
      entry(acc_row(p), A(p, 0)), entry(acc_row(p), A(p, 1));
    }
    for (int j = 1; j < pieces_; ++j) entry(speed_row(j), V(j, 0)), entry(speed_row(j), V(j, 1));
    for (std::size_t b = 0; b < balls_.size(); ++b)
      for (int d = 0; d < dims_; ++d) entry(ball_row(b), X(visit_[balls_[b]], d));
    if (radius(0) > 0.0)
      for (int d = 0; d < dims_; ++d) entry(close_row(d), X(pieces_, d)), entry(close_row(d), X(0, d));
    std::vector<double> ones(static_cast<std::size_t>(variables()), 1.0), lambda(static_cast<std::size_t>(rows()), 1.0);
    hessian(ones.data(), lambda.data(), [&](int i, int j, double) {
      if (hess_index_.emplace(key(i, j), static_cast<int>(hess_rows_.size())).second)
        hess_rows_.push_back(i), hess_cols_.push_back(j);
    });
  }

  // The solution slowed by the limits' largest excess (h by s, speeds by 1/s, accelerations by 1/s^2: the same
  // positions); none if a visit is outside its neighbourhood.
  std::optional<Flight> slowed(const double* x) const {
    const auto& l = problem_.limits;
    const double z = problem_.instance.depot().z();
    Flight f;
    double s = 1.0;
    for (int j = 0; j <= pieces_; ++j) {
      Vec3 p(0.0, 0.0, z), v = Vec3::Zero();
      for (int d = 0; d < dims_; ++d) p[d] = x[X(j, d)], v[d] = x[V(j, d)];
      s = std::max({s, std::hypot(v.x(), v.y()) / l.v_horiz, std::abs(v.z()) / l.v_vert});
      f.x.push_back(p), f.v.push_back(v);
    }
    for (int p = 0; p < pieces_; ++p) {
      Vec3 a = Vec3::Zero();
      for (int d = 0; d < dims_; ++d) a[d] = x[A(p, d)];
      s = std::max({s, std::sqrt(std::hypot(a.x(), a.y()) / l.a_horiz), std::sqrt(std::abs(a.z()) / l.a_vert)});
      f.a.push_back(a), f.h.push_back(x[leg_of_[p]] / pieces_in(leg_of_[p]));
    }
    s *= 1.0 + 1e-9;
    for (double& h : f.h) h *= s;
    for (Vec3& v : f.v) v /= s;
    for (Vec3& a : f.a) a /= s * s;
    for (int k = 0; k < legs_; ++k) {
      Vec3 d = f.x[visit_[k]] - centre(k);
      if (dims_ == 2) d.z() = 0.0;
      if (d.norm() > radius(k) * (1.0 - 1e-9)) return std::nullopt;
    }
    return f;
  }

  const Problem& problem_;
  const std::vector<std::size_t>& sequence_;
  const Flight& start_;
  std::vector<int> visit_;  // each leg's first joint, and the last joint
  const Deadline& deadline_;
  int legs_, pieces_, dims_;
  std::vector<int> leg_of_;  // each piece's leg
  std::vector<int> balls_;   // the legs whose first joint must lie in a ball of positive radius
  std::vector<Ipopt::Index> jac_rows_, jac_cols_, hess_rows_, hess_cols_;
  std::unordered_map<long long, int> hess_index_;
};

}  // namespace

std::optional<Flight> exact_flight(const Problem& problem, const std::vector<std::size_t>& sequence,
                                   const Flight& start, const std::vector<int>& visit, const Deadline& deadline,
                                   int& iterations) {
  if (deadline.expired()) return std::nullopt;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto& o = *app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");
  o.SetNumericValue("tol", 1e-9);
  o.SetNumericValue("constr_viol_tol", 1e-10);
  o.SetNumericValue("bound_push", 1e-6);
  o.SetNumericValue("bound_frac", 1e-6);
  o.SetStringValue("mu_strategy", "adaptive");
  o.SetIntegerValue("max_iter", 500);
  if (deadline.limited()) o.SetNumericValue("max_cpu_time", std::max(deadline.remaining_s(), 1e-3));
  if (app->Initialize("") != Ipopt::Solve_Succeeded) return std::nullopt;
  Ipopt::SmartPtr<LegTiming> nlp = new LegTiming(problem, sequence, start, visit, deadline);
  app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));  // the outcome is nlp->result
  iterations += nlp->iterations;
  return nlp->result;
}

Flight split_pieces(const Flight& f, std::vector<int>& visit, int parts) {
  Flight out;
  for (std::size_t p = 0; p < f.a.size(); ++p) {
    const double h = f.h[p] / parts;
    for (int i = 0; i < parts; ++i) {
      const double t = h * i;
      out.x.push_back(f.x[p] + f.v[p] * t + 0.5 * f.a[p] * t * t);
      out.v.push_back(f.v[p] + f.a[p] * t);
      out.a.push_back(f.a[p]), out.h.push_back(h);
    }
  }
  out.x.push_back(f.x.back()), out.v.push_back(f.v.back());
  for (int& j : visit) j *= parts;
  return out;
}

}  // namespace survplan
