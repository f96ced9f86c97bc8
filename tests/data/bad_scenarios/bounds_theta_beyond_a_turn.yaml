# expect: 25:12: bounds.constraint.theta: [-720, 150] reaches beyond ±360 degrees
name: bounds_theta_beyond_a_turn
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
    theta: [-720, 150]
    phi: [-60, 60]
planner:
  neighbours: 8
  seed: 0
