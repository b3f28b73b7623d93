add_executable(pe_bench_lockstep main.cpp)
target_link_libraries(pe_bench_lockstep PRIVATE pe_launch pe_mapio CLI11::CLI11)
install(TARGETS pe_bench_lockstep RUNTIME DESTINATION bin)
