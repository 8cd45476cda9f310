#include <gtest/gtest.h>

#include "survplan/baselines/flight_sketch.hpp"
#include "survplan/baselines/ordered_tour.hpp"

namespace survplan {
namespace {

Problem square(double delta) {
  Problem p;
  for (const Vec3& c : {Vec3(0, 0, 5), Vec3(20, 0, 5), Vec3(20, 20, 5), Vec3(0, 20, 5)}) p.instance.locations.push_back({c, {}});
  p.delta = delta;
  return p;
}

TEST(FlightSketch, FliesTheShortestPolygonOfTheOrderThroughItsWaypoints) {
  const Problem p = square(3.0);
  const std::vector<std::size_t> order{0, 2, 1, 3};  // a crossed order: the sketch keeps it
  const auto s = flight_sketch(p, order);
  ASSERT_TRUE(s);
  ASSERT_EQ(s->waypoints.size(), order.size());
  std::vector<Ball> balls;
  for (const auto r : order) balls.push_back({p.instance.locations[r].position, p.radius(r)});
  const OrderedTour shortest = shortest_ordered_tour(balls);
  EXPECT_NEAR(closed_polygon_length(s->waypoints), shortest.length, 1e-6);
  for (std::size_t k = 0; k < order.size(); ++k) {
    EXPECT_LE((s->waypoints[k] - p.instance.locations[order[k]].position).norm(), p.inner_radius(order[k]));
    EXPECT_LT(s->path.closest_point(s->waypoints[k]).closest.distance, 1e-9) << k;  // the chain passes through it
  }
  EXPECT_EQ(s->path.segments.size(), order.size());
  EXPECT_GE(s->path.length(), shortest.length - 1e-6);  // a curve through the vertices is no shorter
}

TEST(FlightSketch, IsNoneWhenEveryBallHoldsTheDepot) {
  EXPECT_FALSE(flight_sketch(square(30.0), {0, 1, 2, 3}));
  EXPECT_TRUE(flight_sketch(square(10.0), {0, 1, 2, 3}));
}

}  // namespace
}  // namespace survplan
