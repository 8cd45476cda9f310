# The registry of every method by name: above both method folders, so neither depends on the other; and `refine`,
# any of them followed by the time-optimal reference of bounds/.
add_library(survplan_registry src/registry.cpp src/refined_solver.cpp)
add_library(survplan::registry ALIAS survplan_registry)
set_target_properties(survplan_registry PROPERTIES EXPORT_NAME registry OUTPUT_NAME survplan_registry)
target_include_directories(survplan_registry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(survplan_registry PUBLIC survplan::solver_api PRIVATE survplan::solvers survplan::baselines survplan::bounds
  fmt::fmt $<BUILD_INTERFACE:survplan_warnings>)
install(TARGETS survplan_registry EXPORT survplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
