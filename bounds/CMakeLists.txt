# Certified lower bounds (the close-enough TSP by branch-and-bound, the travel time bound) and the time-optimal
# reference for a given order (refine): docs/bounds.md.
add_library(survplan_bounds src/cetsp_bound.cpp src/tte_bound.cpp src/problem_bounds.cpp src/refine.cpp)
add_library(survplan::bounds ALIAS survplan_bounds)
set_target_properties(survplan_bounds PROPERTIES EXPORT_NAME bounds OUTPUT_NAME survplan_bounds)
target_include_directories(survplan_bounds PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(survplan_bounds SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
target_link_libraries(survplan_bounds PUBLIC survplan::core PRIVATE survplan::baselines fmt::fmt ${GLPK_LIBRARY}
  $<BUILD_INTERFACE:survplan_warnings>)
install(TARGETS survplan_bounds EXPORT survplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
