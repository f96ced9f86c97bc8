# An anchored 1.5 m cable from the foot of a wall, up over it and down behind it.
#
# The wall (assets/low_wall.obj) stands on the ground, 4 long (x in [-2, 2]), 0.3 thick
# (y in [-0.15, 0.15]) and 0.55 high. Face A is held 0.1 in front of it (y = -0.25) and 0.1
# above the ground, at x = 0, pointing up (+z); the cable starts straight up from it.
#
# Why a straight cable cannot reach the goal: the goal has face B behind the wall (y = 0.25),
# 0.1 above the ground; a straight axis from A to B stays below 0.55 and so runs through the
# wall, and it cannot reach round an end of the wall (2 m from A along it; the cable is 1.5).
# And no straight cable has its ends 0.5 apart.
#
# Why a bent one can: the goal itself, an inverted U (face B held at (0, 0.5, 0) from A and turned
# 180 degrees) whose turn clears the wall's top by more than 0.05: checked valid by
# tests/test_scenario.cpp (BendingScenarios).
name: cable_over_wall
kind: plan

object:
  lattice: [31, 3, 3]
  size: [1.5, 0.04, 0.04]      # [m]; spacing 0.05 x 0.02 x 0.02
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

anchor:                        # face A, fixed: at the wall's foot, pointing up
  position: [0, -0.25, 0.1]
  rpy: [0, -90, 0]

obstacles:
  - name: ground
    box: [4.4, 2.4, 0.05]
    position: [0, 0, -0.025]
  - name: wall
    mesh: ../../assets/low_wall.obj
    position: [0, 0, 0]
    colour: [0.7, 0.6, 0.5]

start:
  constraint: rest
goal:
  constraint: {x: 0.0, y: 0.5, z: 0.0, theta: 180, phi: 0}

bounds:
  constraint:
    x: [-0.4, 1.51]
    y: [-1.0, 1.0]
    z: [-1.0, 1.0]
    theta: [-180, 180]
    phi: [-90, 90]

planner:
  nodes_per_deformation: 1
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  corridor_fraction: 0.5
