# One solve request, the same for every front end (the command line, the Python module, a sweep's trial): the
# method by name, the problem, a team or restarts, checked in one place and run (docs/architecture.md).
survplan_library(request
  SOURCES src/solve_request.cpp
  PUBLIC survplan::registry survplan::team survplan::solver_api
  PRIVATE fmt::fmt)
