# The model every method shares: instances and problems, limits, Bezier curves, segments and paths, the velocity
# profile (profile/, a file per stage), trajectories, solutions and teams, the verifier, the energy of a flight.
# No file format, no geodesy, no process: those are the floors formats/, geodesy/ and system/'s processes.
survplan_library(model
  SOURCES src/bezier.cpp src/energy.cpp src/geo_origin.cpp src/instance.cpp src/instance_generator.cpp src/kept_balls.cpp src/limits.cpp
          src/path.cpp src/plane_grid.cpp src/polyline_index.cpp src/segment.cpp src/smooth_chain.cpp src/team.cpp
          src/team_verification.cpp src/trajectory.cpp src/verification.cpp
          profile/instruction_sets.cpp profile/passes.cpp profile/sampling.cpp profile/velocity_profiler.cpp
  PUBLIC Eigen3::Eigen survplan::system
  PRIVATE fmt::fmt)
survplan_floor_options(survplan_model)
