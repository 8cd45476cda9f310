#pragma once
// The best-first search over partial visiting orders that both bounds over all orders instantiate: the length's
// (cetsp_bound.cpp) and the flight time's (flight_time_bound.cpp). A node bounds every tour below it; the least
// bound of the open nodes and of the nodes closed on the way is certified at every moment (docs/bounds.md
// sections 4 and 8). The bound's own code says what a node is, how it is expanded and when it is pruned.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <vector>

#include "survplan/system/deadline.hpp"

namespace survplan::detail {

/// `Node` has a `double bound` and orders by it (`operator>`).
template <class Node>
class BestFirst {
public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  /// Open when its bound is below `prune`, else closed.
  void offer(Node n, double prune) {
    if (n.bound >= prune) close(n.bound);
    else open_.push(std::move(n));
  }
  /// A node that needs no children: its bound still holds its subtree.
  void close(double bound) { closed_ = std::min(closed_, bound); }

  /// Takes the least open node and gives it to `step` (which offers its children, or offers or closes it again),
  /// until no node is open; or stops when the deadline expires or more than `max_open` nodes (or `full()`) are
  /// open. Returns why it stopped: "exhausted", "deadline" or "node limit".
  template <class Step, class Full>
  std::string run(const Deadline& deadline, std::size_t max_open, Full&& full, Step&& step) {
    while (!open_.empty()) {
      if (deadline.expired()) return "deadline";
      if (open_.size() > max_open || full()) return "node limit";
      Node node = open_.top();
      open_.pop();
      step(std::move(node));
    }
    return "exhausted";
  }

  /// The certified value: the least bound of the open and closed nodes, at most `upper`; infinite when there are none.
  double least(double upper) const { return std::min({closed_, open_.empty() ? kInf : open_.top().bound, upper}); }
  std::size_t open() const { return open_.size(); }
  const Node* weakest() const { return open_.empty() ? nullptr : &open_.top(); }

private:
  std::priority_queue<Node, std::vector<Node>, std::greater<>> open_;
  double closed_ = kInf;
};

}  // namespace survplan::detail
