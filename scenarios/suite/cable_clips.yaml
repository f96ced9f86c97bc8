# An anchored cable laid into two open clips, as a harness is routed: the goal shape runs through
# both, and each must be entered from above.
#
# The clips (assets/u_clip.obj): U-shaped cradles 0.04 deep along the cable, their channel 0.09
# wide with its floor 0.045 below the cable's centre line and its rim 0.05 above it. The cable is
# 1.25 long with a 0.05 x 0.05 section: in a channel it has 0.02 m on each side and below (0.015
# beyond the clearance margin), and its top is 0.025 under the rim. The clips stand where the
# goal's minimum-energy shape passes, centred on it and square to it: on the centre line at masses
# i = 14 and i = 20 of 26 (`defvol minimize --lattice 26x3x3 --size 1.25,0.05,0.05 --constraint
# 0.4,0.65,0.15,160,10`), turned to its tangent there, opening upwards, 0.23 m and 0.51 m off the
# start's straight line.
#
# What makes it hard: the goal is bent through 160 degrees, and both clips have to take the cable
# at once, through their tops. From above, the cable comes down into two 0.09 m channels 0.3 m
# apart along it, whose rims it must clear by the margin until it is in: a descent of some 0.08 m
# during which the parts at both clips stay within 0.015 m of the channels' middles across them.
# Face B raised straight up from the goal drifts the cable at clip 1 sideways into its wall
# (from 0.06 m up); raised while moved 0.04 m along x and -0.04 m along y per 0.2 m up, it comes
# out of both clips cleanly (tests/test_scenario.cpp checks that lift). The straight-line motion
# from start to goal sweeps the cable into the clips' sides (checked too).
#
# The closed-ring version of this scene, whose goal looks like an isolated pocket for a model with
# no contact, is scenarios/hard/cable_rings.yaml.
name: cable_clips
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
    mesh: ../../assets/u_clip.obj
    position: [0.6157, 0.2251, 0.0328]
    rpy: [0, -10.4, 65.9]
  - name: clip_2               # at mass 20 of the goal shape
    mesh: ../../assets/u_clip.obj
    position: [0.5912, 0.5038, 0.0988]
    rpy: [0, -13.3, 123.48]

start:                         # straight out of the base
  constraint: rest
goal:                          # in both clips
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
