#pragma once
// The paper's travel time model of a Dubins tour (Sec. IV) in closed form: arcs flown at most at
// v = sqrt(rho a_horiz), straight segments accelerating up to v_horiz and braking before the next arc, at rest at
// the ends. On an arc the speed changes within what the radial acceleration leaves (a_tan^2 + (v^2/rho)^2 <=
// a_horiz^2, eq. 9), which integrates exactly: v^2 = a rho sin(phi) with d phi / ds = 2 / rho.
#include "survplan/model/limits.hpp"
#include "survplan/model/path.hpp"

namespace survplan {

/// TTE of a planar path of lines and arcs with G1 joints. Throws InputError for a Bézier segment or a climb.
/// The independent check of the common profile on Dubins tours.
double dubins_travel_time(const Path& path, const VehicleLimits& limits);

}  // namespace survplan
