# A small experiment for the test suite: two scenarios x three episodes, 15 s episodes.
name: small
episodes: 3
first_seed: 5
scenarios:
  - {name: short_0pct, file: short_0pct.yaml, pursuer_speed_advantage_pct: 0}
  - {name: short_20pct, file: short_20pct.yaml, pursuer_speed_advantage_pct: 20}
