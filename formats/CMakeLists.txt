# The files survplan reads and writes: instances (text, TSPLIB, CETSP, and maps: GeoJSON and lat,lon CSV), solution
# and team files, path and trajectory CSV, and the JSON fields every reader names its errors by.
survplan_library(formats
  SOURCES src/geo_instance.cpp src/instance_file.cpp src/json_fields.cpp src/path_csv.cpp src/solution_file.cpp
          src/team_file.cpp src/trajectory_csv.cpp
  PUBLIC survplan::model nlohmann_json::nlohmann_json
  PRIVATE survplan::geodesy fmt::fmt)
survplan_floor_options(survplan_formats)
