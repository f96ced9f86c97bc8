# A free-flying short pipe and a wall it could pass under, but face A is bounded above the
# wall's lower edge, so it cannot: the corridor search must find no passage within the bounds
# rather than a route under the wall that face A cannot follow (tests/test_planner.cpp; the
# defect: OMPL.app's cubicles, whose corridor ran under an open floor).
object:
  lattice: [6, 3, 3]
  size: [0.2, 0.04, 0.04]
  material: {young: 2.0e6, poisson: 0.3}
limits: {strain: 0.2, clearance: 0.005}
obstacles:                     # x in [0.475, 0.525], y in [-1, 1], z in [-0.1, 1]
  - {name: wall, box: [0.05, 2.0, 1.1], position: [0.5, 0, 0.45]}
start:
  constraint: rest
  position: [0, 0, 0.2]
goal:
  constraint: rest
  position: [0.8, 0, 0.2]
bounds:
  constraint: {x: [0.15, 0.21], y: [-0.05, 0.05], z: [-0.05, 0.05], theta: [-20, 20], phi: [-20, 20]}
  position: {min: [-0.5, -0.5, 0.0], max: [1.5, 0.5, 0.5]}
planner: {nodes_per_deformation: 5, neighbours: 5, enhancement_nodes: 2, seed: 1, time_limit: 2}
