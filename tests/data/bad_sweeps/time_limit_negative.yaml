# expect: 4:13: time_limit
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 3}
time_limit: -1
