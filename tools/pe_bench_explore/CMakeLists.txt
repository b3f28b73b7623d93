# pe_bench_explore: exploration coverage of the pursuer alone (issue 4), in process.
add_executable(pe_bench_explore main.cpp)
target_link_libraries(pe_bench_explore PRIVATE pe_simcore pe_agent_parts pe_mapio pe_launch
  CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(pe_bench_explore PRIVATE PE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS pe_bench_explore RUNTIME DESTINATION bin)
