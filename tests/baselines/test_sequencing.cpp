#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "survplan/baselines/sequencing.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"

namespace survplan {
namespace {

std::vector<Vec3> positions(const Instance& i) {
  std::vector<Vec3> p;
  for (const auto& l : i.locations) p.push_back(l.position);
  return p;
}

TEST(Sequencing, LocalSearchTourIsAPermutationFromTheDepot) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 100);
  for (int n : {1, 2, 3, 4, 7, 30}) {
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), 0);
    auto tour = local_search_tour(pts);
    ASSERT_EQ(tour.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(tour.front(), 0u);
    std::sort(tour.begin(), tour.end());
    for (int i = 0; i < n; ++i) EXPECT_EQ(tour[i], static_cast<std::size_t>(i));
  }
}

TEST(Sequencing, LocalSearchIsCloseToTheKnownOptimum) {
  // 2-opt + Or-opt is a heuristic: within 8 % of the TSPLIB optimum (real distances are within a few units of it).
  const Instance berlin = read_instance(std::string(SURVPLAN_TEST_DATA) + "/berlin52.tsp");
  const auto pts = positions(berlin);
  const double len = tour_length(pts, local_search_tour(pts));
  EXPECT_LT(len, 7542 * 1.08);
  EXPECT_GT(len, 7542 * 0.99);
}

TEST(Sequencing, PaperInstanceTourIsNearTheExactOne) {
  // The exact Euclidean TSP tour of the 22 locations is 261.71 m (shared/anchors.md).
  const auto pts = positions(read_instance(std::string(SURVPLAN_INSTANCES) + "/paper22-2d.txt"));
  const double len = tour_length(pts, local_search_tour(pts));
  EXPECT_GE(len, 261.71 - 0.01);
  EXPECT_LT(len, 261.71 * 1.05);
}

}  // namespace
}  // namespace survplan
