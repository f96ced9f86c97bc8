# A free 1.5 m hose pushed into a U-shaped duct, round its bend and back out towards the mouth it
# did not come in by, to lie wholly inside it.
#
# The duct (assets/u_bend_duct.obj): a block x in [0, 0.9], y in [-0.3, 0.8], z in [0.1, 0.5]
# with a duct of square section 0.16 (z in [0.22, 0.38]): in through the -x face at
# y in [-0.08, 0.08], 0.52 along +x to a chamber x in [0.52, 0.75] across y in [-0.08, 0.58],
# and 0.52 back along -x at y in [0.42, 0.58] to a second mouth on the -x face. The hose starts
# outside, straight and lined up with the first mouth.
#
# Why a straight hose cannot be in the goal: the goal has the hose wholly inside the duct, whose
# bounding box (0.75 x 0.66 x 0.16) has a diagonal of 1.01, shorter than the hose (L = 1.5); no
# straight segment that long fits, so every configuration inside the duct is bent.
#
# Why a bent one can: the goal, a U (face B held at (0, 0.5, 0) from A and turned 180 degrees)
# with face A 0.05 inside the first mouth and face B 0.05 inside the second, its turn in the
# chamber: checked valid by tests/test_scenario.cpp (BendingScenarios), 0.02 m or more from the
# walls. To get there the hose has to be fed in at the first mouth and bent round as it goes.
name: hose_u_bend
kind: plan

object:
  lattice: [31, 3, 3]
  size: [1.5, 0.04, 0.04]      # [m]; spacing 0.05 x 0.02 x 0.02
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: ground
    box: [3.6, 2.4, 0.05]
    position: [-0.4, 0.25, -0.025]
  - name: duct
    mesh: ../../assets/u_bend_duct.obj
    position: [0, 0, 0]
    colour: [0.6, 0.62, 0.58]

start:                         # outside, lined up with the first mouth
  constraint: rest
  position: [-1.7, 0.0, 0.3]
  rpy: [0, 0, 0]
goal:                          # the U inside the duct
  constraint: {x: 0.0, y: 0.5, z: 0.0, theta: 180, phi: 0}
  position: [0.05, 0.0, 0.3]
  rpy: [0, 0, 0]

bounds:
  constraint:
    x: [-0.2, 1.51]
    y: [-0.8, 0.8]
    z: [-0.4, 0.4]
    theta: [-180, 180]
    phi: [-60, 60]
  position:
    min: [-2.0, -0.6, 0.1]
    max: [1.2, 1.2, 0.6]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5
  corridor_fraction: 0.5
