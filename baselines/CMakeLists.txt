# The Dubins baselines and sequencing: Dubins geometry (OMPL), the ETSP (GLPK), AA, LIO, SOM-Dubins, the memetic
# algorithm, the shortest tour through balls in a given order and the flight sketch on it, stop-and-go, the close-enough TSP heuristic (docs/baselines.md).
survplan_library(baselines
  SOURCES src/sequencing.cpp src/dubins.cpp src/etsp.cpp src/dubins_tour.cpp src/dubins_solvers.cpp src/dubins_tte.cpp
          src/memetic.cpp src/som_dubins.cpp src/ordered_tour.cpp src/stop_and_go.cpp src/cetsp_search.cpp
          src/flight_sketch.cpp
  PUBLIC survplan::model survplan::solver_api
  PRIVATE fmt::fmt survplan_ompl ${GLPK_LIBRARY})
target_include_directories(survplan_baselines SYSTEM PRIVATE ${GLPK_INCLUDE_DIR})
