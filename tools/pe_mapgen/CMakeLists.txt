# pe_mapgen: seeded arena generator (library for tests, plus the command).
add_library(pe_mapgen_lib STATIC mapgen.cpp)
target_link_libraries(pe_mapgen_lib PUBLIC pe_mapio opencv::imgproc)
add_executable(pe_mapgen main.cpp)
target_link_libraries(pe_mapgen PRIVATE pe_mapgen_lib opencv::imgcodecs CLI11::CLI11)
install(TARGETS pe_mapgen RUNTIME DESTINATION bin)
