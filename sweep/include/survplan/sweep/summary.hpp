#pragma once
// Per-setting statistics of sweep rows, the headline table, and the regression check against thresholds.
#include <optional>
#include <string>
#include <vector>

#include "survplan/sweep/bounds_file.hpp"
#include "survplan/sweep/statistics.hpp"
#include "survplan/sweep/trial_record.hpp"

namespace survplan::sweep {

/// The trials of one setting: instance, solver configuration, rho, delta.
struct SettingSummary {
  std::string instance, solver, config, rho, delta;  ///< as the CSV spells them (rho empty without one)
  std::size_t trials = 0, feasible = 0, errors = 0;
  std::size_t duplicates = 0;  ///< rows of a trial already counted (two sweeps wrote one file): not counted again
  double mean_tte_s = 0.0, best_tte_s = 0.0, mean_length_m = 0.0, median_cpu_s = 0.0;  ///< over feasible trials
  Interval mean_tte_interval;  ///< 95 % percentile-bootstrap interval of the mean TTE (statistics.hpp)
  double median_tte_s = 0.0, q1_tte_s = 0.0, q3_tte_s = 0.0;  ///< the TTE's quartiles (type 7)
  std::optional<double> tte_lb_s;  ///< the certified TTE bound of its instance and delta (bounds_file.hpp)
  std::optional<double> flight_time_lb_s;  ///< the certified flight-time bound over all orders, where computed
  /// How far the mean TTE is above a bound, as a share of the bound (the TTE bound by default).
  double gap() const { return gap(tte_lb_s); }
  double gap(const std::optional<double>& bound) const {
    return bound && *bound > 0.0 ? mean_tte_s / *bound - 1.0 : 0.0;
  }
};

/// Sorted by instance, delta and rho (as numbers), solver (registry order) and configuration label.
std::vector<SettingSummary> summarise(const std::vector<TrialRecord>& records);
/// Gives each setting the TTE bound and the flight-time bound of its instance and delta, the largest where several
/// rows hold one (each is certified, so the largest is too).
void attach_bounds(std::vector<SettingSummary>& settings, const std::vector<BoundRecord>& bounds);
/// The table; with a bound column and the mean TTE's gap to it when any setting has a bound, and the same for the
/// flight-time bound when any setting has one.
std::string format_summary(const std::vector<SettingSummary>& settings);

/// The settings as CSV, every number at full precision (the table's columns, the interval and quartiles too).
std::string format_summary_csv(const std::vector<SettingSummary>& settings);

/// One setting against the reference setting of the same instance and delta, trial by trial on the same seed
/// (both feasible): the differences other - reference of the TTE, their median with its 95 % percentile-bootstrap
/// interval, the Wilcoxon signed-rank test, its p-value adjusted by Holm over every comparison of the table, and
/// how often the reference was faster (win), equal, or slower (loss).
struct Comparison {
  std::string instance, delta;
  std::string reference, reference_rho;  ///< configuration label and rho (empty without one)
  std::string other, other_rho;
  std::size_t pairs = 0, wins = 0, ties = 0, losses = 0;
  double median_difference_s = 0.0;
  Interval difference_interval;
  SignedRankTest test;
  double holm_p = 1.0;
};

/// Every other setting of `settings` (summarise(records)) against `reference`: a configuration label, or a solver
/// name with one configuration in the results. Throws InputError naming what the results hold when it matches none,
/// or a solver with several.
std::vector<Comparison> compare_versus(const std::vector<TrialRecord>& records,
                                       const std::vector<SettingSummary>& settings, const std::string& reference);
std::string format_comparisons(const std::vector<Comparison>& comparisons);
std::string format_comparisons_csv(const std::vector<Comparison>& comparisons);

/// The thresholds file: instance,config,rho,delta,mean_tte_s (results/README.md).
std::string format_thresholds(const std::vector<SettingSummary>& settings);
/// One message per regression: a setting of the thresholds missing from the results, a trial that is not
/// feasible, or a mean TTE above threshold * (1 + tolerance). Throws InputError for a malformed thresholds file, one
/// that names no setting, or a tolerance that is not a finite non-negative number.
std::vector<std::string> check_thresholds(const std::vector<SettingSummary>& settings,
                                          const std::string& thresholds_file, double tolerance);

}  // namespace survplan::sweep
