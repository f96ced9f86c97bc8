# expect: 3:44: the seeds would pass 2^63 - 1
scenarios: [../../../scenarios/small_post.yaml]
seeds: {first: 9223372036854775800, count: 20}
