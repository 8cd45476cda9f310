#pragma once
// A team's evaluation with the common profile and its verification (docs/team.md): the team counterpart of
// verification.hpp.
#include "survplan/model/team.hpp"
#include "survplan/model/verification.hpp"

namespace survplan {

/// Times every vehicle's path with the common profile and sets each tte_s and length_m, the mission's tte_s and
/// total_tte_s. Throws InputError when a TTE or length is not finite.
void evaluate_team(TeamSolution& solution);

/// Every vehicle's path and trajectory as verify() checks a single vehicle (against its depot and the locations of
/// its sequence), and that every location is within its radius of some vehicle's path; violations of vehicle k
/// start with "vehicle k: ".
VerificationReport verify_team(const TeamProblem& problem, const TeamSolution& solution, double dt = 0.01);

}  // namespace survplan
