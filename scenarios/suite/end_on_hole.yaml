# A straight pipe through a square hole in a wall: it needs only the right orientation.
#
# The wall (assets/square_hole_wall.obj, made by assets/make_assets.py) stands in the y-z plane,
# 0.1 thick (x in [-0.05, 0.05]) and 2.4 x 2.4, with a square hole of side w = 0.14 through its
# centre. The pipe is 0.8 long with a 0.05 x 0.05 section. Face A is bounded to |y|, |z| <= 0.35,
# so no point of the pipe gets within 0.015 of the wall's edge (0.35 + 0.8 + 0.035 < 1.2): the
# hole is the only way from the start's side (x < 0) to the goal's (x > 0).
#
# Why orientation is needed. The start and goal lie parallel to the wall, along y. A straight bar
# of section t crosses a square tunnel of width w and length d (the wall's thickness) tilted by
# alpha from the tunnel's axis (x) only if
#     d sin(alpha) + t <= w cos(alpha):  alpha <= 37.6 degrees in the plane of a side,
# and alpha <= 44.6 degrees in a diagonal plane (w and t both times sqrt(2)), where the hole is
# widest. The pipe must be turned end-on, within 45 degrees of x, to pass: at least 45 degrees
# from where it starts and ends.
#
# Why bending is not. End-on and straight, the pipe's section leaves (w - t) / 2 = 0.045 m on
# every side, nine times the clearance margin: turn, push straight through along x, turn back.
# A rigid-body planner solves this; the deformation only has to stay near rest. (The end-on
# configuration through the hole is checked valid, with more than 0.04 m of clearance, in
# tests/test_scenario.cpp.)
name: end_on_hole
kind: plan

object:
  lattice: [17, 3, 3]
  size: [0.8, 0.05, 0.05]      # [m]; spacing 0.05 x 0.025 x 0.025
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: wall
    mesh: ../../assets/square_hole_wall.obj
    position: [0, 0, 0]
    opacity: 0.5

start:                         # in front of the wall, lying along +y
  constraint: rest
  position: [-0.45, -0.35, 0.1]
  rpy: [0, 0, 90]
goal:                          # behind it, lying along -y
  constraint: rest
  position: [0.45, 0.35, -0.1]
  rpy: [0, 0, -90]

bounds:
  constraint:
    x: [0.6, 0.81]
    y: [-0.3, 0.3]
    z: [-0.3, 0.3]
    theta: [-60, 60]
    phi: [-60, 60]
  position:
    min: [-0.9, -0.35, -0.35]
    max: [0.9, 0.35, 0.35]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5         # the hole is a narrow passage for placements
  corridor_fraction: 0.5
