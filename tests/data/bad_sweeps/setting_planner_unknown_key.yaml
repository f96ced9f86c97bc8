# expect: 6:30: unknown key 'neighbors' in 'settings[0].planner' (did you mean 'neighbours'?)
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 3}
settings:
  - name: a
    planner: {neighbours: 4, neighbors: 5}
