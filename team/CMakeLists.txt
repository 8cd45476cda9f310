# Teams of vehicles: any single-vehicle method on a partition of the locations, or a method that plans the whole
# team itself (Solver::plan_team); it never names a method (docs/team.md).
survplan_library(team
  SOURCES src/team_solver.cpp
  PUBLIC survplan::model survplan::solver_api
  PRIVATE survplan::baselines fmt::fmt)
