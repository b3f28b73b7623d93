cmake_minimum_required(VERSION 3.25)
project(pursuit_evasion VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every command lands in one bin/ folder of the build tree.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(PE_WERROR "Treat warnings as errors" ON)
option(PE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(PE_WERROR)
  add_compile_options(-Werror)
endif()
if(PE_SANITIZE)
  # GCC 12's -Wmaybe-uninitialized misfires under the sanitizers' instrumentation (std::optional
  # of an Eigen vector, std::regex); the Release build keeps the warning as an error. Clang (the
  # asan preset) has no such warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  # No vptr check: LCM 1.3.1's member-function subscriptions (used by the agent's driver and the
  # tests' listeners) fail it inside LCM's own header (see lcm_bridge.cpp).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
# Debian's LCM 1.3.1 ships lcm.pc and no CMake package (docs/DESIGN.md section 8).
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)  # the belief message's cells (common/belief_code.hpp)
include(cmake/OpenCVModules.cmake)

# The git commit goes into every episode's provenance: common/git_commit.hpp, written by
# cmake/GitCommit.cmake at configure time and again on every build (only rewritten on a change).
set(PE_GIT_COMMIT_CPP ${CMAKE_BINARY_DIR}/generated/git_commit.cpp)
set(PE_GIT_COMMIT_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${PE_GIT_COMMIT_CPP}
    -P ${CMAKE_SOURCE_DIR}/cmake/GitCommit.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${PE_GIT_COMMIT_ARGS})
add_custom_target(pe_git_commit_stamp COMMAND ${CMAKE_COMMAND} ${PE_GIT_COMMIT_ARGS}
                  BYPRODUCTS ${PE_GIT_COMMIT_CPP} VERBATIM)
add_library(pe_git_commit STATIC ${PE_GIT_COMMIT_CPP})
target_include_directories(pe_git_commit PUBLIC ${CMAKE_SOURCE_DIR})
add_dependencies(pe_git_commit pe_git_commit_stamp)

add_subdirectory(lcmtypes)
add_subdirectory(common)
add_subdirectory(simulator)
add_subdirectory(agent)
add_subdirectory(tools)

if(PE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

install(DIRECTORY maps/ DESTINATION share/pursuit_evasion/maps)
