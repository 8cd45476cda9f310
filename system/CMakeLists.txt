# The system floor, below the model and knowing nothing of it: errors, checked numbers, atomic files and the
# deadline (survplan::system), and the child processes of the external solver with their guard, the
# survplan-guard program (survplan::processes), apart so that only what runs a program links them.
survplan_library(system
  SOURCES src/files.cpp src/numbers.cpp
  PRIVATE fmt::fmt)
survplan_floor_options(survplan_system)

# The parent and subreaper of every external program (src/guard.cpp): standalone, single-threaded, no library.
add_executable(survplan-guard src/guard.cpp)
target_link_libraries(survplan-guard PRIVATE survplan_warnings)
target_compile_features(survplan-guard PRIVATE cxx_std_20)
install(TARGETS survplan-guard RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

survplan_library(processes
  SOURCES src/child_process.cpp
  PUBLIC survplan::system
  PRIVATE fmt::fmt ${CMAKE_DL_LIBS})
survplan_floor_options(survplan_processes)
# Where child_process.cpp looks for survplan-guard after $SURVPLAN_GUARD and beside the running program; built
# first, since the external solver cannot run without it.
target_compile_definitions(survplan_processes PRIVATE SURVPLAN_GUARD_BUILT="$<TARGET_FILE:survplan-guard>"
  SURVPLAN_GUARD_INSTALLED="${CMAKE_INSTALL_FULL_BINDIR}/survplan-guard")
add_dependencies(survplan_processes survplan-guard)
