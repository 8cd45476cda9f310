#include "survplan/solvers/solver.hpp"

#include <cmath>
#include <ctime>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "survplan/core/error.hpp"

namespace survplan {

Parameters::Parameters(const std::string& solver, const std::vector<ParameterSpec>& specs,
                       const std::map<std::string, std::string>& given)
    : solver_(solver) {
  for (const auto& s : specs) values_[s.name] = s.default_value;
  for (const auto& [key, value] : given) {
    if (!values_.count(key)) {
      std::string known;
      for (const auto& s : specs) known += (known.empty() ? "" : ", ") + s.name;
      throw InputError(fmt::format("{}: unknown parameter '{}' (known: {})", solver, key, known));
    }
    values_[key] = value;
  }
}

double Parameters::number(const std::string& key) const {
  const std::string& text = values_.at(key);
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v)) {
    throw InputError(fmt::format("{}: parameter {}='{}' is not a finite number", solver_, key, text));
  }
  return v;
}

int Parameters::integer(const std::string& key) const {
  const double v = number(key);
  if (v != std::floor(v) || std::abs(v) > 1e9) {
    throw InputError(fmt::format("{}: parameter {}='{}' is not a whole number", solver_, key, values_.at(key)));
  }
  return static_cast<int>(v);
}

std::string Parameters::json() const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [key, value] : values_) {
    std::size_t used = 0;
    try {
      const double v = std::stod(value, &used);
      if (used == value.size()) {
        j[key] = v;
        continue;
      }
    } catch (const std::exception&) {
    }
    j[key] = value;
  }
  return j.dump();
}

void parse_parameter(const std::string& text, std::map<std::string, std::string>& params) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(fmt::format("--param '{}': expected key=value", text));
  }
  params[text.substr(0, eq)] = text.substr(eq + 1);
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace survplan
