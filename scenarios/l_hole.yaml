# Fig. 6 of the paper: a free-flying elastic pipe goes through an L-shaped hole inside a cube.
#
# The block (assets/l_hole_block.obj, made by assets/make_assets.py): a cube of side 0.8 centred
# on the origin, hanging under a 2.6 x 2.6 x 0.05 plate whose top is at z = 0.45. The tunnel has a
# square section w = 0.2: down from the plate's top at the centre to the cube's centre, then out
# through the cube's +x face. The plate is our addition: without it a free pipe would simply fly
# around the cube. With face A's position bounded to |x|, |y| <= 0.6 and the pipe 0.6 long, no
# point of the pipe gets within 0.1 of the plate's edge, so the tunnel is the only way down.
#
# Corner bound (why the pipe cannot pass rigidly). A rigid bar of length L and thickness t turns a
# right-angled corner between corridors of width w only if, at 45 degrees with its inner side on
# the inner corner and both ends on the outer walls, it fits:
#     L <= 2 (sqrt(2) w - t) = 2 (0.2828 - 0.04) = 0.486 m.
# Tilting the bar across the tunnel's other dimension gains at most (w - t) = 0.16 m of depth:
#     L <= sqrt(0.486^2 + 0.16^2) = 0.512 m.
# Both 45-degree end points lie inside the legs (0.30 m of leg beyond the corner is needed and
# the legs have 0.35 and 0.30 m), so the corridors' finite length does not help. The pipe is
# L = 0.60 m > 0.512 m: it must bend. Bent to a radius R its outer fibres stretch by about
# (t/2)/R, so the strain limit 0.15 allows R down to 0.13 m, well inside the tunnel's width.
name: l_hole
kind: plan

object:
  lattice: [21, 3, 3]          # the paper's 21 x 3 x 3
  size: [0.6, 0.04, 0.04]      # [m]; spacing 0.03 x 0.02 x 0.02
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: block
    mesh: ../assets/l_hole_block.obj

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
    x: [0.25, 0.61]
    y: [-0.35, 0.35]
    z: [-0.35, 0.35]
    theta: [-120, 120]
    phi: [-80, 80]
  position:                    # face A's origin in the world [m]
    min: [-0.6, -0.6, -0.3]
    max: [0.6, 0.6, 1.2]

planner:
  nodes_per_deformation: 200   # N, as in the paper
  neighbours: 20               # K, as in the paper
  enhancement_nodes: 5         # M
  seed: 1
  time_limit: 600              # [s]
  resolution: 0.25

render:
  width: 1280
  height: 720
  camera: {eye: [2.2, -2.0, 1.6], target: [0.2, 0, 0.2], up: [0, 0, 1], fov: 40}
  frames: 150
  snapshots: 6
  snapshot_style: overlay
