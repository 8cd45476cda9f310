#include "partial_orders.hpp"

#include <algorithm>
#include <limits>

namespace survplan::detail {

std::pair<std::uint32_t, double> farthest_ball(const Balls& balls, const std::vector<std::uint32_t>& order,
                                               const std::vector<Vec3>& points) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<bool> in_order(balls.ball.size(), false);
  for (const auto i : order) in_order[i] = true;
  std::pair<std::uint32_t, double> far{static_cast<std::uint32_t>(balls.ball.size()), -kInf};
  for (std::uint32_t j = 0; j < balls.ball.size(); ++j) {
    if (in_order[j]) continue;
    double d = kInf;
    for (std::size_t s = 0; s < points.size() && d > balls.ball[j].radius; ++s)
      d = std::min(d, closest_on_segment(balls.ball[j].centre, points[s], points[(s + 1) % points.size()]).distance);
    if (d - balls.ball[j].radius > far.second) far = {j, d - balls.ball[j].radius};
  }
  return far;
}

std::vector<std::uint32_t> search_root(const Balls& balls) {
  std::vector<std::uint32_t> root{0};
  const auto gap = [&](std::uint32_t i) { return (balls.ball[i].centre - balls.ball[0].centre).norm() - balls.ball[i].radius; };
  std::uint32_t far = 1;
  for (std::uint32_t j = 1; j < balls.ball.size(); ++j)
    if (gap(j) > gap(far)) far = j;
  root.push_back(far);
  std::vector<Ball> two{balls.ball[0], balls.ball[far]};
  const auto [third, distance] = farthest_ball(balls, root, shortest_ordered_tour(two).points);
  if (distance > 0.0) root.push_back(third);
  return root;
}

}  // namespace survplan::detail
