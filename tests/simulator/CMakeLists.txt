# Simulator: physics, sensors, episode rules, map/scenario loading, messages (fast, no processes).
find_package(PNG REQUIRED)  # the PNG corpus test writes its pictures with libpng
pe_add_gtest(test_sim_unit physics_test.cpp map_io_test.cpp picture_io_test.cpp png_corpus_test.cpp
  scenario_test.cpp messages_test.cpp
  clock_test.cpp
  LIBS pe_simcore pe_mapio pe_mapgen_lib pe_test_support opencv::imgcodecs PNG::PNG)

# pe_sim over LCM with in-process fake agents.
pe_add_gtest(test_sim_lockstep lockstep_test.cpp
  LIBS pe_lcmtypes pe_test_support opencv::imgcodecs opencv::imgproc LABELS lcm TIMEOUT 120)
add_dependencies(test_sim_lockstep pe_sim)

if(PE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_sim_step bench_sim_step.cpp)
  target_link_libraries(bench_sim_step PRIVATE pe_simcore pe_mapio benchmark::benchmark)
  target_compile_definitions(bench_sim_step PRIVATE PE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
