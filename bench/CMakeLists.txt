add_executable(survplan_bench_tte bench_tte.cpp)
target_link_libraries(survplan_bench_tte PRIVATE survplan::formats benchmark::benchmark survplan_warnings)
target_compile_definitions(survplan_bench_tte PRIVATE SURVPLAN_INSTANCES="${PROJECT_SOURCE_DIR}/instances")


add_executable(survplan_bench_etsp etsp_time.cpp)
target_link_libraries(survplan_bench_etsp PRIVATE survplan::baselines survplan_warnings)

add_executable(survplan_bench_cetsp cetsp_search.cpp)
target_link_libraries(survplan_bench_cetsp PRIVATE survplan::baselines survplan::formats survplan_warnings)

add_executable(survplan_bench_exact_flight exact_flight.cpp)
target_link_libraries(survplan_bench_exact_flight PRIVATE survplan::bounds survplan::flight survplan::baselines
  survplan::formats survplan_warnings)
