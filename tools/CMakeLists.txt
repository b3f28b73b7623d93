# Each tool lives in its own folder tools/<name>/ with its own CMakeLists.txt.
file(GLOB PE_TOOL_DIRS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(tool_cmake ${PE_TOOL_DIRS})
  get_filename_component(tool_dir ${tool_cmake} DIRECTORY)
  add_subdirectory(${tool_dir})
endforeach()
