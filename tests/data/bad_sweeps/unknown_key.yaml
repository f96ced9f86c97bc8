# expect: 4:1: seeed
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 3}
seeed: 4
