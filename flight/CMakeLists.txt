# Flight optimisers: `refine`, the time-optimal flight of a given visiting order within the limits, its visit points
# free in their balls (CLP, re-solved warm as cuts are added), then each leg's duration freed (Ipopt; docs/bounds.md,
# section 5); and `point_mass`, a per-axis upper estimate through fixed waypoints in about a millisecond.
survplan_library(flight
  SOURCES src/refine.cpp src/exact_flight.cpp src/point_mass.cpp
  PUBLIC survplan::model
  PRIVATE survplan::lp fmt::fmt ${IPOPT_LIBRARY})
target_include_directories(survplan_flight SYSTEM PRIVATE ${IPOPT_INCLUDE_DIR})
target_compile_definitions(survplan_flight PRIVATE HAVE_CSTDDEF)
