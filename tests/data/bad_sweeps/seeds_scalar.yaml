# expect: 3:8: neither a range nor a list
scenarios: [../../../scenarios/small_post.yaml]
seeds: 20
