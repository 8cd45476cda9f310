# The solver interface (typed parameters, the one solve flow, results) every method implements.
survplan_library(solver_api
  SOURCES src/solver.cpp src/incumbents.cpp
  PUBLIC survplan::model Threads::Threads
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)

# SOM-Bezier: the interface and the model only (no OMPL, no GLPK, no file format).
survplan_library(solvers
  SOURCES src/som_bezier.cpp
  PUBLIC survplan::solver_api
  PRIVATE fmt::fmt)
# The external solver, a program in any language run under survplan-guard: files written and read, processes.
survplan_library(external
  SOURCES src/external.cpp
  PUBLIC survplan::solver_api
  PRIVATE survplan::formats survplan::processes fmt::fmt nlohmann_json::nlohmann_json)
