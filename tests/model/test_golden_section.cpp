#include <gtest/gtest.h>

#include <cmath>

#include "survplan/model/golden_section.hpp"

namespace survplan {
namespace {

TEST(GoldenSection, FindsTheMinimumOfUnimodalFunctionsToTheBracketsWidth) {
  int calls = 0;
  const auto parabola = [&](double x) { return ++calls, (x - 0.3) * (x - 0.3); };
  const GoldenBracket b = golden_section(parabola, -2.0, 5.0, 1000, 1e-10);
  EXPECT_LE(b.hi - b.lo, 1e-10);
  EXPECT_LE(b.lo, 0.3);
  EXPECT_GE(b.hi, 0.3);
  EXPECT_NEAR(b.middle(), 0.3, 1e-10);
  EXPECT_NEAR(b.best_x(), 0.3, 1e-10);
  EXPECT_DOUBLE_EQ(b.best_value(), std::min(b.f1, b.f2));
  // One evaluation per step after the first two: the width shrinks by 0.618 per evaluation.
  EXPECT_EQ(calls, 2 + static_cast<int>(std::ceil(std::log(1e-10 / 7.0) / std::log(0.5 * (std::sqrt(5.0) - 1.0)))));

  // A kink at the edge of the interval, and a minimum at its left end.
  const GoldenBracket kink = golden_section([](double x) { return std::abs(x - 1.0); }, -3.0, 1.0, 200);
  EXPECT_NEAR(kink.middle(), 1.0, 1e-12);
  const GoldenBracket left = golden_section([](double x) { return x; }, 2.0, 3.0, 200);
  EXPECT_NEAR(left.best_x(), 2.0, 1e-12);
}

TEST(GoldenSection, StopsAfterItsStepsAndKeepsTheInnerPointsOrdered) {
  const GoldenBracket b = golden_section([](double x) { return std::cos(x); }, 0.0, 6.0, 5);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  EXPECT_NEAR(b.hi - b.lo, 6.0 * std::pow(g, 5), 1e-12);  // five steps, whatever the width
  EXPECT_LT(b.lo, b.x1);
  EXPECT_LT(b.x1, b.x2);
  EXPECT_LT(b.x2, b.hi);
  EXPECT_DOUBLE_EQ(b.f1, std::cos(b.x1));
  EXPECT_DOUBLE_EQ(b.f2, std::cos(b.x2));
}

}  // namespace
}  // namespace survplan
