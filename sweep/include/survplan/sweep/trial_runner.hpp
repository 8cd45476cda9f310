#pragma once
// One trial in this process: the solver's one solve flow (which verifies what it returns), the row, and the kept
// files. Exceptions become a row with status "error".
#include <string>

#include "survplan/model/solution.hpp"
#include "survplan/model/team.hpp"
#include "survplan/sweep/experiment.hpp"
#include "survplan/sweep/trial_record.hpp"

namespace survplan::sweep {

/// The record's fields that come from the trial's definition, before it runs.
TrialRecord trial_record(const Experiment& experiment, const Trial& trial);

/// Where a kept solution goes, relative to the CSV's folder: <csv stem>-solutions/<config>/<instance>[_rho<r>]
/// _delta<d>_trial<k>.json. Its trajectory and sampled path go beside it (kept_files).
std::string kept_solution_name(const std::string& results_csv, const Trial& trial);
/// Where a traced trial's improvements go, relative to the CSV's folder: <csv stem>-traces/<config>/<instance>
/// [_rho<r>]_delta<d>_trial<k>.csv, columns experiment,instance,config,rho,delta,trial,seed,cpu_s,wall_s,tte_s,
/// length_m (results/README.md).
std::string trace_name(const std::string& results_csv, const Trial& trial);

/// The files written for a kept solution `solution.json`: `solution.trajectory.csv` (the common profile sampled
/// every kTrajectoryDt seconds) and `solution.path.csv` (kPathSamples points per segment): what plots read.
struct KeptFiles {
  std::string solution, trajectory, path;
};
KeptFiles kept_files(const std::string& solution_file);
/// Writes the trajectory and the sampled path of `solution` where `files` says (not the solution itself).
void write_kept_files(const Solution& solution, const KeptFiles& files);
/// The same for a team, each file with a leading `vehicle` column.
void write_kept_files(const TeamSolution& solution, const KeptFiles& files);
inline constexpr double kTrajectoryDt = 0.2;
inline constexpr int kTrajectoryDigits = 6;
inline constexpr int kPathSamples = 12;

/// Runs the trial. With `keep_as` (relative to `results_dir`) the solution, its trajectory and its sampled path are
/// written there and the row names the solution.
TrialRecord run_trial(const Experiment& experiment, const Trial& trial, const std::string& results_dir,
                      const std::string& keep_as, const std::string& trace_as = "");

/// This machine's name, and the project's version, as the rows record them.
std::string host_name();
std::string project_version();

}  // namespace survplan::sweep
