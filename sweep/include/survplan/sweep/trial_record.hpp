#pragma once
// One trial's row of the sweep's tidy CSV, typed (columns in results/README.md), and its text form: the CSV line,
// the trial key that resume and merge use, and the conversion back that names file, line and column on bad input.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace survplan::sweep {

struct TrialRecord {
  // What the trial is: from the experiment, before it runs.
  std::string experiment, instance;
  std::size_t n = 0;
  std::string solver, config;
  std::optional<double> rho;  ///< the solver's turning radius; none for a solver without one
  double delta = 0.0, altitude_lo = 0.0, altitude_hi = 0.0;
  std::optional<double> time_limit_s;
  int trial = 1;
  std::uint64_t seed = 1;
  // What came of it.
  std::string status = "error";  ///< ok, infeasible or error
  bool feasible = false;
  std::optional<double> tte_s, length_m, cpu_s, wall_s;
  std::optional<std::int64_t> epochs, tte_evaluations;
  std::string solution_file;  ///< relative to the CSV's folder; empty when not kept
  std::string host, version, message;
  std::optional<double> peak_rss_mb;  ///< the trial process's peak resident memory [MB]
  std::optional<double> energy_wh;    ///< the flight's battery energy (model/energy.hpp)
};

/// The columns, in file order.
const std::vector<std::string>& result_columns();
/// The columns of the earlier schemas, oldest first: the first without `peak_rss_mb` and `energy_wh`, the second
/// without `energy_wh`. Such files are still read (results_file.hpp).
const std::vector<std::vector<std::string>>& earlier_result_columns();
/// The columns that identify a trial: a resumed sweep skips a trial whose key is already in the file.
const std::vector<std::string>& key_columns();
/// The columns that depend on the machine and the moment (cpu_s, wall_s, host): two runs of one trial agree on
/// every other column.
const std::vector<std::string>& machine_columns();

/// Column name -> text exactly as in the file.
using Fields = std::map<std::string, std::string>;

Fields to_fields(const TrialRecord& record);
/// The record of a row's fields; every number checked. Throws InputError "<where>: column <c>: ..." naming the
/// column and the bad value.
TrialRecord record_from_fields(const Fields& fields, const std::string& where);

/// The header line (with its newline).
std::string csv_header();
/// One line (with its newline); fields are quoted where they hold a comma, a quote or white space; newlines in a
/// message become spaces so a row is always one line.
std::string csv_line(const TrialRecord& record);
std::string csv_line(const Fields& fields);
/// Splits one CSV line into fields (RFC 4180 quoting).
std::vector<std::string> split_csv_line(const std::string& line);

/// The key columns joined: equal for two rows of the same trial.
std::string trial_key(const TrialRecord& record);
/// Whether two rows of the same trial agree on everything but the machine columns.
bool same_result(const TrialRecord& a, const TrialRecord& b);

}  // namespace survplan::sweep
