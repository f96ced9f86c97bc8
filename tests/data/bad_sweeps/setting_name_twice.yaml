# expect: 6:11: the name 'a' is used twice
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 3}
settings:
  - name: a
  - name: a
    classic: true
