# The sweep engine: experiment files, trial records and the results CSV, the process pool, resume, progress,
# summaries and OMPL logs. A library of its own, below the command line, so tests reach it directly.
add_library(survplan_sweep
  src/bounds_file.cpp
  src/experiment.cpp
  src/ompl_log.cpp
  src/process_pool.cpp
  src/progress.cpp
  src/results_file.cpp
  src/summary.cpp
  src/sweep.cpp
  src/trial_record.cpp
  src/trial_runner.cpp)
add_library(survplan::sweep ALIAS survplan_sweep)
set_target_properties(survplan_sweep PROPERTIES EXPORT_NAME sweep OUTPUT_NAME survplan_sweep)
target_include_directories(survplan_sweep PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(survplan_sweep PUBLIC survplan::core survplan::request survplan::registry survplan::team
  PRIVATE survplan::bounds fmt::fmt nlohmann_json::nlohmann_json $<BUILD_INTERFACE:survplan_warnings>)
target_compile_definitions(survplan_sweep PRIVATE SURVPLAN_VERSION="${PROJECT_VERSION}")
install(TARGETS survplan_sweep EXPORT survplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
