#pragma once
// Every number the project reads from text goes through here: whole text, finite, and a message that names it.
#include <cstdint>
#include <string>
#include <string_view>

namespace survplan {

/// The finite number `text` spells out in full (C locale; no leading or trailing characters). Throws InputError
/// "<what>: expected a number, got '<text>'" otherwise; `what` names the field, flag or file:line.
double parse_number(std::string_view text, std::string_view what);
/// A whole number of `text` in [lo, hi]; the message names the range.
std::int64_t parse_integer(std::string_view text, std::string_view what, std::int64_t lo, std::int64_t hi);
/// A non-negative whole number (a seed, an index) up to 2^64 - 1; a minus sign is refused, not wrapped.
std::uint64_t parse_unsigned(std::string_view text, std::string_view what);

/// Shortest text that reads back as the same double (what the CSV and the file names hold).
std::string format_number(double value);

}  // namespace survplan
