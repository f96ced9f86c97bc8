# A free 0.8 m rod pushed into a coil spring wound round an arc, to lie wholly inside its core.
#
# The coil (assets/curved_coil.obj, 18 180 triangles), raised to z = 0.3: its axis is the arc of
# radius R = 0.5 about (0, 0, 0.3) in the plane z = 0.3, from 0 to 130 degrees (from +x towards
# +y); the wire (0.012 in radius) turns 0.07 from the axis once every 0.03 along it, so its core
# is free within r = 0.058 of the axis, and the gaps between its turns (0.006 at most) are far
# narrower than the rod (0.04). Its mouths are at (0.5, 0, 0.3), facing -y, and at 130 degrees.
# The rod starts outside, straight and lined up with the first mouth.
#
# Why a straight rod cannot be in the goal: the goal has the rod wholly in the core, a thick arc.
# A straight segment in it projects onto the arc's plane inside the annulus between R - r and
# R + r, where the longest segment is the tangent to the inner circle, 4 sqrt(R r) = 0.681 long
# (the arc's 130 degrees hold it: it needs 2 acos((R - r)/(R + r)) = 75 degrees); out of the
# plane it gains at most 2 r, so it is at most sqrt(0.681^2 + 0.116^2) = 0.691, shorter than the
# rod (L = 0.8).
#
# Why a bent one can: the goal, the rod on the arc from 19 to 110.7 degrees (face B held at
# (R sin a, R (1 - cos a), 0) from A and turned a = L / R = 91.67 degrees): checked valid by
# tests/test_scenario.cpp (BendingScenarios), its centre line within 0.001 of the axis. To get
# there the rod has to be fed in at the mouth and bent as it goes.
name: rod_coil
kind: plan

object:
  lattice: [17, 3, 3]
  size: [0.8, 0.04, 0.04]      # [m]; spacing 0.05 x 0.02 x 0.02
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: ground
    box: [3.0, 3.0, 0.05]
    position: [0.3, 0.0, -0.025]
  - name: coil
    mesh: ../../assets/curved_coil.obj
    position: [0, 0, 0.3]
    colour: [0.7, 0.55, 0.35]

start:                         # outside, lined up with the first mouth
  constraint: rest
  position: [0.5, -0.9, 0.3]
  rpy: [0, 0, 90]
goal:                          # on the coil's axis, from 19 to 110.7 degrees
  constraint: {x: 0.49979, y: 0.51460, z: 0.0, theta: 91.673, phi: 0}
  position: [0.47276, 0.16278, 0.3]
  rpy: [0, 0, 109]

bounds:
  constraint:
    x: [0.3, 0.81]
    y: [-0.6, 0.6]
    z: [-0.4, 0.4]
    theta: [-120, 120]
    phi: [-60, 60]
  position:
    min: [-0.4, -1.2, 0.1]
    max: [1.2, 1.0, 0.6]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5
  corridor_fraction: 0.5
