# expect: 3:44: the seeds would pass 2^62 (the last is 4611686018427387919)
scenarios: [../../../scenarios/small_post.yaml]
seeds: {first: 4611686018427387900, count: 20}
