# expect: 3:15: seed 2 is listed twice
scenarios: [../../../scenarios/small_post.yaml]
seeds: [1, 2, 2]
