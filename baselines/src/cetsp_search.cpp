#include "survplan/baselines/cetsp_search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <random>

#include "survplan/baselines/sequencing.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/golden_section.hpp"
#include "survplan/model/path.hpp"

namespace survplan {

namespace {

using Clock = std::chrono::steady_clock;

// Tours of more legs than this are met through a grid (exact_tour), and built from a Euclidean tour of the
// centres instead of by insertion (IteratedLocalSearch::first_tour): both were O(n^2), 25 s at 2·10^4 locations (issue #35,
// finding 7). The published instances (up to 1 000 disks) stay below it, so their tours are unchanged.
constexpr std::size_t kIndexedLegs = 2000;

// The point of `ball` on the shortest path from a to b through it, and that path's length.
struct Detour {
  Vec3 point;
  double length;
};

Detour through_ball(const Ball& ball, const Vec3& a, const Vec3& b) {
  const Vec3& c = ball.centre;
  const double r = ball.radius;
  const SegmentPoint on = closest_on_segment(c, a, b);
  if (on.distance <= r) return {a + on.u * (b - a), (b - a).norm()};  // the leg crosses the ball already
  if (r <= 0.0) return {c, (a - c).norm() + (c - b).norm()};
  // Both ends are outside: the point is on the sphere, in the plane of c, a and b, between the directions to a
  // and b, where the sum of distances (unimodal there) is least; golden-section search on the angle.
  const Vec3 da = (a - c).normalized(), db = (b - c).normalized();
  const double cos_phi = std::clamp(da.dot(db), -1.0, 1.0);
  Vec3 e = db - cos_phi * da;
  if (e.norm() < 1e-12) {
    const Vec3 p = c + r * da;
    return {p, (a - p).norm() + (p - b).norm()};
  }
  e.normalize();
  const auto at = [&](double theta) { return Vec3(c + r * (std::cos(theta) * da + std::sin(theta) * e)); };
  const auto cost = [&](double theta) {
    const Vec3 p = at(theta);
    return (a - p).norm() + (p - b).norm();
  };
  const GoldenBracket g = golden_section(cost, 0.0, std::acos(cos_phi), 24, 1e-9);  // length error ~ angle's squared
  return {at(g.best_x()), g.best_value()};
}

// A tour: the order of the balls on it (order[0] the depot) and a touring point for every ball on it.
struct Tour {
  std::vector<std::uint32_t> order;
  std::vector<Vec3> point;  // by ball
  double length = 0.0;
};

double tour_length(const Tour& t) {
  double sum = 0.0;
  for (std::size_t k = 0; k < t.order.size(); ++k)
    sum += (t.point[t.order[k]] - t.point[t.order[(k + 1) % t.order.size()]]).norm();
  return sum;
}

// How near a polygon must pass a ball to meet it: its radius, within a relative 1e-9.
double meeting_reach(const Ball& b) { return b.radius * (1.0 + 1e-9) + 1e-9; }

// Whether the closed polygon of m points (point(k) the k-th) meets the ball (a polygon of one point is that point).
template <class PointAt>
bool polygon_meets(const Ball& b, std::size_t m, const PointAt& point) {
  const double reach = meeting_reach(b);
  for (std::size_t k = 0; k < m; ++k)
    if (closest_on_segment(b.centre, point(k), point((k + 1) % m)).distance <= reach) return true;
  return false;
}

// Beyond kIndexedLegs legs, the closed polygon's legs in a grid (PathIndex): a ball is met where a leg passes
// within its meeting reach, found among the few legs near it.
class PolygonLegs {
public:
  template <class PointAt>
  PolygonLegs(std::size_t m, const PointAt& point) : path_(legs(m, point)), index_(path_) {}
  // The leg that meets the ball, or where none does, the leg that passes nearest; and whether it meets it.
  std::pair<std::size_t, bool> nearest(const Ball& b) const {
    const PathPoint c = index_.closest_within(b.centre, meeting_reach(b));
    return {c.segment, !(c.closest.distance > meeting_reach(b))};
  }

private:
  template <class PointAt>
  static Path legs(std::size_t m, const PointAt& point) {
    Path p;
    for (std::size_t k = 0; k < m; ++k) p.segments.push_back(LineSegment{point(k), point((k + 1) % m)});
    return p;
  }
  Path path_;
  PathIndex index_;
};

// The exact shortest polygon of the order, made to meet every ball (a ball the exact points miss goes on where
// it costs least, and the order is solved again).
struct Exact {
  std::vector<std::uint32_t> order;
  OrderedTour tour;
};

Exact exact_tour(const std::vector<Ball>& balls, std::vector<std::uint32_t> order, const Deadline& deadline = {}) {
  for (;;) {  // each round puts at least one ball on the order, so it ends
    std::vector<Ball> in_order;
    for (const std::uint32_t b : order) in_order.push_back(balls[b]);
    OrderedTourOptions options;
    options.deadline = deadline;  // stopped early, the points are still in their balls: a longer tour, no wrong one
    OrderedTour exact = shortest_ordered_tour(in_order, options);
    const std::size_t m = order.size();
    const auto point = [&](std::size_t k) -> const Vec3& { return exact.points[k]; };
    std::vector<char> on(balls.size(), 0);
    for (const std::uint32_t b : order) on[b] = 1;
    const std::optional<PolygonLegs> legs =
        m > kIndexedLegs ? std::optional<PolygonLegs>(std::in_place, m, point) : std::nullopt;
    // Each missed ball goes after the vertex whose outgoing leg passes nearest: (that vertex, the ball).
    std::vector<std::pair<std::size_t, std::uint32_t>> missed;
    for (std::uint32_t j = 1; j < balls.size(); ++j) {
      if (on[j]) continue;
      if (legs) {
        if (const auto [leg, meets] = legs->nearest(balls[j]); !meets) missed.push_back({leg, j});
        continue;
      }
      if (polygon_meets(balls[j], m, point)) continue;
      std::size_t best = 0;
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < m; ++k) {
        const double d = closest_on_segment(balls[j].centre, point(k), point((k + 1) % m)).distance;
        if (d < nearest) nearest = d, best = k;
      }
      missed.push_back({best, j});
    }
    if (missed.empty()) return {std::move(order), std::move(exact)};
    // From the last vertex back, so that every position still names the vertex it was found for.
    std::sort(missed.begin(), missed.end(), std::greater<>());
    for (const auto& [after, j] : missed) order.insert(order.begin() + static_cast<std::ptrdiff_t>(after + 1), j);
  }
}

class IteratedLocalSearch {
public:
  IteratedLocalSearch(const std::vector<Ball>& balls, std::uint64_t seed, const Deadline& deadline)
      : ball_(balls), rng_(seed), deadline_(deadline) {}

  // The first tour: by random insertion, or beyond kIndexedLegs balls the Euclidean tour of their centres with
  // every point at its centre (every ball met), its points then relaxed.
  Tour first_tour() {
    if (ball_.size() <= kIndexedLegs) return random_insertion();
    std::vector<Vec3> centres;
    for (const Ball& b : ball_) centres.push_back(b.centre);
    Tour t;
    t.point = centres;
    for (const std::size_t k : local_search_tour(centres, deadline_.share(0.3)))
      t.order.push_back(static_cast<std::uint32_t>(k));
    relax(t);
    t.length = tour_length(t);
    return t;
  }

  // A tour through the balls inserted in random order, each where it costs least.
  Tour random_insertion() {
    Tour t;
    t.point.assign(ball_.size(), Vec3::Zero());
    t.order = {0};
    t.point[0] = ball_[0].centre;
    std::vector<std::uint32_t> rest(ball_.size() - 1);
    std::iota(rest.begin(), rest.end(), 1u);
    std::shuffle(rest.begin(), rest.end(), rng_);
    for (const std::uint32_t j : rest) insert_if_missed(t, j);
    relax(t);
    t.length = tour_length(t);
    return t;
  }

  // Moves and touring points until nothing shortens the tour, then the exact shortest polygon of the order, made to
  // meet every ball (exact_tour): the length the search compares is always that one. The moves run again from the
  // exact points while that shortens it (they can leave a corner the coordinate-wise relaxation cannot).
  void local_search(Tour& t) {
    Tour best;
    best.length = std::numeric_limits<double>::infinity();
    for (int round = 0; round < 4 && (round == 0 || !deadline_.expired()); ++round) {
      passes(t);
      polish(t);
      if (round > 0 && !(t.length < best.length - 1e-9 * best.length)) break;
      best = t;
    }
    t = std::move(best);
  }

  // Ruin and recreate: a ball and its nearest neighbours on the tour leave it; the balls it then misses go back. Or,
  // with probability `bridge`, a double bridge.
  void perturb(Tour& t, double ruin, double bridge) {
    const std::size_t m = t.order.size();
    if (m <= 2) return;
    if (m >= 8 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < bridge) {
      double_bridge(t);
      return;
    }
    const std::size_t most = std::max<std::size_t>(1, static_cast<std::size_t>(ruin * static_cast<double>(m - 1)));
    const std::size_t count = std::uniform_int_distribution<std::size_t>(1, most)(rng_);
    const std::uint32_t seed_ball = t.order[std::uniform_int_distribution<std::size_t>(1, m - 1)(rng_)];
    std::vector<std::pair<double, std::uint32_t>> near;
    for (std::size_t k = 1; k < m; ++k)
      near.push_back({(t.point[t.order[k]] - t.point[seed_ball]).squaredNorm(), t.order[k]});
    const std::size_t take = std::min(count, near.size());
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(take), near.end());
    std::vector<char> out(ball_.size(), 0);
    for (std::size_t k = 0; k < take; ++k) out[near[k].second] = 1;
    std::erase_if(t.order, [&](std::uint32_t b) { return out[b] != 0; });
    relax(t);
    repair(t);
    t.length = tour_length(t);
  }

  // The order cut in three random places and its middle two runs swapped, A B C D -> A C B D; then the points
  // relaxed and the missed balls put back. Unlike ruin and recreate it changes where the tour goes far from any one
  // ball (which strips of a grid of disks it sweeps, say), which no 2-opt or relocation undoes: on bubbles5 it took
  // 300-s runs from 0.40-0.74 % above the best known to 0.05 % (docs/bounds.md section 4).
  void double_bridge(Tour& t) {
    const std::size_t m = t.order.size();
    std::array<std::size_t, 3> cut{};
    for (auto& c : cut) c = std::uniform_int_distribution<std::size_t>(2, m - 1)(rng_);
    std::sort(cut.begin(), cut.end());
    if (cut[0] == cut[1] || cut[1] == cut[2]) return;
    const auto at = [&](std::size_t k) { return t.order.begin() + static_cast<std::ptrdiff_t>(k); };
    std::vector<std::uint32_t> order(t.order.begin(), at(cut[0]));
    order.insert(order.end(), at(cut[1]), at(cut[2]));
    order.insert(order.end(), at(cut[0]), at(cut[1]));
    order.insert(order.end(), at(cut[2]), t.order.end());
    t.order = std::move(order);
    relax(t);
    repair(t);
    t.length = tour_length(t);
  }

private:
  // The cheapest leg of `t` to take ball j in: the position in the order to insert it at, the extra length and the
  // touring point there; extra 0 when a leg crosses the ball. Legs are screened by their distance to the ball, the
  // closest few costed.
  struct Insertion {
    std::size_t at;
    double extra;
    Vec3 point;
  };
  Insertion cheapest_leg(const Tour& t, std::uint32_t j) const {
    const std::size_t m = t.order.size();
    const Ball& b = ball_[j];
    constexpr std::size_t kCosted = 6;
    std::array<std::pair<double, std::size_t>, kCosted> best;
    best.fill({std::numeric_limits<double>::infinity(), 0});
    for (std::size_t k = 0; k < m; ++k) {
      const Vec3& p = t.point[t.order[k]];
      const Vec3& q = t.point[t.order[(k + 1) % m]];
      const double gap = closest_on_segment(b.centre, p, q).distance - b.radius;
      if (gap <= 0.0) return {k + 1, 0.0, Vec3::Zero()};
      if (gap < best.back().first) {
        best.back() = {gap, k};
        std::sort(best.begin(), best.end());
      }
    }
    Insertion out{1, std::numeric_limits<double>::infinity(), Vec3::Zero()};
    for (const auto& [gap, k] : best) {
      if (!std::isfinite(gap)) break;
      const Vec3& p = t.point[t.order[k]];
      const Vec3& q = t.point[t.order[(k + 1) % m]];
      const Detour d = through_ball(b, p, q);
      const double extra = d.length - (q - p).norm();
      if (extra < out.extra) out = {k + 1, extra, d.point};
    }
    return out;
  }

  // The relaxed moves, pass after pass, while a pass shortens the tour; every ball met after each.
  void passes(Tour& t) {
    for (int pass = 0; pass < 30 && (pass == 0 || !deadline_.expired()); ++pass) {
      const Tour before = t;  // a pass that ends longer (a ball left off went back dearer) is undone
      two_opt(t);
      or_opt(t);
      relocate(t);
      relax(t);
      if (relocate_depot(t)) relax(t);  // from relaxed points: its gain is the move's own
      repair(t);
      t.length = tour_length(t);
      if (t.length > before.length - 1e-9 * before.length) {
        if (t.length > before.length) t = before;
        break;
      }
    }
  }

  // The exact shortest polygon of the order, every ball met, as the tour.
  void polish(Tour& t) const {
    Exact exact = exact_tour(ball_, t.order, deadline_);
    t.order = std::move(exact.order);
    for (std::size_t k = 0; k < t.order.size(); ++k) t.point[t.order[k]] = exact.tour.points[k];
    t.length = exact.tour.length;
  }

  // Puts ball j on the tour where it costs least, unless a leg crosses it already; true if it went on.
  bool insert_if_missed(Tour& t, std::uint32_t j) {
    const Insertion leg = cheapest_leg(t, j);
    if (leg.extra <= 0.0) return false;
    t.point[j] = leg.point;
    t.order.insert(t.order.begin() + static_cast<std::ptrdiff_t>(leg.at), j);
    return true;
  }

  // Every ball the polygon misses goes on, in random order, where it costs least.
  void repair(Tour& t) {
    std::vector<char> on(ball_.size(), 0);
    for (const std::uint32_t b : t.order) on[b] = 1;
    std::vector<std::uint32_t> missed;
    const std::size_t m = t.order.size();
    if (m > kIndexedLegs) {  // through the legs' grid, as in exact_tour
      const PolygonLegs legs(m, [&](std::size_t k) -> const Vec3& { return t.point[t.order[k]]; });
      for (std::uint32_t j = 1; j < ball_.size(); ++j)
        if (!on[j] && !legs.nearest(ball_[j]).second) missed.push_back(j);
    } else {
      for (std::uint32_t j = 1; j < ball_.size(); ++j)
        if (!on[j] && !met(t, j)) missed.push_back(j);
    }
    std::shuffle(missed.begin(), missed.end(), rng_);
    for (const std::uint32_t j : missed) insert_if_missed(t, j);
  }

  bool met(const Tour& t, std::uint32_t j) const {
    return polygon_meets(ball_[j], t.order.size(), [&](std::size_t k) -> const Vec3& { return t.point[t.order[k]]; });
  }

  // The point at position k of the order moved to the best of its ball for its neighbours.
  void move_to_best(Tour& t, std::size_t k) const {
    const std::size_t m = t.order.size();
    t.point[t.order[k]] =
        through_ball(ball_[t.order[k]], t.point[t.order[(k + m - 1) % m]], t.point[t.order[(k + 1) % m]]).point;
  }

  // With ball j just taken off at position k: the points of the kWindow balls on each side moved to their best for
  // their neighbours, a few times. If the polygon then crosses ball j and is no longer than with j on it, the new
  // points stay and true is returned; otherwise the points are put back.
  bool leaves_order(Tour& t, std::size_t k, std::uint32_t j) {
    constexpr std::size_t kWindow = 3;
    const std::size_t m = t.order.size();
    if (m < 3) return false;
    std::vector<std::size_t> window;  // positions, never the depot's
    for (std::size_t d = kWindow; d >= 1; --d) window.push_back((k + m - d) % m);
    for (std::size_t d = 0; d < kWindow; ++d) window.push_back((k + d) % m);
    std::erase_if(window, [](std::size_t w) { return w == 0; });
    std::sort(window.begin(), window.end());
    window.erase(std::unique(window.begin(), window.end()), window.end());
    const auto local_length = [&] {  // the legs into, between and out of the window
      double sum = 0.0;
      std::vector<char> seen(m, 0);
      for (const std::size_t w : window)
        for (const std::size_t leg : {(w + m - 1) % m, w})
          if (!seen[leg]) {
            seen[leg] = 1;
            sum += (t.point[t.order[leg]] - t.point[t.order[(leg + 1) % m]]).norm();
          }
      return sum;
    };
    std::vector<Vec3> kept;
    for (const std::size_t w : window) kept.push_back(t.point[t.order[w]]);
    const double before = local_length() + (t.point[j] - t.point[t.order[(k + m - 1) % m]]).norm() +
                          (t.point[j] - t.point[t.order[k % m]]).norm() -
                          (t.point[t.order[(k + m - 1) % m]] - t.point[t.order[k % m]]).norm();
    for (int sweep = 0; sweep < 4; ++sweep)
      for (const std::size_t w : window) move_to_best(t, w);
    if (local_length() <= before && cheapest_leg(t, j).extra <= 0.0) return true;
    for (std::size_t i = 0; i < window.size(); ++i) t.point[t.order[window[i]]] = kept[i];
    return false;
  }

  // Gauss-Seidel on the touring points: each the best of its ball for its neighbours, until the length settles.
  void relax(Tour& t) const {
    const std::size_t m = t.order.size();
    if (m < 2) return;
    double previous = std::numeric_limits<double>::infinity();
    for (int sweep = 0; sweep < 40 && !deadline_.expired(); ++sweep) {
      // Stopped inside a sweep, every point is still in its ball (repair meets the balls off the order again).
      for (std::size_t k = 1; k < m && (k % 1024 != 0 || !deadline_.expired()); ++k) move_to_best(t, k);
      const double now = tour_length(t);
      if (now > previous - 1e-8 * now) break;
      previous = now;
    }
  }

  // 2-opt on the polygon with its points fixed: reverses order[i+1..j] where that shortens it.
  void two_opt(Tour& t) const {
    const std::size_t m = t.order.size();
    if (m < 4) return;
    for (int sweep = 0; sweep < 50; ++sweep) {
      bool improved = false;
      for (std::size_t i = 0; i + 2 < m; ++i) {
        if (i % 64 == 63 && deadline_.expired()) return;
        const Vec3& a = t.point[t.order[i]];
        const Vec3& b = t.point[t.order[i + 1]];
        const double ab = (a - b).norm();
        for (std::size_t j = i + 2; j < m; ++j) {
          if (i == 0 && j == m - 1) continue;  // the same two legs
          const Vec3& c = t.point[t.order[j]];
          const Vec3& d = t.point[t.order[(j + 1) % m]];
          const double gain = ab + (c - d).norm() - (a - c).norm() - (b - d).norm();
          if (gain > 1e-10 * (ab + 1.0)) {
            std::reverse(t.order.begin() + static_cast<std::ptrdiff_t>(i + 1),
                         t.order.begin() + static_cast<std::ptrdiff_t>(j + 1));
            improved = true;
            break;
          }
        }
      }
      if (!improved) break;
    }
  }

  // Or-opt on the polygon with its points fixed: a run of 2 or 3 consecutive balls moved, either way round, to the
  // leg where that shortens it most (single balls are relocate's, with their points moved).
  void or_opt(Tour& t) const {
    const std::size_t m = t.order.size();
    if (m < 6) return;
    const auto at = [&](std::size_t k) -> const Vec3& { return t.point[t.order[k % m]]; };
    for (int sweep = 0; sweep < 50; ++sweep) {
      bool improved = false;
      for (std::size_t run = 2; run <= 3 && !improved; ++run) {
        for (std::size_t i = 1; i + run <= m && !improved; ++i) {
          if (i % 64 == 63 && deadline_.expired()) return;
          const std::size_t last = i + run - 1;
          const Vec3 &before = at(i - 1), &first = at(i), &end = at(last), &after = at(last + 1);
          const double saved = (before - first).norm() + (end - after).norm() - (before - after).norm();
          if (saved <= 1e-12) continue;
          double best_gain = 1e-10 * (saved + 1.0);
          std::size_t best_leg = m;
          bool best_reversed = false;
          for (std::size_t a = 0; a < m; ++a) {  // the leg order[a] -> order[a + 1], outside the run
            if (a + 1 >= i && a <= last) continue;
            const Vec3 &p = at(a), &q = at(a + 1);
            const double pq = (p - q).norm();
            const double kept = saved - ((p - first).norm() + (end - q).norm() - pq);
            const double turned = saved - ((p - end).norm() + (first - q).norm() - pq);
            if (kept > best_gain) best_gain = kept, best_leg = a, best_reversed = false;
            if (turned > best_gain) best_gain = turned, best_leg = a, best_reversed = true;
          }
          if (best_leg == m) continue;
          std::vector<std::uint32_t> moved(t.order.begin() + static_cast<std::ptrdiff_t>(i),
                                           t.order.begin() + static_cast<std::ptrdiff_t>(last + 1));
          if (best_reversed) std::reverse(moved.begin(), moved.end());
          std::vector<std::uint32_t> order;
          order.reserve(m);
          for (std::size_t a = 0; a < m; ++a) {
            if (a >= i && a <= last) continue;
            order.push_back(t.order[a]);
            if (a == best_leg) order.insert(order.end(), moved.begin(), moved.end());
          }
          t.order = std::move(order);
          improved = true;
        }
      }
      if (!improved) break;
    }
  }

  // The depot moved to another leg (the tour's start on a ring of balls, say), the order rotated to start at it
  // again. With the points fixed the move gains little: the points around the old and the new place are relaxed for
  // each of the kTried legs where it costs least, and the shortest result is kept if it shortens the tour.
  bool relocate_depot(Tour& t) const {
    const std::size_t m = t.order.size();
    if (m < 4) return false;
    const Vec3& d = t.point[0];
    constexpr std::size_t kTried = 6;
    std::vector<std::pair<double, std::size_t>> legs;  // (extra, k): between order[k] and order[k+1]
    for (std::size_t k = 1; k + 1 < m; ++k) {
      const Vec3& a = t.point[t.order[k]];
      const Vec3& b = t.point[t.order[k + 1]];
      legs.push_back({(a - d).norm() + (d - b).norm() - (a - b).norm(), k});
    }
    const std::size_t tried = std::min(kTried, legs.size());
    std::partial_sort(legs.begin(), legs.begin() + static_cast<std::ptrdiff_t>(tried), legs.end());
    const double now = tour_length(t);
    Tour best;
    double shortest = now - 1e-7 * now;
    for (std::size_t i = 0; i < tried; ++i) {
      const std::size_t k = legs[i].second;
      // 0 1 ... k | k+1 ... m-1  ->  0 k+1 ... m-1 1 ... k
      Tour moved = t;
      moved.order.assign(1, 0);
      moved.order.insert(moved.order.end(), t.order.begin() + static_cast<std::ptrdiff_t>(k + 1), t.order.end());
      moved.order.insert(moved.order.end(), t.order.begin() + 1, t.order.begin() + static_cast<std::ptrdiff_t>(k + 1));
      const std::size_t old_place = m - k;  // where order[1] went
      std::vector<std::size_t> window;
      for (std::size_t w = 1; w <= 3 && w < m; ++w) window.push_back(w), window.push_back(m - w);
      for (std::size_t w = 0; w < 6; ++w) {
        const std::size_t at = (old_place + m - 3 + w) % m;
        if (at != 0) window.push_back(at);
      }
      for (int sweep = 0; sweep < 4; ++sweep)
        for (const std::size_t w : window) move_to_best(moved, w);
      const double length = tour_length(moved);
      if (length < shortest) shortest = length, best = std::move(moved);
    }
    if (best.order.empty()) return false;
    t = std::move(best);
    return true;
  }

  // Each ball in turn taken off and put back on its cheapest leg, or left off where a leg crosses it, when that
  // shortens the tour.
  void relocate(Tour& t) {
    for (std::size_t k = 1; k < t.order.size();) {
      if (k % 64 == 0 && deadline_.expired()) return;  // every ball is met between two balls' moves
      const std::size_t m = t.order.size();
      const std::uint32_t j = t.order[k];
      const Vec3& p = t.point[t.order[k - 1]];
      const Vec3& q = t.point[t.order[(k + 1) % m]];
      const double saved = (p - t.point[j]).norm() + (t.point[j] - q).norm() - (p - q).norm();
      if (saved <= 1e-12) {
        ++k;
        continue;
      }
      t.order.erase(t.order.begin() + static_cast<std::ptrdiff_t>(k));
      const Insertion leg = cheapest_leg(t, j);
      if (leg.extra <= 0.0) continue;  // another leg meets it: it leaves the order
      if (leg.extra < saved && leaves_order(t, k, j)) continue;  // its neighbours, moved, cross it
      if (leg.extra < saved - 1e-9 * saved) {
        t.point[j] = leg.point;
        t.order.insert(t.order.begin() + static_cast<std::ptrdiff_t>(leg.at), j);
        if (leg.at > k) continue;  // the ball now at k is the next one
        ++k;
        continue;
      }
      t.order.insert(t.order.begin() + static_cast<std::ptrdiff_t>(k), j);
      ++k;
    }
  }

  const std::vector<Ball>& ball_;
  std::mt19937_64 rng_;
  Deadline deadline_;  // the passes stop at it (a tour is always complete: every ball met)
};

}  // namespace

CetspSearchResult cetsp_search(const Problem& problem, const CetspSearchOptions& options) {
  if (!(options.ruin > 0.0 && options.ruin <= 1.0))
    throw InputError(fmt::format("cetsp search: ruin must lie in (0, 1], got {}", options.ruin));
  if (!(options.threshold >= 0.0 && options.threshold <= 0.1))
    throw InputError(fmt::format("cetsp search: threshold must lie in [0, 0.1], got {}", options.threshold));
  if (!(options.bridge >= 0.0 && options.bridge <= 1.0))
    throw InputError(fmt::format("cetsp search: bridge must lie in [0, 1], got {}", options.bridge));
  const Clock::time_point start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  const CetspBalls kept = kept_balls(problem);
  CetspSearchResult result;
  result.implied = kept.implied;
  IteratedLocalSearch search(kept.ball, options.seed, options.deadline);
  Tour current = search.first_tour();
  search.local_search(current);
  Tour best = current;
  result.history.push_back({elapsed(), best.length});
  // A tour of the search as the polygon it returns: instance rows, points, length.
  const auto polygon_of = [&](const Tour& t) {
    NeighbourhoodPolygon polygon;
    for (const std::uint32_t b : t.order) polygon.rows.push_back(kept.row[b]), polygon.points.push_back(t.point[b]);
    polygon.length = t.length;
    return polygon;
  };
  const auto offer = [&] {
    if (options.on_best) options.on_best(polygon_of(best));
  };
  offer();
  // Record-to-record travel: a candidate within `threshold` of the best becomes the current tour, the threshold
  // falling to 0 as the iterations run out, so the search can cross a ridge early and descends at the end. Not with
  // the time: a search stopped only by its deadline keeps its threshold, so the same seed given more time repeats
  // every perturbation of the shorter run and ends no longer (issue #38).
  long long since_best = 0;
  for (long long it = 0; it < options.iterations && !options.deadline.expired(); ++it) {
    Tour candidate = current;
    search.perturb(candidate, options.ruin, options.bridge);
    search.local_search(candidate);
    ++result.iterations;
    const double progress = static_cast<double>(it) / static_cast<double>(options.iterations);
    const double allowed = best.length * (1.0 + options.threshold * std::max(0.0, 1.0 - progress));
    if (candidate.length < best.length - 1e-9 * best.length) {
      best = candidate;
      since_best = 0;
      ++result.improvements;
      result.seconds_to_best = elapsed();
      result.history.push_back({result.seconds_to_best, best.length});
      offer();
    }
    if (candidate.length < current.length - 1e-9 * current.length || candidate.length < allowed)
      current = std::move(candidate);
    // A search that has not improved the best for `stall` perturbations starts again from a new random tour: the
    // structure of a tour (where it crosses between rings of balls, say) is more than ruin and recreate changes.
    if (options.stall > 0 && ++since_best >= options.stall) {
      current = search.first_tour();
      search.local_search(current);
      since_best = 0;
      ++result.restarts;
    }
  }
  const Exact exact = exact_tour(kept.ball, best.order, options.deadline);
  result.order_lower_bound = exact.tour.lower_bound;
  if (exact.tour.length <= best.length * (1.0 + 1e-6)) {
    result.polygon.length = exact.tour.length;
    result.polygon.points = exact.tour.points;
    for (const std::uint32_t b : exact.order) result.polygon.rows.push_back(kept.row[b]);
  } else {
    // The deadline cut the exact solve of the best order short (its points barely moved, and the balls they missed
    // went on the order): the search's own tour, which meets every ball, is the shorter. Before, a 300-s run of
    // bubbles5 returned 2093 m where its best tour was within 0.5 % of 1035.32 m (issue #38).
    result.polygon = polygon_of(best);
  }
  result.seconds = elapsed();
  return result;
}

std::vector<ParameterSpec> CetspSolver::parameters() const {
  using P = ParameterSpec;
  return {P::integer("iterations", 1000, 0, 100'000'000,
                     "perturbations (ruin and recreate, then the local search); the time limit ends it earlier"),
          P::real("ruin", 0.2, 1e-6, 1.0, "the largest share of the order's balls one perturbation takes off"),
          P::real("bridge", 0.25, 0.0, 1.0,
                  "the share of perturbations that are a double bridge (the order cut in three, two runs swapped)"),
          P::real("threshold", 0.001, 0.0, 0.1,
                  "a tour within this share of the best becomes the current one, falling to 0 over the iterations"),
          P::integer("stall", 300, 0, 100'000'000,
                     "perturbations without a better tour after which the search starts again from a new one (0: never)")};
}

Plan CetspSolver::plan(const PlanContext& c) const {
  CetspSearchOptions options;
  options.seed = c.seed;
  options.deadline = c.deadline;
  // Under a time limit the search uses the time it is given, unless the caller set a number of perturbations.
  options.iterations = c.deadline.limited() && !c.params.given("iterations") ? std::numeric_limits<long long>::max()
                                                                             : c.params.integer("iterations");
  if (c.tracing()) options.on_best = [&](const NeighbourhoodPolygon& p) {
    const Plan flown = polygon_plan(c.problem, p);
    c.offer(flown.sequence, flown.waypoints, flown.path);
  };
  options.ruin = c.params.real("ruin");
  options.threshold = c.params.real("threshold");
  options.bridge = c.params.real("bridge");
  options.stall = c.params.integer("stall");
  Plan plan = polygon_plan(c.problem, cetsp_search(c.problem, options).polygon);
  plan.timed_out = c.deadline.expired();
  if (plan.path.empty()) plan.message = "every location is at the depot: there is nothing to fly";
  return plan;
}

}  // namespace survplan
