# An anchored 1.2 m cable woven through a rack: in front of its first post, behind the middle
# one, in front of the third.
#
# The rack (assets/weave_rack.obj): three posts 0.04 square, centred at x = -0.33, 0 and 0.37 in
# the plane y = 0, between a bottom rail on the ground (z in [0, 0.04]) and a top rail
# (z in [0.8, 0.84]), both 1.2 long (x in [-0.6, 0.6]). Face A is held 0.2 in front of the rack
# (y = -0.2) at x = -0.45, z = 0.3, pointing +x; the cable starts straight along +x, in front of
# every post.
#
# Why a straight cable cannot reach the goal: the goal has the cable in front of the first and
# the third post (y < -0.02 at x = -0.33 and 0.37) and behind the middle one (y > 0.02 at x = 0),
# so its axis crosses the rack's plane at least twice; a straight axis crosses a plane at most
# once.
#
# Why a bent one can: the goal itself, face B held at (0.9, 0, 0) from A and turned -30 degrees
# (yaw), a buckled arc that bows 0.35 behind A's line at the middle post: checked valid by
# tests/test_scenario.cpp (BendingScenarios), with the crossings where the header says. To get
# there face B has to thread behind the middle post through the rack's first window and come
# back through the second: with A only 0.4 from that window and 1.2 of cable, the cable makes a
# loop in front as B goes through, which rises to z = 0.57 (the windows are 0.76 tall for it;
# 0.48, with the top rail at 0.52, left no way). The planner follows B's threading route
# (planning/passages/threading_route.h).
name: cable_weave
kind: plan

object:
  lattice: [25, 3, 3]
  size: [1.2, 0.03, 0.03]      # [m]; spacing 0.05 x 0.015 x 0.015
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: ground
    box: [2.4, 1.6, 0.05]
    position: [0, 0, -0.025]
  - name: rack
    mesh: ../../assets/weave_rack.obj
    position: [0, 0, 0]
    colour: [0.55, 0.6, 0.7]

anchor:                        # face A, fixed
  position: [-0.45, -0.2, 0.3]
  rpy: [0, 0, 0]

start:
  constraint: rest
goal:
  constraint: {x: 0.9, y: 0.0, z: 0.0, theta: -30, phi: 0}

bounds:
  constraint:
    x: [0.3, 1.21]
    y: [-0.6, 0.8]
    z: [-0.28, 0.5]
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
