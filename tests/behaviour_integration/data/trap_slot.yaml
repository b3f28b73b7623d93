# The random walk's own scenario (issue 14): the evader starts wedged in the dead-end slot of
# trap_slot_map.yaml, nose to the end wall, with its goal below the slot's mouth. It can neither
# go on nor turn round, so the stuck detector must fire; the random walk must then get it out.
map: trap_slot_map.yaml       # relative to this file
seed: 1                       # default episode seed (pe_sim --seed overrides)
tick_hz: 20                   # [Hz] sensor frames and motor commands
physics_substeps: 4           # per tick
time_limit_s: 120             # [s]
goal: {x_m: 3.82, y_m: 1.0, radius_m: 0.3048}   # below the slot
sensors:
  range_angles_deg: [0, 45, -45]                # centre, left, right, relative to heading
  range_max_m: [0.3048, 0.4572, 0.4572]         # 12, 18, 18 in
  vision_fov_deg: 360
  vision_rays: 180
  vision_range_m: 6.096                         # 240 in
robots:
  - id: P1
    role: pursuer
    start: {x_m: 6.6, y_m: 1.0, theta_deg: 90}  # inside the closed box
    length_m: 0.4572                            # 18 in
    base_m: 0.3048                              # 12 in
    max_wheel_speed_mps: 0.762                  # 30 in/s
  - id: E1
    role: evader
    start: {x_m: 3.82, y_m: 5.6, theta_deg: 90}  # in the slot, facing its end wall
    length_m: 0.4572
    base_m: 0.3048
    max_wheel_speed_mps: 0.762                  # 30 in/s
