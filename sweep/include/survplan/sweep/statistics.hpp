#pragma once
// The statistics of `survplan summary`: quantiles, bootstrap intervals, the Wilcoxon signed-rank test and Holm's
// correction (docs/statistics.md). Each follows a stated textbook definition and is checked against scipy's in
// tests/statistics_oracle_test.py.
#include <cstdint>
#include <vector>

namespace survplan::sweep {

/// The p-quantile of `values` (p in [0, 1]) by linear interpolation between order statistics (Hyndman and Fan's
/// type 7, numpy's default). Throws InputError on no values.
double quantile(std::vector<double> values, double p);
double median(const std::vector<double>& values);
double mean(const std::vector<double>& values);

enum class Statistic { Mean, Median };

/// A two-sided percentile-bootstrap interval of the mean or median of `values`: `resamples` resamples with
/// replacement (a fixed-seed generator, so the interval is the same at every run), the statistic of each, and the
/// (1 - level)/2 and (1 + level)/2 quantiles of those. One value, or values all equal, give the point interval.
struct Interval {
  double lo = 0.0, hi = 0.0;
};
Interval bootstrap_interval(const std::vector<double>& values, Statistic statistic, double level = 0.95,
                            int resamples = 10000, std::uint64_t seed = 1);

/// The two-sided Wilcoxon signed-rank test of paired differences (zeros dropped, Wilcoxon's rule; ties get mid
/// ranks). With at most 50 non-zero differences and no ties among their magnitudes, the exact null distribution of
/// the positive rank sum; otherwise the normal approximation with the tie correction of the variance and no
/// continuity correction. `p` is 1 when every difference is zero.
struct SignedRankTest {
  std::size_t nonzero = 0;  ///< the differences ranked
  double statistic = 0.0;   ///< min(R+, R-), as scipy.stats.wilcoxon reports it
  double p = 1.0;
  bool exact = false;
};
SignedRankTest wilcoxon_signed_rank(const std::vector<double>& differences);

/// Holm's step-down adjustment of p-values for a family of tests (same order as given): the k-th smallest p times
/// (m - k + 1), made non-decreasing, at most 1.
std::vector<double> holm_adjusted(const std::vector<double>& p);

}  // namespace survplan::sweep
