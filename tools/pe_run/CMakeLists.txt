add_executable(pe_run main.cpp)
target_link_libraries(pe_run PRIVATE pe_launch CLI11::CLI11)
install(TARGETS pe_run RUNTIME DESTINATION bin)
