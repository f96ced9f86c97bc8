# expect: 6:12: settings[0].model
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 3}
settings:
  - name: a
    model: rubber
