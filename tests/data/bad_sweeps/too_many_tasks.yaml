# expect: 3:8: tasks
scenarios: [../../../scenarios/small_post.yaml]
seeds: {count: 1000000}
settings: [{name: a}, {name: b}, {name: c}, {name: d}, {name: e}, {name: f}, {name: g}, {name: h}, {name: i}, {name: j}, {name: k}]
