// system/src/numbers.cpp: every number read from text.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "survplan/system/error.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan {
namespace {

std::string message_of(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Numbers, ParseTakesTheWholeTextAndOnlyFiniteNumbers) {
  EXPECT_EQ(parse_number("2.5", "x"), 2.5);
  EXPECT_EQ(parse_number("-1e3", "x"), -1000.0);
  for (const char* bad : {"", " 1", "1 ", "1,5", "nan", "inf", "-inf", "1e999", "0x10", "one"}) {
    EXPECT_THROW(parse_number(bad, "x"), InputError) << "'" << bad << "'";
  }
  EXPECT_EQ(message_of([] { parse_number("abc", "line 3"); }), "line 3: expected a finite number, got 'abc'");
}

TEST(Numbers, IntegersKeepTheirRangeAndUnsignedRefusesASign) {
  EXPECT_EQ(parse_integer("7", "k", 1, 10), 7);
  EXPECT_THROW(parse_integer("11", "k", 1, 10), InputError);
  EXPECT_THROW(parse_integer("2.5", "k", 1, 10), InputError);
  EXPECT_NE(message_of([] { parse_integer("0", "--jobs", 1, 64); }).find("1"), std::string::npos);
  EXPECT_EQ(parse_unsigned("18446744073709551615", "seed"), std::numeric_limits<std::uint64_t>::max());
  EXPECT_THROW(parse_unsigned("18446744073709551616", "seed"), InputError);
  EXPECT_THROW(parse_unsigned("-1", "seed"), InputError);  // not wrapped to 2^64 - 1
}

TEST(Numbers, FormatIsTheShortestTextThatReadsBack) {
  EXPECT_EQ(format_number(2.5), "2.5");
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(format_number(1e10), "10000000000");
  for (const double v : {1.0 / 3.0, 2.0 / 7.0 * 1e-9, 123456.789, -0.0}) {
    EXPECT_EQ(parse_number(format_number(v), "v"), v) << format_number(v);
  }
}

}  // namespace
}  // namespace survplan
