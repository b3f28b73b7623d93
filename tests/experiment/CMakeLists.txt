pe_add_gtest(test_experiment_unit stats_test.cpp motion_test.cpp experiment_config_test.cpp
  journal_test.cpp LIBS pe_experiment_lib)
pe_add_gtest(test_experiment experiment_test.cpp runner_test.cpp emit_test.cpp
  LIBS pe_test_support nlohmann_json::nlohmann_json opencv::imgcodecs opencv::core
  LABELS integration TIMEOUT 900)
