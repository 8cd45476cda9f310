# The model every method shares; core/profile/ is the velocity profile, a file per stage (docs/architecture.md).
survplan_library(core
  SOURCES src/bezier.cpp src/child_process.cpp src/energy.cpp src/files.cpp src/geo_instance.cpp src/geodesy.cpp src/geoid.cpp src/instance.cpp src/mission_export.cpp src/mission_replay.cpp src/instance_generator.cpp
          src/json_fields.cpp src/limits.cpp src/numbers.cpp src/path.cpp src/polyline_index.cpp src/segment.cpp src/smooth_chain.cpp
          src/solution.cpp src/team.cpp src/team_file.cpp src/team_verification.cpp src/trajectory.cpp
          src/verification.cpp
          profile/instruction_sets.cpp profile/passes.cpp profile/sampling.cpp profile/velocity_profiler.cpp
  PUBLIC Eigen3::Eigen
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json ${GEOGRAPHICLIB_LIBRARY})
target_compile_features(survplan_core PUBLIC cxx_std_20)
# sqrt never needs errno and nothing reads the floating-point exception flags: without them the compiler can
# vectorise the sample loops and their selects. No contraction into FMA, which the profile's AVX-512 loops could
# use: every instruction set must give the baseline's bits.
target_compile_options(survplan_core PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
target_include_directories(survplan_core SYSTEM PRIVATE ${GEOGRAPHICLIB_INCLUDE_DIR})
# Where child_process.cpp looks for survplan-guard (app/guard.cpp) after $SURVPLAN_GUARD and beside the running
# program; built first, since the external solver cannot run without it.
target_compile_definitions(survplan_core PRIVATE SURVPLAN_GUARD_BUILT="$<TARGET_FILE:survplan-guard>"
  SURVPLAN_GUARD_INSTALLED="${CMAKE_INSTALL_FULL_BINDIR}/survplan-guard")
target_link_libraries(survplan_core PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(survplan_core survplan-guard)
