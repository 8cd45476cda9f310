#include "survplan/model/energy.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "survplan/system/error.hpp"
#include "survplan/model/velocity_profile.hpp"

namespace survplan {

void PowerModel::validate() const {
  const std::pair<const char*, double> positive[] = {
      {"weight_n", weight_n},         {"air_density", air_density}, {"rotor_radius_m", rotor_radius_m},
      {"rotor_area_m2", rotor_area_m2}, {"blade_speed", blade_speed}, {"solidity", solidity},
      {"profile_drag", profile_drag}, {"fuselage_drag", fuselage_drag}};
  for (const auto& [name, value] : positive)
    if (!std::isfinite(value) || value <= 0.0)
      throw InputError(fmt::format("power model: {} must be finite and positive, got {}", name, value));
  if (!std::isfinite(induced_correction) || induced_correction < 0.0)
    throw InputError(fmt::format("power model: induced_correction must be finite and at least 0, got {}",
                                 induced_correction));
}

double PowerModel::blade_profile_power() const {
  return profile_drag / 8.0 * air_density * solidity * rotor_area_m2 * std::pow(blade_speed * rotor_radius_m, 3.0);
}

double PowerModel::induced_power() const {
  return (1.0 + induced_correction) * std::pow(weight_n, 1.5) / std::sqrt(2.0 * air_density * rotor_area_m2);
}

double PowerModel::induced_velocity() const { return std::sqrt(weight_n / (2.0 * air_density * rotor_area_m2)); }

double PowerModel::level_power(double speed) const {
  const double v2 = speed * speed, u = tip_speed(), v0 = induced_velocity();
  const double q = v2 / (2.0 * v0 * v0);
  // sqrt(1 + q^2) - q, written as 1 / (sqrt(1 + q^2) + q) so that it keeps its digits at high speed.
  const double induced = 1.0 / (std::sqrt(1.0 + q * q) + q);
  return blade_profile_power() * (1.0 + 3.0 * v2 / (u * u)) + induced_power() * std::sqrt(induced) +
         0.5 * fuselage_drag * air_density * solidity * rotor_area_m2 * v2 * speed;
}

namespace {
// P(|v_xy|) plus the work of climbing, W max(0, v_z) [W].
double flight_power(const PowerModel& model, const Vec3& velocity) {
  return model.level_power(std::hypot(velocity.x(), velocity.y())) + model.weight_n * std::max(0.0, velocity.z());
}
}  // namespace

double trajectory_energy_j(const Trajectory& trajectory, const PowerModel& model, double step_s) {
  model.validate();
  if (!(step_s > 0.0)) throw InputError(fmt::format("energy: the integration step must be positive, got {}", step_s));
  const auto power = [&](double t) { return flight_power(model, trajectory.at_time(t).velocity); };
  // Composite Simpson over the whole flight: the integrand is continuous (the speed is), and a tour's knots can be
  // far denser than the step (10^6 of them on a cusp-ridden 500-location tour), so the step does not follow them.
  const double duration = trajectory.duration();
  if (!(duration > 0.0)) return 0.0;
  if (!std::isfinite(duration))  // the step count below must be a whole number
    throw InputError(fmt::format("energy: a flight of {} s at steps of {} s is beyond what is integrated", duration,
                                 step_s));
  step_s = std::max(step_s, duration / kMaxEnergySteps);
  const auto steps = static_cast<std::size_t>(std::ceil(duration / step_s));
  const std::size_t n = 2 * std::max<std::size_t>(1, (steps + 1) / 2);
  const double h = duration / static_cast<double>(n);
  double sum = power(0.0) + power(duration);
  for (std::size_t i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * power(static_cast<double>(i) * h);
  const double energy = sum * h / 3.0;
  return energy;
}

double states_energy_j(const std::vector<TrajectoryState>& states, const PowerModel& model) {
  model.validate();
  const auto power = [&](const TrajectoryState& s) { return flight_power(model, s.velocity); };
  double energy = 0.0;
  for (std::size_t i = 1; i < states.size(); ++i) {
    const double dt = states[i].t - states[i - 1].t;
    if (!(dt >= 0.0))
      throw InputError(fmt::format("energy: the states' times must not decrease, but row {} is at {} s after {} s", i + 1,
                                   states[i].t, states[i - 1].t));
    energy += 0.5 * dt * (power(states[i - 1]) + power(states[i]));
  }
  return energy;
}

double path_energy_wh(const Path& path, const VehicleLimits& limits, const PowerModel& model) {
  if (path.empty()) return 0.0;
  return joules_to_wh(trajectory_energy_j(VelocityProfiler(limits).trajectory(path), model));
}

double solution_energy_wh(const Solution& s) {
  return s.energy_wh ? *s.energy_wh : path_energy_wh(s.path, s.limits);
}

}  // namespace survplan
