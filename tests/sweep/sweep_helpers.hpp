#pragma once
// What the sweep's tests share: an experiment's error, a minimal experiment, a fresh folder, a results file's rows
// without the machine's columns, a valid record, the first difference of two row sets.
#include <filesystem>
#include <map>
#include <string>

#include "survplan/system/error.hpp"
#include "survplan/sweep/experiment.hpp"
#include "survplan/sweep/results_file.hpp"

namespace sweep_test {

using namespace survplan;
using namespace survplan::sweep;
namespace fs = std::filesystem;


inline const std::string kData = SURVPLAN_TEST_DATA;

inline std::string error_of(const std::string& json) {
  try {
    parse_experiment(json, "exp.json", kData);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

inline std::string minimal(const std::string& extra) {
  return R"({"name": "t", "trials": 2, "instances": ["../../instances/paper22-2d.txt"], "solvers": ["aa"])" +
         extra + "}";
}

inline fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("survplan-test-sweep-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// The rows keyed by trial, without the columns that depend on the machine and the moment.
inline std::map<std::string, Fields> stable_rows(const std::string& file) {
  std::map<std::string, Fields> out;
  for (const auto& record : read_results(file).records) {
    Fields row = to_fields(record);
    for (const auto& c : machine_columns()) row.erase(c);
    row["solution_file"] = fs::path(row["solution_file"]).filename().string();  // folder named after the CSV
    out.emplace(trial_key(record), row);
  }
  return out;
}

/// A valid record (a feasible trial, each call another trial number) with `fields` over it, through the same
/// checks as a row read from a file.
inline TrialRecord make_row(const Fields& fields) {
  static int trial = 0;
  TrialRecord base;
  base.experiment = "e", base.instance = "p", base.solver = "aa", base.config = "aa", base.n = 22;
  base.trial = ++trial, base.status = "ok", base.feasible = true;
  base.tte_s = 1.0, base.length_m = 1.0, base.cpu_s = 1.0, base.wall_s = 1.0;
  Fields f = to_fields(base);
  for (const auto& [column, value] : fields) f[column] = value;
  return record_from_fields(f, "test");
}

/// Empty when equal, else the first differing trial and column (gtest would print every row).
inline std::string difference(const std::map<std::string, Fields>& a, const std::map<std::string, Fields>& b) {
  if (a.size() != b.size()) return "row counts " + std::to_string(a.size()) + " and " + std::to_string(b.size());
  for (const auto& [key, row] : a) {
    const auto it = b.find(key);
    if (it == b.end()) return "trial only in the first: " + key;
    for (const auto& [column, value] : row)
      if (it->second.at(column) != value) return key + " " + column + ": " + value + " vs " + it->second.at(column);
  }
  return "";
}

}  // namespace sweep_test
