# One solve request, the same for every front end (the command line, the Python module, a sweep's trial): the
# method by name, the problem, a team or restarts, checked in one place and run (docs/architecture.md).
add_library(survplan_request src/solve_request.cpp)
add_library(survplan::request ALIAS survplan_request)
set_target_properties(survplan_request PROPERTIES EXPORT_NAME request OUTPUT_NAME survplan_request)
target_include_directories(survplan_request PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(survplan_request PUBLIC survplan::registry survplan::team survplan::solver_api PRIVATE fmt::fmt
  $<BUILD_INTERFACE:survplan_warnings>)
install(TARGETS survplan_request EXPORT survplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
