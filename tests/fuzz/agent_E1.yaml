robot:
  id: "E1"
  role: evader
  length_m: 0.4572
  base_m: 0.30480000000000002
  max_wheel_speed_mps: 0.76200000000000001
sensors:
  range_centre: {angle_deg: 0, max_m: 0.30480000000000002}
  range_left: {angle_deg: 45, max_m: 0.4572}
  range_right: {angle_deg: -45, max_m: 0.4572}
  vision_fov_deg: 360
  vision_rays: 180
  vision_range_m: 6.0960000000000001
world:
  width_m: 15.24
  height_m: 15.24
  resolution_m: 0.025399999999999999
  origin_x_m: 0
  origin_y_m: 0
goal:
  x_m: 1
  y_m: 14.24
  radius_m: 0.30480000000000002
timing:
  tick_hz: 20
  sensing_hz: 20
  mapping_hz: 20
  behaviour_hz: 20
  planner_hz: 20
  motor_hz: 20
  telemetry_hz: 5
  belief_hz: 1
seed: 8589221980302374992
planner:
  population: 16
  cycles_per_tick: 25
  time_budget_ms: 5
  budget: cycles
  flee_weight: 2
  unreachable_after_s: 3
  clearance_margin_m: 0.050000000000000003
control:
  lookahead_m: 0.60959999999999992
  stuck_window_s: 3
  stuck_distance_m: 0.4572
  random_walk_s: 3
  circle_radius_m: 1
  turn_accel_rps2: 40
behaviour:
  prediction: true
  smart_seeding: true
  flee: true
  explore_seeds: 256
  seed_rays: 180
  seed_range_m: 6.0960000000000001
  smart_seeds: 64
  smart_radius_m: 1.524
  track_window_s: 2
  prediction_min_time_s: 1
  rechoose_hz: 2
  sight_lost_s: 0.25
  smart_seeding_timeout_s: 10
  resume_after_s: 5
  evade_radius_m: 0
watchdog:
  frame_timeout_s: 0.5
  exit_after_silence_s: 10
  startup_timeout_s: 60
