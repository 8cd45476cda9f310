# The registry of every method by name: above both method folders, so neither depends on the other; and `refine`,
# any of them followed by the time-optimal flight of flight/.
survplan_library(registry
  SOURCES src/registry.cpp src/refined_solver.cpp src/order_search.cpp
  PUBLIC survplan::solver_api
  PRIVATE survplan::solvers survplan::external survplan::baselines survplan::flight survplan::bounds fmt::fmt)
