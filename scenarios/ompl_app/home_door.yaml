# A free 1.3 m pipe through the one doorway between OMPL.app's Home's south room and the north
# room behind it: longer than the house is high, so it has to go through lying down.
#
# Frame and ceiling as in home_hallway.yaml (rpy [-90, 0, 0], scale 0.01; the ceiling box is
# ours, 6 mm above the walls). Measured in the mesh (metres): the wall between the rooms lies at
# y in [-0.286, -0.050], from x = -2.77 east, with one doorway at x in [-1.751, -1.031], 0.72 m
# wide and full height; floor top z = 0.236, walls' tops z = 1.417.
#
# What makes it hard: the pipe (1.3 m) is longer than the 1.18 m from floor to ceiling, so it
# can neither stand up nor be tipped over on its end; it starts and ends lying parallel to the
# wall, and a straight bar of thickness t = 0.05 crosses a doorway of width w = 0.72 in a wall of
# depth d = 0.236 only within 68 degrees of the wall's normal (d sin(a) + t <= w cos(a)): it has
# to be swung round by at least 22 degrees in the south room, pushed through, and swung back in the
# north room, below the ceiling and clear of the furniture. Face A is bounded to the two rooms
# (x in [-2.5, 0]), which keeps the long way round, through the west hallway, out of reach.
name: home_door
kind: plan

object:
  lattice: [27, 3, 3]
  size: [1.3, 0.05, 0.05]      # [m]; spacing 0.05 x 0.025 x 0.025
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.01              # [m]

obstacles:
  - name: home
    mesh: ../../assets/ompl_app/Home_env.dae
    scale: 0.01                # OMPL.app's units to metres: a 7.1 m house
    rpy: [-90, 0, 0]           # stands the SketchUp model on its floor (see above)
    position: [0, 0, 0]
  - name: ceiling              # ours: closes the roofless house
    box: [7.1, 7.1, 0.05]
    position: [-0.294, -0.168, 1.4485]
    opacity: 0.15

start:                         # south room, lying along +x, 0.3 m from the wall
  constraint: rest
  position: [-2.0, -0.6, 0.7]
  rpy: [0, 0, 0]
goal:                          # north room, lying along -x, 0.45 m beyond the wall
  constraint: rest
  position: [-0.7, 0.4, 0.7]
  rpy: [0, 0, 180]

bounds:
  constraint:
    x: [1.05, 1.31]
    y: [-0.3, 0.3]
    z: [-0.3, 0.3]
    theta: [-60, 60]
    phi: [-60, 60]
  position:                    # the south room and the north one, floor to ceiling
    min: [-2.5, -2.8, 0.27]
    max: [0.0, 2.4, 1.39]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5
  corridor_fraction: 0.5
