# The smallest experiment for the test suite: one 3 s scenario x two episodes.
name: tiny
episodes: 2
first_seed: 5
scenarios:
  - {name: tiny_3s, file: tiny_3s.yaml, pursuer_speed_advantage_pct: 0}
