#include "survplan/baselines/dubins_tour.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <limits>

#include "survplan/baselines/etsp.hpp"
#include "survplan/model/golden_section.hpp"
#include "survplan/system/error.hpp"

namespace survplan {

constexpr double kPi = std::numbers::pi;

double tour_length(const DubinsGeometry& g, const DubinsTour& tour) {
  double sum = 0.0;
  const std::size_t n = tour.poses.size();
  for (std::size_t i = 0; i < n; ++i) sum += g.length(tour.poses[i], tour.poses[(i + 1) % n]);
  return sum;
}

Path tour_path(const DubinsGeometry& g, const DubinsTour& tour) {
  Path path;
  const std::size_t n = tour.poses.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    for (auto& s : g.segments(tour.poses[i], tour.poses[j], tour.altitude[i], tour.altitude[j])) {
      path.segments.push_back(std::move(s));
    }
  }
  return path;
}

namespace {

// The point of the disk (centre c, radius r, horizontal) minimising |a - x| + |x - b|.
Vec3 best_in_disk(const Vec3& a, const Vec3& b, const Vec3& c, double r) {
  if (r <= 0.0) return c;
  auto cost = [&](const Vec3& x) { return (a - x).head<2>().norm() + (x - b).head<2>().norm(); };
  // If the segment a-b passes through the disk, its closest point to c is as good as any.
  const Vec2 ab = (b - a).head<2>(), ac = (c - a).head<2>();
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp(ac.dot(ab) / len2, 0.0, 1.0) : 0.0;
  const Vec2 p = a.head<2>() + u * ab;
  if ((p - c.head<2>()).norm() <= r) return Vec3(p.x(), p.y(), c.z());
  // Otherwise the optimum is on the circle: golden section on the angle around the direction to p.
  const double mid = std::atan2(p.y() - c.y(), p.x() - c.x());
  auto at = [&](double t) { return Vec3(c.x() + r * std::cos(t), c.y() + r * std::sin(t), c.z()); };
  const GoldenBracket g = golden_section([&](double t) { return cost(at(t)); }, mid - kPi / 2, mid + kPi / 2, 80);
  const Vec3 best = at(g.middle());
  return cost(best) < cost(at(mid)) ? best : at(mid);
}

}  // namespace

std::vector<Vec3> shorten_in_neighbourhoods(const Problem& problem, const std::vector<std::size_t>& order,
                                            const Deadline& deadline) {
  const std::size_t n = order.size();
  std::vector<Vec3> w;
  for (const auto i : order) w.push_back(problem.instance.locations[i].position);
  if (n < 2) return w;
  for (int sweep = 0; sweep < 1000 && !deadline.expired(); ++sweep) {
    double gain = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3& a = w[(k + n - 1) % n];
      const Vec3& b = w[(k + 1) % n];
      const Vec3& c = problem.instance.locations[order[k]].position;
      const double r = problem.inner_radius(order[k]);
      const Vec3 x = best_in_disk(a, b, c, r);
      const double before = (a - w[k]).head<2>().norm() + (w[k] - b).head<2>().norm();
      const double after = (a - x).head<2>().norm() + (x - b).head<2>().norm();
      if (after < before) gain += before - after, w[k] = x;
    }
    if (gain < 1e-9) break;
  }
  return w;
}

namespace {
double heading_to(const Vec3& a, const Vec3& b) { return std::atan2(b.y() - a.y(), b.x() - a.x()); }
}  // namespace

// The exact ETSP order of the locations by horizontal distance, depot first.
std::vector<std::size_t> etsp_order(const Problem& problem, const Deadline& deadline) {
  std::vector<Vec3> flat;
  for (const auto& l : problem.instance.locations) flat.emplace_back(l.position.x(), l.position.y(), 0.0);
  return solve_tsp(euclidean_distances(flat), deadline).order;
}


// AA (Savla, Frazzoli, Bullo): along the order, every other edge is flown straight, with both of its headings
// along it; the edges between are Dubins paths. With an odd count the closing edge is a Dubins path too, its
// start heading towards the depot.
DubinsTour alternating_tour(const std::vector<std::size_t>& order, const std::vector<Vec3>& w) {
  const std::size_t n = order.size();
  DubinsTour t{order, std::vector<Pose2>(n), {}};
  for (std::size_t k = 0; k < n; ++k) t.altitude.push_back(w[k].z()), t.poses[k] = {w[k].x(), w[k].y(), 0.0};
  for (std::size_t k = 0; k + 1 < n || (k + 1 == n && n % 2 == 0); k += 2) {
    const double h = heading_to(w[k], w[(k + 1) % n]);
    t.poses[k].heading = h, t.poses[(k + 1) % n].heading = h;
  }
  if (n % 2 == 1) t.poses[n - 1].heading = heading_to(w[n - 1], w[0]);
  return t;
}

namespace {

// What the local searches move: per waypoint its heading and, inside a neighbourhood, its place in polar form
// around the location (angle, share of the radius); and the length of the two Dubins paths a waypoint touches.
class TourVariables {
public:
  TourVariables(const Problem& problem, const DubinsGeometry& g, DubinsTour& tour)
      : problem_(problem), g_(g), tour_(tour), n_(tour.poses.size()), angle_(n_), share_(n_), radius_(n_) {
    for (std::size_t k = 0; k < n_; ++k) {
      const Vec3& c = problem.instance.locations[tour.order[k]].position;
      radius_[k] = problem.inner_radius(tour.order[k]);
      const double dx = tour.poses[k].x - c.x(), dy = tour.poses[k].y - c.y();
      angle_[k] = std::atan2(dy, dx);
      share_[k] = radius_[k] > 0.0 ? std::min(1.0, std::hypot(dx, dy) / radius_[k]) : 0.0;
    }
  }
  std::size_t size() const { return n_; }
  bool movable(std::size_t k) const { return radius_[k] > 0.0; }
  double& heading(std::size_t k) { return tour_.poses[k].heading; }
  double& angle(std::size_t k) { return angle_[k]; }
  double& share(std::size_t k) { return share_[k]; }
  /// Puts waypoint k where its angle and share say.
  void place(std::size_t k) {
    const Vec3& c = problem_.instance.locations[tour_.order[k]].position;
    tour_.poses[k].x = c.x() + share_[k] * radius_[k] * std::cos(angle_[k]);
    tour_.poses[k].y = c.y() + share_[k] * radius_[k] * std::sin(angle_[k]);
  }
  double local(std::size_t k) const {
    return g_.length(tour_.poses[(k + n_ - 1) % n_], tour_.poses[k]) +
           g_.length(tour_.poses[k], tour_.poses[(k + 1) % n_]);
  }

private:
  const Problem& problem_;
  const DubinsGeometry& g_;
  DubinsTour& tour_;
  std::size_t n_;
  std::vector<double> angle_, share_, radius_;
};

}  // namespace

int local_optimise(const Problem& problem, const DubinsGeometry& g, DubinsTour& tour, const LocalSteps& steps,
                   const Deadline& deadline) {
  TourVariables v(problem, g, tour);
  const std::size_t n = v.size();
  if (n < 2) return 0;
  bool scanning = false;  // the scan runs in the first pass only: it escapes loops, the climb refines
  std::vector<char> dirty(n, 1);
  std::vector<double> first(3 * n);
  for (std::size_t k = 0; k < n; ++k) first[3 * k] = steps.heading, first[3 * k + 1] = steps.position, first[3 * k + 2] = 0.25;
  auto climb = [&](std::size_t k, double& value, double& first_step, double lo, double hi, bool wraps) {
    double best = v.local(k), gain = 0.0, step = first_step, largest = 0.0;
    if (wraps && steps.scan > 0 && scanning) {
      const double start = value;
      double best_value = value;
      for (int i = 1; i < steps.scan; ++i) {
        value = std::remainder(start + 2.0 * kPi * i / steps.scan, 2.0 * kPi);
        v.place(k);
        const double c = v.local(k);
        if (c < best - 1e-12) gain += best - c, best = c, best_value = value;
      }
      value = best_value;
      v.place(k);
    }
    while (step >= steps.minimum) {
      bool moved = false;
      for (const double dir : {1.0, -1.0}) {
        const double old = value;
        value = wraps ? std::remainder(old + dir * step, 2.0 * kPi) : std::clamp(old + dir * step, lo, hi);
        v.place(k);
        const double c = v.local(k);
        if (c < best - 1e-12) {
          gain += best - c, best = c, moved = true, largest = std::max(largest, step);
          break;
        }
        value = old;
        v.place(k);
      }
      step = moved ? std::min(step * 2.0, kPi) : step * 0.5;
    }
    // The next climb of this variable starts from twice its largest successful step (at least 8 times the minimum).
    first_step = std::max(2.0 * largest, 8.0 * steps.minimum);
    return gain;
  };
  double length = tour_length(g, tour);
  int passes = 0;
  while (passes < steps.max_passes) {
    if (deadline.expired()) break;
    ++passes;
    scanning = passes == 1;
    double gain = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (k % 16 == 0 && deadline.expired()) break;
      // A waypoint that did not move, between neighbours that did not either, would not move again: skip it.
      if (!dirty[k]) continue;
      double moved = climb(k, v.heading(k), first[3 * k], 0.0, 0.0, true);
      if (v.movable(k)) {
        moved += climb(k, v.angle(k), first[3 * k + 1], 0.0, 0.0, true);
        moved += climb(k, v.share(k), first[3 * k + 2], 0.0, 1.0, false);
      }
      dirty[k] = moved > 0.0;
      if (moved > 0.0) dirty[(k + n - 1) % n] = dirty[(k + 1) % n] = true;
      gain += moved;
    }
    length -= gain;
    if (gain < 1e-9 * length) break;
  }
  return passes;
}

DubinsTour lio_tour(const Problem& problem, const DubinsGeometry& g, const LocalSteps& steps, const Deadline& deadline,
                    int* passes) {
  // The ETSP fixes the cycle, not the direction, and Dubins paths are not symmetric: optimise both, keep the shorter.
  // The sequencing gets a third of the time, each direction half of what is left.
  const std::vector<std::size_t> forward = etsp_order(problem, deadline.share(1.0 / 3.0));
  std::vector<std::size_t> backward{forward.front()};
  backward.insert(backward.end(), forward.rbegin(), forward.rend() - 1);
  DubinsTour best;
  double best_length = std::numeric_limits<double>::infinity();
  bool first = true;
  for (const std::vector<std::size_t>& order : {forward, backward}) {
    DubinsTour tour = alternating_tour(order, shorten_in_neighbourhoods(problem, order, deadline));
    const int made = local_optimise(problem, g, tour, steps, first ? deadline.share(0.5) : deadline);
    first = false;
    if (passes) *passes += made;
    const double length = tour_length(g, tour);
    if (length < best_length) best_length = length, best = std::move(tour);
  }
  return best;
}

int gradient_optimise(const Problem& problem, const DubinsGeometry& g, DubinsTour& tour, const GradientSteps& steps,
                      const Deadline& deadline) {
  TourVariables v(problem, g, tour);
  const std::size_t n = v.size();
  if (n < 2) return 0;
  std::vector<double> step(n, steps.initial);
  double length = tour_length(g, tour);
  int passes = 0;
  while (passes < steps.max_passes) {
    if (deadline.expired()) break;
    ++passes;
    double gain = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (k % 16 == 0 && deadline.expired()) break;
      // The waypoint's variables; the share only where the neighbourhood has room.
      std::array<double*, 3> x{&v.heading(k), &v.angle(k), &v.share(k)};
      const std::size_t dims = v.movable(k) ? 3 : 1;
      const double f0 = v.local(k);
      std::array<double, 3> grad{0.0, 0.0, 0.0}, start{*x[0], *x[1], *x[2]};
      double norm = 0.0;
      for (std::size_t d = 0; d < dims; ++d) {
        // Central difference; the share one-sided at its bounds.
        const double lo = d == 2 ? std::max(0.0, start[d] - steps.difference) : start[d] - steps.difference;
        const double hi = d == 2 ? std::min(1.0, start[d] + steps.difference) : start[d] + steps.difference;
        *x[d] = hi, v.place(k);
        const double fh = v.local(k);
        *x[d] = lo, v.place(k);
        const double fl = v.local(k);
        *x[d] = start[d], v.place(k);
        grad[d] = (fh - fl) / (hi - lo);
        norm += grad[d] * grad[d];
      }
      norm = std::sqrt(norm);
      if (!(norm > 1e-12)) continue;
      // Backtracking along the negative gradient, from the step that last worked here.
      double t = step[k];
      bool moved = false;
      while (t >= steps.minimum) {
        for (std::size_t d = 0; d < dims; ++d) *x[d] = start[d] - t * grad[d] / norm;
        *x[2] = std::clamp(*x[2], 0.0, 1.0);
        v.place(k);
        const double f = v.local(k);
        if (f < f0 - 1e-12) {
          gain += f0 - f, moved = true;
          break;
        }
        t *= 0.5;
      }
      if (!moved) {
        for (std::size_t d = 0; d < 3; ++d) *x[d] = start[d];
        v.place(k);
      }
      *x[0] = std::remainder(*x[0], 2.0 * kPi), *x[1] = std::remainder(*x[1], 2.0 * kPi), v.place(k);
      step[k] = moved ? std::min(2.0 * t, kPi) : steps.initial;
    }
    length -= gain;
    if (gain < 1e-9 * length) break;
  }
  return passes;
}

Plan dubins_plan(const DubinsGeometry& g, const DubinsTour& tour, int iterations) {
  Plan plan;
  plan.sequence = tour.order;
  for (std::size_t k = 0; k < tour.poses.size(); ++k) {
    plan.waypoints.emplace_back(tour.poses[k].x, tour.poses[k].y, tour.altitude[k]);
  }
  plan.path = tour_path(g, tour);
  plan.iterations = iterations;
  if (plan.path.empty()) plan.message = "every waypoint is at the depot: the tour has no length, there is nothing to fly";
  return plan;
}

ParameterSpec rho_spec() {
  return ParameterSpec::real("rho", 5.0, 0.0, kMaxRho, "turning radius of the Dubins vehicle [m]", true);
}

}  // namespace survplan
