# The agent firmware. agent/ never includes simulator/; LCM appears only in agent/drivers/.
# Algorithm libraries first (no LCM): the planner and the behaviours.
foreach(part planner behaviour)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
