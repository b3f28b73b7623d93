# pe_sim: the world, physics, sensors, clocks and the LCM bridge.
# pe_simcore holds everything but the LCM bridge and main(), for tests and benchmarks.
add_library(pe_simcore STATIC kinematics.cpp collision.cpp world.cpp ray_hits.cpp
  range_sensors.cpp vision.cpp episode.cpp simulation.cpp link.cpp lockstep_clock.cpp
  realtime_clock.cpp episode_digest.cpp)
target_link_libraries(pe_simcore PUBLIC pe_common pe_lcmtypes)

add_executable(pe_sim main.cpp lcm_bridge.cpp truth_csv.cpp)
target_link_libraries(pe_sim PRIVATE pe_simcore pe_mapio pe_lcmtypes pe_git_commit CLI11::CLI11)
install(TARGETS pe_sim RUNTIME DESTINATION bin)
