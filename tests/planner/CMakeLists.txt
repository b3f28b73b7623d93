pe_add_gtest(test_planner clearance_map_test.cpp footprint_test.cpp evaluation_test.cpp
  operators_test.cpp planner_test.cpp flee_term_test.cpp start_footprint_test.cpp grid_route_test.cpp start_escape_test.cpp LIBS pe_planner)

# Speed: planning cycles per second (Google Benchmark), built into bin/.
if(PE_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_planner bench_planner.cpp)
    target_link_libraries(bench_planner PRIVATE pe_agent_parts pe_mapio benchmark::benchmark)
    target_compile_definitions(bench_planner PRIVATE PE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    set_target_properties(bench_planner PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  endif()
endif()
