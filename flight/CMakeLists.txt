# Flight optimisers: `refine`, the time-optimal flight of a given visiting order within the limits, its visit points
# free in their balls (CLP, re-solved warm as cuts are added; docs/bounds.md, section 5).
survplan_library(flight
  SOURCES src/refine.cpp
  PUBLIC survplan::model
  PRIVATE survplan::lp fmt::fmt)
