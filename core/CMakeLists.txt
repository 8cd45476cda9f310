add_library(survplan_core
  src/bezier.cpp
  src/child_process.cpp
  src/files.cpp
  src/instance.cpp
  src/instance_generator.cpp
  src/json_fields.cpp
  src/limits.cpp
  src/numbers.cpp
  src/path.cpp
  src/segment.cpp
  src/smooth_chain.cpp
  src/solution.cpp
  src/team.cpp
  src/team_file.cpp
  src/team_verification.cpp
  src/trajectory.cpp
  profile/instruction_sets.cpp
  profile/passes.cpp
  profile/sampling.cpp
  profile/velocity_profiler.cpp
  src/verification.cpp)
add_library(survplan::core ALIAS survplan_core)
set_target_properties(survplan_core PROPERTIES EXPORT_NAME core OUTPUT_NAME survplan_core)
target_compile_features(survplan_core PUBLIC cxx_std_20)
# sqrt never needs errno and nothing reads the floating-point exception flags: without them the compiler can
# vectorise the sample loops and the lanes' selects.
# No contraction into FMA, which the batched engine's AVX-512 build could use: it must match the one-path bits.
target_compile_options(survplan_core PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
target_include_directories(survplan_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(survplan_core PUBLIC Eigen3::Eigen PRIVATE fmt::fmt nlohmann_json::nlohmann_json
  $<BUILD_INTERFACE:survplan_warnings>)

install(TARGETS survplan_core EXPORT survplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
