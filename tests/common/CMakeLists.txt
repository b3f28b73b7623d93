pe_add_gtest(test_common geometry_test.cpp grid_test.cpp belief_code_test.cpp
  yaml_fields_test.cpp ray_caster_test.cpp stall_meter_test.cpp agent_seed_test.cpp
  LIBS pe_common pe_beliefcode pe_mapio ZLIB::ZLIB)

pe_add_gtest(test_git_commit git_commit_test.cpp LIBS pe_test_support)
