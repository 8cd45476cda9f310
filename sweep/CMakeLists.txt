# The sweep engine: experiment files, trial records and the results CSV, the process pool, resume, progress,
# summaries and OMPL logs. A library of its own, below the command line, so tests reach it directly.
survplan_library(sweep
  SOURCES src/bounds_file.cpp src/experiment.cpp src/ompl_log.cpp src/process_pool.cpp src/progress.cpp
          src/results_file.cpp src/statistics.cpp src/summary.cpp src/sweep.cpp src/trial_record.cpp src/trial_runner.cpp
  PUBLIC survplan::model survplan::formats survplan::request survplan::registry survplan::team
  PRIVATE survplan::bounds survplan::processes fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(survplan_sweep PRIVATE SURVPLAN_VERSION="${PROJECT_VERSION}")
