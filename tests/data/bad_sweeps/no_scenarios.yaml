# expect: 2:1: scenarios
seeds: {count: 3}
