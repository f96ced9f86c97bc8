# expect: 29:9: planner.seed: 4611686018427387905 is out of range; expected a seed: a whole number from 1 to 4611686018427387904 (2^62)
name: seed_beyond_2_62
object:
  lattice: [10, 3, 3]
  size: [0.45, 0.04, 0.04]
  material: {young: 2.0e6, poisson: 0.3}
limits:
  strain: 0.2
  clearance: 0.005
anchor:
  position: [0, 0, 0]
obstacles:
  - name: post
    cylinder: {radius: 0.025, height: 0.3}
    position: [0.39, 0.15, -0.05]
start:
  constraint: rest
goal:
  constraint: {x: 0.3, y: 0.28, z: 0, theta: 70, phi: 0}
bounds:
  constraint:
    x: [0.1, 0.46]
    y: [-0.1, 0.4]
    z: [-0.1, 0.3]
    theta: [-30, 150]
    phi: [-60, 60]
planner:
  neighbours: 8
  seed: 4611686018427387905
