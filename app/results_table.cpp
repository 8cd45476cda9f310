#include "results_table.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "survplan/core/error.hpp"

namespace survplan::app {

const std::vector<std::string>& result_columns() {
  static const std::vector<std::string> columns{
      "experiment", "instance", "n",        "solver",   "config",  "rho",         "delta",
      "altitude_lo", "altitude_hi", "time_limit_s", "trial", "seed", "status",  "feasible",
      "tte_s",      "length_m", "cpu_s",    "wall_s",   "epochs",  "tte_evaluations", "solution_file",
      "host",       "version",  "message"};
  return columns;
}

const std::vector<std::string>& key_columns() {
  static const std::vector<std::string> columns{"experiment", "instance", "config", "rho",
                                                "delta",      "time_limit_s", "trial"};
  return columns;
}

const std::vector<std::string>& machine_columns() {
  static const std::vector<std::string> columns{"cpu_s", "wall_s", "host"};
  return columns;
}

namespace {

std::string quoted(const std::string& field) {
  std::string text = field;
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  if (text.find_first_of(",\" \t") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

}  // namespace

std::string csv_header() {
  std::string line;
  for (const auto& c : result_columns()) line += (line.empty() ? "" : ",") + c;
  return line + '\n';
}

std::string csv_line(const ResultRow& row) {
  std::string line;
  bool first = true;
  for (const auto& c : result_columns()) {
    if (!first) line += ',';
    first = false;
    const auto it = row.find(c);
    if (it != row.end()) line += quoted(it->second);
  }
  return line + '\n';
}

std::string row_key(const ResultRow& row) {
  std::string key;
  for (const auto& c : key_columns()) {
    const auto it = row.find(c);
    key += (it == row.end() ? std::string() : it->second) + '\x1f';
  }
  return key;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> fields(1);
  bool in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      in_quotes = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

ResultFile read_results(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the results file", path));
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  ResultFile file;
  std::size_t pos = 0, line_number = 0;
  const auto& columns = result_columns();
  while (pos < text.size()) {
    const auto end = text.find('\n', pos);
    if (end == std::string::npos) {
      file.partial_tail = true;
      break;
    }
    ++line_number;
    const std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line_number == 1) {
      if (line + '\n' != csv_header())
        throw InputError(fmt::format("{}:1: the header is not that of a survplan sweep (expected '{}')", path,
                                     csv_header().substr(0, csv_header().size() - 1)));
    } else if (!line.empty()) {
      const auto fields = split_csv_line(line);
      if (fields.size() != columns.size())
        throw InputError(fmt::format("{}:{}: {} fields, expected {}", path, line_number, fields.size(),
                                     columns.size()));
      ResultRow row;
      for (std::size_t i = 0; i < columns.size(); ++i) row.emplace(columns[i], fields[i]);
      file.rows.push_back(std::move(row));
      file.lines.push_back(line_number);
    }
    file.complete_bytes = pos;
  }
  if (line_number == 0 && !file.partial_tail) throw InputError(fmt::format("{}: empty results file", path));
  return file;
}

}  // namespace survplan::app
