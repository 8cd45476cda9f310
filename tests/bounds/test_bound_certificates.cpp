// The certified cores against flights they did not make (issue #35, finding 12), in the spirit of ruckig's
// randomised tests: many random tiny problems (2D and 3D, random limits and radii), random visiting orders, and
// random flights of each order (straight legs through random points of the balls, flown stop-and-go, and the same
// through refine), every one verified; no flight may be faster than its order's bound, nor than the bound over all
// orders. None of the bounds is given the flight's time: they return at most a known value, which would make the
// checks hold by construction.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "survplan/baselines/stop_and_go.hpp"
#include "survplan/bounds/flight_time_bound.hpp"
#include "survplan/bounds/order_time_bound.hpp"
#include "survplan/bounds/problem_bounds.hpp"
#include "survplan/flight/refine.hpp"
#include "survplan/model/velocity_profile.hpp"
#include "survplan/model/verification.hpp"

namespace survplan {
namespace {

struct Flight {
  std::vector<std::size_t> order;
  double tte_s = 0.0;
};

// A verified flight of `order` through a random point of each ball (the depot's own point where it has no radius).
std::optional<Flight> random_flight(const Problem& p, const std::vector<std::size_t>& order, std::mt19937_64& rng,
                                    bool refined) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vec3> at;
  for (const std::size_t row : order) {
    Vec3 d(unit(rng), unit(rng), p.instance.locations[row].position.z() != p.instance.locations[0].position.z() ? unit(rng) : 0.0);
    if (d.norm() > 1.0) d.normalize();
    at.push_back(p.into_neighbourhood(row, p.instance.locations[row].position + p.radius(row) * d));
  }
  double length = 0.0;
  for (std::size_t k = 0; k < at.size(); ++k) length += (at[(k + 1) % at.size()] - at[k]).norm();
  const Plan plan = polygon_plan(p, NeighbourhoodPolygon{order, at, length});
  if (plan.path.empty()) return std::nullopt;
  Solution s;
  s.limits = p.limits, s.delta = p.delta;
  s.sequence = plan.sequence, s.waypoints = plan.waypoints, s.path = plan.path;
  s.tte_s = VelocityProfiler(p.limits).travel_time(s.path), s.length_m = s.path.length();
  if (refined) {
    const RefineResult r = refine(p, s, {0.3, 1e-3, 2, {}});
    if (r.improved) s = r.solution;
  }
  if (!verify(p, s).ok()) return std::nullopt;
  return Flight{s.sequence, s.tte_s};
}

TEST(BoundCertificates, NoRandomFlightBeatsItsOrdersBoundNorTheBoundOverAllOrders) {
  std::mt19937_64 rng(35);
  std::uniform_real_distribution<double> u(0.0, 1.0);
#ifdef SURVPLAN_SANITIZED
  const int cases = 6;  // the same code paths, fewer problems
#else
  const int cases = 16;
#endif
  int flights = 0;
  for (int c = 0; c < cases; ++c) {
    const VehicleLimits limits{2.0 + 6.0 * u(rng), 1.0 + 3.0 * u(rng), 0.5 + 2.5 * u(rng), 0.5 + 1.5 * u(rng)};
    const bool in_3d = c % 2 == 1;
    const int n = 3 + c % 2;
    Instance inst;
    for (int i = 0; i < n; ++i)
      inst.locations.push_back({Vec3(40.0 * u(rng), 30.0 * u(rng), in_3d ? 5.0 + 8.0 * u(rng) : 5.0), std::nullopt});
    const Problem p{inst, 2.5 * u(rng), limits};
    FlightTimeBoundOptions all;
    all.samples = 2, all.node_seconds = 0.2;
    all.deadline = Deadline::after(0.3);
    const double over_all_orders = flight_time_bound(p, all).lower_s;
    std::vector<std::size_t> rest(inst.size() - 1);
    std::iota(rest.begin(), rest.end(), 1);
    for (int k = 0; k < 2; ++k) {
      std::shuffle(rest.begin(), rest.end(), rng);
      std::vector<std::size_t> order{0};
      order.insert(order.end(), rest.begin(), rest.end());
      OrderTimeBoundOptions o;
      o.samples = 2, o.max_rounds = 12;
      o.deadline = Deadline::after(0.25);  // a bound whenever it stops
      const OrderTimeBound b = order_time_bound(p, order, o);
      EXPECT_GT(b.lower_s, 0.0);
      EXPECT_GT(b.lps, 0u);
      for (const bool refined : {false, true}) {
        const auto f = random_flight(p, order, rng, refined);
        if (!f) continue;
        ++flights;
        EXPECT_LE(b.lower_s, f->tte_s * (1.0 + 1e-9)) << "case " << c << " order " << k << (refined ? " refined" : "");
        EXPECT_LE(over_all_orders, f->tte_s * (1.0 + 1e-9)) << "case " << c << " over all orders";
      }
    }
  }
  EXPECT_GE(flights, 2 * cases);
}

}  // namespace
}  // namespace survplan
