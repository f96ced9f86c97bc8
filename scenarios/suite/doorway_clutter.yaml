# A free 1 m pipe carried from one cluttered room to the next through a doorway.
#
# Two rooms, each 3.0 x 1.5 (x in [-1.5, 1.5]; y in [-1.5, 0] and [0, 1.5]) and 1.2 high, under
# a ceiling, split by a partition 0.1 thick (y in [-0.05, 0.05]) with one doorway, 0.5 wide
# (x in [-0.25, 0.25]) and 0.9 high, near the middle. Each room holds clutter: crates and a
# column. All obstacles are boxes and cylinders. Rooms and ceiling are closed, so the doorway is
# the only way across.
#
# What makes it hard: the pipe (1.0 m) is twice the doorway's width and longer than the doorway
# is high (0.9), so it can neither cross lying parallel to the partition (as it starts and ends)
# nor standing up. A straight bar of thickness t = 0.05 crosses a doorway of width w = 0.5 in a
# wall of depth d = 0.1 only within 73 degrees of the wall's normal (d sin(a) + t <= w cos(a)),
# so it has to be turned by at least 17 degrees in the south room, passed through and turned back
# in the north room. In the south
# room a column (x = 0.05, y = -0.95) stands between the start and the doorway, with a crate on
# either side of the way (x <= -0.3 and x >= 0.4); in the north room a crate (x in [0.25, 0.85])
# stands 0.28 m beyond the partition, just east of the doorway, and a column (x = -0.1, y = 1.0)
# between the doorway and the goal. A cluttered, mostly two-dimensional problem; the pipe never
# needs to bend.
name: doorway_clutter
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
  - name: ground
    box: [3.2, 3.2, 0.05]
    position: [0, 0, -0.025]
  - name: ceiling
    box: [3.2, 3.2, 0.05]
    position: [0, 0, 1.225]
    opacity: 0.2
  - {name: wall_west, box: [0.1, 3.2, 1.2], position: [-1.55, 0, 0.6], opacity: 0.3}
  - {name: wall_east, box: [0.1, 3.2, 1.2], position: [1.55, 0, 0.6], opacity: 0.3}
  - {name: wall_south, box: [3.2, 0.1, 1.2], position: [0, -1.55, 0.6], opacity: 0.3}
  - {name: wall_north, box: [3.2, 0.1, 1.2], position: [0, 1.55, 0.6], opacity: 0.3}
  - {name: partition_left, box: [1.25, 0.1, 1.2], position: [-0.875, 0, 0.6]}
  - {name: partition_right, box: [1.25, 0.1, 1.2], position: [0.875, 0, 0.6]}
  - {name: lintel, box: [0.5, 0.1, 0.3], position: [0, 0, 1.05]}
  # clutter, south room
  - {name: crate_s1, box: [0.5, 0.4, 0.5], position: [-0.55, -0.55, 0.25]}
  - {name: crate_s2, box: [0.4, 0.4, 0.8], position: [0.6, -0.45, 0.4]}
  - name: column_s
    cylinder: {radius: 0.08, height: 1.2}
    position: [0.05, -0.95, 0.6]
  # clutter, north room
  - {name: crate_n1, box: [0.6, 0.35, 0.6], position: [0.55, 0.5, 0.3]}
  - {name: crate_n2, box: [0.35, 0.5, 0.45], position: [-0.6, 0.7, 0.225]}
  - name: column_n
    cylinder: {radius: 0.08, height: 1.2}
    position: [-0.1, 1.0, 0.6]

start:                         # south room, along the back wall, behind the crates
  constraint: rest
  position: [-0.5, -1.25, 0.6]
  rpy: [0, 0, 0]
goal:                          # north room, along its back wall
  constraint: rest
  position: [0.5, 1.3, 0.75]
  rpy: [0, 0, 180]

bounds:
  constraint:
    x: [0.75, 1.01]
    y: [-0.35, 0.35]
    z: [-0.35, 0.35]
    theta: [-60, 60]
    phi: [-60, 60]
  position:
    min: [-1.45, -1.45, 0.05]
    max: [1.45, 1.45, 1.15]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5
  corridor_fraction: 0.5
