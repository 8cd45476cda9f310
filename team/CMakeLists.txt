# Teams of vehicles: any single-vehicle method on a partition of the locations, or a method that plans the whole
# team itself (Solver::plan_team); it never names a method (docs/team.md).
add_library(survplan_team src/team_solver.cpp)
add_library(survplan::team ALIAS survplan_team)
set_target_properties(survplan_team PROPERTIES EXPORT_NAME team OUTPUT_NAME survplan_team)
target_include_directories(survplan_team PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(survplan_team PUBLIC survplan::core survplan::solver_api PRIVATE survplan::baselines fmt::fmt
  $<BUILD_INTERFACE:survplan_warnings>)
install(TARGETS survplan_team EXPORT survplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
