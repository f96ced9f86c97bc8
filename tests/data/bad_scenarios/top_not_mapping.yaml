# expect: 2:1: expected a mapping
- just
- a list
