// The command line's range checks, with messages that state the range as a user would write it.
#include <fmt/format.h>

#include "commands.hpp"
#include "survplan/core/error.hpp"
#include "survplan/core/numbers.hpp"

namespace survplan::app {
namespace {

CLI::Validator number_check(std::string description, std::function<bool(double)> ok) {
  return CLI::Validator(
      [description, ok](std::string& text) -> std::string {
        double v = 0.0;
        try {
          v = parse_number(text, "value");
        } catch (const InputError&) {
          return fmt::format("expected {}, got '{}'", description, text);
        }
        return ok(v) ? std::string() : fmt::format("expected {}, got '{}'", description, text);
      },
      description);
}

}  // namespace

CLI::Validator non_negative() {
  return number_check("a number >= 0", [](double v) { return v >= 0.0; });
}

CLI::Validator positive() {
  return number_check("a number > 0", [](double v) { return v > 0.0; });
}

CLI::Validator within(double lo, double hi) {
  return number_check(fmt::format("a number in [{}, {}]", format_number(lo), format_number(hi)),
                      [lo, hi](double v) { return v >= lo && v <= hi; });
}

CLI::Validator whole_within(long long lo, long long hi) {
  return number_check(fmt::format("a whole number in [{}, {}]", lo, hi), [lo, hi](double v) {
    return v == static_cast<double>(static_cast<long long>(v)) && v >= static_cast<double>(lo) &&
           v <= static_cast<double>(hi);
  });
}

}  // namespace survplan::app
