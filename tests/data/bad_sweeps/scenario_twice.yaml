# expect: 4:5: is listed twice
scenarios:
  - ../../../scenarios/small_post.yaml
  - ../../../scenarios/../scenarios/small_post.yaml
seeds: {count: 3}
