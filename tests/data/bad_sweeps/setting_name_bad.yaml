# expect: 5:11: settings[0].name: got 'has space'
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 3}
settings:
  - name: has space
