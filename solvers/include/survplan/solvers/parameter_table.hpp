#pragma once
// A solver's parameters declared once, each bound to the field of the solver's settings that it fills: name, type,
// range, default and description in one line (as OMPL's declareParam). specs() is what Solver::parameters()
// returns; read() fills the settings from the checked Parameters.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "survplan/solvers/solver.hpp"

namespace survplan {

template <class Settings>
class ParameterTable {
public:
  ParameterTable& integer(std::string name, int Settings::*field, long long value, long long min, long long max,
                          std::string description) {
    return add(ParameterSpec::integer(std::move(name), value, min, max, std::move(description)),
               [field](const Parameters& p, const std::string& key, Settings& s) {
                 s.*field = static_cast<int>(p.integer(key));
               });
  }
  ParameterTable& real(std::string name, double Settings::*field, double value, double min, double max,
                       std::string description, bool min_open = false) {
    return add(ParameterSpec::real(std::move(name), value, min, max, std::move(description), min_open),
               [field](const Parameters& p, const std::string& key, Settings& s) { s.*field = p.real(key); });
  }
  ParameterTable& boolean(std::string name, bool Settings::*field, bool value, std::string description) {
    return add(ParameterSpec::boolean(std::move(name), value, std::move(description)),
               [field](const Parameters& p, const std::string& key, Settings& s) { s.*field = p.boolean(key); });
  }
  /// A choice whose first value is the default; `field` is true when the first value is chosen.
  ParameterTable& choice(std::string name, bool Settings::*field, std::vector<std::string> choices,
                         std::string description) {
    std::string first = choices.front();
    return add(ParameterSpec::choice(std::move(name), first, std::move(choices), std::move(description)),
               [field, first](const Parameters& p, const std::string& key, Settings& s) {
                 s.*field = p.choice(key) == first;
               });
  }

  std::vector<ParameterSpec> specs() const {
    std::vector<ParameterSpec> out;
    for (const Entry& e : entries_) out.push_back(e.spec);
    return out;
  }
  /// Every field from `params` (which Solver::read_parameters checked against specs()).
  Settings read(const Parameters& params) const {
    Settings s{};
    for (const Entry& e : entries_) e.fill(params, e.spec.name, s);
    return s;
  }

private:
  using Fill = std::function<void(const Parameters&, const std::string&, Settings&)>;
  struct Entry {
    ParameterSpec spec;
    Fill fill;
  };
  ParameterTable& add(ParameterSpec spec, Fill fill) {
    entries_.push_back({std::move(spec), std::move(fill)});
    return *this;
  }
  std::vector<Entry> entries_;
};

}  // namespace survplan
