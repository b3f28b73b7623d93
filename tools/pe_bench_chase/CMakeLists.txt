# pe_bench_chase: a benchmark of pursuit from starts in sight (library for tests, plus the command).
add_library(pe_bench_chase_lib STATIC cells.cpp starts.cpp)
target_include_directories(pe_bench_chase_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pe_bench_chase_lib PUBLIC pe_common pe_planner pe_mapgen_lib)
add_executable(pe_bench_chase main.cpp)
target_link_libraries(pe_bench_chase PRIVATE pe_bench_chase_lib pe_experiment_lib pe_launch
  CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS pe_bench_chase RUNTIME DESTINATION bin)
