# lcm-gen writes the C++ headers into the build tree; they are never committed.
file(GLOB PE_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(PE_LCM_OUT ${CMAKE_CURRENT_BINARY_DIR}/include)
set(PE_LCM_HEADERS)
foreach(lcm_file ${PE_LCM_FILES})
  get_filename_component(name ${lcm_file} NAME_WE)
  list(APPEND PE_LCM_HEADERS ${PE_LCM_OUT}/pe/${name}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${PE_LCM_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PE_LCM_OUT}
  COMMAND ${LCM_GEN} --cpp --cpp-hpath ${PE_LCM_OUT} ${PE_LCM_FILES}
  COMMAND ${CMAKE_COMMAND} -DDIR=${PE_LCM_OUT}/pe -P ${CMAKE_CURRENT_SOURCE_DIR}/patch_decode.cmake
  DEPENDS ${PE_LCM_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/patch_decode.cmake
  COMMENT "lcm-gen: C++ message headers")
add_custom_target(pe_lcmtypes_gen DEPENDS ${PE_LCM_HEADERS})
add_library(pe_lcmtypes INTERFACE)
add_dependencies(pe_lcmtypes pe_lcmtypes_gen)
target_include_directories(pe_lcmtypes SYSTEM INTERFACE ${PE_LCM_OUT})
target_link_libraries(pe_lcmtypes INTERFACE PkgConfig::LCM)
