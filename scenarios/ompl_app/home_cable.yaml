# An anchored cable in OMPL.app's Home: its end is carried from the large south room through the
# doorway in the wall to the north rooms, the cable's root staying fixed near the room's west
# wall.
#
# Frame and ceiling as in home_hallway.yaml (rpy [-90, 0, 0], scale 0.01; the ceiling box is
# ours). Measured in the mesh: the wall between the south room and the north rooms lies at
# y in [-0.286, -0.050] and its one doorway at x in [-1.751, -1.031] (0.72 m), full height.
#
# What makes it hard: the anchor is 0.36 m south of the wall and 0.25 m west of the doorway; the
# straight start reaches 0.53 m east of the doorway, and the goal puts face B in the middle of the
# doorway's width 0.45 m north of the wall, pointing north. The cable (1.5 m) has to bend through
# 90 degrees and run through the doorway, and the straight-line motion from start to goal (in
# face B's five parameters) sweeps the cable into the wall east of the doorway
# (tests/test_scenario.cpp checks that it collides): the end has to be drawn back west before it
# can go north. Like cable_frame, with the opening in a wall and the bend close to the anchor.
name: home_cable
kind: plan

object:
  lattice: [31, 3, 3]
  size: [1.5, 0.05, 0.05]      # [m]; spacing 0.05 x 0.025 x 0.025
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.01              # [m]

anchor:                        # face A, 0.36 m south of the wall, pointing east (+x)
  position: [-2.0, -0.65, 0.7]
  rpy: [0, 0, 0]

obstacles:
  - name: home
    mesh: ../../assets/ompl_app/Home_env.dae
    scale: 0.01
    rpy: [-90, 0, 0]
    position: [0, 0, 0]
  - name: ceiling
    box: [7.1, 7.1, 0.05]
    position: [-0.294, -0.168, 1.4485]
    opacity: 0.15

start:                         # straight along +x, parallel to the wall
  constraint: rest
goal:                          # B through the doorway, 0.45 m north of the wall, pointing north
  constraint: {x: 0.609, y: 1.05, z: 0.0, theta: 90, phi: 0}

bounds:
  constraint:
    x: [0.2, 1.5]
    y: [-0.6, 1.4]
    z: [-0.4, 0.6]
    theta: [-180, 180]
    phi: [-80, 80]

planner:
  nodes_per_deformation: 1     # anchored: one placement each
  neighbours: 8
  enhancement_nodes: 20
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
