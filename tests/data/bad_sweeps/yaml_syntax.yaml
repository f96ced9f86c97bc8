# expect: 3:6: YAML syntax error
scenarios: [../../../scenarios/small_post.yaml
seeds: {count: 3}
