# A trap: 300x300 px at one inch per pixel, walled round. A dead-end slot open at the bottom, its
# inside 15 in wide (pixels x 143-157), from y 4.57 m (the mouth) to 6.10 m (the end wall): the
# 12 in robot fits but cannot turn in it, and the planner's footprint rule (base plus its margin
# each side) finds no feasible path there. A closed outline box at the bottom right
# (pixels 230-290) parks the pursuer out of reach.
image: trap_slot.png
resolution: 0.0254
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
obstacle_colours:
  - {min_rgb: [0, 0, 0], max_rgb: [100, 100, 100]}
