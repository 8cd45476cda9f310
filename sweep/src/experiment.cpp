#include "survplan/sweep/experiment.hpp"

#include "survplan/model/team.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/formats/json_fields.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/registry/registry.hpp"
#include "survplan/formats/instance_file.hpp"

namespace survplan::sweep {
namespace {

// A name that becomes part of file names (kept solutions, logs) and of the rows' keys: letters, digits and . _ + -
// only, neither "." nor "..", at most 100 characters. ".." as a config wrote solutions outside their folder; a CR
// in a name made every resume rerun every trial (issue #24, finding 6).
bool safe_name(const std::string& name) {
  if (name.empty() || name.size() > 100 || name == "." || name == "..") return false;
  for (const unsigned char c : name)
    if (!(std::isalnum(c) || c == '.' || c == '_' || c == '+' || c == '-')) return false;
  return true;
}
constexpr double kMaxTrials = 1e6;
constexpr const char* kSafeName = "letters, digits and . _ + - only (neither . nor ..), at most 100 characters";


using nlohmann::json;

// The experiment file's own checks on top of the common field reader.
struct Reader : JsonFields {
  using JsonFields::JsonFields;
  int positive_integer(const json& j, const std::string& field) const {
    return static_cast<int>(integer(j, field, 1, 1'000'000));
  }
  /// A number or a list of numbers.
  std::vector<double> numbers(const json& j, const std::string& field, bool strictly_positive) const {
    std::vector<double> out;
    auto one = [&](const json& v, const std::string& f) {
      out.push_back(strictly_positive ? positive(v, f) : non_negative(v, f));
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
      r.only_keys(item, field, {"file", "altitude", "trials", "depots"});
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
    if (item.is_object() && item.contains("depots")) {
      const json& d = item["depots"];
      if (!d.is_array() || d.empty()) r.fail(field + ".depots", "expected a non-empty list of row indices");
      for (std::size_t k = 0; k < d.size(); ++k) {
        const std::string where = fmt::format("{}.depots[{}]", field, k);
        const auto row = r.unsigned_integer(d[k], where);
        if (row >= ei.instance.size())
          r.fail(where, fmt::format("row {} is beyond the instance's {} rows", row, ei.instance.size()));
        ei.depots.push_back(static_cast<std::size_t>(row));
      }
      if (ei.depots.size() > kMaxVehicles) r.fail(field + ".depots", fmt::format("more than {} vehicles", kMaxVehicles));
    }
    ei.name = std::filesystem::path(ei.path).stem().string();
    if (!safe_name(ei.name))
      r.fail(field, fmt::format("the file name's stem '{}' names the rows: it needs {}", ei.name, kSafeName));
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

// A parameter value of the file as the text the solver's typed parameters read.
std::string param_text(const json& v, const Reader& r, const std::string& field) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return v.is_number_unsigned() ? std::to_string(v.get<std::uint64_t>())
                                                           : std::to_string(v.get<long long>());
  if (v.is_number()) return format_number(r.number(v, field));
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  r.fail(field, "expected a string, a number or true/false");
}

// The grid points of one solver: every combination of the values of the axes that apply to it.
std::vector<std::map<std::string, std::string>> grid_points(const Experiment& e, const ExperimentSolver& s) {
  std::vector<std::map<std::string, std::string>> points{{}};
  for (const auto& axis : e.axes) {
    if (std::find(s.axes.begin(), s.axes.end(), axis.parameter) == s.axes.end()) continue;
    std::vector<std::map<std::string, std::string>> next;
    for (const auto& point : points)
      for (const auto& value : axis.values) {
        auto p = point;
        p[axis.parameter] = value;
        next.push_back(std::move(p));
      }
    points = std::move(next);
  }
  return points;
}

std::string describe(const std::map<std::string, std::string>& point) {
  std::string out;
  for (const auto& [k, v] : point) out += fmt::format("{}{}={}", out.empty() ? "" : " ", k, v);
  return out;
}

// A solver entry's `team`: method, nesting, balance (checked against the solver later, TeamOptions::validate).
TeamOptions read_team(const Reader& r, const json& t, const std::string& where) {
  TeamOptions team;
  if (!t.is_object()) r.fail(where, "expected an object with method, balance or nesting");
  r.only_keys(t, where, {"method", "balance", "nesting"});
  try {
    if (t.contains("method")) team.method = parse_team_method(r.string(t["method"], where + ".method"), where + ".method");
    if (t.contains("nesting")) team.nesting = parse_nesting(r.string(t["nesting"], where + ".nesting"), where + ".nesting");
  } catch (const InputError& err) {
    r.fail(where, err.what());
  }
  if (t.contains("balance")) team.ring_balance = r.number(t["balance"], where + ".balance");
  return team;
}

// The external solver's [program, arguments...], run in the experiment file's folder.
ExternalCommand read_command(const Reader& r, const json& c, const std::string& where, const std::string& folder) {
  if (!c.is_array() || c.empty()) r.fail(where, "expected a non-empty list of strings");
  ExternalCommand command;
  for (std::size_t k = 0; k < c.size(); ++k) command.argv.push_back(r.string(c[k], fmt::format("{}[{}]", where, k)));
  command.folder = std::filesystem::absolute(folder).lexically_normal().string();
  return command;
}

void read_solvers(const Reader& r, const json& list, Experiment& e, const std::string& folder) {
  if (!list.is_array() || list.empty()) r.fail("solvers", "expected a non-empty list");
  std::vector<bool> axis_used(e.axes.size(), false);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string field = fmt::format("solvers[{}]", i);
    const json& item = list[i];
    ExperimentSolver s;
    std::vector<std::optional<double>> limits{std::nullopt};
    std::string config;
    if (item.is_string()) {
      s.solver = r.string(item, field);
    } else if (item.is_object()) {
      r.only_keys(item, field, {"solver", "config", "params", "time_limit_s", "keep_solutions", "trace", "trials",
                                "command", "team"});
      s.solver = r.string(r.field(item, "solver", field), field + ".solver");
      if (item.contains("config")) config = r.string(item["config"], field + ".config");
      if (item.contains("config") && !safe_name(config)) r.fail(field + ".config", kSafeName);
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
      if (item.contains("keep_solutions")) s.keep_solutions = r.boolean(item["keep_solutions"], field + ".keep_solutions");
      if (item.contains("trace")) s.trace = r.boolean(item["trace"], field + ".trace");
      if (item.contains("team")) s.team = read_team(r, item["team"], field + ".team");
      if (item.contains("command")) s.command = read_command(r, item["command"], field + ".command", folder);
    } else {
      r.fail(field, "expected a solver name or an object with 'solver'");
    }
    const bool external = s.solver == "external";
    if (!external && !make_solver(s.solver))
      r.fail(field + ".solver", fmt::format("unknown solver '{}' (known: {}, external)", s.solver, solver_list()));
    if (external && s.command.empty()) r.fail(field + ".command", "the external solver needs [program, arguments...]");
    if (!external && !s.command.empty()) r.fail(field + ".command", "only the external solver takes a command");
    std::unique_ptr<Solver> solver;
    try {
      solver = require_solver(s.solver, field + ".solver", s.command);
    } catch (const InputError& err) {
      r.fail(field + ".command", err.what());
    }
    try {
      s.team.validate(*solver);
    } catch (const InputError& err) {
      r.fail(field + ".team", err.what());
    }
    const auto specs = solver->parameters();
    for (std::size_t a = 0; a < e.axes.size(); ++a) {
      const std::string& name = e.axes[a].parameter;
      if (name != kVehiclesAxis &&
          std::none_of(specs.begin(), specs.end(), [&](const ParameterSpec& p) { return p.name == name; }))
        continue;
      if (s.params.count(name))
        r.fail(field + ".params." + name, fmt::format("{} is swept by grid.{}; set it in one place", name, name));
      s.axes.push_back(name);
      axis_used[a] = true;
    }
    // The grid's size before a point of it is made: 4 axes of 100 values took all memory (issue #24, finding 8).
    double points = static_cast<double>(e.delta.size()) * static_cast<double>(e.instances.size());
    for (const auto& axis : e.axes)
      if (std::find(s.axes.begin(), s.axes.end(), axis.parameter) != s.axes.end())
        points *= static_cast<double>(axis.values.size());
    if (points * s.trials.value_or(1) > kMaxTrials)
      r.fail("grid", fmt::format("{} trials or more for {}, beyond the {:g} a sweep runs; split the experiment",
                                 points * s.trials.value_or(1), field, kMaxTrials));
    // Every grid point's parameters, typed and checked now, so that no trial fails on a bad value later.
    try {
      solver->read_parameters(s.params);
    } catch (const InputError& err) {
      r.fail(field + ".params", err.what());
    }
    for (const auto& point : grid_points(e, s)) {
      auto all = s.params;
      all.insert(point.begin(), point.end());
      all.erase(kVehiclesAxis);
      try {
        solver->read_parameters(all);
      } catch (const InputError& err) {
        r.fail("grid", fmt::format("at {} for {}: {}", describe(point), field, err.what()));
      }
    }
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
  for (std::size_t a = 0; a < e.axes.size(); ++a)
    if (!axis_used[a])
      r.fail("grid." + e.axes[a].parameter,
             fmt::format("no solver of the experiment has a parameter '{}'", e.axes[a].parameter));
}

}  // namespace

Experiment parse_experiment(const std::string& json_text, const std::string& source, const std::string& folder) {
  const Reader r{source};
  const json j = r.parse(json_text);
  if (!j.is_object()) throw InputError(source + ": expected a JSON object");
  r.only_keys(j, "", {"name", "description", "trials", "first_seed", "limits", "instances", "solvers", "grid",
                      "trial_timeout_s", "bounds"});
  Experiment e;
  e.file = source;
  e.name = r.string(r.field(j, "name", ""), "name");
  if (!safe_name(e.name)) r.fail("name", kSafeName);
  if (j.contains("description")) e.description = r.string(j["description"], "description");
  const int trials = r.positive_integer(r.field(j, "trials", ""), "trials");
  if (j.contains("first_seed")) e.first_seed = r.unsigned_integer(j["first_seed"], "first_seed");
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
  e.delta = grid.contains("delta") ? r.numbers(grid["delta"], "grid.delta", false) : std::vector<double>{0.0};
  // Every other key is a solver parameter; rho first, as its own CSV column, then the rest in file order.
  std::vector<std::string> names;
  if (grid.contains("rho")) names.push_back("rho");
  for (const auto& [key, value] : grid.items())
    if (key != "delta" && key != "rho") names.push_back(key);
  for (const auto& name : names) {
    const json& values = grid[name];
    GridAxis axis{name, {}};
    const std::string field = "grid." + name;
    if (name.find_first_of(",\"\n\t /=") != std::string::npos) r.fail(field, "not a parameter name");
    if (name == "rho") {
      for (double v : r.numbers(values, field, true)) axis.values.push_back(format_number(v));
    } else if (name == kVehiclesAxis) {
      if (!values.is_array() || values.empty()) r.fail(field, "expected a list of team sizes");
      for (std::size_t i = 0; i < values.size(); ++i) {
        const int m = r.positive_integer(values[i], fmt::format("{}[{}]", field, i));
        if (static_cast<std::size_t>(m) > kMaxVehicles) r.fail(field, fmt::format("more than {} vehicles", kMaxVehicles));
        axis.values.push_back(std::to_string(m));
      }
    } else if (values.is_array()) {
      if (values.empty()) r.fail(field, "expected at least one value");
      for (std::size_t i = 0; i < values.size(); ++i)
        axis.values.push_back(param_text(values[i], r, fmt::format("{}[{}]", field, i)));
    } else {
      axis.values.push_back(param_text(values, r, field));
    }
    for (const auto& v : axis.values)
      if (!safe_name(v)) r.fail(field, fmt::format("value '{}' would break the configuration label: {}", v, kSafeName));
    e.axes.push_back(std::move(axis));
  }
  read_instances(r, r.field(j, "instances", ""), folder, trials, e);
  if (grid.contains(kVehiclesAxis))
    for (std::size_t i = 0; i < e.instances.size(); ++i)
      if (!e.instances[i].depots.empty())
        r.fail(fmt::format("instances[{}].depots", i), "and grid.vehicles: give the team once");
  read_solvers(r, r.field(j, "solvers", ""), e, folder);
  // Trial t's seed is first_seed + t - 1: it must not wrap (2^64 - 1 and 2 trials made the second seed 0).
  int most = 0;
  for (const auto& i : e.instances) most = std::max(most, i.trials);
  for (const auto& s : e.solvers) most = std::max(most, s.trials.value_or(0));
  if (e.first_seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(most - 1))
    r.fail("first_seed", fmt::format("{} and {} trials: the last seed would pass 2^64 - 1", e.first_seed, most));
  // And the whole, every solver's trials together.
  double trials_at_most = static_cast<double>(e.instances.size()) * static_cast<double>(e.delta.size()) *
                          static_cast<double>(e.solvers.size()) * std::max(most, 1);
  for (const auto& axis : e.axes) trials_at_most *= static_cast<double>(axis.values.size());
  if (trials_at_most > kMaxTrials)
    r.fail("grid", fmt::format("up to {:.3g} trials, beyond the {:g} a sweep runs; split the experiment",
                               trials_at_most, kMaxTrials));
  if (j.contains("bounds")) {
    const json& b = j["bounds"];
    if (!b.is_object()) r.fail("bounds", "expected an object such as {\"time_limit_s\": 60}");
    r.only_keys(b, "bounds", {"time_limit_s", "flight_time_s"});
    e.bounds_time_limit_s = r.positive(r.field(b, "time_limit_s", "bounds"), "bounds.time_limit_s");
    if (b.contains("flight_time_s"))
      e.bounds_flight_time_s = r.positive(b["flight_time_s"], "bounds.flight_time_s");
    // The bounds are of one vehicle's tour; a team's mission time has none of them (docs/bounds.md).
    if (grid.contains(kVehiclesAxis)) r.fail("bounds", "and grid.vehicles: the bounds are for one vehicle");
    for (std::size_t i = 0; i < e.instances.size(); ++i)
      if (!e.instances[i].depots.empty())
        r.fail(fmt::format("instances[{}].depots", i), "and bounds: the bounds are for one vehicle");
  }
  return e;
}

Experiment read_experiment(const std::string& path) {
  const std::string text = read_text_file(path, "the experiment file");
  const auto folder = std::filesystem::path(path).parent_path().string();
  return parse_experiment(text, path, folder.empty() ? "." : folder);
}

std::vector<Trial> expand_trials(const Experiment& e) {
  std::vector<Trial> out;
  for (const auto& inst : e.instances)
    for (double delta : e.delta)
      for (const auto& s : e.solvers) {
        const auto solver = require_solver(s.solver, s.config, s.command);
        for (const auto& point : grid_points(e, s)) {
          Trial base;
          base.instance = &inst;
          base.solver = &s;
          base.delta = delta;
          base.params = s.params;
          base.params.insert(point.begin(), point.end());
          if (const auto it = base.params.find(kVehiclesAxis); it != base.params.end()) {
            base.vehicles = static_cast<std::size_t>(std::stoul(it->second));
            base.params.erase(it);
          }
          base.config = s.config;
          for (const auto& [name, value] : point)
            if (name != "rho") base.config += "-" + name + value;
          const Parameters params = solver->read_parameters(base.params);
          if (params.has("rho")) base.rho = params.real("rho");
          for (int t = 1; t <= s.trials.value_or(inst.trials); ++t) {
            Trial trial = base;
            trial.index = out.size();
            trial.trial = t;
            trial.seed = e.first_seed + static_cast<std::uint64_t>(t - 1);
            out.push_back(std::move(trial));
          }
        }
      }
  return out;
}

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  long long k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw InputError("no slash");
    k = parse_integer(text.substr(0, slash), "--shard", -1'000'000'000, 1'000'000'000);
    n = parse_integer(text.substr(slash + 1), "--shard", -1'000'000'000, 1'000'000'000);
  } catch (const InputError&) {
    throw InputError(fmt::format("--shard: expected K/N (e.g. 3/8), got '{}'", text));
  }
  if (n < 1 || k < 1 || k > n) throw InputError(fmt::format("--shard: need 1 <= K <= N, got '{}'", text));
  return {static_cast<int>(k), static_cast<int>(n)};
}

}  // namespace survplan::sweep
