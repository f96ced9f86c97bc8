# expect: 28:10: bounds.position.min: a coordinate is beyond 1e4 m
name: bounds_position_far
object:
  lattice: [10, 3, 3]
  size: [0.45, 0.04, 0.04]
  material: {young: 2.0e6, poisson: 0.3}
limits:
  strain: 0.2
  clearance: 0.005
obstacles:
  - name: post
    cylinder: {radius: 0.025, height: 0.3}
    position: [0.39, 0.15, -0.05]
start:
  constraint: rest
  position: [0, 0, 0]
goal:
  constraint: {x: 0.3, y: 0.28, z: 0, theta: 70, phi: 0}
  position: [0, 0, 0]
bounds:
  constraint:
    x: [0.1, 0.46]
    y: [-0.1, 0.4]
    z: [-0.1, 0.3]
    theta: [-30, 150]
    phi: [-60, 60]
  position:
    min: [-1e308, -1, -1]
    max: [1e308, 1, 1]
planner:
  neighbours: 8
  seed: 1
