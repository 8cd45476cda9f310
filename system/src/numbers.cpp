#include "survplan/system/numbers.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "survplan/system/error.hpp"

namespace survplan {

double parse_number(std::string_view text, std::string_view what) {
  double value = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;  // from_chars refuses a leading plus; people write it
  const auto [end, error] = std::from_chars(first, last, value);
  if (text.empty() || error != std::errc() || end != last || !std::isfinite(value)) {
    const bool overflow = error == std::errc::result_out_of_range;
    throw InputError(fmt::format("{}: expected a finite number, got '{}'{}", what, text,
                                 overflow ? " (out of the range of a double)" : ""));
  }
  return value;
}

std::int64_t parse_integer(std::string_view text, std::string_view what, std::int64_t lo, std::int64_t hi) {
  std::int64_t value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, value);
  if (text.empty() || error != std::errc() || end != last || value < lo || value > hi) {
    throw InputError(fmt::format("{}: expected a whole number in [{}, {}], got '{}'", what, lo, hi, text));
  }
  return value;
}

std::uint64_t parse_unsigned(std::string_view text, std::string_view what) {
  std::uint64_t value = 0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [end, error] = std::from_chars(first, last, value);
  if (text.empty() || error != std::errc() || end != last) {
    throw InputError(fmt::format("{}: expected a whole number in [0, 18446744073709551615], got '{}'", what, text));
  }
  return value;
}

std::string format_number(double value) { return fmt::format("{}", value); }

}  // namespace survplan
