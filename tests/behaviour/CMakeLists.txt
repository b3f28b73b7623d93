pe_add_gtest(behaviour_visibility_test visibility_test.cpp LIBS pe_behaviour)
pe_add_gtest(behaviour_prediction_test prediction_test.cpp LIBS pe_behaviour)

if(PE_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    # Google Benchmark of Algorithm 3 (issue 4): a command in bin/, not a test.
    add_executable(bench_visibility bench_visibility.cpp)
    set_target_properties(bench_visibility PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
    target_link_libraries(bench_visibility PRIVATE pe_behaviour pe_mapio benchmark::benchmark)
    target_compile_definitions(bench_visibility PRIVATE PE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()
pe_add_gtest(behaviour_pursuer_test pursuer_test.cpp LIBS pe_behaviour)
pe_add_gtest(behaviour_evader_test evader_test.cpp LIBS pe_behaviour)
pe_add_gtest(behaviour_settings_io_test settings_io_test.cpp LIBS pe_behaviour)
pe_add_gtest(behaviour_frontier_test frontier_test.cpp LIBS pe_behaviour)
# The scripted line policy against hand-made worlds (the firmware's test world).
pe_add_gtest(behaviour_policy_test policy_test.cpp LIBS pe_agent_test_world)
