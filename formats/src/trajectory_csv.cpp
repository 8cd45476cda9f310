#include "survplan/formats/trajectory_csv.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "survplan/system/error.hpp"
#include "survplan/system/files.hpp"
#include "survplan/model/input_limits.hpp"
#include "survplan/system/numbers.hpp"

namespace survplan {

namespace {
// The states as CSV rows under `header`: t, then position, velocity and acceleration, each through `axes`.
template <class Axes>
std::string states_csv(const std::vector<TrajectoryState>& states, const char* header, const Axes& axes, int digits) {
  std::string out = header;
  for (const auto& s : states) {
    fmt::format_to(std::back_inserter(out), "{:.{}g}", s.t, digits);
    for (const Vec3* v : {&s.position, &s.velocity, &s.acceleration}) {
      const Vec3 w = axes(*v);
      for (int c = 0; c < 3; ++c) fmt::format_to(std::back_inserter(out), ",{:.{}g}", w[c], digits);
    }
    out += '\n';
  }
  return out;
}
}  // namespace

std::string trajectory_csv(const std::vector<TrajectoryState>& states, int digits) {
  return states_csv(states, "t,x,y,z,vx,vy,vz,ax,ay,az\n", [](const Vec3& v) { return v; }, digits);
}

void write_trajectory_csv(const std::vector<TrajectoryState>& states, const std::string& file, int digits) {
  write_file_atomically(file, trajectory_csv(states, digits));
}

SetpointFrame parse_setpoint_frame(const std::string& name) {
  if (name == "enu") return SetpointFrame::enu;
  if (name == "ned") return SetpointFrame::ned;
  throw InputError(fmt::format("unknown setpoint frame '{}' (enu or ned)", name));
}

Vec3 in_frame(const Vec3& v, SetpointFrame frame) {
  return frame == SetpointFrame::enu ? v : Vec3(v.y(), v.x(), -v.z());
}

std::string setpoint_csv(const Trajectory& trajectory, double rate_hz, SetpointFrame frame, int digits) {
  if (!(rate_hz >= 0.1 && rate_hz <= 1000.0))
    throw InputError(fmt::format("the setpoint rate must lie within [0.1, 1000] Hz, got {}", rate_hz));
  const char* header = frame == SetpointFrame::enu
                           ? "t,east,north,up,v_east,v_north,v_up,a_east,a_north,a_up\n"
                           : "t,north,east,down,v_north,v_east,v_down,a_north,a_east,a_down\n";
  std::vector<TrajectoryState> states = trajectory.sample(1.0 / rate_hz);
  // The last row holds the vehicle at rest at the depot: no velocity, and no braking acceleration left to command.
  if (!states.empty()) states.back().velocity = states.back().acceleration = Vec3::Zero();
  // + 0.0 turns a negative zero (a down axis at rest) into 0.
  return states_csv(states, header, [&](const Vec3& v) { return Vec3(in_frame(v, frame) + Vec3::Zero()); }, digits);
}

std::vector<TrajectoryState> read_trajectory_csv(const std::string& file) {
  std::istringstream in(read_text_file(file, "the trajectory file"));
  std::string line;
  if (!std::getline(in, line)) throw InputError(fmt::format("{}: empty trajectory file", file));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "t,x,y,z,vx,vy,vz,ax,ay,az") {
    throw InputError(fmt::format("{}:1: expected the header t,x,y,z,vx,vy,vz,ax,ay,az", file));
  }
  static constexpr const char* columns[] = {"t", "x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az"};
  std::vector<TrajectoryState> states;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    double v[10];
    std::stringstream row(line);
    std::string cell;
    int c = 0;
    while (std::getline(row, cell, ',')) {
      if (c >= 10) throw InputError(fmt::format("{}:{}: more than 10 columns", file, number));
      try {
        v[c] = parse_number(cell, "");
      } catch (const InputError&) {
        throw InputError(fmt::format("{}:{}: column {} is not a finite number: '{}'", file, number, columns[c], cell));
      }
      ++c;
    }
    if (c != 10) throw InputError(fmt::format("{}:{}: expected 10 columns, found {}", file, number, c));
    if (!states.empty() && !(v[0] > states.back().t)) {
      throw InputError(fmt::format("{}:{}: time {} does not increase", file, number, v[0]));
    }
    states.push_back({v[0], {v[1], v[2], v[3]}, {v[4], v[5], v[6]}, {v[7], v[8], v[9]}});
  }
  if (states.size() < 3) throw InputError(fmt::format("{}: a trajectory needs at least 3 rows", file));
  return states;
}

}  // namespace survplan
