# An anchored cable threaded through two closed rings, in order: the goal shape runs through
# both. Kept out of the suite as an open problem: no run has solved it, and the goal looks like an
# isolated pocket of the free space. The model has no contact, so a cable already in a ring cannot
# be slid along through it; its shape is the free minimum for face B's pose, and that shape must
# miss both rings. Measured with probes of this scene (not part of the tests): face B drawn back
# from the goal along its own axis collides from 4 cm on; of 400 random B poses within 8 cm and
# 18 deg of the goal's, 23 are clear, the furthest of them 1.8 cm back along B's axis (within
# 4 cm / 9 deg: 7 of 400). `defvol bench suite --dir scenarios/hard` plans it. The suite's
# cable_clips.yaml is the same cable into open clips, which it can be pressed into from above.
#
# The rings (assets/clip.obj): square frames 0.2 x 0.2 with a 0.1 x 0.1 opening, 0.04 deep. The
# cable is 1.25 long with a 0.05 x 0.05 section, so inside an opening it has 0.025 m on each side
# (0.02 beyond the clearance margin). The clips stand where the goal's minimum-energy shape
# passes, centred on it and square to it: on the centreline at masses i = 14 and i = 20 of 26
# (`defvol minimize --lattice 26x3x3 --size 1.25,0.05,0.05 --constraint 0.4,0.65,0.15,160,10`),
# turned to its tangent there, 0.23 m and 0.51 m off the start's straight line.
#
# What makes it hard: the goal is a configuration in which the cable goes through both openings,
# so face B has to be led through clip 1 and then through clip 2 while the rest of the cable
# follows it in; any shape in between has to keep the part of the cable already threaded inside
# the openings. Each opening is a 0.1 x 0.1 window for a 0.05 cable: the threading moves are a
# thin slice of the 5-D space of face B's poses, and the straight-line motion from start to goal
# collides (tests/test_scenario.cpp checks it).
name: cable_rings
kind: plan

object:
  lattice: [26, 3, 3]
  size: [1.25, 0.05, 0.05]     # [m]; spacing 0.05 x 0.025 x 0.025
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
  - name: clip_1               # at mass 14 of the goal shape
    mesh: ../../assets/clip.obj
    position: [0.6157, 0.2251, 0.0328]
    rpy: [0, -10.4, 65.9]
  - name: clip_2               # at mass 20 of the goal shape
    mesh: ../../assets/clip.obj
    position: [0.5912, 0.5038, 0.0988]
    rpy: [0, -13.3, 123.48]

start:                         # straight out of the base
  constraint: rest
goal:                          # through both clips
  constraint: {x: 0.4, y: 0.65, z: 0.15, theta: 160, phi: 10}

bounds:
  constraint:
    x: [0.1, 1.25]
    y: [-0.6, 1.1]
    z: [-0.5, 0.6]
    theta: [-180, 180]
    phi: [-80, 80]

planner:
  nodes_per_deformation: 1
  neighbours: 8
  enhancement_nodes: 20
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
