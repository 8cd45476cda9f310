// model/src/energy.cpp: the battery energy of a trajectory.
#include <gtest/gtest.h>

#include <cmath>

#include "survplan/model/energy.hpp"
#include "survplan/system/error.hpp"
#include "survplan/model/velocity_profile.hpp"

namespace survplan {
namespace {

Path there_and_back(const Vec3& a, const Vec3& b) {
  Path p;
  p.segments.push_back(LineSegment{a, b});
  p.segments.push_back(LineSegment{b, a});
  return p;
}

// The model's hover and level-flight powers are the paper's (Zeng, Xu and Zhang 2019, Table I and Fig. 2):
// P0 = 79.86 W, Pi = 88.63 W, v0 = 4.03 m/s, hover 168.49 W; less than hover's power at cruise, more at 30 m/s.
TEST(Energy, ThePowerModelHasThePapersValues) {
  const PowerModel m;
  EXPECT_NEAR(m.blade_profile_power(), 79.86, 0.01);
  EXPECT_NEAR(m.induced_power(), 88.63, 0.01);
  EXPECT_NEAR(m.induced_velocity(), 4.03, 0.005);
  EXPECT_NEAR(m.level_power(0.0), 168.49, 0.02);
  EXPECT_LT(m.level_power(10.0), m.level_power(0.0));
  EXPECT_GT(m.level_power(30.0), m.level_power(0.0));
  // The speeds the paper reads off its power curve: least power (maximum endurance) at 10.2 m/s, least energy per
  // metre (maximum range) at 18.3 m/s; within 1 %.
  double endurance = 0.0, range = 0.0;
  for (double v = 0.01; v < 40.0; v += 0.001) {
    if (m.level_power(v) < m.level_power(endurance)) endurance = v;
    if (range == 0.0 || m.level_power(v) / v < m.level_power(range) / range) range = v;
  }
  EXPECT_NEAR(endurance, 10.2, 0.102);
  EXPECT_NEAR(range, 18.3, 0.183);
  // The induced term written without cancellation: at 100 m/s it still falls as v0^2 / V.
  const double v = 100.0, v0 = m.induced_velocity();
  const double induced = m.level_power(v) - m.blade_profile_power() * (1.0 + 3.0 * v * v / (m.tip_speed() * m.tip_speed())) -
                         0.5 * m.fuselage_drag * m.air_density * m.solidity * m.rotor_area_m2 * v * v * v;
  EXPECT_NEAR(induced, m.induced_power() * v0 / v, 1e-3 * m.induced_power() * v0 / v);
}

// 40 m out and back along a line: accelerate at a to v, cruise, brake, each way. The energy is the integral of
// P over that speed profile, computed here from the closed form of the speed by a fine midpoint rule.
TEST(Energy, AStraightFlightIsTheIntegralOfItsSpeedProfile) {
  const VehicleLimits l{};
  const PowerModel m;
  const Path p = there_and_back(Vec3(0, 0, 5), Vec3(40, 0, 5));
  const Trajectory t = VelocityProfiler(l).trajectory(p);
  const double ramp = l.v_horiz / l.a_horiz, cruise = 40.0 / l.v_horiz - ramp, leg = 2.0 * ramp + cruise;
  ASSERT_NEAR(t.duration(), 2.0 * leg, 1e-3);  // the profile's samples: 21.00024 s against 21 s
  const auto speed = [&](double s) {  // within one leg
    return s < ramp ? l.a_horiz * s : s < ramp + cruise ? l.v_horiz : l.a_horiz * (leg - s);
  };
  double exact = 0.0;
  const int steps = 200000;
  for (int i = 0; i < steps; ++i) exact += m.level_power(speed((i + 0.5) * leg / steps)) * leg / steps;
  exact *= 2.0;
  EXPECT_NEAR(trajectory_energy_j(t, m), exact, 1e-4 * exact);
  EXPECT_NEAR(path_energy_wh(p, l, m), exact / 3600.0, 1e-4 * exact / 3600.0);
  // A finer step changes nothing that matters.
  EXPECT_NEAR(trajectory_energy_j(t, m, 0.005), trajectory_energy_j(t, m), 1e-5 * exact);
  // From its states sampled every 0.1 s (what a trajectory CSV holds) by the trapezoidal rule.
  EXPECT_NEAR(states_energy_j(t.sample(0.1), m), exact, 1e-3 * exact);
  std::vector<TrajectoryState> backwards = t.sample(1.0);
  std::swap(backwards[3], backwards[4]);
  EXPECT_THROW(states_energy_j(backwards, m), InputError);
}

// Straight up h and back down: hovering power throughout, and W h for the climb, none back on the way down.
TEST(Energy, ClimbingCostsTheWeightTimesTheHeight) {
  const VehicleLimits l{};
  const PowerModel m;
  const double h = 6.0;
  const Trajectory t = VelocityProfiler(l).trajectory(there_and_back(Vec3(0, 0, 5), Vec3(0, 0, 5 + h)));
  const double exact = m.level_power(0.0) * t.duration() + m.weight_n * h;
  EXPECT_NEAR(trajectory_energy_j(t, m), exact, 1e-5 * exact);  // 4e-6 off: Simpson across the stop at the top
}

TEST(Energy, BadParametersAreRefusedByName) {
  PowerModel m;
  m.rotor_area_m2 = 0.0;
  const Trajectory t = VelocityProfiler(VehicleLimits{}).trajectory(there_and_back(Vec3(0, 0, 5), Vec3(4, 0, 5)));
  try {
    trajectory_energy_j(t, m);
    FAIL() << "a rotor of no area was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rotor_area_m2"), std::string::npos) << e.what();
  }
  m = PowerModel{};
  m.induced_correction = std::nan("");
  EXPECT_THROW(m.validate(), InputError);
  EXPECT_THROW(trajectory_energy_j(t, PowerModel{}, 0.0), InputError);
}

}  // namespace
}  // namespace survplan
