# pe_common: geometry, grids, ray casting, settings helpers. No LCM, no OpenCV: both the simulator
# and the agent link it.
add_library(pe_common STATIC geometry.cpp grid.cpp yaml_fields.cpp distance_transform.cpp
  ray_caster.cpp stall_meter.cpp agent_seed.cpp)
target_include_directories(pe_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pe_common PUBLIC Eigen3::Eigen yaml-cpp)

# Scenario files (no OpenCV): pe_sim, the launcher and the agent-config writer read them.
target_sources(pe_common PRIVATE scenario.cpp)

# pe_mapio: map pictures + YAML -> OccupancyGrid. Needs OpenCV, so it is kept out of pe_common
# (the agent must not need OpenCV).
pkg_check_modules(GLIB REQUIRED IMPORTED_TARGET glib-2.0)
# Pictures are decoded with libpng and libjpeg, not OpenCV's imgcodecs, whose ~120 dependent
# libraries made every pe_sim start cost ~190 ms (common/picture_io.hpp).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
add_library(pe_mapio STATIC map_io.cpp picture_io.cpp)
target_link_libraries(pe_mapio PUBLIC pe_common opencv::core opencv::imgproc
  PRIVATE PkgConfig::GLIB PNG::PNG JPEG::JPEG)

# pe_beliefcode: the cells of the belief message (BELIEF_<ID>), deflated with zlib. The agent's LCM
# driver writes them; pe_view and the tests read them.
add_library(pe_beliefcode STATIC belief_code.cpp)
target_link_libraries(pe_beliefcode PUBLIC pe_common pe_lcmtypes PRIVATE ZLIB::ZLIB)
