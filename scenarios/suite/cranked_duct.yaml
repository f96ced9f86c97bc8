# A free pipe pushed into a blind duct with two right-angled bends in perpendicular planes: in
# along +y, up a riser, then along +x to a closed end, where the goal lies (a pipedream-like
# crank, not a planar Z: the pipe has to change the plane it bends in between the corners).
#
# The block (assets/cranked_duct.obj): x in [-0.5, 1.2], y in [-0.9, 0.5], z in [-0.5, 1.2].
# The tunnel has a square section w = 0.22: in through the -y face at x, z in [-0.11, 0.11],
# along +y to the first bend (centre (0, 0, 0)), up +z to the second (centre (0, 0, 0.8)), then
# along +x (y in [-0.11, 0.11], z in [0.69, 0.91]) to its closed end at x = 1.0. It is a dead
# end, so the mouth is the only way in; the goal has the whole pipe in the last leg.
#
# Corner bound (why the pipe cannot pass rigidly), as in l_hole.yaml: a rigid bar of length L and
# thickness t turns a right-angled corner between corridors of width w only if
#     L <= 2 (sqrt(2) w - t) = 2 (0.3111 - 0.04) = 0.542 m,
# and tilting it across the tunnel's other dimension gains at most (w - t) = 0.18 m:
#     L <= sqrt(0.542^2 + 0.18^2) = 0.571 m.
# The 45-degree end points lie about 1.5 w = 0.33 m from a corner's centre; the legs are 0.9 (in),
# 0.8 (riser, between the corners' centres) and 1.0 (out, to the closed end) long, so neither
# the legs' ends nor the other corner help. The pipe is L = 0.60 m > 0.571 m: it must bend at
# both corners, first in the y-z plane, then in the x-z plane.
#
# Bent, it fits: l_hole's corner configuration (face B at (x 0.359, z 0.359, phi 90) in A's
# frame) turned to each corner is valid (tests/test_scenario.cpp checks both): at the first,
# face A at (0, -0.284, -0.075) pointing +y (rpy [0, 0, 90]), B pointing up the riser; at the
# second, face A at (-0.075, 0, 0.516) pointing +z (quaternion [0, 0.7071, 0, 0.7071]), B
# pointing along the last leg (+x).
name: cranked_duct
kind: plan

object:
  lattice: [21, 3, 3]
  size: [0.6, 0.04, 0.04]      # [m]; l_hole's pipe
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: duct
    mesh: ../../assets/cranked_duct.obj
    position: [0, 0, 0]
    opacity: 0.35

start:                         # in front of the mouth, pointing into it (+y)
  constraint: rest
  position: [0, -1.6, 0]
  rpy: [0, 0, 90]
goal:                          # in the last leg, face B 0.05 short of the closed end
  constraint: rest
  position: [0.35, 0, 0.8]
  rpy: [0, 0, 0]

bounds:
  constraint:
    x: [0.3, 0.61]
    y: [-0.45, 0.45]
    z: [-0.45, 0.45]
    theta: [-110, 110]
    phi: [-90, 90]
  position:
    min: [-0.6, -1.7, -0.6]
    max: [1.0, 0.4, 1.0]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  corridor_fraction: 0.5       # deformations laid along the tunnel
