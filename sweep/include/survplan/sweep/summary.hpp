#pragma once
// Per-setting statistics of sweep rows, the headline table, and the regression check against thresholds.
#include <optional>
#include <string>
#include <vector>

#include "survplan/sweep/bounds_file.hpp"
#include "survplan/sweep/trial_record.hpp"

namespace survplan::sweep {

/// The trials of one setting: instance, solver configuration, rho, delta.
struct SettingSummary {
  std::string instance, solver, config, rho, delta;  ///< as the CSV spells them (rho empty without one)
  std::size_t trials = 0, feasible = 0, errors = 0;
  std::size_t duplicates = 0;  ///< rows of a trial already counted (two sweeps wrote one file): not counted again
  double mean_tte_s = 0.0, best_tte_s = 0.0, mean_length_m = 0.0, median_cpu_s = 0.0;  ///< over feasible trials
  std::optional<double> tte_lb_s;  ///< the certified TTE bound of its instance and delta (bounds_file.hpp)
  /// How far the mean TTE is above the bound, as a share of the bound.
  double gap() const { return tte_lb_s && *tte_lb_s > 0.0 ? mean_tte_s / *tte_lb_s - 1.0 : 0.0; }
};

/// Sorted by instance, delta and rho (as numbers), solver (registry order) and configuration label.
std::vector<SettingSummary> summarise(const std::vector<TrialRecord>& records);
/// Gives each setting the TTE bound of its instance and delta, the largest where several rows hold one (each is
/// certified, so the largest is too).
void attach_bounds(std::vector<SettingSummary>& settings, const std::vector<BoundRecord>& bounds);
/// The table; with a bound column and the mean TTE's gap to it when any setting has a bound.
std::string format_summary(const std::vector<SettingSummary>& settings);

/// The thresholds file: instance,config,rho,delta,mean_tte_s (results/README.md).
std::string format_thresholds(const std::vector<SettingSummary>& settings);
/// One message per regression: a setting of the thresholds missing from the results, a trial that is not
/// feasible, or a mean TTE above threshold * (1 + tolerance). Throws InputError for a malformed thresholds file, one
/// that names no setting, or a tolerance that is not a finite non-negative number.
std::vector<std::string> check_thresholds(const std::vector<SettingSummary>& settings,
                                          const std::string& thresholds_file, double tolerance);

}  // namespace survplan::sweep
