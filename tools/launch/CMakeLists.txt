# pe_launch: starting and ending child processes, writing agent configurations from a scenario,
# and running one episode (pe_sim + agents [+ lcm-logger]) on an LCM URL of its own.
add_library(pe_launch STATIC child_process.cpp episode.cpp agent_configs.cpp lcm_port.cpp)
target_include_directories(pe_launch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pe_launch PUBLIC nlohmann_json::nlohmann_json PUBLIC pe_agent_core PRIVATE pe_mapio)
