# Agent firmware tests: unit tests on the core (no LCM) and tests of the real pe_agent over LCM.
add_library(pe_agent_test_world STATIC test_world.cpp)
target_link_libraries(pe_agent_test_world PUBLIC pe_agent_core)

pe_add_gtest(test_agent
  scheduler_test.cpp obstacle_avoidance_test.cpp body_guard_test.cpp blocked_reflex_test.cpp sensing_mapping_test.cpp motor_control_test.cpp
  turn_round_watch_test.cpp turn_arc_test.cpp
  config_test.cpp settings_schema_test.cpp firmware_test.cpp layering_test.cpp
  LIBS pe_agent_test_world pe_test_support pe_simcore)  # pe_simcore: the plant for closed-loop tests

pe_add_gtest(test_agent_wiring wiring_test.cpp
  LIBS pe_agent_test_world pe_agent_parts pe_test_support nlohmann_json::nlohmann_json)

pe_add_gtest(test_agent_process agent_process_test.cpp
  LIBS pe_agent_test_world pe_test_support pe_lcmtypes
  LABELS lcm TIMEOUT 60)
add_dependencies(test_agent_process pe_agent)

if(PE_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_agent_step bench_agent_step.cpp)
    target_link_libraries(bench_agent_step PRIVATE pe_agent_test_world pe_agent_parts
      benchmark::benchmark)
  endif()
endif()
