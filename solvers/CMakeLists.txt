add_library(survplan_solvers src/solver.cpp src/som_bezier.cpp)
add_library(survplan::solvers ALIAS survplan_solvers)
set_target_properties(survplan_solvers PROPERTIES EXPORT_NAME solvers OUTPUT_NAME survplan_solvers)
target_include_directories(survplan_solvers PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(survplan_solvers PUBLIC survplan::core PRIVATE fmt::fmt nlohmann_json::nlohmann_json
  $<BUILD_INTERFACE:survplan_warnings>)
install(TARGETS survplan_solvers EXPORT survplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
