#include "survplan/bounds/cetsp_bound.hpp"

#include <algorithm>
#include <limits>
#include <queue>

#include <fmt/format.h>

#include "survplan/baselines/etsp.hpp"
#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/baselines/stop_and_go.hpp"
#include "survplan/core/error.hpp"

namespace survplan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The balls of the search, index 0 the depot; `row` maps each back to the instance.
struct Balls {
  std::vector<Ball> ball;
  std::vector<std::size_t> row;
};

// Keeps the depot and the locations no other ball implies: a tour meeting ball i meets every ball that contains
// it, and one from a depot of radius 0 meets every ball around the depot.
Balls kept_balls(const Problem& problem, std::size_t& implied) {
  const auto& locations = problem.instance.locations;
  std::vector<Ball> all;
  for (std::size_t i = 0; i < locations.size(); ++i) {
    all.push_back(Ball{locations[i].position, problem.radius(i)});
  }
  Balls kept;
  kept.ball.push_back(all[0]), kept.row.push_back(0);
  implied = 0;
  for (std::size_t j = 1; j < all.size(); ++j) {
    bool is_implied = false;
    for (std::size_t i = 0; i < all.size() && !is_implied; ++i) {
      if (i == j) continue;
      // Ball i inside ball j (with a margin for rounding); of two equal balls the lower row stays.
      const double d = (all[i].centre - all[j].centre).norm();
      const bool equal = d == 0.0 && all[i].radius == all[j].radius;
      is_implied = equal ? i < j : d + all[i].radius <= all[j].radius * (1.0 - 1e-12);
    }
    if (is_implied) {
      ++implied;
    } else {
      kept.ball.push_back(all[j]), kept.row.push_back(j);
    }
  }
  return kept;
}

struct Evaluated {
  OrderedTour tour;
  double farthest_gap = -kInf;  // largest distance beyond its radius of a ball off the order
  std::uint32_t farthest = 0;   // that ball
};

class Search {
public:
  explicit Search(const Balls& balls) : balls_(balls) {}

  Evaluated evaluate(const std::vector<std::uint32_t>& order) {
    scratch_.clear();
    for (const auto i : order) scratch_.push_back(balls_.ball[i]);
    Evaluated e;
    e.tour = shortest_ordered_tour(scratch_);
    ++nodes_;
    in_order_.assign(balls_.ball.size(), false);
    for (const auto i : order) in_order_[i] = true;
    const auto& p = e.tour.points;
    for (std::uint32_t j = 0; j < balls_.ball.size(); ++j) {
      if (in_order_[j]) continue;
      double d = kInf;
      for (std::size_t s = 0; s < p.size() && d > balls_.ball[j].radius; ++s)
        d = std::min(d, closest_on_segment(balls_.ball[j].centre, p[s], p[(s + 1) % p.size()]).distance);
      if (d - balls_.ball[j].radius > e.farthest_gap) e.farthest_gap = d - balls_.ball[j].radius, e.farthest = j;
    }
    return e;
  }

  std::int64_t nodes() const { return nodes_; }

private:
  const Balls& balls_;
  std::vector<Ball> scratch_;
  std::vector<bool> in_order_;
  std::int64_t nodes_ = 0;
};

struct Node {
  double bound = 0.0;
  std::vector<std::uint32_t> order;
  std::uint32_t branch = 0;  // the ball the children insert
  bool operator>(const Node& other) const { return bound > other.bound; }
};

// The best tour found so far: instance rows of the balls in `order`, its points and length.
void take_tour(CetspResult& result, const Balls& balls, const std::vector<std::uint32_t>& order,
               const OrderedTour& tour) {
  result.order.clear();
  for (const auto i : order) result.order.push_back(balls.row[i]);
  result.points = tour.points;
  result.upper_bound = tour.length;
}

// The close-enough TSP of points is the Euclidean TSP: solved exactly by branch-and-cut (etsp.hpp).
void exact_tsp_of_points(const Balls& balls, const CetspOptions& options, CetspResult& result) {
  std::vector<Vec3> centres;
  for (const auto& b : balls.ball) centres.push_back(b.centre);
  const TspTour tsp = solve_tsp(euclidean_distances(centres), options.deadline);
  std::vector<std::uint32_t> order(tsp.order.begin(), tsp.order.end());
  std::vector<Ball> in_order;
  for (const auto i : order) in_order.push_back(balls.ball[i]);
  take_tour(result, balls, order, shortest_ordered_tour(in_order));
  result.exact_tsp = true, result.nodes = 1;
  result.proven = tsp.optimal;
  result.stopped_by = tsp.optimal ? "gap" : "deadline";
  // Without the proof, the farthest location and back is still a bound.
  double far = 0.0;
  for (const auto& b : balls.ball) far = std::max(far, (b.centre - balls.ball[0].centre).norm());
  result.lower_bound = tsp.optimal ? result.upper_bound : 2.0 * far;
}

}  // namespace

CetspResult solve_cetsp(const Problem& given, const CetspOptions& options) {
  given.validate();
  Problem problem = given;
  if (options.horizontal)
    for (auto& l : problem.instance.locations) l.position.z() = 0.0;
  if (!(options.gap >= 0.0 && options.gap < 1.0))
    throw InputError(fmt::format("the bound's gap must be in [0, 1), got {}", options.gap));
  CetspResult result;
  const Balls balls = kept_balls(problem, result.implied);
  const std::size_t m = balls.ball.size();
  auto take = [&](const std::vector<std::uint32_t>& order, const OrderedTour& tour) {
    take_tour(result, balls, order, tour);
  };

  if (m == 1) {
    result.order = {0}, result.points = {balls.ball[0].centre};
    result.proven = true, result.stopped_by = "gap";
    return result;
  }
  const bool all_points = std::all_of(balls.ball.begin(), balls.ball.end(), [](const Ball& b) { return b.radius == 0.0; });
  if (all_points) {
    exact_tsp_of_points(balls, options, result);
    return result;
  }

  Search search(balls);
  {
    const NeighbourhoodPolygon first = neighbourhood_polygon(problem, options.deadline.share(0.2));
    result.order = first.rows, result.points = first.points, result.upper_bound = first.length;
  }

  // The root: the depot, the ball farthest from it, and the ball farthest from that out-and-back tour. Fixing the
  // root's orientation counts every cyclic order once, not with its reverse.
  std::vector<std::uint32_t> root{0};
  std::uint32_t far = 1;
  for (std::uint32_t j = 1; j < m; ++j) {
    const auto gap = [&](std::uint32_t i) { return (balls.ball[i].centre - balls.ball[0].centre).norm() - balls.ball[i].radius; };
    if (gap(j) > gap(far)) far = j;
  }
  root.push_back(far);
  Evaluated first = search.evaluate(root);
  if (first.farthest_gap > 0.0) {
    root.push_back(first.farthest);
    first = search.evaluate(root);
  }

  double upper = result.upper_bound;
  double floor = kInf;  // the least bound of the nodes closed without children (met every ball, or pruned)
  std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
  auto consider = [&](std::vector<std::uint32_t> order, const Evaluated& e, double parent_bound) {
    const double bound = std::max(e.tour.lower_bound, parent_bound);
    if (e.farthest_gap <= 0.0) {  // its polygon meets every ball: a tour, and its subtree's best
      if (e.tour.length < upper) upper = e.tour.length, take(order, e.tour);
      floor = std::min(floor, bound);
    } else if (bound >= upper * (1.0 - options.gap)) {
      floor = std::min(floor, bound);
    } else {
      open.push(Node{bound, std::move(order), e.farthest});
    }
  };
  consider(root, first, 0.0);

  result.stopped_by = "gap";
  while (!open.empty()) {
    if (options.deadline.expired()) {
      result.stopped_by = "deadline";
      break;
    }
    if (open.size() > options.max_open_nodes) {
      result.stopped_by = "node limit";
      break;
    }
    Node node = open.top();
    open.pop();
    if (node.bound >= upper * (1.0 - options.gap)) {
      floor = std::min(floor, node.bound);
      continue;
    }
    for (std::size_t pos = 1; pos <= node.order.size(); ++pos) {
      std::vector<std::uint32_t> child = node.order;
      child.insert(child.begin() + static_cast<std::ptrdiff_t>(pos), node.branch);
      const Evaluated e = search.evaluate(child);
      consider(std::move(child), e, node.bound);
    }
  }
  double lower = std::min(floor, upper);
  if (!open.empty()) lower = std::min(lower, open.top().bound);
  result.lower_bound = lower;
  result.upper_bound = upper;
  result.nodes = search.nodes();
  result.proven = upper - lower <= options.gap * upper;
  return result;
}

}  // namespace survplan
