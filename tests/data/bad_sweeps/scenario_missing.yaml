# expect: 4:5: no scenario file
scenarios:
  - ../../../scenarios/small_post.yaml
  - ../../../scenarios/no_such_scenario.yaml
seeds: {count: 3}
