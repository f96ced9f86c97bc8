# expect: 2:12: scenarios: not a list
scenarios: ../../../scenarios/small_post.yaml
seeds: {count: 3}
