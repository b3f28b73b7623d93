# pe_relay: a lossy LCM relay between two URLs (drop, duplicate, reorder), for reliability tests.
add_library(pe_relay_core STATIC lossy_link.cpp)
target_include_directories(pe_relay_core PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(pe_relay main.cpp)
target_link_libraries(pe_relay PRIVATE pe_relay_core PkgConfig::LCM CLI11::CLI11
                      nlohmann_json::nlohmann_json)
install(TARGETS pe_relay RUNTIME DESTINATION bin)
