# expect: 3:16: seeds.count
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 0}
