# expect: 6:21: a setting cannot fix the seed
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 3}
settings:
  - name: a
    planner: {seed: 5}
