# expect: 6:27: settings[0].planner.neighbours: 0 is out of range
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 3}
settings:
  - name: a
    planner: {neighbours: 0}
