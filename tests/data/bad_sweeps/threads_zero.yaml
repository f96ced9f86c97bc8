# expect: 4:10: threads
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 3}
threads: 0
