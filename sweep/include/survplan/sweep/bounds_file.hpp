#pragma once
// The bounds file beside a results CSV (`<stem>-bounds.csv`, columns in results/README.md): one row of certified
// bounds per (instance, delta) of an experiment with `bounds`, computed once and kept, so a resumed sweep, the
// summary and the figures read it instead of computing it again.
#include <optional>
#include <string>
#include <vector>

#include "survplan/sweep/experiment.hpp"

namespace survplan::sweep {

struct BoundRecord {
  std::string experiment, instance;
  std::size_t n = 0;
  double delta = 0.0;
  double time_limit_s = 0.0;
  double length_lb_m = 0.0, length_ub_m = 0.0;  ///< the close-enough TSP of the instance's balls
  double horizontal_lb_m = 0.0;                 ///< of the balls projected to the plane (equal for a planar one)
  double tte_lb_s = 0.0, tte_horizontal_lb_s = 0.0, tte_vertical_lb_s = 0.0;
  bool proven = false;  ///< both searches closed their gap within the time limit
  std::int64_t nodes = 0;
  double seconds = 0.0;
  std::string version;
  /// With `bounds.flight_time_s`: the flight-time bound over all orders, its time limit and the fastest verified
  /// tour it pruned with (order-search's, seed 1). Empty columns without, and in files written before them.
  std::optional<double> flight_time_limit_s, flight_time_lb_s, fastest_tour_s;
};

/// `<folder>/<stem>-bounds.csv` of `<folder>/<stem>.csv`.
std::string bounds_file_of(const std::string& results_csv);
/// The rows of a bounds file; throws InputError naming file, line and column for anything malformed.
std::vector<BoundRecord> read_bounds(const std::string& path);
/// The same from the file's text; `path` names it in messages.
std::vector<BoundRecord> parse_bounds(const std::string& text, const std::string& path);
/// Replaces the file atomically (system/files.hpp).
void write_bounds(const std::vector<BoundRecord>& records, const std::string& path);
/// The bounds of one instance of the experiment at `delta`, within the experiment's bounds time limit, and the
/// flight-time bound when the experiment asks for it.
BoundRecord compute_bound(const Experiment& experiment, const ExperimentInstance& instance, double delta);
/// Fills in the flight-time columns of `record` (of `instance`) within the experiment's `bounds.flight_time_s`.
void compute_flight_time_bound(const Experiment& experiment, const ExperimentInstance& instance, BoundRecord& record);

}  // namespace survplan::sweep
