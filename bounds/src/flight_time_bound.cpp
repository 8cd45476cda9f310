// The flight-time bound over all visiting orders (flight_time_bound.hpp, docs/bounds.md section 8).
//
// A node is a partial order S of the balls, the depot first. Its value bounds every tour whose order restricted to
// S is S: first by S's shortest polygon (the rest-to-rest time of its length, section 2), then, when the node comes
// first in the queue, by S's flight-time bound (section 6). A child inserts one more ball, so its feasible tours are
// among its parent's and it inherits the parent's value. Best-first: the least value of the open nodes, and of the
// nodes closed on the way, is certified at every moment.
#include "survplan/bounds/flight_time_bound.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "best_first.hpp"
#include "partial_orders.hpp"
#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/bounds/order_time_bound.hpp"
#include "survplan/bounds/tte_bound.hpp"
#include "survplan/system/error.hpp"

namespace survplan {
namespace {

constexpr double kHistoryStep = 1e-3;  // [relative] a rise of the bound recorded in the history
// A complete order (complete() below) is not branched on, so when it comes first again its bound is computed again with 4x the time,
// twice the samples (up to 16, or the option's) and a third of the gap, warm-started from its last: a weak first
// bound of one full order would otherwise hold the search's bound down for good. After this many, or once it
// converged at the most samples and the finest gap, it is closed. (Sixteen samples, not the earlier eight, since
// the tightened drift rows: they close small orders to 0.5 %, eight to about 1 %; issue #37.)
constexpr int kFullOrderLevels = 5;
constexpr int kMostSamples = 16;
constexpr double kFinestNodeGap = 1e-3;

struct Node {
  double bound = 0.0;
  std::vector<std::uint32_t> order;
  std::uint32_t branch = 0;  // the ball the children insert; the number of balls when every ball is in the order
  bool covered = false;      // its shortest polygon meets every ball
  int level = -1;            // how often its flight-time bound was computed, each time with more effort; -1: never
  // Before timing, the parent's column generation and where this order inserted its ball; after, its own.
  std::shared_ptr<const OrderTimeWarmStart> warm;
  std::size_t inserted = 0;
  bool operator>(const Node& other) const { return bound > other.bound; }
};

class FlightTimeSearch {
public:
  FlightTimeSearch(const Problem& problem, const detail::Balls& balls) : problem_(problem), balls_(balls) {}

  // A node of `order` with its length's bound, at least `parent`.
  Node node(std::vector<std::uint32_t> order, double parent) const {
    std::vector<Ball> in_order, projected;
    for (const auto i : order) {
      in_order.push_back(balls_.ball[i]);
      const Vec3& c = balls_.ball[i].centre;
      projected.push_back({Vec3(c.x(), c.y(), 0.0), balls_.ball[i].radius});
    }
    const OrderedTour tour = shortest_ordered_tour(in_order);
    const double horizontal =
        problem_.instance.planar() ? tour.lower_bound : shortest_ordered_tour(projected).lower_bound;
    Node n;
    n.bound = std::max(parent, order.size() > 1 ? tte_lower_bound(problem_, horizontal).tte_s : 0.0);
    const auto [farthest, distance] = detail::farthest_ball(balls_, order, tour.points);
    n.branch = farthest, n.covered = distance <= 0.0;
    n.order = std::move(order);
    return n;
  }

  std::vector<std::size_t> rows(const std::vector<std::uint32_t>& order) const {
    std::vector<std::size_t> out;
    for (const auto i : order) out.push_back(balls_.row[i]);
    return out;
  }

  // Every ball is in the order, or its polygon already meets the others: inserting them adds no length, and
  // branching on them would multiply nodes of the same value; more effort on this order is what raises it.
  bool complete(const Node& n) const { return n.branch >= balls_.ball.size() || n.covered; }

private:
  const Problem& problem_;
  const detail::Balls& balls_;
};

}  // namespace

FlightTimeBoundResult flight_time_bound(const Problem& problem, const FlightTimeBoundOptions& options) {
  problem.validate();
  if (options.samples < 1 || options.samples > 64)
    throw InputError(fmt::format("the flight-time bound's samples per leg must lie in 1..64, not {}", options.samples));
  if (!(options.node_seconds > 0.0))
    throw InputError(fmt::format("the flight-time bound's seconds per node must be positive, not {}", options.node_seconds));
  if (!(options.gap >= 0.0 && options.gap < 1.0))
    throw InputError(fmt::format("the flight-time bound's gap must be in [0, 1), not {}", options.gap));
  if (!(options.node_gap >= 0.0 && options.node_gap < 1.0))
    throw InputError(fmt::format("the flight-time bound's node gap must be in [0, 1), not {}", options.node_gap));
  if (!(options.upper_s > 0.0))
    throw InputError(fmt::format("the flight-time bound's known tour time must be positive, not {}", options.upper_s));
  const auto start = std::chrono::steady_clock::now();
  FlightTimeBoundResult result;
  result.upper_s = options.upper_s;
  const detail::Balls balls = kept_balls(problem);
  result.implied = balls.implied;
  const double upper = options.upper_s, prune = upper * (1.0 - options.gap);
  if (balls.ball.size() == 1) {  // every ball holds the depot: staying there meets them all
    result.lower_s = 0.0, result.stopped_by = "gap", result.proven = true;
    return result;
  }
  const FlightTimeSearch search(problem, balls);
  detail::BestFirst<Node> tree;
  const auto offer = [&](Node n) { tree.offer(std::move(n), prune); };
  // The certified value now: the least of the open and closed nodes', at most the known tour, at least the floor.
  const auto lower_now = [&] {
    const double least = tree.least(upper);
    return std::max(options.floor_s, std::isfinite(least) ? least : options.floor_s);
  };
  const auto record = [&](bool always) {
    FlightTimeProgress p;
    p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    p.lower_s = lower_now(), p.upper_s = upper, p.nodes = result.nodes, p.open = tree.open();
    if (always || result.history.empty() || p.lower_s > result.history.back().lower_s * (1.0 + kHistoryStep))
      result.history.push_back(p);
    if (options.progress) options.progress(p);
  };
  offer(search.node(detail::search_root(balls), 0.0));
  const auto step = [&](Node node) {
    if (node.level < 0 || search.complete(node)) {
      const int level = node.level + 1;  // 0 the first time
      const double effort = std::pow(4.0, level);
      OrderTimeBoundOptions o;
      if (std::isfinite(upper)) o.upper_s = upper;
      const int most_samples = std::max(options.samples, kMostSamples);
      o.samples = std::min(most_samples, options.samples << level);
      o.gap = std::max(kFinestNodeGap, options.node_gap / std::pow(3.0, level));
      OrderTimeWarmStart warm_start;
      if (node.warm && node.inserted > 0) {
        warm_start = warm_start_with_insertion(*node.warm, node.inserted);
        o.warm = &warm_start;
      } else if (node.warm) {
        o.warm = node.warm.get();  // its own last bound's (used only at as many samples: order_time_bound.hpp)
      }
      const double seconds = options.node_seconds * effort;
      o.deadline = options.deadline.limited() && options.deadline.remaining_s() < seconds ? options.deadline
                                                                                         : Deadline::after(seconds);
      OrderTimeBound b = order_time_bound(problem, search.rows(node.order), o);
      node.warm = std::make_shared<const OrderTimeWarmStart>(std::move(b.warm)), node.inserted = 0;
      ++result.nodes;
      result.depth = std::max(result.depth, node.order.size() - 1);
      node.bound = std::max(node.bound, b.lower_s), node.level = level;
      // More effort would not change it much: converged at the most samples and (nearly) the finest gap.
      const bool settled = b.converged && o.samples == most_samples && o.gap <= 1.5 * kFinestNodeGap;
      if (search.complete(node) && (settled || level + 1 >= kFullOrderLevels)) tree.close(node.bound);
      else offer(std::move(node));
      record(false);
      return;
    }
    for (std::size_t pos = 1; pos <= node.order.size(); ++pos) {
      std::vector<std::uint32_t> child = node.order;
      child.insert(child.begin() + static_cast<std::ptrdiff_t>(pos), node.branch);
      Node n = search.node(std::move(child), node.bound);
      n.warm = node.warm, n.inserted = pos;
      offer(std::move(n));
      ++result.children;
    }
  };
  result.stopped_by = tree.run(options.deadline, options.max_open_nodes, [] { return false; }, step);
  result.lower_s = lower_now();
  result.open = tree.open();
  if (const Node* weakest = tree.weakest()) result.weakest = search.rows(weakest->order);
  result.proven = result.lower_s >= prune;
  if (result.proven) result.stopped_by = "gap";
  record(true);
  return result;
}

}  // namespace survplan
