# pe_common: geometry, grids, ray casting, settings helpers. No LCM, no OpenCV: both the simulator
# and the agent link it.
add_library(pe_common STATIC geometry.cpp grid.cpp rle.cpp yaml_fields.cpp)
target_include_directories(pe_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pe_common PUBLIC Eigen3::Eigen yaml-cpp)
