# The `survplan` command: one thin file per subcommand over the libraries.
add_executable(survplan main.cpp checks.cpp paths.cpp solve.cpp generate.cpp evaluate.cpp export.cpp verify.cpp chain.cpp sweep.cpp bound.cpp refine.cpp replay.cpp)
target_link_libraries(survplan PRIVATE survplan::sweep survplan::request survplan::registry survplan::team survplan::bounds survplan::flight survplan::field survplan::formats survplan::geodesy survplan::model
  survplan::processes survplan::baselines
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json survplan_warnings)
target_compile_definitions(survplan PRIVATE SURVPLAN_VERSION="${PROJECT_VERSION}")
install(TARGETS survplan EXPORT survplanTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Every subcommand's file parses its flags with CLI11 (header-only, its App compiled again in each file): built as
# two unity files, one per core, that compile it twice instead of 13 times (docs/performance.md, the CI row).
set_target_properties(survplan PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
