#pragma once
// Vehicle limits of a multi-rotor UAV (paper Sec. II-A): horizontal and vertical speed and acceleration.
#include <string>

namespace survplan {

struct VehicleLimits {
  double v_horiz = 5.0;  ///< maximal horizontal speed [m/s]
  double a_horiz = 2.0;  ///< maximal horizontal acceleration [m/s^2]
  double v_vert = 1.0;   ///< maximal vertical speed [m/s]
  double a_vert = 1.0;   ///< maximal vertical acceleration [m/s^2]

  /// The range every limit must lie in [m/s, m/s^2].
  static constexpr double kMinLimit = 1e-6, kMaxLimit = 1e6;
  /// Throws InputError naming the first value that is not finite and positive, or outside [kMinLimit, kMaxLimit].
  void validate() const;
  /// Parses "vh,ah,vv,av" (four numbers separated by commas) and validates it.
  static VehicleLimits parse(const std::string& text);
};

}  // namespace survplan
