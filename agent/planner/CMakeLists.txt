# pe_planner: the anytime evolutionary path planner (paper section II). No LCM, no OpenCV.
add_library(pe_planner STATIC clearance_map.cpp footprint.cpp evaluation.cpp flee_term.cpp operators.cpp
  planner.cpp settings.cpp obstacle_field.cpp start_footprint.cpp grid_route.cpp)
target_include_directories(pe_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pe_planner PUBLIC pe_common)
