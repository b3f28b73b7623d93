# Fuzz targets (issue 8). Each source is built twice:
#  - always: into test_fuzz_replay, which replays the committed corpus (seeds and crashes found);
#  - with -DPE_FUZZ=ON and clang (the `fuzz` preset): as libFuzzer programs fuzz_<target>.
option(PE_FUZZ "Build the libFuzzer programs (needs clang)" OFF)

set(PE_FUZZ_SOURCES fuzz_map_loader.cpp fuzz_scenario_loader.cpp fuzz_sim_command.cpp
                    fuzz_agent_frame.cpp)
set(PE_FUZZ_LIBS pe_mapio pe_common pe_simcore pe_agent_core pe_agent_parts pe_lcmtypes
  pe_beliefcode)
set(PE_FUZZ_DEFS PE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_library(pe_fuzz_targets STATIC ${PE_FUZZ_SOURCES})
target_include_directories(pe_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(pe_fuzz_targets PRIVATE ${PE_FUZZ_DEFS})
target_link_libraries(pe_fuzz_targets PUBLIC ${PE_FUZZ_LIBS} PkgConfig::LCM)

pe_add_gtest(test_fuzz_replay replay_test.cpp LIBS pe_fuzz_targets LABELS unit fuzz)

add_executable(fuzz_make_seeds make_seeds.cpp)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(fuzz_make_seeds PRIVATE ${PE_FUZZ_DEFS})
target_link_libraries(fuzz_make_seeds PRIVATE pe_lcmtypes opencv::core opencv::imgcodecs)

if(PE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PE_FUZZ needs clang (libFuzzer): use the `fuzz` preset")
  endif()
  add_custom_target(pe_fuzzers)
  foreach(src ${PE_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE PE_LIBFUZZER ${PE_FUZZ_DEFS})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE ${PE_FUZZ_LIBS} PkgConfig::LCM)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    add_dependencies(pe_fuzzers ${name})
  endforeach()
endif()
