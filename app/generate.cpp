#include <fmt/format.h>

#include <sstream>

#include "commands.hpp"
#include "survplan/system/error.hpp"
#include "survplan/system/numbers.hpp"
#include "survplan/model/instance.hpp"
#include "survplan/formats/instance_file.hpp"
#include "survplan/model/instance_generator.hpp"

namespace survplan::app {
namespace {

std::pair<double, double> parse_pair(const std::string& text, char sep, const char* flag) {
  std::stringstream in(text);
  std::string a, b, rest;
  double x = 0.0, y = 0.0;
  if (!std::getline(in, a, sep) || !std::getline(in, b, sep) || std::getline(in, rest, sep)) {
    throw InputError(fmt::format("{} '{}': expected two numbers separated by '{}'", flag, text, sep));
  }
  try {
    x = parse_number(a, flag), y = parse_number(b, flag);
  } catch (const InputError&) {
    throw InputError(fmt::format("{} '{}': expected two numbers separated by '{}'", flag, text, sep));
  }
  return {x, y};
}

}  // namespace

Action add_generate(CLI::App& app) {
  struct Options {
    std::string from, out, area = "80x50", altitude = "5,5";
    std::size_t n = 22;
    std::uint64_t seed = 1;
  };
  auto o = std::make_shared<Options>();
  app.add_option("--out", o->out, "Write the instance here (replaced if it exists)")->required();
  app.add_option("--from", o->from, "Keep the locations of this instance, draw new altitudes");
  app.add_option("-n", o->n, "Number of random locations (without --from)")->check(whole_within(2, 100000));
  app.add_option("--area", o->area, "Random locations in [0,W] x [0,H], as WxH [m]");
  app.add_option("--altitude", o->altitude, "Altitude range low,high [m]; the depot takes low");
  app.add_option("--seed", o->seed, "Random seed");
  return [o] {
    refuse_same_paths({{"--from", o->from}}, {{"--out", o->out}});
    const auto [z_low, z_high] = parse_pair(o->altitude, ',', "--altitude");
    Instance inst;
    std::string how;
    if (!o->from.empty()) {
      inst = with_random_altitudes(read_instance(o->from), z_low, z_high, o->seed);
      how = fmt::format("survplan generate --from {} --altitude {} --seed {}", o->from, o->altitude, o->seed);
    } else {
      const auto [w, h] = parse_pair(o->area, 'x', "--area");
      inst = random_instance(o->n, w, h, z_low, z_high, o->seed);
      how = fmt::format("survplan generate -n {} --area {} --altitude {} --seed {}", o->n, o->area, o->altitude,
                        o->seed);
    }
    write_instance(inst, o->out, fmt::format("{} locations, depot first; made by\n{}", inst.size(), how));
    fmt::print("{}: {} locations\n", o->out, inst.size());
    return kOk;
  };
}

}  // namespace survplan::app
