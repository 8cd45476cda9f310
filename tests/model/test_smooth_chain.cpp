// model/src/smooth_chain.cpp: the Catmull-Rom chain through points.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "survplan/system/error.hpp"
#include "survplan/model/smooth_chain.hpp"

namespace survplan {
namespace {

TEST(SmoothChain, ItIsAClosedG1ChainThroughThePoints) {
  const std::vector<Vec3> p{Vec3(0, 0, 5), Vec3(10, 0, 5), Vec3(10, 10, 5), Vec3(0, 10, 5)};
  const Path path = catmull_rom_tour(p, 1.0);
  ASSERT_EQ(path.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& c = std::get<CubicBezier>(path.segments[i]);
    const auto& next = std::get<CubicBezier>(path.segments[(i + 1) % 4]);
    EXPECT_EQ(c.b[0], p[i]);
    EXPECT_EQ(c.b[3], next.b[0]);
    const Vec3 out = c.b[3] - c.b[2], in = next.b[1] - next.b[0];
    EXPECT_NEAR(out.normalized().dot(in.normalized()), 1.0, 1e-12);  // one tangent direction at each point
  }
}

// Where the chain is born, what would poison everything after it is refused: a NaN, infinite or huge scale, a
// coordinate beyond the model's range (these made later steps spin), fewer than two distinct points.
TEST(SmoothChain, BadScalesAndCoordinatesAreRefused) {
  const std::vector<Vec3> p{Vec3(0, 0, 5), Vec3(10, 0, 5), Vec3(10, 10, 5)};
  for (const double scale : {std::nan(""), std::numeric_limits<double>::infinity(), 1e300, 0.0, -1.0, 3.5}) {
    EXPECT_THROW(catmull_rom_tour(p, scale), InputError) << scale;
  }
  EXPECT_NO_THROW(catmull_rom_tour(p, 3.0));
  for (const double x : {1e200, std::nan(""), -std::numeric_limits<double>::infinity()}) {
    std::vector<Vec3> q = p;
    q[1].x() = x;
    EXPECT_THROW(catmull_rom_tour(q, 1.0), InputError) << x;
  }
  EXPECT_THROW(catmull_rom_tour({Vec3(1, 1, 1), Vec3(1, 1, 1)}, 1.0), InputError);
}

}  // namespace
}  // namespace survplan
