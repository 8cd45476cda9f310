add_library(survplan_baselines src/sequencing.cpp src/dubins.cpp src/etsp.cpp src/dubins_tour.cpp src/dubins_solvers.cpp src/dubins_tte.cpp src/memetic.cpp src/som_dubins.cpp src/ordered_tour.cpp src/stop_and_go.cpp)
add_library(survplan::baselines ALIAS survplan_baselines)
set_target_properties(survplan_baselines PROPERTIES EXPORT_NAME baselines OUTPUT_NAME survplan_baselines)
target_include_directories(survplan_baselines SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
target_include_directories(survplan_baselines PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(survplan_baselines PUBLIC survplan::core survplan::solver_api PRIVATE fmt::fmt survplan_ompl ${GLPK_LIBRARY}
  $<BUILD_INTERFACE:survplan_warnings>)
install(TARGETS survplan_baselines EXPORT survplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
