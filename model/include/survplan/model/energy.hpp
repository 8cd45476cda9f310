#pragma once
// The battery energy of a trajectory (docs/energy.md): the rotary-wing propulsion power model of Zeng, Xu and Zhang,
// "Energy Minimization for Wireless Communication With Rotary-Wing UAV", IEEE Trans. Wireless Communications
// 18(4), 2019, eq. (12), as a function of the horizontal speed V, plus the work of climbing:
//   P(V) = P0 (1 + 3 V^2 / U_tip^2) + Pi (sqrt(1 + V^4 / (4 v0^4)) - V^2 / (2 v0^2))^(1/2) + d0 rho s A V^3 / 2,
//   P0 = delta / 8 rho s A Omega^3 R^3 (blade profile, hover), Pi = (1 + k) W^(3/2) / sqrt(2 rho A) (induced, hover),
//   v0 = sqrt(W / (2 rho A)) (the rotor's mean induced velocity in hover), U_tip = Omega R;
// climbing at v_z > 0 costs W v_z more, descending recovers nothing. The trajectory starts and ends at rest, so its
// kinetic energy nets to zero.
#include <string>
#include <vector>

#include "survplan/model/limits.hpp"
#include "survplan/model/solution.hpp"
#include "survplan/model/trajectory.hpp"

namespace survplan {

/// The model's parameters, the paper's Table I by default (a 2 kg quadrotor-sized craft).
struct PowerModel {
  double weight_n = 20.0;          ///< W, the aircraft's weight [N]
  double air_density = 1.225;      ///< rho [kg/m^3]
  double rotor_radius_m = 0.4;     ///< R [m]
  double rotor_area_m2 = 0.503;    ///< A = pi R^2 [m^2]
  double blade_speed = 300.0;      ///< Omega, the blades' angular velocity [rad/s]
  double solidity = 0.05;          ///< s, the rotor solidity
  double profile_drag = 0.012;     ///< delta, the blades' profile drag coefficient
  double induced_correction = 0.1; ///< k, the incremental correction to induced power
  double fuselage_drag = 0.6;      ///< d0, the fuselage drag ratio
  /// Throws InputError naming the first parameter that is not finite and positive (k may be 0).
  void validate() const;

  double tip_speed() const { return blade_speed * rotor_radius_m; }
  double blade_profile_power() const;  ///< P0 [W]
  double induced_power() const;        ///< Pi [W]
  double induced_velocity() const;     ///< v0 [m/s]
  /// P(V) of level flight at horizontal speed V [W], eq. (12).
  double level_power(double speed) const;
};

/// The energy of flying `trajectory` [J]: P(|v_xy|) plus W max(0, v_z), integrated by composite Simpson's rule over
/// steps of at most `step_s` (within 1e-5 relative of a 10x finer step on a straight flight: the speed's kinks), and
/// of at most kMaxEnergySteps steps: a flight longer than 10^4 s gets longer steps (issue #35, finding 7: a 10^5-s
/// tour took 2.5·10^6 evaluations, 0.3 s).
inline constexpr double kMaxEnergySteps = 2e5;
double trajectory_energy_j(const Trajectory& trajectory, const PowerModel& model = {}, double step_s = 0.05);

/// The same from states sampled in time (a trajectory CSV, a flight log): the trapezoidal rule over the rows [J].
/// Throws InputError if a row's time is before the previous row's.
double states_energy_j(const std::vector<TrajectoryState>& states, const PowerModel& model = {});

inline double joules_to_wh(double j) { return j / 3600.0; }

/// The energy of flying `path` as the common profile times it under `limits` [Wh].
double path_energy_wh(const Path& path, const VehicleLimits& limits, const PowerModel& model = {});

/// A solution's energy: the one it carries, else its path's under its limits [Wh].
double solution_energy_wh(const Solution& solution);

}  // namespace survplan
