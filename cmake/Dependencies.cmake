# Every dependency comes from a Debian package installed by scripts/setup-debian.sh.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# OMPL 1.5.2's config defines only OMPL_INCLUDE_DIRS / OMPL_LIBRARIES: wrap them in one interface target,
# so that the Dubins baselines link survplan_ompl and nothing else touches OMPL's variables.
find_package(ompl REQUIRED)
add_library(survplan_ompl INTERFACE)
target_include_directories(survplan_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(survplan_ompl INTERFACE ${OMPL_LIBRARIES})

# GLPK (libglpk-dev) has no CMake config: the exact TSP's branch-and-cut.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)

# CLP (coinor-libclp-dev) has no CMake config either: refine's linear programs, re-solved warm as cuts are added
# (docs/bounds.md, section 5, says why CLP and not GLPK there).
find_path(CLP_INCLUDE_DIR ClpSimplex.hpp PATH_SUFFIXES coin REQUIRED)
find_library(CLP_LIBRARY Clp REQUIRED)
find_library(COINUTILS_LIBRARY CoinUtils REQUIRED)

# Ipopt (coinor-libipopt-dev, with MUMPS) has a pkg-config file but no CMake config: the exact flight of an order,
# each leg's duration free (docs/bounds.md, section 5, says why Ipopt).
find_path(IPOPT_INCLUDE_DIR IpIpoptApplication.hpp PATH_SUFFIXES coin REQUIRED)
find_library(IPOPT_LIBRARY ipopt REQUIRED)

# GeographicLib (libgeographiclib-dev): WGS84 <-> the local east-north frame of instances read from a map. Its
# Debian package ships a find module, not a config; the header and the library are all it takes.
find_path(GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/LocalCartesian.hpp REQUIRED)
find_library(GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)

if(SURVPLAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(SURVPLAN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
install(TARGETS survplan_ompl EXPORT survplanTargets)
