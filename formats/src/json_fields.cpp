#include "survplan/formats/json_fields.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "survplan/system/error.hpp"

namespace survplan {

using nlohmann::json;

void JsonFields::fail(const std::string& where, const std::string& what) const {
  throw InputError(fmt::format("{}: field '{}': {}", source_, where, what));
}

std::string JsonFields::join(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}

const json& JsonFields::field(const json& object, const std::string& key, const std::string& where) const {
  if (!object.is_object()) fail(where.empty() ? "(top)" : where, "expected an object");
  const auto it = object.find(key);
  if (it == object.end()) fail(join(where, key), "missing");
  return *it;
}

void JsonFields::only_keys(const json& object, const std::string& where, std::initializer_list<const char*> keys) const {
  for (const auto& item : object.items()) {
    const std::string key = item.key();
    if (std::none_of(keys.begin(), keys.end(), [&](const char* k) { return key == k; }))
      fail(join(where, key), "unknown field");
  }
}

double JsonFields::number(const json& v, const std::string& where) const {
  if (!v.is_number()) fail(where, "expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fail(where, "expected a finite number");
  return d;
}

double JsonFields::positive(const json& v, const std::string& where) const {
  const double d = number(v, where);
  if (!(d > 0.0)) fail(where, fmt::format("expected a positive number, got {}", d));
  return d;
}

double JsonFields::non_negative(const json& v, const std::string& where) const {
  const double d = number(v, where);
  if (d < 0.0) fail(where, fmt::format("expected a non-negative number, got {}", d));
  return d;
}

std::int64_t JsonFields::integer(const json& v, const std::string& where, std::int64_t lo, std::int64_t hi) const {
  const bool whole = v.is_number_integer() ||
                     (v.is_number_float() && std::isfinite(v.get<double>()) && v.get<double>() == std::floor(v.get<double>()) &&
                      std::abs(v.get<double>()) < 9e15);
  if (!whole) fail(where, fmt::format("expected a whole number in [{}, {}]", lo, hi));
  std::int64_t x = 0;
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(hi)) fail(where, fmt::format("expected a whole number in [{}, {}], got {}", lo, hi, u));
    x = static_cast<std::int64_t>(u);
  } else if (v.is_number_integer()) {
    x = v.get<std::int64_t>();
  } else {
    x = static_cast<std::int64_t>(v.get<double>());
  }
  if (x < lo || x > hi) fail(where, fmt::format("expected a whole number in [{}, {}], got {}", lo, hi, x));
  return x;
}

std::uint64_t JsonFields::unsigned_integer(const json& v, const std::string& where) const {
  if (!v.is_number_unsigned()) fail(where, "expected a non-negative whole number");
  return v.get<std::uint64_t>();
}

bool JsonFields::boolean(const json& v, const std::string& where) const {
  if (!v.is_boolean()) fail(where, "expected true or false");
  return v.get<bool>();
}

std::string JsonFields::string(const json& v, const std::string& where, bool allow_empty) const {
  if (!v.is_string() || (!allow_empty && v.get<std::string>().empty())) fail(where, "expected a non-empty string");
  return v.get<std::string>();
}

Vec3 JsonFields::vec3(const json& v, const std::string& where) const {
  if (!v.is_array() || v.size() != 3) fail(where, "expected [x, y, z]");
  return {number(v[0], where + "[0]"), number(v[1], where + "[1]"), number(v[2], where + "[2]")};
}

json JsonFields::parse(const std::string& text) const {
  // Refused before the document is built: a file of deep nesting ([ x 100 000) crashed every reader, and a large
  // one took 13 times its size in memory.
  if (text.size() > kMaxJsonBytes)
    throw InputError(fmt::format("{}: {} bytes, beyond the {} MB a survplan JSON file may have", source_, text.size(),
                                 kMaxJsonBytes >> 20));
  int depth = 0;
  bool quoted = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') quoted = false;
    } else if (c == '"') {
      quoted = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw InputError(fmt::format("{}: nested deeper than {} levels (at byte {}); no survplan file is",
                                     source_, kMaxJsonDepth, i));
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    // parse_error for syntax, out_of_range for a number like 1e400: both are the file's fault.
    throw InputError(fmt::format("{}: not valid JSON: {}", source_, e.what()));
  }
}

}  // namespace survplan
