# An anchored cable whose free end has to be threaded end-on through a grommet: a small square
# hole in a large plate that stands across its way.
#
# The plate (assets/grommet_plate.obj): 1.6 x 1.6, 0.04 thick, with a square hole of side
# w = 0.12 through its centre. The cable is 1.2 long with a 0.04 x 0.04 section (t), so in the
# hole it has 0.04 m on each side (0.035 beyond the clearance margin). The goal is a planar arc
# (`defvol minimize --lattice 25x3x3 --size 1.2,0.04,0.04 --constraint 0.99,0.57,0,60,0`: face B
# turned 60 degrees), and the plate stands where it passes, its hole centred on the arc's
# centreline at mass i = 21 of 25 and square to its tangent there (yaw 52.77 degrees), so that
# the last 0.15 m of the cable is through the hole.
#
# What makes it hard: the start is bent a quarter turn the other way (face B at (0.76, -0.76, 0)
# pointing -y), wholly on the anchor's side of the plate, whose edges are 0.8 from the hole, so
# face B has to be swung round to the hole and pushed through it end first. A straight end of
# section t passes a hole of width w in a plate of depth d = 0.04 tilted by at most alpha from the
# hole's axis with
#     d sin(alpha) + t <= w cos(alpha):  alpha <= 53.1 degrees in the plane of a side
# (57.8 in a diagonal plane), but only within 0.04 of the hole's centre: face B's five
# parameters have to hit that window, and then the part already through has to stay in the hole
# while the end is carried on to the goal, a thin slice of the 5-D space. The straight-line
# motion from start to goal collides. Checked in tests/test_scenario.cpp: the goal passes the
# hole with more than 0.02 m of clearance, and so does the end pushed 0.02, 0.05, 0.08 and
# 0.11 m through it on the way (face B on the goal's arc past the hole, turned from the hole's
# axis towards the goal's 60 degrees in proportion).
name: grommet_plate
kind: plan

object:
  lattice: [25, 3, 3]
  size: [1.2, 0.04, 0.04]      # [m]; spacing 0.05 x 0.02 x 0.02
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

anchor:                        # face A, fixed to the base, pointing along +x
  position: [0, 0, 0]
  rpy: [0, 0, 0]

obstacles:
  - name: base
    box: [0.2, 0.3, 0.3]
    position: [-0.11, 0, 0]
  - name: plate                # its hole at mass 21 of the goal shape
    mesh: ../../assets/grommet_plate.obj
    position: [0.9062, 0.4457, 0]
    rpy: [0, 0, 52.77]
    opacity: 0.5

start:                         # bent a quarter turn to -y, short of the plate
  constraint: {x: 0.76, y: -0.76, z: 0, theta: -90, phi: 0}
goal:                          # through the hole, its last 0.15 m beyond it
  constraint: {x: 0.99, y: 0.57, z: 0, theta: 60, phi: 0}

bounds:
  constraint:
    x: [0.1, 1.2]
    y: [-1.0, 1.0]
    z: [-0.6, 0.6]
    theta: [-180, 180]
    phi: [-80, 80]

planner:
  nodes_per_deformation: 1
  neighbours: 8
  enhancement_nodes: 20
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
