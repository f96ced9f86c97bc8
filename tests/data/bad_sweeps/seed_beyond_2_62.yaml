# expect: 3:12: seeds[1]: 4611686018427387905 is out of range; expected a seed: a whole number from 1 to 4611686018427387904 (2^62)
scenarios: [../../../scenarios/small_post.yaml]
seeds: [1, 4611686018427387905]
