# A free 0.6 m rod pushed into the core of OMPL.app's Spirelli coil, along the coil's axis.
#
# The world (spirelli_env.dae, 42 736 triangles, scale 0.01 to metres): a helix of hollow,
# double-walled tube, its axis along x at y = 0.094, z = 0.254, from x = -0.035 to 0.593,
# about 3.5 turns 0.18 apart; the tube's walls span radii 0.107 to 0.141 from the axis, so the
# core is free within 0.107 of it, and the turns leave gaps about 0.15 wide between them. Small
# supports stand at both ends below the coil.
#
# What makes it hard: the goal has the rod (L = 0.6, t = 0.04) wholly inside the core, on the
# axis; fully inside, a straight rod is tilted from the axis by at most alpha with
# L sin(alpha) + t cos(alpha) <= 2 r = 0.214: alpha <= 16.1 degrees, so it has to be lined up
# with the coil outside, beyond an end, and pushed in; or slipped between turns, which a 0.6 m rod
# can only do across the core. The start lies above the coil and along it, so that the way straight
# down crosses every turn. And the world is
# dense: every check near the coil is near thousands of triangles (the scene that measures
# `bench plan`'s collision checks per second on a large mesh).
#
# Key configurations, checked valid by `defvol check`: the start and the goal.
name: spirelli_rod
kind: plan

object:
  lattice: [13, 3, 3]
  size: [0.6, 0.04, 0.04]      # [m]; spacing 0.05 x 0.02 x 0.02
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: coil
    mesh: ../../assets/ompl_app/spirelli_env.dae
    scale: 0.01                # OMPL.app's units to metres: a coil 0.63 m long
    position: [0, 0, 0]

start:                         # above the coil, along it: straight down crosses every turn
  constraint: rest
  position: [0.0, 0.094, 0.475]
  rpy: [0, 0, 0]
goal:                          # in the core, on the axis, x from 0 to 0.6
  constraint: rest
  position: [0.0, 0.094, 0.254]
  rpy: [0, 0, 0]

bounds:
  constraint:
    x: [0.45, 0.61]
    y: [-0.3, 0.3]
    z: [-0.3, 0.3]
    theta: [-60, 60]
    phi: [-60, 60]
  position:
    min: [-0.8, -0.5, 0.05]
    max: [1.4, 0.7, 0.9]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5
  corridor_fraction: 0.5
