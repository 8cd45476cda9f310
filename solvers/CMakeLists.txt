# The solver interface (typed parameters, the one solve flow, results) every method implements.
survplan_library(solver_api
  SOURCES src/solver.cpp
  PUBLIC survplan::core Threads::Threads
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)

# SOM-Bezier, and the external solver (a program in any language): the interface and the core only (no OMPL, no
# GLPK).
survplan_library(solvers
  SOURCES src/som_bezier.cpp src/external.cpp
  PUBLIC survplan::solver_api
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
