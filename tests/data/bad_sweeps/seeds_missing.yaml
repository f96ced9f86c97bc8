# expect: 2:1: seeds
scenarios: [../../../scenarios/small_post.yaml]
