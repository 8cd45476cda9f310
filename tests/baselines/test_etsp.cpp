#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "survplan/baselines/etsp.hpp"
#include "survplan/baselines/sequencing.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"

namespace survplan {
namespace {

std::vector<Vec3> points_of(const std::string& file) {
  std::vector<Vec3> p;
  for (const auto& l : read_instance(file).locations) p.push_back(l.position);
  return p;
}

double brute_force(const DistanceMatrix& d) {
  std::vector<std::size_t> perm(d.n - 1);
  std::iota(perm.begin(), perm.end(), 1);
  double best = std::numeric_limits<double>::infinity();
  do {
    double len = d(0, perm.front()) + d(perm.back(), 0);
    for (std::size_t i = 0; i + 1 < perm.size(); ++i) len += d(perm[i], perm[i + 1]);
    best = std::min(best, len);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

void expect_permutation(const TspTour& t, std::size_t n) {
  ASSERT_EQ(t.order.size(), n);
  EXPECT_EQ(t.order.front(), 0u);
  auto sorted = t.order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(sorted[i], i);
}

TEST(Etsp, HeldKarpMatchesBruteForce) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 100);
  for (std::size_t n : {2, 3, 4, 6, 8, 9}) {
    std::vector<Vec3> p;
    for (std::size_t i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng), 0);
    const auto d = euclidean_distances(p);
    const TspTour t = held_karp(d);
    expect_permutation(t, n);
    EXPECT_NEAR(t.length, n < 3 ? 2 * d(0, n - 1) : brute_force(d), 1e-9) << n;
  }
}

TEST(Etsp, BranchAndCutMatchesHeldKarp) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0, 100);
  for (int k = 0; k < 5; ++k) {
    std::vector<Vec3> p;
    for (int i = 0; i < 13; ++i) p.emplace_back(u(rng), u(rng), 0);
    const auto d = euclidean_distances(p);
    // 13 points: solve_tsp uses branch-and-cut (Held-Karp stops at 12).
    const TspTour bc = solve_tsp(d);
    expect_permutation(bc, 13);
    EXPECT_TRUE(bc.optimal);
    EXPECT_NEAR(bc.length, held_karp(d).length, 1e-6);
  }
}

// Published optima under TSPLIB's rounded distances (tests/data/README.md).
TEST(Etsp, ReproducesTsplibOptima) {
  const std::pair<const char*, double> cases[] = {{"eil51", 426}, {"berlin52", 7542}, {"st70", 675}};
  for (const auto& [name, optimum] : cases) {
    const auto p = points_of(std::string(SURVPLAN_TEST_DATA) + "/" + name + ".tsp");
    const TspTour t = solve_tsp(tsplib_distances(p));
    expect_permutation(t, p.size());
    EXPECT_TRUE(t.optimal) << name;
    EXPECT_NEAR(t.length, optimum, 1e-6) << name;
  }
}

TEST(Etsp, PaperInstanceOptimum) {
  const auto p = points_of(std::string(SURVPLAN_INSTANCES) + "/paper22-2d.txt");
  const TspTour t = solve_tsp(euclidean_distances(p));
  EXPECT_TRUE(t.optimal);
  EXPECT_NEAR(t.length, 261.71, 0.005);  // shared/anchors.md
}

TEST(Etsp, ACetspInstanceGivesAHamiltonianTour) {
#ifdef SURVPLAN_SANITIZED
  GTEST_SKIP() << "20 s in a release build; the release suite runs it";
#endif
  // 149 points on concentric circles: GLPK's rounding heuristic once offered an integer point with subtours,
  // which came back as the optimal tour.
  const auto p = points_of(std::string(SURVPLAN_TEST_DATA) + "/concentricCircles5.txt");
  const TspTour t = solve_tsp(euclidean_distances(p));
  ASSERT_EQ(t.order.size(), p.size());
  std::vector<std::size_t> sorted = t.order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], i) << "not a permutation";
  EXPECT_NEAR(t.length, tour_length(euclidean_distances(p), t.order), 1e-9);
  EXPECT_LE(t.length, tour_length(euclidean_distances(p), local_search_tour(p)) + 1e-9);
}

}  // namespace
}  // namespace survplan
