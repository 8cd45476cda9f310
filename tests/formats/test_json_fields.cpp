// formats/src/json_fields.cpp: typed JSON fields whose errors name the file and the field.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "survplan/system/error.hpp"
#include "survplan/formats/json_fields.hpp"

namespace survplan {
namespace {

std::string failure(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Issue #24, finding 1: [ x 100 000 crashed every reader (exit 139); refused before the document is built, as is
// a file beyond the size any survplan file has. Brackets inside strings are text, not nesting.
TEST(JsonFields, DeepNestingAndHugeFilesAreRefusedNotCrashedOn) {
  const JsonFields r("s.json");
  const std::string deep = "{\"parameters\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  EXPECT_NE(failure([&] { r.parse(deep); }).find("s.json: nested deeper than 64 levels"), std::string::npos);
  const std::string ok = std::string(64, '[') + std::string(64, ']');
  EXPECT_NO_THROW(r.parse(ok));
  EXPECT_NO_THROW(r.parse("{\"s\": \"" + std::string(1000, '[') + "\\\"\"}"));
  EXPECT_NE(failure([&] { r.parse(std::string(kMaxJsonBytes + 1, ' ')); }).find("beyond the 64 MB"),
            std::string::npos);
}

TEST(JsonFields, ValuesAreTypedAndErrorsNameTheFileAndTheField) {
  const JsonFields r("exp.json");
  const nlohmann::json j = r.parse(R"({"a": {"n": 2.5, "k": 3, "s": "x", "b": true, "v": [1, 2, 3]}})");
  const nlohmann::json& a = r.field(j, "a", "");
  EXPECT_EQ(r.number(r.field(a, "n", "a"), "a.n"), 2.5);
  EXPECT_EQ(r.integer(r.field(a, "k", "a"), "a.k", 1, 5), 3);
  EXPECT_EQ(r.string(r.field(a, "s", "a"), "a.s"), "x");
  EXPECT_TRUE(r.boolean(r.field(a, "b", "a"), "a.b"));
  EXPECT_EQ(r.vec3(r.field(a, "v", "a"), "a.v"), Vec3(1, 2, 3));
  EXPECT_EQ(JsonFields::join("", "a"), "a");
  EXPECT_EQ(JsonFields::join("a", "n"), "a.n");
  const std::string missing = failure([&] { r.field(a, "m", "a"); });
  EXPECT_NE(missing.find("exp.json"), std::string::npos) << missing;
  EXPECT_NE(missing.find("a.m"), std::string::npos) << missing;
  EXPECT_NE(failure([&] { r.integer(a["k"], "a.k", 4, 5); }).find("a.k"), std::string::npos);
  EXPECT_NE(failure([&] { r.positive(nlohmann::json(-1.0), "a.t"); }).find("a.t"), std::string::npos);
  EXPECT_NE(failure([&] { r.only_keys(a, "a", {"n", "k", "s", "b"}); }).find("v"), std::string::npos);
  EXPECT_NE(failure([&] { r.parse("{\"a\": 1e999}"); }).find("exp.json"), std::string::npos);
  EXPECT_NE(failure([&] { r.parse("{"); }).find("exp.json"), std::string::npos);
}

}  // namespace
}  // namespace survplan
