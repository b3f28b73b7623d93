# Whole episodes as real processes (pe_run), 20 seeds per test, two at a time: minutes, not
# seconds, hence the `integration` and `long` labels.
pe_add_gtest(test_behaviour_integration behaviour_integration_test.cpp
  LIBS pe_test_support nlohmann_json::nlohmann_json
  LABELS integration long TIMEOUT 3600)
