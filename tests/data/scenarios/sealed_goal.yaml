# A free-flying short pipe whose goal lies inside a closed hollow box: the goal is a valid
# configuration (clear of every wall), but no path reaches it. `defvol plan` must end with
# "no path" within the time limit (tests/test_planner.cpp).
object:
  lattice: [6, 3, 3]
  size: [0.2, 0.04, 0.04]
  material: {young: 2.0e6, poisson: 0.3}
limits: {strain: 0.2, clearance: 0.005}
obstacles:                     # a box of 0.6 outside, walls 0.05 thick, centred at (1, 0, 0)
  - {name: floor, box: [0.6, 0.6, 0.05], position: [1, 0, -0.275]}
  - {name: roof, box: [0.6, 0.6, 0.05], position: [1, 0, 0.275]}
  - {name: left, box: [0.6, 0.05, 0.5], position: [1, -0.275, 0]}
  - {name: right, box: [0.6, 0.05, 0.5], position: [1, 0.275, 0]}
  - {name: back, box: [0.05, 0.5, 0.5], position: [0.725, 0, 0]}
  - {name: front, box: [0.05, 0.5, 0.5], position: [1.275, 0, 0]}
start:
  constraint: rest
  position: [0, 0, 0]
goal:
  constraint: rest
  position: [0.9, 0, 0]
bounds:
  constraint: {x: [0.15, 0.21], y: [-0.05, 0.05], z: [-0.05, 0.05], theta: [-20, 20], phi: [-20, 20]}
  position: {min: [-0.5, -0.5, -0.5], max: [1.5, 0.5, 0.5]}
planner: {nodes_per_deformation: 5, neighbours: 5, enhancement_nodes: 2, seed: 1, time_limit: 3}
