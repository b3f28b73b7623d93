# GoogleTest suites, mirrored by folder: tests/<area>/ tests <area>/.
# pe_add_gtest(NAME sources... LIBS libs... [LABELS labels...] [TIMEOUT seconds])
function(pe_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main Threads::Threads)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    PE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PE_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}")
endfunction()

# Process and LCM-URL helpers for tests that start real commands.
add_library(pe_test_support STATIC support/process.cpp)
target_include_directories(pe_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pe_test_support PUBLIC pe_launch GTest::gtest)
target_compile_definitions(pe_test_support PRIVATE
  PE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PE_BIN_DIR="${CMAKE_BINARY_DIR}/bin")

foreach(area common simulator agent planner behaviour behaviour_integration tools integration experiment reliability fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
