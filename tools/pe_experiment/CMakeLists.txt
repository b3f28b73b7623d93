add_library(pe_experiment_lib STATIC emit.cpp episode_record.cpp experiment_config.cpp figures.cpp journal.cpp
  report.cpp stats.cpp)
target_include_directories(pe_experiment_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pe_experiment_lib PUBLIC pe_common pe_mapio opencv::imgproc opencv::imgcodecs
  nlohmann_json::nlohmann_json)
add_executable(pe_experiment main.cpp)
# pe_git_commit: the commit (common/git_commit.hpp) goes into the journal's header (journal.hpp).
target_link_libraries(pe_experiment PRIVATE pe_experiment_lib pe_launch pe_git_commit CLI11::CLI11)
install(TARGETS pe_experiment RUNTIME DESTINATION bin)
