# The `survplan` command: one thin file per subcommand over the libraries.
add_executable(survplan main.cpp checks.cpp paths.cpp solve.cpp generate.cpp evaluate.cpp export.cpp verify.cpp chain.cpp sweep.cpp bound.cpp refine.cpp)
target_link_libraries(survplan PRIVATE survplan::sweep survplan::request survplan::registry survplan::team survplan::bounds survplan::core survplan::baselines
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json survplan_warnings)
target_compile_definitions(survplan PRIVATE SURVPLAN_VERSION="${PROJECT_VERSION}")
install(TARGETS survplan EXPORT survplanTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
