#include "survplan/sweep/ompl_log.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>

#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan::sweep {
namespace {

struct RunProperty {
  const char* name;  ///< OMPL turns spaces into underscores for the SQLite column
  const char* type;
  const char* column;
};

// "time" is the property Planner Arena plots as computation time.
constexpr RunProperty kRunProperties[] = {
    {"time", "REAL", "cpu_s"},         {"wall time", "REAL", "wall_s"},     {"travel time", "REAL", "tte_s"},
    {"length", "REAL", "length_m"},    {"solved", "BOOLEAN", "feasible"},   {"trial", "INTEGER", "trial"},
    {"seed", "INTEGER", "seed"},       {"epochs", "INTEGER", "epochs"},     {"tte evaluations", "INTEGER", "tte_evaluations"},
};

std::string value_of(const Fields& row, const RunProperty& p) {
  const std::string& v = row.at(p.column);
  if (std::string(p.type) == "BOOLEAN") return v == "true" ? "1" : "0";
  return v;
}

std::string cpu_info() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

void write_log(const std::vector<const TrialRecord*>& records, const std::string& rho, const std::string& file) {
  const Fields first = to_fields(*records.front());
  std::vector<std::string> planners;
  std::map<std::string, std::vector<Fields>> by_planner;
  double total = 0.0, time_limit = 0.0;
  std::uint64_t min_seed = UINT64_MAX;
  for (const TrialRecord* r : records) {
    if (!by_planner.count(r->config)) planners.push_back(r->config);
    by_planner[r->config].push_back(to_fields(*r));
    total += r->wall_s.value_or(0.0);
    time_limit = std::max(time_limit, r->time_limit_s.value_or(0.0));
    min_seed = std::min<std::uint64_t>(min_seed, r->seed);
  }
  std::size_t runs_per_planner = 0;
  for (const auto& [name, list] : by_planner) runs_per_planner = std::max(runs_per_planner, list.size());

  std::string name = fmt::format("{}_{}", first.at("experiment"), first.at("instance"));
  if (!rho.empty()) name += "_rho" + rho;
  name += "_delta" + first.at("delta");

  std::vector<std::pair<std::string, std::string>> properties;  // "name TYPE", value
  properties.emplace_back("instance VARCHAR(256)", first.at("instance"));
  properties.emplace_back("n INTEGER", first.at("n"));
  if (!rho.empty()) properties.emplace_back("rho REAL", rho);
  properties.emplace_back("delta REAL", first.at("delta"));
  properties.emplace_back("altitude_lo REAL", first.at("altitude_lo"));
  properties.emplace_back("altitude_hi REAL", first.at("altitude_hi"));

  std::string out;
  out += fmt::format("survplan version {}\n", first.at("version"));
  out += fmt::format("Experiment {}\n", name);
  out += fmt::format("{} experiment properties\n", properties.size());
  for (const auto& [key, value] : properties) out += fmt::format("{} = {}\n", key, value);
  out += fmt::format("Running on {}\n", first.at("host"));
  out += fmt::format("Starting at {:%Y-%m-%d %H:%M:%S}\n", fmt::localtime(std::time(nullptr)));
  out += fmt::format("<<<|\nsurvplan sweep, experiment {}: the trials of one grid point\n|>>>\n",
                     first.at("experiment"));
  out += fmt::format("<<<|\n{}\n|>>>\n", cpu_info());
  out += fmt::format("{} is the random seed\n", min_seed);
  out += fmt::format("{} seconds per run\n", time_limit);
  out += "0 MB per run\n";
  out += fmt::format("{} runs per planner\n", runs_per_planner);
  out += fmt::format("{} seconds spent to collect the data\n", total);
  out += "0 enum types\n";
  out += fmt::format("{} planners\n", planners.size());
  for (const auto& planner : planners) {
    out += planner + "\n0 common properties\n";
    out += fmt::format("{} properties for each run\n", std::size(kRunProperties));
    for (const auto& p : kRunProperties) out += fmt::format("{} {}\n", p.name, p.type);
    const auto& list = by_planner[planner];
    out += fmt::format("{} runs\n", list.size());
    for (const Fields& r : list) {
      for (const auto& p : kRunProperties) out += value_of(r, p) + "; ";
      out += "\n";
    }
    out += ".\n";
  }
  write_file_atomically(file, out);
}

}  // namespace

std::vector<std::string> write_ompl_logs(const std::vector<TrialRecord>& records, const std::string& path,
                                         const std::function<void(const std::string&)>& check) {
  // A solver without rho (SOM-Bezier) belongs to every rho of its (instance, delta): it is the reference the
  // Dubins solvers are compared with at each radius.
  const auto base_key = [](const TrialRecord& r) {
    return r.experiment + '\x1f' + r.instance + '\x1f' + format_number(r.delta);
  };
  const auto rho_of = [](const TrialRecord& r) { return r.rho ? format_number(*r.rho) : std::string(); };
  std::map<std::string, std::vector<std::string>> rhos_of;  // base key -> rho values, in order
  for (const auto& r : records) {
    auto& list = rhos_of[base_key(r)];
    if (r.rho && std::find(list.begin(), list.end(), rho_of(r)) == list.end()) list.push_back(rho_of(r));
  }
  std::vector<std::string> points;
  std::map<std::string, std::vector<const TrialRecord*>> by_point;
  auto add = [&](const std::string& key, const TrialRecord& r) {
    if (!by_point.count(key)) points.push_back(key);
    by_point[key].push_back(&r);
  };
  for (const auto& r : records) {
    const auto& rhos = rhos_of[base_key(r)];
    if (r.rho || rhos.empty()) {
      add(base_key(r) + '\x1f' + rho_of(r), r);
    } else {
      for (const auto& rho : rhos) add(base_key(r) + '\x1f' + rho, r);
    }
  }
  std::vector<std::string> files;
  if (points.empty()) return files;
  const std::filesystem::path p(path);
  for (std::size_t k = 0; k < points.size(); ++k) {
    std::string file = path;
    if (points.size() > 1)
      file = (p.parent_path() / fmt::format("{}-{}{}", p.stem().string(), k + 1, p.extension().string())).string();
    if (check) check(file);  // every name before the first file is written
    files.push_back(file);
  }
  for (std::size_t k = 0; k < points.size(); ++k)
    write_log(by_point[points[k]], points[k].substr(points[k].rfind('\x1f') + 1), files[k]);
  return files;
}

}  // namespace survplan::sweep
