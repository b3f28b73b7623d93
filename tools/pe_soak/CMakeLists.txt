# pe_soak: N lockstep episodes back to back with memory, descriptor and leftover-process checks.
add_library(pe_proc_scan STATIC proc_scan.cpp)
target_include_directories(pe_proc_scan PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(pe_soak main.cpp)
target_link_libraries(pe_soak PRIVATE pe_launch pe_proc_scan CLI11::CLI11)
install(TARGETS pe_soak RUNTIME DESTINATION bin)
