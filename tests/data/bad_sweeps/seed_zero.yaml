# expect: 3:12: seeds[1]: 0 is out of range
scenarios: [../../../scenarios/small_post.yaml]
seeds: [1, 0, 2]
