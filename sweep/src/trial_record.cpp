#include "survplan/sweep/trial_record.hpp"

#include <fmt/format.h>

#include <limits>

#include "survplan/system/error.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/formats/solution_file.hpp"

namespace survplan::sweep {

const std::vector<std::string>& result_columns() {
  static const std::vector<std::string> columns{
      "experiment", "instance", "n",        "solver",   "config",  "rho",         "delta",
      "altitude_lo", "altitude_hi", "time_limit_s", "trial", "seed", "status",  "feasible",
      "tte_s",      "length_m", "cpu_s",    "wall_s",   "epochs",  "tte_evaluations", "solution_file",
      "host",       "version",  "message",  "peak_rss_mb", "energy_wh"};
  return columns;
}

const std::vector<std::vector<std::string>>& earlier_result_columns() {
  static const std::vector<std::vector<std::string>> schemas{
      {result_columns().begin(), result_columns().end() - 2}, {result_columns().begin(), result_columns().end() - 1}};
  return schemas;
}

const std::vector<std::string>& key_columns() {
  static const std::vector<std::string> columns{"experiment", "instance", "config", "rho",
                                                "delta",      "time_limit_s", "trial"};
  return columns;
}

const std::vector<std::string>& machine_columns() {
  static const std::vector<std::string> columns{"cpu_s", "wall_s", "host", "peak_rss_mb"};
  return columns;
}

namespace {

std::string optional_number(const std::optional<double>& v) { return v ? format_number(*v) : ""; }
std::string optional_seconds(const std::optional<double>& v) { return v ? fmt::format("{:.4f}", *v) : ""; }
std::string optional_integer(const std::optional<std::int64_t>& v) { return v ? std::to_string(*v) : ""; }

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

Fields to_fields(const TrialRecord& r) {
  return {{"experiment", r.experiment},
          {"instance", r.instance},
          {"n", std::to_string(r.n)},
          {"solver", r.solver},
          {"config", r.config},
          {"rho", optional_number(r.rho)},
          {"delta", format_number(r.delta)},
          {"altitude_lo", format_number(r.altitude_lo)},
          {"altitude_hi", format_number(r.altitude_hi)},
          {"time_limit_s", optional_number(r.time_limit_s)},
          {"trial", std::to_string(r.trial)},
          {"seed", std::to_string(r.seed)},
          {"status", r.status},
          {"feasible", r.feasible ? "true" : "false"},
          {"tte_s", optional_number(r.tte_s)},
          {"length_m", optional_number(r.length_m)},
          {"cpu_s", optional_seconds(r.cpu_s)},
          {"wall_s", optional_seconds(r.wall_s)},
          {"epochs", optional_integer(r.epochs)},
          {"tte_evaluations", optional_integer(r.tte_evaluations)},
          {"solution_file", r.solution_file},
          {"host", r.host},
          {"version", r.version},
          {"message", r.message},
          {"peak_rss_mb", r.peak_rss_mb ? fmt::format("{:.1f}", *r.peak_rss_mb) : ""},
          {"energy_wh", r.energy_wh ? fmt::format("{:.4f}", *r.energy_wh) : ""}};
}

TrialRecord record_from_fields(const Fields& f, const std::string& where) {
  const auto text = [&](const char* column) -> const std::string& {
    const auto it = f.find(column);
    if (it == f.end()) throw InputError(fmt::format("{}: column {} missing", where, column));
    return it->second;
  };
  const auto what = [&](const char* column) { return fmt::format("{}: column {}", where, column); };
  const auto number = [&](const char* column) { return parse_number(text(column), what(column)); };
  // Times, lengths, distances and radii are never negative: such a row is no trial of a sweep.
  const auto non_negative = [&](const char* column) {
    const double v = number(column);
    if (v < 0.0) throw InputError(fmt::format("{}: expected a number >= 0, got {}", what(column), text(column)));
    return v;
  };
  const auto optional = [&](const char* column) -> std::optional<double> {
    if (text(column).empty()) return std::nullopt;
    return non_negative(column);
  };
  const auto optional_int = [&](const char* column) -> std::optional<std::int64_t> {
    if (text(column).empty()) return std::nullopt;
    return parse_integer(text(column), what(column), 0, std::numeric_limits<std::int64_t>::max());
  };
  TrialRecord r;
  r.experiment = text("experiment");
  r.instance = text("instance");
  r.n = static_cast<std::size_t>(parse_integer(text("n"), what("n"), 0, std::numeric_limits<std::int64_t>::max()));
  r.solver = text("solver");
  r.config = text("config");
  r.rho = optional("rho");
  r.delta = non_negative("delta");
  r.altitude_lo = number("altitude_lo");
  r.altitude_hi = number("altitude_hi");
  r.time_limit_s = optional("time_limit_s");
  r.trial = static_cast<int>(parse_integer(text("trial"), what("trial"), 1, std::numeric_limits<int>::max()));
  r.seed = parse_unsigned(text("seed"), what("seed"));
  r.status = text("status");
  if (r.status != "ok" && r.status != "infeasible" && r.status != "error")
    throw InputError(fmt::format("{}: expected ok, infeasible or error, got '{}'", what("status"), r.status));
  const std::string& feasible = text("feasible");
  if (feasible != "true" && feasible != "false")
    throw InputError(fmt::format("{}: expected true or false, got '{}'", what("feasible"), feasible));
  r.feasible = feasible == "true";
  r.tte_s = optional("tte_s");
  r.length_m = optional("length_m");
  r.cpu_s = optional("cpu_s");
  r.wall_s = optional("wall_s");
  r.epochs = optional_int("epochs");
  r.tte_evaluations = optional_int("tte_evaluations");
  if (r.feasible && !(r.tte_s && r.length_m && r.cpu_s))
    throw InputError(fmt::format("{}: a feasible row needs tte_s, length_m and cpu_s", where));
  r.solution_file = text("solution_file");
  r.host = text("host");
  r.version = text("version");
  r.message = text("message");
  if (f.count("peak_rss_mb")) r.peak_rss_mb = optional("peak_rss_mb");  // none in a file of the first schema
  if (f.count("energy_wh")) r.energy_wh = optional("energy_wh");        // nor of the second
  return r;
}

std::string csv_header() {
  std::string line;
  for (const auto& c : result_columns()) line += (line.empty() ? "" : ",") + c;
  return line + '\n';
}

std::string csv_line(const Fields& fields) {
  std::string line;
  bool first = true;
  for (const auto& c : result_columns()) {
    if (!first) line += ',';
    first = false;
    const auto it = fields.find(c);
    if (it != fields.end()) line += quoted(it->second);
  }
  return line + '\n';
}

std::string csv_line(const TrialRecord& record) { return csv_line(to_fields(record)); }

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

std::string trial_key(const TrialRecord& record) {
  const Fields f = to_fields(record);
  std::string key;
  for (const auto& c : key_columns()) key += f.at(c) + '\x1f';
  return key;
}

bool same_result(const TrialRecord& a, const TrialRecord& b) {
  Fields fa = to_fields(a), fb = to_fields(b);
  for (const auto& c : machine_columns()) fa.erase(c), fb.erase(c);
  return fa == fb;
}

}  // namespace survplan::sweep
