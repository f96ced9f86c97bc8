# l_hole.yaml with the finite-element model (model: fem, neo-Hookean): the same pipe, block and
# settings, its shapes the minima of the solid's energy rather than the springs'.
#
# Fig. 6 of the paper: a free-flying elastic pipe goes through an L-shaped hole inside a cube.
#
# The block (assets/l_hole_block.obj, made by assets/make_assets.py): a cube of side 0.8 centred
# on the origin, hanging under a 2.6 x 2.6 x 0.05 plate whose top is at z = 0.45. The tunnel has a
# square section w = 0.22: down from the plate's top at the centre to the cube's centre, then out
# through the cube's +x face. The plate is our addition: without it a free pipe would simply fly
# around the cube. With face A's position bounded to |x|, |y| <= 0.6 and the pipe 0.6 long, no
# point of the pipe gets within 0.1 of the plate's edge, so the tunnel is the only way down.
#
# Corner bound (why the pipe cannot pass rigidly). A rigid bar of length L and thickness t turns a
# right-angled corner between corridors of width w only if, at 45 degrees with its inner side on
# the inner corner and both ends on the outer walls, it fits:
#     L <= 2 (sqrt(2) w - t) = 2 (0.3111 - 0.04) = 0.542 m.
# Tilting the bar across the tunnel's other dimension gains at most (w - t) = 0.18 m of depth:
#     L <= sqrt(0.542^2 + 0.18^2) = 0.571 m.
# The 45-degree end points lie about 1.5 w = 0.33 m from the corner's centre, inside both legs
# (0.45 m up, 0.40 m out), so the corridors' finite length does not help. The pipe is
# L = 0.60 m > 0.571 m: it must bend.
#
# Bent, it fits: with face A at (-0.075, 0, 0.284), pointing down, and face B at
# (x 0.359, z 0.359, phi 90) in A's frame — B pointing along the horizontal leg — the minimum-
# energy shape wraps the inner corner with strain 0.083 (limit 0.15) and 0.014 m of clearance
# (tests/test_scenario.cpp checks this configuration).
#
# The planner finds that passage through the workspace corridor (README, "Planning"): A* from the
# start's centroid to the goal's finds the tunnel, and half the deformations are laid along it.
# Without it (corridor_fraction: 0) the corner configurations are about one random deformation in
# 10^5 and 600 s runs end with no path.
name: l_hole_fem
kind: plan

object:
  lattice: [21, 3, 3]          # the paper's 21 x 3 x 3
  size: [0.6, 0.04, 0.04]      # [m]; spacing 0.03 x 0.02 x 0.02
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5
  model: fem                   # finite elements over the hull (README "Model")
  law: neo-hookean

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: block
    mesh: ../assets/l_hole_block.obj
    opacity: 0.35              # drawn see-through, so that the tunnel inside shows

start:                         # above the tunnel's mouth, hanging straight down
  constraint: rest
  position: [0, 0, 1.1]
  rpy: [0, 90, 0]              # roll, pitch, yaw [deg]: the pipe's +x turned to -z
goal:                          # out of the cube's +x face, lying along +x
  constraint: rest
  position: [0.55, 0, 0]
  rpy: [0, 0, 0]

bounds:
  constraint:                  # face B in face A's frame [m, degrees]
    x: [0.3, 0.61]
    y: [-0.45, 0.45]
    z: [-0.45, 0.45]
    theta: [-110, 110]
    phi: [-90, 90]
  position:                    # face A's origin in the world [m]
    min: [-0.6, -0.6, -0.3]
    max: [0.6, 0.6, 1.2]

planner:
  nodes_per_deformation: 20    # N (the paper: 200)
  neighbours: 10               # K (the paper: 20)
  enhancement_nodes: 10        # M
  seed: 1
  time_limit: 600              # [s]
  resolution: 0.5              # a step moves no mass more than 1 cm
  corridor_fraction: 0.5       # deformations laid along the start-to-goal corridor
  end_shape_fraction: 0        # the start's and goal's shapes are straight, and a straight pipe
                               # cannot round the corner (the bound above): re-placing them adds
                               # nodes that cannot help (seeds 1-5: 4-53 s, median 10 s, without
                               # them; seed 2 took 114 s with the default 0.2)

render:
  width: 1280
  height: 720
  camera: {eye: [1.9, -2.2, 1.25], target: [0.15, 0, 0.2], up: [0, 0, 1], fov: 38}
  frames: 150
  snapshots: 6
  snapshot_style: overlay
