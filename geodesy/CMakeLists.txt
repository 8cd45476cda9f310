# Where on the Earth: WGS84 and the local east-north frame of a take-off point (GeographicLib), the geoid's mean
# sea level. The only floor that links GeographicLib.
survplan_library(geodesy
  SOURCES src/geodesy.cpp src/geoid.cpp
  PUBLIC survplan::model
  PRIVATE fmt::fmt ${GEOGRAPHICLIB_LIBRARY})
target_include_directories(survplan_geodesy SYSTEM PRIVATE ${GEOGRAPHICLIB_INCLUDE_DIR})
survplan_floor_options(survplan_geodesy)
