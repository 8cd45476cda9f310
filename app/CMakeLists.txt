# The experiment runner as a library of its own, so the tests reach it without the command line.
add_library(survplan_sweep STATIC experiment.cpp results_table.cpp sweep_runner.cpp summary.cpp ompl_log.cpp)
target_include_directories(survplan_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(survplan_sweep PUBLIC survplan::core survplan::solvers fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE survplan_warnings)
target_compile_definitions(survplan_sweep PRIVATE SURVPLAN_VERSION="${PROJECT_VERSION}")

add_executable(survplan main.cpp solve.cpp generate.cpp evaluate.cpp verify.cpp chain.cpp sweep.cpp)
target_link_libraries(survplan PRIVATE survplan_sweep survplan::core survplan::solvers survplan::baselines
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json survplan_warnings)
target_compile_definitions(survplan PRIVATE SURVPLAN_VERSION="${PROJECT_VERSION}")
install(TARGETS survplan EXPORT survplanTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
