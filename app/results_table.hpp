#pragma once
// The sweep's tidy CSV: one row per trial, its columns in results/README.md. Reading, writing and the trial key.
#include <map>
#include <string>
#include <vector>

namespace survplan::app {

/// The columns, in file order.
const std::vector<std::string>& result_columns();
/// The columns that identify a trial: a resumed sweep skips a trial whose key is already in the file.
const std::vector<std::string>& key_columns();

/// The columns that depend on the machine and the moment (cpu_s, wall_s, host): two runs of one trial agree on
/// every other column.
const std::vector<std::string>& machine_columns();

/// One row: column name -> text exactly as in the file.
using ResultRow = std::map<std::string, std::string>;

/// The header line (with its newline).
std::string csv_header();
/// One line (with its newline); fields are quoted where they hold a comma, a quote or white space; newlines in a
/// message become spaces so a row is always one line.
std::string csv_line(const ResultRow& row);
/// Joins the key columns of a row.
std::string row_key(const ResultRow& row);

struct ResultFile {
  std::vector<ResultRow> rows;
  std::vector<std::size_t> lines;  ///< 1-based line of each row
  std::size_t complete_bytes = 0;  ///< bytes up to the end of the last complete line
  bool partial_tail = false;       ///< the file ends in a line without its newline (cut off mid-write)
};

/// Reads a results file written by `survplan sweep`. Throws InputError naming the file and line when the header
/// is not this schema or a complete line has the wrong number of fields.
ResultFile read_results(const std::string& path);
/// Splits one CSV line into fields (RFC 4180 quoting).
std::vector<std::string> split_csv_line(const std::string& line);

}  // namespace survplan::app
