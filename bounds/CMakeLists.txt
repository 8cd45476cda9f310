# Certified lower bounds: the close-enough TSP by branch-and-bound, the travel time bound, the flight time of an
# order and over all orders (docs/bounds.md).
survplan_library(bounds
  SOURCES src/cetsp_bound.cpp src/tte_bound.cpp src/problem_bounds.cpp src/order_time_bound.cpp src/partial_orders.cpp src/flight_time_bound.cpp
  PUBLIC survplan::model
  PRIVATE survplan::baselines survplan::lp fmt::fmt)

