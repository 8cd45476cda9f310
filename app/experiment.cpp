#include "experiment.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "survplan/core/error.hpp"
#include "survplan/solvers/solver.hpp"

namespace survplan::app {
namespace {

using nlohmann::json;

struct Reader {
  std::string source;

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw InputError(fmt::format("{}: field '{}': {}", source, field, what));
  }
  void only_keys(const json& object, const std::string& field, std::initializer_list<const char*> keys) const {
    for (const auto& [key, value] : object.items())
      if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
        fail(field.empty() ? key : field + "." + key, "unknown field");
  }
  double number(const json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(field, "expected a finite number");
    return v;
  }
  double positive(const json& j, const std::string& field) const {
    const double v = number(j, field);
    if (v <= 0.0) fail(field, fmt::format("expected a positive number, got {}", v));
    return v;
  }
  int positive_integer(const json& j, const std::string& field) const {
    if (!j.is_number_integer() || j.get<long long>() <= 0 || j.get<long long>() > 1'000'000)
      fail(field, "expected a positive integer");
    return j.get<int>();
  }
  std::string string(const json& j, const std::string& field) const {
    if (!j.is_string() || j.get<std::string>().empty()) fail(field, "expected a non-empty string");
    return j.get<std::string>();
  }
  /// A number or a list of numbers.
  std::vector<double> numbers(const json& j, const std::string& field, bool strictly_positive) const {
    std::vector<double> out;
    auto one = [&](const json& v, const std::string& f) {
      const double x = strictly_positive ? positive(v, f) : number(v, f);
      if (!strictly_positive && x < 0.0) fail(f, fmt::format("expected a non-negative number, got {}", x));
      out.push_back(x);
    };
    if (j.is_array()) {
      if (j.empty()) fail(field, "expected at least one value");
      for (std::size_t i = 0; i < j.size(); ++i) one(j[i], fmt::format("{}[{}]", field, i));
    } else {
      one(j, field);
    }
    return out;
  }
};

std::string format_number(double v) { return fmt::format("{}", v); }

void read_instances(const Reader& r, const json& list, const std::string& folder, int default_trials,
                    Experiment& e) {
  if (!list.is_array() || list.empty()) r.fail("instances", "expected a non-empty list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = fmt::format("instances[{}]", i);
    const json& item = list[i];
    ExperimentInstance ei;
    ei.trials = default_trials;
    std::optional<std::pair<double, double>> altitude;
    std::string file;
    if (item.is_string()) {
      file = r.string(item, field);
    } else if (item.is_object()) {
      r.only_keys(item, field, {"file", "altitude", "trials"});
      if (!item.contains("file")) r.fail(field + ".file", "missing");
      file = r.string(item["file"], field + ".file");
      if (item.contains("trials")) ei.trials = r.positive_integer(item["trials"], field + ".trials");
      if (item.contains("altitude")) {
        const json& a = item["altitude"];
        if (!a.is_array() || a.size() != 2) r.fail(field + ".altitude", "expected [low, high]");
        const double lo = r.number(a[0], field + ".altitude[0]"), hi = r.number(a[1], field + ".altitude[1]");
        if (lo > hi) r.fail(field + ".altitude", "low is above high");
        altitude = {lo, hi};
      }
    } else {
      r.fail(field, "expected a file name or an object with 'file'");
    }
    const std::filesystem::path p(file);
    ei.path = (p.is_absolute() ? p : std::filesystem::path(folder) / p).lexically_normal().string();
    ei.instance = read_instance(ei.path);
    ei.name = std::filesystem::path(ei.path).stem().string();
    for (const auto& other : e.instances)
      if (other.name == ei.name)
        r.fail(field, fmt::format("two instances named '{}' ({} and {}); rows would be ambiguous", ei.name,
                                  other.path, ei.path));
    if (altitude) {
      std::tie(ei.altitude_lo, ei.altitude_hi) = *altitude;
    } else {
      ei.altitude_lo = std::numeric_limits<double>::infinity();
      ei.altitude_hi = -ei.altitude_lo;
      for (const auto& loc : ei.instance.locations) {
        ei.altitude_lo = std::min(ei.altitude_lo, loc.position.z());
        ei.altitude_hi = std::max(ei.altitude_hi, loc.position.z());
      }
    }
    e.instances.push_back(std::move(ei));
  }
}

std::string param_text(const json& v, const Reader& r, const std::string& field) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return format_number(r.number(v, field));
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  r.fail(field, "expected a string or a number");
}

void read_solvers(const Reader& r, const json& list, bool grid_has_rho, Experiment& e) {
  if (!list.is_array() || list.empty()) r.fail("solvers", "expected a non-empty list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = fmt::format("solvers[{}]", i);
    const json& item = list[i];
    ExperimentSolver s;
    std::vector<std::optional<double>> limits{std::nullopt};
    std::string config;
    if (item.is_string()) {
      s.solver = r.string(item, field);
    } else if (item.is_object()) {
      r.only_keys(item, field, {"solver", "config", "params", "time_limit_s", "keep_solutions", "trials"});
      if (!item.contains("solver")) r.fail(field + ".solver", "missing");
      s.solver = r.string(item["solver"], field + ".solver");
      if (item.contains("config")) config = r.string(item["config"], field + ".config");
      if (item.contains("params")) {
        if (!item["params"].is_object()) r.fail(field + ".params", "expected an object of key: value");
        for (const auto& [k, v] : item["params"].items())
          s.params[k] = param_text(v, r, field + ".params." + k);
      }
      if (item.contains("time_limit_s")) {
        limits.clear();
        for (double t : r.numbers(item["time_limit_s"], field + ".time_limit_s", true)) limits.emplace_back(t);
      }
      if (item.contains("trials")) s.trials = r.positive_integer(item["trials"], field + ".trials");
      if (item.contains("keep_solutions")) {
        if (!item["keep_solutions"].is_boolean()) r.fail(field + ".keep_solutions", "expected true or false");
        s.keep_solutions = item["keep_solutions"].get<bool>();
      }
    } else {
      r.fail(field, "expected a solver name or an object with 'solver'");
    }
    const auto solver = make_solver(s.solver);
    if (!solver) {
      std::string names;
      for (const auto& n : solver_names()) names += (names.empty() ? "" : ", ") + n;
      r.fail(field + ".solver", fmt::format("unknown solver '{}' (known: {})", s.solver, names));
    }
    const auto specs = solver->parameters();
    s.uses_rho = std::any_of(specs.begin(), specs.end(), [](const ParameterSpec& p) { return p.name == "rho"; });
    if (s.uses_rho && grid_has_rho && s.params.count("rho"))
      r.fail(field + ".params.rho", "rho is swept by grid.rho; set it in one place");
    try {
      const Parameters check(s.solver, specs, s.params);
      if (s.uses_rho && !grid_has_rho) s.rho = check.number("rho");
    } catch (const InputError& err) {
      r.fail(field + ".params", err.what());
    }
    if (s.rho && !(*s.rho > 0.0)) r.fail(field + ".params.rho", fmt::format("expected a positive number, got {}", *s.rho));
    for (const auto& limit : limits) {
      ExperimentSolver c = s;
      c.time_limit_s = limit;
      c.config = !config.empty() ? config : s.solver;
      if (limit && (config.empty() || limits.size() > 1)) c.config += fmt::format("-{}s", *limit);
      for (const auto& other : e.solvers)
        if (other.config == c.config)
          r.fail(field, fmt::format("configuration '{}' appears twice; give each a distinct 'config'", c.config));
      e.solvers.push_back(std::move(c));
    }
  }
}

}  // namespace

Experiment parse_experiment(const std::string& json_text, const std::string& source, const std::string& folder) {
  const Reader r{source};
  json j;
  try {
    j = json::parse(json_text);
  } catch (const json::parse_error& err) {
    throw InputError(fmt::format("{}: not valid JSON: {}", source, err.what()));
  }
  if (!j.is_object()) throw InputError(source + ": expected a JSON object");
  r.only_keys(j, "", {"name", "description", "trials", "first_seed", "limits", "instances", "solvers", "grid",
                      "trial_timeout_s"});
  Experiment e;
  e.file = source;
  if (!j.contains("name")) r.fail("name", "missing");
  e.name = r.string(j["name"], "name");
  if (e.name.find_first_of(" ,\"\n\t") != std::string::npos) r.fail("name", "no spaces, commas or quotes");
  if (j.contains("description")) e.description = r.string(j["description"], "description");
  if (!j.contains("trials")) r.fail("trials", "missing");
  const int trials = r.positive_integer(j["trials"], "trials");
  if (j.contains("first_seed")) {
    if (!j["first_seed"].is_number_unsigned()) r.fail("first_seed", "expected a non-negative integer");
    e.first_seed = j["first_seed"].get<std::uint64_t>();
  }
  if (j.contains("limits")) {
    try {
      e.limits = VehicleLimits::parse(r.string(j["limits"], "limits"));
    } catch (const InputError& err) {
      r.fail("limits", err.what());
    }
  }
  if (j.contains("trial_timeout_s")) e.trial_timeout_s = r.positive(j["trial_timeout_s"], "trial_timeout_s");
  const json grid = j.value("grid", json::object());
  if (!grid.is_object()) r.fail("grid", "expected an object");
  r.only_keys(grid, "grid", {"rho", "delta"});
  if (grid.contains("rho")) e.rho = r.numbers(grid["rho"], "grid.rho", true);
  e.delta = grid.contains("delta") ? r.numbers(grid["delta"], "grid.delta", false) : std::vector<double>{0.0};
  if (!j.contains("instances")) r.fail("instances", "missing");
  read_instances(r, j["instances"], folder, trials, e);
  if (!j.contains("solvers")) r.fail("solvers", "missing");
  read_solvers(r, j["solvers"], !e.rho.empty(), e);
  return e;
}

Experiment read_experiment(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the experiment file", path));
  std::stringstream text;
  text << in.rdbuf();
  const auto folder = std::filesystem::path(path).parent_path().string();
  return parse_experiment(text.str(), path, folder.empty() ? "." : folder);
}

std::vector<Trial> expand_trials(const Experiment& e) {
  std::vector<Trial> out;
  for (const auto& inst : e.instances)
    for (double delta : e.delta)
      for (const auto& s : e.solvers) {
        std::vector<std::optional<double>> rhos{s.rho};
        if (s.uses_rho && !e.rho.empty()) rhos.assign(e.rho.begin(), e.rho.end());
        for (const auto& rho : rhos)
          for (int t = 1; t <= s.trials.value_or(inst.trials); ++t) {
            Trial trial;
            trial.index = out.size();
            trial.instance = &inst;
            trial.solver = &s;
            trial.rho = rho;
            trial.delta = delta;
            trial.trial = t;
            trial.seed = e.first_seed + static_cast<std::uint64_t>(t - 1);
            out.push_back(trial);
          }
      }
  return out;
}

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  int k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used_k = 0, used_n = 0;
    k = std::stoi(text.substr(0, slash), &used_k);
    n = std::stoi(text.substr(slash + 1), &used_n);
    if (used_k != slash || used_n != text.size() - slash - 1) throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw InputError(fmt::format("--shard: expected K/N (e.g. 3/8), got '{}'", text));
  }
  if (n < 1 || k < 1 || k > n) throw InputError(fmt::format("--shard: need 1 <= K <= N, got '{}'", text));
  return {k, n};
}

}  // namespace survplan::app
