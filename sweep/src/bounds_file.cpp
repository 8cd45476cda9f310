#include "survplan/sweep/bounds_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <limits>
#include <sstream>

#include "survplan/bounds/flight_time_bound.hpp"
#include "survplan/bounds/problem_bounds.hpp"
#include "survplan/registry/order_search.hpp"
#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/sweep/trial_record.hpp"
#include "survplan/formats/solution_file.hpp"

#ifndef SURVPLAN_VERSION
#define SURVPLAN_VERSION "unknown"
#endif

namespace survplan::sweep {

namespace {

constexpr const char* kHeader =
    "experiment,instance,n,delta,time_limit_s,length_lb_m,length_ub_m,horizontal_lb_m,tte_lb_s,tte_horizontal_lb_s,"
    "tte_vertical_lb_s,proven,nodes,seconds,version";
constexpr const char* kFlightTimeColumns = ",flight_time_limit_s,flight_time_lb_s,fastest_tour_s";
constexpr std::size_t kLengthColumns = 15, kColumns = 18;

std::string optional_number(const std::optional<double>& v) { return v ? format_number(*v) : ""; }

}  // namespace

std::string bounds_file_of(const std::string& results_csv) {
  const std::filesystem::path p(results_csv);
  return (p.parent_path() / (p.stem().string() + "-bounds.csv")).string();
}

std::vector<BoundRecord> read_bounds(const std::string& path) {
  return parse_bounds(read_text_file(path, "the bounds file"), path);
}

std::vector<BoundRecord> parse_bounds(const std::string& text, const std::string& path) {
  if (text.find('\0') != std::string::npos) throw InputError(fmt::format("{}: not a text file", path));
  std::istringstream in(text);
  std::vector<BoundRecord> out;
  std::string line;
  std::size_t number = 0, columns = kColumns;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      // Files written before the flight-time columns have only the first 15.
      if (line == kHeader) columns = kLengthColumns;
      else if (line == std::string(kHeader) + kFlightTimeColumns) columns = kColumns;
      else throw InputError(fmt::format("{}:1: expected the header {}{}", path, kHeader, kFlightTimeColumns));
      continue;
    }
    if (line.empty()) continue;
    const auto f = split_csv_line(line);
    const std::string where = fmt::format("{}:{}", path, number);
    if (f.size() != columns) throw InputError(fmt::format("{}: {} fields, expected {}", where, f.size(), columns));
    const auto num = [&](std::size_t i, const char* column) {
      return parse_number(f[i], fmt::format("{}: column {}", where, column));
    };
    BoundRecord r;
    r.experiment = f[0], r.instance = f[1];
    r.n = static_cast<std::size_t>(parse_integer(f[2], where + ": column n", 0, std::numeric_limits<std::int64_t>::max()));
    r.delta = num(3, "delta"), r.time_limit_s = num(4, "time_limit_s");
    r.length_lb_m = num(5, "length_lb_m"), r.length_ub_m = num(6, "length_ub_m");
    r.horizontal_lb_m = num(7, "horizontal_lb_m"), r.tte_lb_s = num(8, "tte_lb_s");
    r.tte_horizontal_lb_s = num(9, "tte_horizontal_lb_s"), r.tte_vertical_lb_s = num(10, "tte_vertical_lb_s");
    if (f[11] != "true" && f[11] != "false")
      throw InputError(fmt::format("{}: column proven: expected true or false, got '{}'", where, f[11]));
    r.proven = f[11] == "true";
    r.nodes = parse_integer(f[12], where + ": column nodes", 0, std::numeric_limits<std::int64_t>::max());
    r.seconds = num(13, "seconds");
    r.version = f[14];
    if (!(r.length_lb_m >= 0.0 && r.length_lb_m <= r.length_ub_m * (1.0 + 1e-9) && r.tte_lb_s >= 0.0))
      throw InputError(fmt::format("{}: the lower bound must lie in [0, length_ub_m]", where));
    if (columns == kColumns) {
      const bool any = !f[15].empty() || !f[16].empty() || !f[17].empty();
      if (any) {
        if (f[15].empty() || f[16].empty() || f[17].empty())
          throw InputError(fmt::format("{}: flight_time_limit_s, flight_time_lb_s and fastest_tour_s are all empty "
                                       "or all numbers", where));
        r.flight_time_limit_s = num(15, "flight_time_limit_s");
        r.flight_time_lb_s = num(16, "flight_time_lb_s");
        r.fastest_tour_s = num(17, "fastest_tour_s");
        if (!(*r.flight_time_lb_s >= 0.0 && *r.flight_time_lb_s <= *r.fastest_tour_s * (1.0 + 1e-9)))
          throw InputError(fmt::format("{}: the flight-time bound must lie in [0, fastest_tour_s]", where));
      }
    }
    out.push_back(std::move(r));
  }
  if (number == 0) throw InputError(fmt::format("{}: empty bounds file", path));
  return out;
}

void write_bounds(const std::vector<BoundRecord>& records, const std::string& path) {
  std::string text = std::string(kHeader) + kFlightTimeColumns + '\n';
  for (const auto& r : records)
    text += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{:.3f},{},{},{},{}\n", r.experiment, r.instance, r.n,
                        format_number(r.delta), format_number(r.time_limit_s), format_number(r.length_lb_m),
                        format_number(r.length_ub_m), format_number(r.horizontal_lb_m), format_number(r.tte_lb_s),
                        format_number(r.tte_horizontal_lb_s), format_number(r.tte_vertical_lb_s),
                        r.proven ? "true" : "false", r.nodes, r.seconds, r.version,
                        optional_number(r.flight_time_limit_s), optional_number(r.flight_time_lb_s),
                        optional_number(r.fastest_tour_s));
  write_file_atomically(path, text);
}

BoundRecord compute_bound(const Experiment& e, const ExperimentInstance& instance, double delta) {
  if (!e.bounds_time_limit_s) throw InputError(fmt::format("{}: the experiment asks for no bounds", e.file));
  const Problem problem{instance.instance, delta, e.limits};
  const ProblemBounds b = problem_bounds(problem, e.bounds_time_limit_s);
  BoundRecord r;
  r.experiment = e.name, r.instance = instance.name, r.n = instance.instance.size();
  r.delta = delta, r.time_limit_s = *e.bounds_time_limit_s;
  r.length_lb_m = b.tour.lower_bound, r.length_ub_m = b.tour.upper_bound, r.horizontal_lb_m = b.horizontal_lb_m();
  r.tte_lb_s = b.tte.tte_s, r.tte_horizontal_lb_s = b.tte.horizontal_s, r.tte_vertical_lb_s = b.tte.vertical_s;
  r.proven = b.proven();
  r.nodes = b.tour.nodes + (b.horizontal ? b.horizontal->nodes : 0);
  r.seconds = b.seconds;
  r.version = SURVPLAN_VERSION;
  if (e.bounds_flight_time_s) compute_flight_time_bound(e, instance, r);
  return r;
}

void compute_flight_time_bound(const Experiment& e, const ExperimentInstance& instance, BoundRecord& r) {
  if (!e.bounds_flight_time_s) throw InputError(fmt::format("{}: the experiment asks for no flight-time bound", e.file));
  const Problem problem{instance.instance, r.delta, e.limits};
  const Deadline deadline = Deadline::after(*e.bounds_flight_time_s);
  // As `survplan bound --flight-time`: order-search's tour prunes the search.
  const Solution fastest = order_search_tour(problem, e.bounds_flight_time_s);
  FlightTimeBoundOptions options;
  options.upper_s = fastest.tte_s;
  options.floor_s = r.tte_lb_s;
  options.deadline = deadline;
  const FlightTimeBoundResult b = flight_time_bound(problem, options);
  r.flight_time_limit_s = *e.bounds_flight_time_s;
  r.flight_time_lb_s = b.lower_s;
  r.fastest_tour_s = fastest.tte_s;
}

}  // namespace survplan::sweep
