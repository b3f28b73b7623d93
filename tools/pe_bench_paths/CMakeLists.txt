# pe_bench_paths: path quality of the evolutionary planner against 8-connected A* and the
# visibility-graph optimum (paper Fig. 1).
add_library(pe_reference_paths STATIC reference_paths.cpp)
target_include_directories(pe_reference_paths PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pe_reference_paths PUBLIC pe_planner)
add_executable(pe_bench_paths main.cpp)
target_link_libraries(pe_bench_paths PRIVATE pe_reference_paths pe_agent_parts pe_mapio CLI11::CLI11)
target_compile_definitions(pe_bench_paths PRIVATE PE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
