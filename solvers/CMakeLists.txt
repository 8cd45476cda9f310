# The solver interface (typed parameters, the one solve flow, results) every method implements.
add_library(survplan_solver_api src/solver.cpp)
add_library(survplan::solver_api ALIAS survplan_solver_api)
set_target_properties(survplan_solver_api PROPERTIES EXPORT_NAME solver_api OUTPUT_NAME survplan_solver_api)
target_include_directories(survplan_solver_api PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(survplan_solver_api PUBLIC survplan::core Threads::Threads PRIVATE fmt::fmt nlohmann_json::nlohmann_json
  $<BUILD_INTERFACE:survplan_warnings>)

# SOM-Bezier, and the external solver (a program in any language): the interface and the core only (no OMPL, no
# GLPK).
add_library(survplan_solvers src/som_bezier.cpp src/external.cpp)
add_library(survplan::solvers ALIAS survplan_solvers)
set_target_properties(survplan_solvers PROPERTIES EXPORT_NAME solvers OUTPUT_NAME survplan_solvers)
target_link_libraries(survplan_solvers PUBLIC survplan::solver_api PRIVATE fmt::fmt nlohmann_json::nlohmann_json
  $<BUILD_INTERFACE:survplan_warnings>)

install(TARGETS survplan_solver_api survplan_solvers EXPORT survplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
