# A free 1.5 m pole from one room into the next through a window, where the rooms are shallower
# than a straight pole needs: it passes only bent.
#
# The building (assets/two_rooms.obj, one closed shell): two rooms 2.4 long (x in [-1.2, 1.2]),
# 0.6 deep and 0.8 high (z in [0, 0.8]), the south one y in [-0.75, -0.15], the north one
# y in [0.15, 0.75], apart by a partition 0.3 thick with one window 0.3 x 0.3 through it
# (x in [-0.15, 0.15], z in [0.25, 0.55]).
#
# Why a straight pole cannot pass (L = 1.5, section t = 0.04): take the first moment some point
# of its axis reaches the north face of the partition (y = 0.15). The axis then crosses the whole
# partition inside the window, so over the partition's T = 0.3 it moves sideways by at most the
# diagonal of the window less the section, sqrt(2) (0.3 - 0.04) = 0.368: its angle to the
# partition's normal is alpha <= atan(0.368 / 0.3) = 50.8 degrees. The rest of the axis is in
# the south room and reaches L cos(alpha) - T >= 1.5 cos(50.8°) - 0.3 = 0.648 beyond the
# partition's south face, deeper than the room's 0.6. (The bound is generous: it lets the axis
# touch the window's edges.)
#
# Why a bent one can: the pole bent into a U, B held at (0, 0.5, 0) from A turned 180 degrees, its
# legs along the rooms (y = -0.25 and 0.25) and its turn through the window — face A at
# (-0.573, -0.25, 0.4), rpy [0, 0, 0]; checked valid by tests/test_scenario.cpp
# (BendingScenarios), 0.07 m or more from the building.
name: pole_rooms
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
  - name: building
    mesh: ../../assets/two_rooms.obj
    position: [0, 0, 0]
    colour: [0.7, 0.68, 0.62]

start:                         # lying along the south room, mid-depth
  constraint: rest
  position: [-0.75, -0.45, 0.4]
  rpy: [0, 0, 0]
goal:                          # the same in the north room
  constraint: rest
  position: [-0.75, 0.45, 0.4]
  rpy: [0, 0, 0]

bounds:
  constraint:
    x: [-0.6, 1.51]
    y: [-1.2, 1.2]              # wide enough for arcs up to a U: B is 2R = 0.95 across at a
    z: [-1.2, 1.2]              # half turn, and bends of 140-220 degrees are the ones that pass
    theta: [-180, 180]
    phi: [-60, 60]
  position:
    min: [-1.2, -0.75, 0.0]
    max: [1.2, 0.75, 0.8]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5
  corridor_fraction: 0.5
