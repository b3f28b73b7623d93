# Tests of the log tools and the viewer: pe_logtools/pe_viewlib in-process, and the real pe_log and
# pe_view commands on logs recorded by pe_run.
pe_add_gtest(test_tools_logs episode_log_test.cpp bad_input_test.cpp
  LIBS pe_logtools pe_test_support)
add_dependencies(test_tools_logs pe_log pe_view)

pe_add_gtest(test_tools_episode recorded_episode_test.cpp
  LIBS pe_viewlib pe_test_support nlohmann_json::nlohmann_json opencv::imgcodecs opencv::videoio
  LABELS integration TIMEOUT 600)
add_dependencies(test_tools_episode pe_log pe_view pe_run pe_sim pe_agent)

# pe_bench_chase: the start sampler, goal placement and cells in-process; the real command on a
# small grid (two cells of two short episodes, -j 2 and -j 1).
pe_add_gtest(test_bench_chase_unit bench_chase_starts_test.cpp
  LIBS pe_bench_chase_lib pe_mapio pe_test_support)
pe_add_gtest(test_bench_chase bench_chase_test.cpp
  LIBS pe_test_support nlohmann_json::nlohmann_json
  LABELS integration TIMEOUT 600)
add_dependencies(test_bench_chase pe_bench_chase pe_sim pe_agent)

# cmake -DPE_LCM_JAVA=ON without what it needs: a named warning and a usable build folder.
pe_add_gtest(test_build_options java_option_test.cpp LIBS pe_test_support LABELS integration)
target_compile_definitions(test_build_options PRIVATE PE_CMAKE_COMMAND="${CMAKE_COMMAND}")

# Ports for episodes' LCM URLs: outside the ephemeral range, free, never repeated in a process.
pe_add_gtest(test_lcm_port lcm_port_test.cpp LIBS pe_launch pe_test_support)

# The agents' configurations follow the clock mode (OverridesForMode and pe_run --write-configs).
pe_add_gtest(test_launch_modes launch_modes_test.cpp LIBS pe_launch pe_test_support)
add_dependencies(test_launch_modes pe_run)

# The README's example picture is what its commands draw (tools/rebaseline.sh redraws it).
pe_add_gtest(test_readme_example readme_example_test.cpp
  LIBS pe_test_support opencv::core opencv::imgcodecs LABELS integration TIMEOUT 600)
add_dependencies(test_readme_example pe_run pe_view pe_sim pe_agent)

# pe_bench_lockstep: rtf over the ticks with start-up apart, CPU and context switches per tick,
# scripted policies, and a baseline build alternating with this one (--baseline-bin).
pe_add_gtest(test_bench_lockstep bench_lockstep_test.cpp
  LIBS pe_test_support nlohmann_json::nlohmann_json
  LABELS integration TIMEOUT 600)
add_dependencies(test_bench_lockstep pe_bench_lockstep pe_sim pe_agent)
