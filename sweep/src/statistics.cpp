#include "survplan/sweep/statistics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "survplan/system/error.hpp"

namespace survplan::sweep {

double quantile(std::vector<double> values, double p) {
  if (values.empty()) throw InputError("a quantile of no values");
  if (!(p >= 0.0 && p <= 1.0)) throw InputError(fmt::format("a quantile must lie in [0, 1], not {}", p));
  std::sort(values.begin(), values.end());
  const double at = p * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(at));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (at - static_cast<double>(below)) * (values[above] - values[below]);
}

double median(const std::vector<double>& values) { return quantile(values, 0.5); }

double mean(const std::vector<double>& values) {
  if (values.empty()) throw InputError("a mean of no values");
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

Interval bootstrap_interval(const std::vector<double>& values, Statistic statistic, double level, int resamples,
                            std::uint64_t seed) {
  if (values.empty()) throw InputError("a bootstrap interval of no values");
  if (!(level > 0.0 && level < 1.0)) throw InputError(fmt::format("an interval's level must lie in (0, 1), not {}", level));
  if (resamples < 1) throw InputError(fmt::format("a bootstrap needs at least one resample, not {}", resamples));
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  if (*lo == *hi) return {*lo, *hi};
  const auto of = [&](const std::vector<double>& v) { return statistic == Statistic::Mean ? mean(v) : median(v); };
  std::mt19937_64 rng(seed);
  const std::size_t n = values.size();
  std::vector<double> draws, sample(n);
  draws.reserve(static_cast<std::size_t>(resamples));
  for (int b = 0; b < resamples; ++b) {
    // An index uniform in 0..n-1 from the top 53 bits (the same on every platform, unlike std's distributions).
    for (auto& x : sample) x = values[static_cast<std::size_t>(static_cast<double>(rng() >> 11) * 0x1p-53 * static_cast<double>(n))];
    draws.push_back(of(sample));
  }
  return {quantile(draws, 0.5 * (1.0 - level)), quantile(draws, 0.5 * (1.0 + level))};
}

namespace {

// Mid ranks (1-based) of `values`, and whether any two are equal.
std::pair<std::vector<double>, bool> mid_ranks(const std::vector<double>& values) {
  std::vector<std::size_t> by(values.size());
  std::iota(by.begin(), by.end(), 0);
  std::sort(by.begin(), by.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> rank(values.size());
  bool ties = false;
  for (std::size_t i = 0; i < by.size();) {
    std::size_t j = i;
    while (j + 1 < by.size() && values[by[j + 1]] == values[by[i]]) ++j;
    if (j > i) ties = true;
    for (std::size_t k = i; k <= j; ++k) rank[by[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    i = j + 1;
  }
  return {rank, ties};
}

// P(R+ <= r) for n untied ranks under the null: the coefficients of prod_k (1 + x^k) / 2^n.
double exact_lower_tail(std::size_t n, std::size_t r) {
  std::vector<double> count(n * (n + 1) / 2 + 1, 0.0);
  count[0] = 1.0;
  std::size_t top = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    top += k;
    for (std::size_t s = top; s >= k; --s) count[s] += count[s - k];
  }
  double below = 0.0;
  for (std::size_t s = 0; s <= r && s < count.size(); ++s) below += count[s];
  return below / std::ldexp(1.0, static_cast<int>(n));
}

}  // namespace

SignedRankTest wilcoxon_signed_rank(const std::vector<double>& differences) {
  std::vector<double> d, magnitude;
  for (const double x : differences) {
    if (!std::isfinite(x)) throw InputError(fmt::format("a signed-rank test of a difference that is not finite: {}", x));
    if (x != 0.0) d.push_back(x), magnitude.push_back(std::abs(x));
  }
  SignedRankTest t;
  t.nonzero = d.size();
  if (d.empty()) return t;
  const auto [rank, ties] = mid_ranks(magnitude);
  double plus = 0.0, minus = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) (d[i] > 0.0 ? plus : minus) += rank[i];
  t.statistic = std::min(plus, minus);
  const std::size_t n = d.size();
  const double total = static_cast<double>(n * (n + 1)) / 2.0;
  if (n <= 50 && !ties) {
    t.exact = true;
    const auto r = static_cast<std::size_t>(plus);
    if (2.0 * plus == total) {
      t.p = 1.0;
    } else {
      // Two-sided: twice the smaller tail at R+, the distribution being symmetric about n(n+1)/4.
      const double lower = exact_lower_tail(n, r);
      const double upper = 1.0 - (r == 0 ? 0.0 : exact_lower_tail(n, r - 1));
      t.p = std::min(1.0, 2.0 * std::min(lower, upper));
    }
    return t;
  }
  const double nn = static_cast<double>(n);
  double variance = nn * (nn + 1.0) * (2.0 * nn + 1.0);
  std::vector<double> sorted = magnitude;  // the tie correction: t^3 - t over each group of t equal magnitudes
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j + 1 < sorted.size() && sorted[j + 1] == sorted[i]) ++j;
    const double group = static_cast<double>(j - i + 1);
    variance -= 0.5 * group * (group * group - 1.0);
    i = j + 1;
  }
  const double se = std::sqrt(variance / 24.0);  // positive for n >= 1, whatever the ties
  const double z = (t.statistic - nn * (nn + 1.0) / 4.0) / se;
  t.p = std::min(1.0, std::erfc(std::abs(z) / std::sqrt(2.0)));
  return t;
}

std::vector<double> holm_adjusted(const std::vector<double>& p) {
  const std::size_t m = p.size();
  std::vector<std::size_t> by(m);
  std::iota(by.begin(), by.end(), 0);
  std::stable_sort(by.begin(), by.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adjusted(m);
  double running = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - k) * p[by[k]]));
    adjusted[by[k]] = running;
  }
  return adjusted;
}

}  // namespace survplan::sweep
