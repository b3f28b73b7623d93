# A 3 s copy of short_0pct.yaml for the tests that only need episodes to exist (pe_experiment --emit).
map: ../../../maps/arena.yaml   # relative to this file
seed: 1                       # default episode seed (pe_sim --seed overrides)
tick_hz: 20                   # [Hz] sensor frames and motor commands
physics_substeps: 4           # per tick
time_limit_s: 3               # [s] very short: a test of the pipeline, not a result
goal: {x_m: 1.0, y_m: 14.24, radius_m: 0.3048}   # the evader's goal, top left
sensors:
  range_angles_deg: [0, 45, -45]                # centre, left, right, relative to heading
  range_max_m: [0.3048, 0.4572, 0.4572]         # 12, 18, 18 in
  vision_fov_deg: 360
  vision_rays: 180
  vision_range_m: 6.096                         # 240 in
robots:
  - id: P1
    role: pursuer
    start: {x_m: 1.0, y_m: 1.0, theta_deg: 90}  # bottom left
    length_m: 0.4572                            # 18 in
    base_m: 0.3048                              # 12 in
    max_wheel_speed_mps: 0.762                    # 30 in/s
  - id: E1
    role: evader
    start: {x_m: 14.24, y_m: 1.0, theta_deg: 90}  # bottom right
    length_m: 0.4572
    base_m: 0.3048
    max_wheel_speed_mps: 0.762                  # 30 in/s
