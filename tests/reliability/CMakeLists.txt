# Reliability (issue 8): faults, lost messages, bad input and long runs. The process tests start
# real commands (pe_sim, pe_agent, pe_run, pe_relay, pe_soak, lcm-logger), each on its own URL.
pe_add_gtest(test_reliability_unit lossy_link_test.cpp LIBS pe_relay_core)

set(PE_REL_LIBS pe_test_support pe_proc_scan pe_lcmtypes nlohmann_json::nlohmann_json)
set(PE_REL_COMMANDS pe_sim pe_agent pe_run pe_relay pe_soak)
pe_add_gtest(test_reliability_process process_death_test.cpp watchdog_test.cpp
  bad_messages_test.cpp handshake_test.cpp monitor_test.cpp LIBS ${PE_REL_LIBS} LABELS lcm reliability TIMEOUT 300)
pe_add_gtest(test_reliability_bus lossy_bus_test.cpp
  LIBS ${PE_REL_LIBS} LABELS lcm reliability TIMEOUT 600)
pe_add_gtest(test_reliability_input bad_input_test.cpp
  LIBS ${PE_REL_LIBS} LABELS reliability TIMEOUT 120)
pe_add_gtest(test_reliability_soak soak_test.cpp
  LIBS ${PE_REL_LIBS} LABELS lcm reliability soak TIMEOUT 600)
foreach(cmd pe_experiment pe_bench_lockstep pe_mapgen pe_view pe_log)
  if(TARGET ${cmd})
    add_dependencies(test_reliability_input ${cmd})
  endif()
endforeach()
foreach(t test_reliability_process test_reliability_bus test_reliability_input
          test_reliability_soak)
  add_dependencies(${t} ${PE_REL_COMMANDS})
endforeach()
