# expect: 5:5: settings[0]
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 3}
settings:
  - classic: true
