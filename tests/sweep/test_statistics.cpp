#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "survplan/sweep/statistics.hpp"
#include "survplan/system/error.hpp"

namespace survplan::sweep {
namespace {

TEST(Statistics, QuantilesInterpolateBetweenOrderStatistics) {
  const std::vector<double> v{3, 1, 4, 1, 5, 9, 2, 6};  // numpy.percentile(v, [25, 50, 75]) = 1.75, 3.5, 5.25
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(median(v), 3.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 5.25);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 9.0);
  EXPECT_DOUBLE_EQ(median({7.0}), 7.0);
  EXPECT_THROW(median({}), InputError);
  EXPECT_THROW(quantile(v, 1.5), InputError);
}

// The reference p-values are scipy.stats.wilcoxon's (scipy 1.10.1, Debian 12) on the same differences.
TEST(Statistics, SignedRankTestIsScipys) {
  const SignedRankTest exact = wilcoxon_signed_rank({1.5, -0.5, 2.25, 3.0, -1.0, 4.5, 0.75, 2.0});
  EXPECT_TRUE(exact.exact);
  EXPECT_DOUBLE_EQ(exact.statistic, 4.0);
  EXPECT_NEAR(exact.p, 0.0546875, 1e-15);  // 7/128

  // A zero (dropped) and tied magnitudes: the normal approximation with the tie correction.
  const SignedRankTest ties = wilcoxon_signed_rank({1, 1, -1, 2, 2, 2, 3, -3, 0, 4, 5, 1});
  EXPECT_FALSE(ties.exact);
  EXPECT_EQ(ties.nonzero, 11u);
  EXPECT_DOUBLE_EQ(ties.statistic, 11.0);
  EXPECT_NEAR(ties.p, 0.04875841941501396, 1e-12);

  std::vector<double> many;  // more than 50: the normal approximation
  for (int i = 1; i <= 60; ++i) many.push_back(i == 4 || i == 11 ? -i : i);
  const SignedRankTest large = wilcoxon_signed_rank(many);
  EXPECT_FALSE(large.exact);
  EXPECT_DOUBLE_EQ(large.statistic, 15.0);
  EXPECT_NEAR(large.p / 3.4620901010512977e-11, 1.0, 1e-9);

  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({0.0, 0.0}).p, 1.0);  // no difference, no evidence
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({1.0, -2.0, 3.0, -4.0, 5.0, -5.5}).p > 0.5, true);
  // Symmetric: the sign of every difference flipped gives the same p.
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({-1.5, 0.5, -2.25, -3.0, 1.0, -4.5, -0.75, -2.0}).p, exact.p);
}

TEST(Statistics, HolmMultipliesTheKthSmallestByTheTestsLeftAndKeepsTheOrder) {
  const std::vector<double> adjusted = holm_adjusted({0.01, 0.04, 0.03, 0.5});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_DOUBLE_EQ(adjusted[0], 0.04);
  EXPECT_DOUBLE_EQ(adjusted[1], 0.09);  // 2 x 0.04 = 0.08, raised to the smaller p's 0.09
  EXPECT_DOUBLE_EQ(adjusted[2], 0.09);
  EXPECT_DOUBLE_EQ(adjusted[3], 0.5);
  EXPECT_DOUBLE_EQ(holm_adjusted({0.6, 0.7})[0], 1.0);
  EXPECT_TRUE(holm_adjusted({}).empty());
}

TEST(Statistics, BootstrapIntervalsCoverTheMeanAtTheNormalWidth) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(10.0, 2.0);
  std::vector<double> v;
  for (int i = 0; i < 400; ++i) v.push_back(normal(rng));
  const Interval i = bootstrap_interval(v, Statistic::Mean);
  const double m = mean(v);
  EXPECT_LT(i.lo, m);
  EXPECT_GT(i.hi, m);
  // The normal interval's half-width is 1.96 sd / sqrt(n) = 0.196: the bootstrap's within 10 % of it.
  EXPECT_NEAR(0.5 * (i.hi - i.lo), 1.96 * 2.0 / 20.0, 0.02);
  const Interval again = bootstrap_interval(v, Statistic::Mean);  // a fixed seed: the same at every run
  EXPECT_EQ(again.lo, i.lo);
  EXPECT_EQ(again.hi, i.hi);
  const Interval same = bootstrap_interval({4.0, 4.0, 4.0}, Statistic::Median);
  EXPECT_EQ(same.lo, 4.0);
  EXPECT_EQ(same.hi, 4.0);
  const Interval median_interval = bootstrap_interval(v, Statistic::Median);
  EXPECT_LT(median_interval.lo, median(v));
  EXPECT_GT(median_interval.hi, median(v));
  EXPECT_THROW(bootstrap_interval({}, Statistic::Mean), InputError);
}

}  // namespace
}  // namespace survplan::sweep
