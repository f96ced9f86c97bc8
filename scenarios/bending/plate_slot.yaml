# A free 0.5 x 0.5 plate through a slot in a wall, narrower than the plate is wide and long.
#
# The wall (assets/narrow_slot_wall.obj) stands in the x-z plane, 0.05 thick (y in
# [-0.025, 0.025]), 4 wide and 2 high, with a slot 0.476 x 0.125 through it: x in
# [-0.238, 0.238], z in [0.3375, 0.4625]. The plate (0.02 thick) starts flat on the south side
# and ends flat on the north side.
#
# Why a flat plate cannot pass: while it passes, the wall's mid-plane cuts it along a segment
# that lies in the slot. A segment that cuts a 0.5 x 0.5 square into two parts each holding two
# corners crosses two opposite sides, so it is at least 0.5 long; one that cuts off a single
# corner leaves the plate mostly on one side. Going from one side to the other the cut has to
# pass between the two, through a segment at least 0.5 long, longer than the slot's diagonal
# sqrt(0.476^2 + 0.125^2) = 0.492. (The plate's thickness only makes it harder.)
#
# Why a bent one can: the plate bent a quarter turn about its width (face B held at
# (0.3183, 0, 0.3183) from A and pitched 90 degrees: a quarter cylinder of radius 0.318), its
# chord along the slot and its width through the wall — face A at (-0.2251, 0, 0.4483),
# rpy [0, 45, 0]. Its section is 0.464 x 0.111, inside the slot by 0.006 on every side: checked
# valid by tests/test_scenario.cpp (BendingScenarios). The margin here is 2 mm.
name: plate_slot
kind: plan

object:
  lattice: [11, 11, 2]
  size: [0.5, 0.5, 0.02]       # [m]; spacing 0.05 x 0.05 x 0.02
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.002             # [m]

obstacles:
  - name: ground
    box: [4.0, 4.0, 0.05]
    position: [0, 0, -0.025]
  - name: wall
    mesh: ../../assets/narrow_slot_wall.obj
    position: [0, 0, 0]
    colour: [0.7, 0.68, 0.62]

start:                         # flat, south of the wall, level with the slot
  constraint: rest
  position: [-0.25, -0.5, 0.4]
  rpy: [0, 0, 0]
goal:                          # the same north of it
  constraint: rest
  position: [-0.25, 0.5, 0.4]
  rpy: [0, 0, 0]

bounds:
  constraint:
    x: [0.3, 0.51]
    y: [-0.1, 0.1]
    z: [-0.1, 0.4]
    theta: [-30, 30]
    phi: [-90, 90]
  position:
    min: [-0.8, -1.0, 0.1]
    max: [0.8, 1.0, 1.0]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5
  corridor_fraction: 0.5
