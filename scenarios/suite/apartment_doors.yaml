# A free 1 m pipe carried through a flat under a ceiling: from the west room into a hall and out
# into the east room, through two doorways at opposite ends of the hall.
#
# The flat (assets/apartment.obj, one closed shell): inside x in [-2.0, 2.0], y in [-1.0, 1.0],
# z in [0, 1.2], under a ceiling. Two partitions 0.1 thick (x in [-0.55, -0.45] and
# [0.45, 0.55]) make a west room (1.45 x 2.0), a hall 0.9 wide and an east room. Each has one
# doorway, 0.5 wide and 0.9 high (z in [0, 0.9]): the west one at the hall's north end
# (y in [0.3, 0.8]), the east one at its south end (y in [-0.8, -0.3]), 1.1 m apart along y.
# The rooms are closed (walls, floor and ceiling are one solid), so the doorways are the only
# way across.
#
# What makes it hard: the pipe (L = 1.0, t = 0.05) is twice a doorway's width and longer than a
# doorway is high (0.9) and than the hall is wide (0.9). A straight bar crosses a doorway of
# width w = 0.5 in a wall of depth d = 0.1 only within 73 degrees of the wall's normal
# (d sin(a) + t <= w cos(a)), so it has to be turned across the partition to pass each doorway,
# and in the hall, where it does not fit level along x (1.0 > 0.9 - 2 x 0.005), it has to be
# swung round to run along the hall (y) or tilted up across it, carried 1.1 m south and swung
# back into the east doorway, all under the 1.2 m ceiling. Two narrow passages in series with a turn between them; the pipe
# need not bend (rigid placements pass: the doorway and hall configurations below are valid).
#
# Key configurations, checked valid in tests/test_scenario.cpp: straight through the west
# doorway along +x (face A at (-1.0, 0.55, 0.45), B at x = 0.0 in the hall), straight along the
# hall (face A at (0, -0.5, 0.6) pointing +y), and straight through the east doorway (face A at
# (0, -0.55, 0.45) pointing +x, B at x = 1.0 in the east room).
name: apartment_doors
kind: plan

object:
  lattice: [21, 3, 3]
  size: [1.0, 0.05, 0.05]      # [m]; spacing 0.05 x 0.025 x 0.025
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: flat
    mesh: ../../assets/apartment.obj
    position: [0, 0, 0]
    opacity: 0.3

start:                         # west room, along its west wall
  constraint: rest
  position: [-1.6, -0.5, 0.6]
  rpy: [0, 0, 90]
goal:                          # east room, along its east wall
  constraint: rest
  position: [1.6, 0.5, 0.6]
  rpy: [0, 0, -90]

bounds:
  constraint:
    x: [0.8, 1.01]
    y: [-0.3, 0.3]
    z: [-0.3, 0.3]
    theta: [-60, 60]
    phi: [-60, 60]
  position:                    # the flat's inside
    min: [-1.95, -0.95, 0.05]
    max: [1.95, 0.95, 1.15]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5
  corridor_fraction: 0.5
