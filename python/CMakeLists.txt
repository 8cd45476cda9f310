# The Python module `survplan` (pybind11 from Debian), built for Debian's /usr/bin/python3: after the build,
# PYTHONPATH=build/release/python /usr/bin/python3 -c "import survplan" (docs/python.md). `cmake --install` puts it
# into that interpreter's site-packages.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module REQUIRED)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(survplan_python MODULE module.cpp convert.cpp bind_geometry.cpp bind_solutions.cpp bind_solvers.cpp
  bind_bounds.cpp bind_team.cpp)
# Two unity files (one per core): each pybind11 file otherwise compiles the same binding templates again.
set_target_properties(survplan_python PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)
set_target_properties(survplan_python PROPERTIES OUTPUT_NAME survplan
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(survplan_python PRIVATE survplan::request survplan::registry survplan::team survplan::bounds survplan::flight survplan::baselines survplan::solvers survplan::external survplan::core
  fmt::fmt)
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE SURVPLAN_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
install(TARGETS survplan_python LIBRARY DESTINATION ${SURVPLAN_PYTHON_SITE})
set(SURVPLAN_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "The interpreter the module is built for")
