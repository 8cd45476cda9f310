# The unit tests, one folder per source folder, each file named after what it tests (tests/README.md).
add_executable(survplan_tests
  system/test_child_process.cpp
  system/test_files.cpp
  system/test_numbers.cpp
  model/test_bezier.cpp
  model/test_energy.cpp
  model/test_kept_balls.cpp
  model/test_golden_section.cpp
  model/test_polyline_index.cpp
  model/test_sample_limits.cpp
  model/test_smooth_chain.cpp
  model/test_velocity_profile.cpp
  model/test_verification.cpp
  geodesy/test_geodesy.cpp
  formats/test_instance_file.cpp
  formats/test_json_fields.cpp
  formats/test_solution_file.cpp
  field/test_mission_export.cpp
  field/test_mission_replay.cpp
  solvers/test_som_bezier.cpp
  solvers/test_time_limit.cpp
  solvers/test_trace.cpp
  solvers/test_restarts.cpp
  baselines/test_dubins.cpp
  baselines/test_dubins_solvers.cpp
  baselines/test_cetsp_search.cpp
  baselines/test_etsp.cpp
  baselines/test_flight_sketch.cpp
  baselines/test_sequencing.cpp
  bounds/test_bounds.cpp
  bounds/test_order_time_bound.cpp
  bounds/test_bound_certificates.cpp
  bounds/test_flight_time_bound.cpp
  flight/test_exact_flight.cpp
  flight/test_point_mass.cpp
  registry/test_refined_solver.cpp
  registry/test_order_search.cpp
  team/test_team.cpp
  request/test_solve_request.cpp
  sweep/test_process_pool.cpp
  sweep/test_progress.cpp
  sweep/test_experiment.cpp
  sweep/test_results_file.cpp
  sweep/test_statistics.cpp
  sweep/test_summary.cpp
  sweep/test_sweep.cpp)
target_link_libraries(survplan_tests PRIVATE survplan::sweep survplan::request survplan::team survplan::bounds survplan::flight survplan::registry survplan::core survplan::solvers survplan::external survplan::baselines GTest::gtest_main
  nlohmann_json::nlohmann_json survplan_warnings)
target_compile_definitions(survplan_tests PRIVATE SURVPLAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SURVPLAN_INSTANCES="${PROJECT_SOURCE_DIR}/instances")
# The profile's internal headers (model/profile/), for the tests of its per-sample limits; random_cases.hpp.
target_include_directories(survplan_tests PRIVATE ${PROJECT_SOURCE_DIR}/model ${CMAKE_CURRENT_SOURCE_DIR})
# The tests themselves are glue over the optimised libraries: compiled at -O1, which halves their build time.
target_compile_options(survplan_tests PRIVATE -O1)
include(GoogleTest)
# The wall-clock promise of --time-limit on 500 locations is tested alone (RUN_SERIAL): beside another solve of
# that size, memory traffic alone stretched refine's 2 s to 2.34 s.
gtest_discover_tests(survplan_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-EverySolver/TimeLimit.*")
add_test(NAME time_limits_alone COMMAND survplan_tests --gtest_filter=EverySolver/TimeLimit.*)
set_tests_properties(time_limits_alone PROPERTIES RUN_SERIAL TRUE)
# The profile's vector loops on each narrower instruction set too (the default
# is the widest one).
foreach(isa baseline avx2)
  add_test(NAME simd_tte_${isa} COMMAND survplan_tests
    --gtest_filter=VelocityProfile.OnePathTimesAreTheSameBitsOnEveryInstructionSet)
  set_tests_properties(simd_tte_${isa} PROPERTIES ENVIRONMENT SURVPLAN_SIMD=${isa})
endforeach()

# The command line, end to end: exit codes and messages a user sees.
add_test(NAME cli COMMAND ${CMAKE_COMMAND} -DSURVPLAN=$<TARGET_FILE:survplan>
  -DINSTANCES=${PROJECT_SOURCE_DIR}/instances -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli
  -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
# The longest test (66 s under the sanitizers): started first, so that the others fill the second core beside it.
set_tests_properties(cli PROPERTIES COST 1000)

# The sweep killed with SIGKILL and resumed; its OMPL logs through OMPL's own statistics script.
add_test(NAME sweep_kill_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep_kill_test.sh $<TARGET_FILE:survplan>
  ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep-small.json ${CMAKE_CURRENT_BINARY_DIR}/sweep-kill)

# The figure scripts on a small sweep (Debian's python3 with matplotlib).
add_test(NAME plots COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plots_test.sh $<TARGET_FILE:survplan>
  ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep-small.json ${CMAKE_CURRENT_BINARY_DIR}/plots)
if(SURVPLAN_SANITIZE)
  target_compile_definitions(survplan_tests PRIVATE SURVPLAN_SANITIZED)
endif()

# Inputs that crashed, hung, lost data or passed silently: exit 1 or 2 with the reason.
add_test(NAME robustness COMMAND ${CMAKE_COMMAND} -DSURVPLAN=$<TARGET_FILE:survplan>
  -DINSTANCES=${PROJECT_SOURCE_DIR}/instances -DWORK=${CMAKE_CURRENT_BINARY_DIR}/robustness
  -P ${CMAKE_CURRENT_SOURCE_DIR}/robustness_test.cmake)
add_test(NAME no_loss COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_loss_test.sh $<TARGET_FILE:survplan>
  ${PROJECT_SOURCE_DIR}/instances/paper22-2d.txt ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep-small.json
  ${CMAKE_CURRENT_BINARY_DIR}/no-loss)
# The committed sbatch array on a one-node Slurm cluster the test starts (root only; 77 = skipped otherwise).
add_test(NAME slurm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:survplan>
  ${CMAKE_CURRENT_SOURCE_DIR}/data/sweep-small.json ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(slurm PROPERTIES SKIP_RETURN_CODE 77)
# Nothing an external program starts outlives the harness, however it ends (system/src/guard.cpp).
# Every mission export checked by programs survplan did not write, and replayed (issue #34; tests/README.md).
add_test(NAME field_oracles COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/field_oracles_test.sh $<TARGET_FILE:survplan>
  ${CMAKE_CURRENT_BINARY_DIR}/field-oracles)
add_test(NAME orphans COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/orphans_test.sh $<TARGET_FILE:survplan>
  ${PROJECT_SOURCE_DIR}/instances/paper22-2d.txt ${CMAKE_CURRENT_BINARY_DIR}/orphans)
add_test(NAME corpus_commands COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/corpus_commands_test.sh $<TARGET_FILE:survplan>
  ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus-commands)

# The Python module (tests/python, Debian's python3-pytest) and what docs/python.md's first example runs.
if(SURVPLAN_PYTHON)
  set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "SURVPLAN_CLI=$<TARGET_FILE:survplan>"
    "SURVPLAN_SOURCE=${PROJECT_SOURCE_DIR}")
  add_test(NAME python COMMAND ${SURVPLAN_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_import COMMAND ${SURVPLAN_PYTHON_EXECUTABLE} -c
    "import survplan; print(survplan.solve('${PROJECT_SOURCE_DIR}/instances/paper22-2d.txt', delta=2.5).tte_s)")
  set_tests_properties(python python_import PROPERTIES ENVIRONMENT "${python_env}")
  set_tests_properties(python_import PROPERTIES PASS_REGULAR_EXPRESSION "^6[0-9]\\.[0-9]+")
endif()

# `survplan summary`'s statistics against scipy's on the committed fig6 and fig5 results (Debian's /usr/bin/python3
# with python3-scipy; the python3 first on PATH may lack it).
find_program(SURVPLAN_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SURVPLAN_DEBIAN_PYTHON)
  add_test(NAME statistics_oracle COMMAND ${SURVPLAN_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/statistics_oracle_test.py
    $<TARGET_FILE:survplan> ${PROJECT_SOURCE_DIR}/results/fig6-delta.csv ${CMAKE_CURRENT_BINARY_DIR}/statistics-oracle
    som-bezier order-search)
  add_test(NAME statistics_oracle_rho COMMAND ${SURVPLAN_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/statistics_oracle_test.py
    $<TARGET_FILE:survplan> ${PROJECT_SOURCE_DIR}/results/fig5-rho.csv ${CMAKE_CURRENT_BINARY_DIR}/statistics-oracle-rho
    som-bezier)
endif()

# The report page in headless Chromium (report_test.sh; Debian's chromium, puppeteer-core from tests/oracles).
add_test(NAME report COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_test.sh $<TARGET_FILE:survplan>
  ${CMAKE_CURRENT_BINARY_DIR}/report)

# tests/README.md's map of source files to their tests, against the tree.
add_test(NAME test_map COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_test_map.sh ${PROJECT_SOURCE_DIR})

# Every flag of every subcommand is in README.md's command table.
add_test(NAME readme_flags COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_readme_flags.sh $<TARGET_FILE:survplan>
  ${PROJECT_SOURCE_DIR}/README.md)
