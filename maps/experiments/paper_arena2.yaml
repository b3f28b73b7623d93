# The paper's experiment (section VI) on the second arena (maps/arena2, see README.md): three
# pursuer speed advantages, 50 episodes each.
name: paper_arena2
episodes: 50
first_seed: 1
scenarios:
  - {name: scen1_0pct, file: ../scenarios/arena2_0pct.yaml, pursuer_speed_advantage_pct: 0}
  - {name: scen2_10pct, file: ../scenarios/arena2_10pct.yaml, pursuer_speed_advantage_pct: 10}
  - {name: scen3_20pct, file: ../scenarios/arena2_20pct.yaml, pursuer_speed_advantage_pct: 20}
behaviours:
  prediction: true
  smart_seeding: true
  flee: true
