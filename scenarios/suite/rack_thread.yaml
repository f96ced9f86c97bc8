# A free 1.5 m pipe threaded lengthwise through a shelving rack of posts and beams, among stored
# crates: from the floor in front of the rack to lying through all four of its cross frames.
#
# The rack (assets/rack.obj): 1.26 long (x in [-0.63, 0.63]), 0.66 deep, 1.23 high; posts 0.06
# square at x = -0.6, -0.2, 0.2, 0.6 (y = +-0.3), beams 0.06 square along x and along y at
# z = 0.4, 0.8 and 1.2. At the middle level each cross frame leaves a window y in
# [-0.27, 0.27], z in [0.43, 0.77], and each bay's front and back a window 0.34 x 0.34. Crates
# (boxes) fill the lower level of the west bay and the upper level of the east bay, and one
# stands on the floor west of the rack.
#
# What makes it hard: the goal has the pipe (L = 1.5, t = 0.05) through all four cross frames,
# sticking out 0.12 at both ends, and the start lies parallel to it 0.9 m in front of the rack,
# where the straight move between them runs into the front posts and beams. A straight bar lies
# through both end frames' windows (1.26 apart, outer faces) only if d sin(a) + t <= h cos(a)
# with d = 1.26: within 12.9 degrees of x in the vertical plane (h = 0.34) and 21.1 degrees in
# the horizontal one (h = 0.54). So the pipe has to be brought round to one end of the rack,
# lined up with the frames to within those angles, and pushed in end first through four windows
# in series, or worked in through the bays' front windows (0.34 square, far shorter than the
# pipe) and turned inside a rack only 0.54 deep, which takes bending. The end-on way needs no
# bending: a narrow passage for placements, 1.5 m long.
#
# Key configurations, checked valid in tests/test_scenario.cpp: the goal, and the pipe half
# threaded, face A at (0, 0, 0.6) pointing +x (through the frames at x = 0.2 and 0.6, out to
# x = 1.5), and lined up east of the rack, face A at (0.7, 0, 0.6).
name: rack_thread
kind: plan

object:
  lattice: [31, 3, 3]
  size: [1.5, 0.05, 0.05]      # [m]; spacing 0.05 x 0.025 x 0.025
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: ground
    box: [5.0, 2.6, 0.05]
    position: [0, 0, -0.025]
  - name: rack
    mesh: ../../assets/rack.obj
    position: [0, 0, 0]
    colour: [0.55, 0.6, 0.7]
  - {name: crate_low, box: [0.3, 0.5, 0.3], position: [-0.4, 0, 0.18]}      # west bay, lower level
  - {name: crate_high, box: [0.3, 0.5, 0.3], position: [0.4, 0, 1.0]}       # east bay, upper level
  - {name: crate_floor, box: [0.4, 0.4, 0.6], position: [-1.3, -0.6, 0.3]}  # west of the rack

start:                         # on the floor in front of the rack, along +x
  constraint: rest
  position: [-0.75, -0.9, 0.6]
  rpy: [0, 0, 0]
goal:                          # through all four cross frames at the middle level
  constraint: rest
  position: [-0.75, 0, 0.6]
  rpy: [0, 0, 0]

bounds:
  constraint:
    x: [1.2, 1.51]
    y: [-0.4, 0.4]
    z: [-0.4, 0.4]
    theta: [-60, 60]
    phi: [-60, 60]
  position:
    min: [-2.3, -1.2, 0.1]
    max: [2.3, 1.2, 1.5]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5         # the frames' windows are narrow passages for placements
  corridor_fraction: 0.5
