# The field: missions for autopilots (QGroundControl .plan and WPL, GeoJSON, KML) and their replay by a model of
# the autopilot's mission logic (docs/field.md).
survplan_library(field
  SOURCES src/mission_export.cpp src/mission_replay.cpp
  PUBLIC survplan::formats survplan::geodesy
  PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
survplan_floor_options(survplan_field)
