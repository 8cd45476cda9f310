cmake_minimum_required(VERSION 3.22)
project(survplan VERSION 0.1.0 DESCRIPTION "Surveillance planning for multi-rotor UAVs" LANGUAGES CXX)

option(SURVPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SURVPLAN_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(SURVPLAN_WERROR "Treat compiler warnings as errors" OFF)
option(SURVPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SURVPLAN_FUZZ "Build the libFuzzer targets (clang; scripts/fuzz.sh)" OFF)
option(SURVPLAN_PYTHON "Build the Python module (pybind11; docs/python.md)" ON)
if(SURVPLAN_PYTHON)
  # The libraries go into a shared module too; without interposition, -fPIC code inlines as -fPIE code does.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/Library.cmake)
include(cmake/Layering.cmake)

add_subdirectory(system)
add_subdirectory(model)
add_subdirectory(geodesy)
add_subdirectory(lp)
add_subdirectory(formats)
add_subdirectory(field)
# survplan::core, for another project: every floor below the methods at once (docs/architecture.md).
add_library(survplan_core INTERFACE)
add_library(survplan::core ALIAS survplan_core)
set_target_properties(survplan_core PROPERTIES EXPORT_NAME core)
target_link_libraries(survplan_core INTERFACE survplan::field survplan::formats survplan::geodesy survplan::model
  survplan::processes survplan::system)
install(TARGETS survplan_core EXPORT survplanTargets)
add_subdirectory(solvers)
add_subdirectory(baselines)
add_subdirectory(registry)
add_subdirectory(team)
add_subdirectory(request)
add_subdirectory(flight)
add_subdirectory(bounds)
add_subdirectory(sweep)
add_subdirectory(app)
if(SURVPLAN_PYTHON)
  add_subdirectory(python)
endif()

survplan_check_layering()

if(SURVPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SURVPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SURVPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Package config so that another project can find_package(survplan) and link survplan::core.
include(CMakePackageConfigHelpers)
install(EXPORT survplanTargets NAMESPACE survplan:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/survplan)
configure_package_config_file(cmake/survplanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/survplanConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/survplan)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/survplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/survplanConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/survplanConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/survplan)
