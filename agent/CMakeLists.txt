# The agent firmware. agent/ never includes simulator/; LCM appears only in agent/drivers/.
# Algorithm libraries first (no LCM): the planner and the behaviours.
foreach(part planner behaviour)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# pe_agent_core: everything but the bus (HAL structs, scheduler, tasks, Algorithm 2, policies,
# config, watchdog logic, firmware). Tests and benchmarks link this.
add_library(pe_agent_core STATIC
  config.cpp
  settings_schema.cpp
  diff_drive.cpp
  firmware.cpp
  frame_gate.cpp
  mode_timer.cpp
  motion_account.cpp
  scheduler.cpp
  watchdog.cpp
  policies/policy.cpp
  reactive/blocked_reflex.cpp
  reactive/body_guard.cpp
  reactive/known_obstacles.cpp
  reactive/obstacle_avoidance.cpp
  reactive/random_walk.cpp
  reactive/trail.cpp
  reactive/pure_pursuit.cpp
  reactive/turn_arc.cpp
  tasks/behaviour_task.cpp
  tasks/mapping_task.cpp
  tasks/motor_control_task.cpp
  tasks/sensing_task.cpp
  tasks/simple_behaviour.cpp
  tasks/stuck_detector.cpp
  tasks/turn_round_watch.cpp
  tasks/telemetry_task.cpp)
target_include_directories(pe_agent_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pe_agent_core PUBLIC pe_common pe_planner)  # config holds PlannerSettings

# pe_agent_parts: the paper's agent plugged into the firmware (behaviour adapters, planner task,
# end-of-run summary). Needs the algorithm libraries.
add_library(pe_agent_parts STATIC
  parts.cpp
  summary.cpp
  adapters/behaviour_adapters.cpp
  tasks/planner_task.cpp)
target_link_libraries(pe_agent_parts PUBLIC pe_agent_core pe_planner pe_behaviour
  PRIVATE nlohmann_json::nlohmann_json)

# The LCM driver: the hardware boundary.
add_library(pe_agent_lcm STATIC drivers/lcm_driver.cpp)
target_link_libraries(pe_agent_lcm PUBLIC pe_agent_core PRIVATE pe_lcmtypes pe_beliefcode)

add_executable(pe_agent main.cpp)
target_link_libraries(pe_agent PRIVATE pe_agent_lcm pe_agent_parts CLI11::CLI11)
install(TARGETS pe_agent RUNTIME DESTINATION bin)
