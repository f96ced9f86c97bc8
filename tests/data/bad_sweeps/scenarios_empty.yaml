# expect: 2:12: the list is empty
scenarios: []
seeds: {count: 3}
