add_executable(survplan main.cpp solve.cpp generate.cpp evaluate.cpp verify.cpp chain.cpp)
target_link_libraries(survplan PRIVATE survplan::core survplan::solvers survplan::baselines CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json survplan_warnings)
target_compile_definitions(survplan PRIVATE SURVPLAN_VERSION="${PROJECT_VERSION}")
install(TARGETS survplan EXPORT survplanTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
