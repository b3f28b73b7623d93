pe_add_gtest(test_integration episode_test.cpp digest_test.cpp
  LIBS pe_test_support pe_lcmtypes nlohmann_json::nlohmann_json
  LABELS integration TIMEOUT 600)
