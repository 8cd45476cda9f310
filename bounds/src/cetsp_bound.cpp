#include "survplan/bounds/cetsp_bound.hpp"

#include <algorithm>
#include <limits>
#include <tuple>

#include <fmt/format.h>

#include "survplan/baselines/cetsp_search.hpp"
#include "survplan/baselines/etsp.hpp"
#include "survplan/baselines/ordered_tour.hpp"
#include "survplan/baselines/stop_and_go.hpp"
#include "survplan/system/error.hpp"
#include "best_first.hpp"
#include "partial_orders.hpp"

namespace survplan {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The most balls (after kept_balls) of an instance the search is expected to prove: the benchmark's proven ones
// have up to 36 (bubbles1); team1_100 proves in minutes, concentricCircles5 (148) in no published run.
constexpr std::size_t kProvenBalls = 64;

using detail::Balls;

struct Evaluated {
  OrderedTour tour;
  double farthest_gap = -kInf;  // largest distance beyond its radius of a ball off the order
  std::uint32_t farthest = 0;   // that ball
};

class LengthSearch {
public:
  explicit LengthSearch(const Balls& balls) : balls_(balls) {}

  Evaluated evaluate(const std::vector<std::uint32_t>& order) {
    scratch_.clear();
    for (const auto i : order) scratch_.push_back(balls_.ball[i]);
    Evaluated e;
    e.tour = shortest_ordered_tour(scratch_);
    ++nodes_;
    std::tie(e.farthest, e.farthest_gap) = detail::farthest_ball(balls_, order, e.tour.points);
    return e;
  }

  std::int64_t nodes() const { return nodes_; }

private:
  const Balls& balls_;
  std::vector<Ball> scratch_;
  std::int64_t nodes_ = 0;
};

// The search tree, compactly (issue #25: the open list of concentricCircles5 outgrew memory within the hour): a
// node's order is its parent's with one ball inserted, so each node keeps only that insertion and its parent's
// index, and its order is rebuilt from the root when it is expanded (depth ≤ the number of balls, cheap beside the
// convex solves of its children). 12 bytes per node ever made, 16 per open node.
struct Insertion {
  std::uint32_t parent;    // index into the tree; kNoParent for a child of the root
  std::uint32_t ball;      // inserted
  std::uint32_t position;  // at this place of the parent's order
};
constexpr std::uint32_t kNoParent = std::numeric_limits<std::uint32_t>::max();

class Tree {
public:
  explicit Tree(std::vector<std::uint32_t> root) : root_(std::move(root)) {}
  // Two billion nodes made (24 GB): room left for any node's children.
  bool full() const { return made_.size() >= kNoParent / 2; }
  std::uint32_t add(std::uint32_t parent, std::uint32_t ball, std::uint32_t position) {
    made_.push_back({parent, ball, position});
    return static_cast<std::uint32_t>(made_.size() - 1);
  }
  // The order of node `at` (kNoParent: the root).
  std::vector<std::uint32_t> order(std::uint32_t at) const {
    path_.clear();
    for (std::uint32_t k = at; k != kNoParent; k = made_[k].parent) path_.push_back(k);
    std::vector<std::uint32_t> out = root_;
    for (auto it = path_.rbegin(); it != path_.rend(); ++it)
      out.insert(out.begin() + static_cast<std::ptrdiff_t>(made_[*it].position), made_[*it].ball);
    return out;
  }

private:
  std::vector<std::uint32_t> root_;
  std::vector<Insertion> made_;
  mutable std::vector<std::uint32_t> path_;
};

struct Node {
  double bound = 0.0;
  std::uint32_t at = kNoParent;  // in the tree
  std::uint32_t branch = 0;      // the ball the children insert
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
  const Balls balls = kept_balls(problem);
  result.implied = balls.implied;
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

  LengthSearch search(balls);
  {
    // The first incumbent: the close-enough heuristic's tour in a fifth of the time. On small instances 20
    // perturbations at most: the search finds better tours itself, and 200 perturbations made their proofs 3-60
    // times slower. Beyond kProvenBalls no limit a user gives proves the bound, and the gap printed is the
    // incumbent's: there the heuristic gets its whole fifth (concentricCircles5 after 600 s: 661.36 with 20, where
    // the heuristic reaches 632.98; issue #38).
    CetspSearchOptions heuristic;
    heuristic.deadline = options.deadline.share(0.2);
    heuristic.iterations = balls.ball.size() > kProvenBalls && options.deadline.limited()
                               ? std::numeric_limits<long long>::max()
                               : 20;
    const NeighbourhoodPolygon first = cetsp_search(problem, heuristic).polygon;
    result.order = first.rows, result.points = first.points, result.upper_bound = first.length;
  }

  const std::vector<std::uint32_t> root = detail::search_root(balls);
  const Evaluated first = search.evaluate(root);

  double upper = result.upper_bound;
  detail::BestFirst<Node> search_tree;
  Tree tree(root);
  // A child (`made` by inserting `ball` at `position` of its parent, or the root): a tour, pruned, or open.
  auto consider = [&](const std::vector<std::uint32_t>& order, const Evaluated& e, double parent_bound,
                      std::uint32_t parent, std::uint32_t ball, std::uint32_t position) {
    const double bound = std::max(e.tour.lower_bound, parent_bound);
    const double prune = upper * (1.0 - options.gap);
    if (e.farthest_gap <= 0.0) {  // its polygon meets every ball: a tour, and its subtree's best
      if (e.tour.length < upper) upper = e.tour.length, take(order, e.tour);
      search_tree.close(bound);
    } else if (bound >= prune) {
      search_tree.close(bound);
    } else {
      const std::uint32_t at = order.size() == root.size() ? kNoParent : tree.add(parent, ball, position);
      search_tree.offer(Node{bound, at, e.farthest}, prune);
    }
  };
  consider(root, first, 0.0, kNoParent, 0, 0);

  const std::string stop = search_tree.run(options.deadline, options.max_open_nodes, [&] { return tree.full(); },
                                           [&](Node node) {
    if (node.bound >= upper * (1.0 - options.gap)) return search_tree.close(node.bound);
    const std::vector<std::uint32_t> order = tree.order(node.at);
    for (std::size_t pos = 1; pos <= order.size(); ++pos) {
      std::vector<std::uint32_t> child = order;
      child.insert(child.begin() + static_cast<std::ptrdiff_t>(pos), node.branch);
      const Evaluated e = search.evaluate(child);
      consider(child, e, node.bound, node.at, node.branch, static_cast<std::uint32_t>(pos));
    }
  });
  result.stopped_by = stop == "exhausted" ? "gap" : stop;
  const double lower = search_tree.least(upper);
  result.lower_bound = lower;
  result.upper_bound = upper;
  result.nodes = search.nodes();
  result.proven = upper - lower <= options.gap * upper;
  return result;
}

}  // namespace survplan
