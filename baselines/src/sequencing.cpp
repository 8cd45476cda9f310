#include "survplan/baselines/sequencing.hpp"

#include <algorithm>
#include <cstdint>

#include <algorithm>
#include <limits>

namespace survplan {

double tour_length(const DistanceMatrix& dist, const std::vector<std::size_t>& order) {
  double sum = 0.0;
  for (std::size_t i = 0; i < order.size(); ++i) sum += dist(order[i], order[(i + 1) % order.size()]);
  return sum;
}

double tour_length(const std::vector<Vec3>& points, const std::vector<std::size_t>& order) {
  double sum = 0.0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    sum += (points[order[(i + 1) % order.size()]] - points[order[i]]).norm();
  }
  return sum;
}

namespace {

// The position of (x, y) along the Hilbert curve of a 2^16 x 2^16 grid (the classic rotate-and-flip walk).
std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y) {
  std::uint64_t d = 0;
  for (std::uint32_t s = 1u << 15; s > 0; s >>= 1) {
    const std::uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<std::uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) x = s - 1 - (x & (s - 1)) + (x & ~(s - 1)), y = s - 1 - (y & (s - 1)) + (y & ~(s - 1));
      std::swap(x, y);
    }
  }
  return d;
}

// The points in the order of the Hilbert curve through their bounding box, from the depot (row 0) on: a tour
// within about 25 % of the nearest neighbour's on uniform points, in O(n log n) (issue #35, finding 7).
std::vector<std::size_t> hilbert_tour(const std::vector<Vec3>& p) {
  double x0 = p[0].x(), x1 = x0, y0 = p[0].y(), y1 = y0;
  for (const Vec3& q : p) x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
  const double scale = 65535.0 / std::max({x1 - x0, y1 - y0, 1e-9});
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    keyed[i] = {hilbert_index(static_cast<std::uint32_t>((p[i].x() - x0) * scale),
                              static_cast<std::uint32_t>((p[i].y() - y0) * scale)),
                i};
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> order;
  for (const auto& [key, i] : keyed) order.push_back(i);
  std::rotate(order.begin(), std::find(order.begin(), order.end(), std::size_t{0}), order.end());
  return order;
}

}  // namespace

std::vector<std::size_t> local_search_tour(const DistanceMatrix& dist, const Deadline& deadline) {
  const std::size_t n = dist.n;
  std::vector<std::size_t> tour{0};
  if (n == 0) return {};
  std::vector<bool> used(n, false);
  used[0] = true;
  // Beyond the dense table the points are there: the Hilbert curve's order starts the search instead of the
  // nearest neighbour's O(n^2).
  if (dist.d.empty() && !dist.points.empty()) {
    tour = hilbert_tour(dist.points);
    std::fill(used.begin(), used.end(), true);
  }
  // Nearest neighbour, O(n^2): at the deadline the rest follow in their rows' order (a tour, if a poor one), so
  // that 10^5 locations keep a 2-s limit (issue #35, finding 7).
  for (std::size_t k = tour.size(); k < n; ++k) {
    if (k % 64 == 0 && deadline.expired()) {
      for (std::size_t j = 0; j < n; ++j)
        if (!used[j]) tour.push_back(j);
      break;
    }
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < n; ++j) {
      const double d = dist(j, tour.back());
      if (!used[j] && d < best_d) best_d = d, best = j;
    }
    used[best] = true;
    tour.push_back(best);
  }
  if (n < 4) return tour;
  auto d = [&](std::size_t a, std::size_t b) { return dist(tour[a % n], tour[b % n]); };
  constexpr double kGain = 1e-10;
  for (bool improved = true; improved && !deadline.expired();) {
    improved = false;
    // 2-opt: reverse tour[i+1..j] when edges (i,i+1),(j,j+1) are longer than (i,j),(i+1,j+1).
    for (std::size_t i = 0; i + 2 < n; ++i) {
      if (i % 64 == 0 && deadline.expired()) break;
      for (std::size_t j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;
        if (d(i, i + 1) + d(j, j + 1) - d(i, j) - d(i + 1, j + 1) > kGain) {
          std::reverse(tour.begin() + static_cast<long>(i) + 1, tour.begin() + static_cast<long>(j) + 1);
          improved = true;
        }
      }
    }
    // Or-opt: move a run of 1 to 3 locations (never the depot) to another edge, either way round.
    for (std::size_t len = 1; len <= 3 && !improved; ++len) {
      for (std::size_t i = 1; i + len <= n && !improved; ++i) {
        if (i % 64 == 0 && deadline.expired()) break;
        const std::size_t prev = i - 1, last = i + len - 1, next = (i + len) % n;
        const double removed = d(prev, i) + d(last, next) - d(prev, next);
        std::vector<std::size_t> rest;
        std::vector<std::size_t> run(tour.begin() + static_cast<long>(i), tour.begin() + static_cast<long>(i + len));
        for (std::size_t k = 0; k < n; ++k)
          if (k < i || k > last) rest.push_back(tour[k]);
        const std::size_t m = rest.size();
        for (std::size_t e = 0; e < m && !improved; ++e) {
          const std::size_t a = rest[e], b = rest[(e + 1) % m];
          for (const bool reversed : {false, true}) {
            const std::size_t first = reversed ? run.back() : run.front(), final = reversed ? run.front() : run.back();
            const double added = dist(a, first) + dist(final, b) - dist(a, b);
            if (removed - added > kGain) {
              if (reversed) std::reverse(run.begin(), run.end());
              rest.insert(rest.begin() + static_cast<long>(e) + 1, run.begin(), run.end());
              tour = rest;
              improved = true;
              break;
            }
          }
        }
      }
    }
  }
  // Keep the depot first.
  std::rotate(tour.begin(), std::find(tour.begin(), tour.end(), std::size_t{0}), tour.end());
  return tour;
}

std::vector<std::size_t> local_search_tour(const std::vector<Vec3>& points, const Deadline& deadline) {
  return local_search_tour(euclidean_distances(points), deadline);
}

}  // namespace survplan
