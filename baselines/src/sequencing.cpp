#include "survplan/baselines/sequencing.hpp"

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

std::vector<std::size_t> local_search_tour(const DistanceMatrix& dist, const Deadline& deadline) {
  const std::size_t n = dist.n;
  std::vector<std::size_t> tour{0};
  if (n == 0) return {};
  std::vector<bool> used(n, false);
  used[0] = true;
  for (std::size_t k = 1; k < n; ++k) {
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
