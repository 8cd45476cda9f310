#pragma once
// Typed access to the fields of a JSON file (solutions, experiments) that names the offending field:
// "<source>: field '<path>': <what>". The one reader of JSON values in the project.
#include <cstdint>
#include <initializer_list>
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

#include "survplan/model/vec.hpp"

namespace survplan {

/// What JsonFields::parse accepts: a survplan JSON file (solution, team, experiment) is far smaller and flatter.
inline constexpr std::size_t kMaxJsonBytes = std::size_t{64} << 20;
inline constexpr int kMaxJsonDepth = 64;

class JsonFields {
public:
  explicit JsonFields(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const;
  /// "where.key", or "key" at the top.
  static std::string join(const std::string& where, const std::string& key);

  /// The member `key` of an object; missing is an error.
  const nlohmann::json& field(const nlohmann::json& object, const std::string& key, const std::string& where) const;
  /// Fails on a member of `object` not in `keys`.
  void only_keys(const nlohmann::json& object, const std::string& where, std::initializer_list<const char*> keys) const;

  double number(const nlohmann::json& v, const std::string& where) const;  ///< finite
  double positive(const nlohmann::json& v, const std::string& where) const;
  double non_negative(const nlohmann::json& v, const std::string& where) const;
  /// A whole JSON number in [lo, hi].
  std::int64_t integer(const nlohmann::json& v, const std::string& where, std::int64_t lo, std::int64_t hi) const;
  std::uint64_t unsigned_integer(const nlohmann::json& v, const std::string& where) const;
  bool boolean(const nlohmann::json& v, const std::string& where) const;
  std::string string(const nlohmann::json& v, const std::string& where, bool allow_empty = false) const;
  Vec3 vec3(const nlohmann::json& v, const std::string& where) const;

  /// Parses text as JSON; a syntax error, a number out of range, more than kMaxJsonBytes or nesting deeper than
  /// kMaxJsonDepth names the file.
  nlohmann::json parse(const std::string& text) const;

private:
  std::string source_;
};

}  // namespace survplan
