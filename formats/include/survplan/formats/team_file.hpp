#pragma once
// The team solution file, "survplan-solution/2" (one survplan-solution/1 route per vehicle), and a team's
// trajectory and path CSVs: the team counterpart of solution.hpp and trajectory.hpp.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "survplan/model/team.hpp"

namespace survplan {

inline constexpr const char* kTeamSolutionFormat = "survplan-solution/2";

nlohmann::ordered_json to_json(const TeamSolution& solution);
TeamSolution team_solution_from_json(const nlohmann::json& j, const std::string& source);
/// Reads "survplan-solution/2", or a "/1" file as a team of one vehicle.
TeamSolution read_team_solution(const std::string& file);
void write_team_solution(const TeamSolution& solution, const std::string& file);
/// The format field of a solution file ("survplan-solution/1" or "/2"), as read_* would see it.
std::string solution_format(const std::string& file);
/// Every vehicle's trajectory (the common profile sampled every dt seconds) in one CSV with a leading `vehicle`
/// column: vehicle,t,x,y,z,vx,vy,vz,ax,ay,az; a vehicle that stays at its depot has no rows. Written atomically.
std::string team_trajectory_csv(const TeamSolution& solution, double dt, int digits = 12);
void write_team_trajectory_csv(const TeamSolution& solution, double dt, const std::string& file, int digits = 12);
/// Every vehicle's path sampled as path_csv does, with a leading `vehicle` column: vehicle,segment,u,x,y,z.
void write_team_path_csv(const TeamSolution& solution, int per_segment, const std::string& file);

}  // namespace survplan
