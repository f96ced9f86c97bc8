# cable_frame.yaml with the finite-element model (model: fem, neo-Hookean): the same cable,
# world and settings, its shapes the minima of the solid's energy rather than the springs'.
# `bench plan scenarios/cable_frame_fem.yaml --models springs,fem` compares the two.
#
# Fig. 1 and 5 of the paper: an elastic cable, end A fixed to a base, is manipulated by its free
# end B around the post of a window frame and finally attached on the far side of the frame.
# The straight-line motion from start to goal sweeps the cable through the frame's right-hand
# post, so a plan must first pull B back and thread the cable through the window.
#
# World: z up, the base at the origin, the frame standing on the ground in the plane y ~ 0.45.
name: cable_frame_fem
kind: plan

object:
  lattice: [32, 3, 3]          # masses along the cable (x), across (y), up (z): the paper's
  size: [1.55, 0.06, 0.06]     # rest length and section [m]; spacing 0.05 x 0.03 x 0.03 m
  material: {young: 2.0e6, poisson: 0.3}   # a soft rubber cable [Pa]
  zeta: 0.5
  model: fem                   # finite elements over the hull (README "Model")
  law: neo-hookean

limits:
  strain: 0.15                 # largest |l - l0| / l0 of any spring
  curvature: 10                # largest |cos angle| / (la + lb) [1/m]
  clearance: 0.01              # smallest distance to an obstacle [m]

anchor:                        # face A, fixed to the base: at the origin, pointing along +x
  position: [0, 0, 0]
  rpy: [0, 0, 0]

obstacles:
  - name: base                 # the block the cable comes out of
    box: [0.2, 0.3, 0.55]
    position: [-0.12, 0, -0.175]
  - name: ground
    box: [3.0, 3.0, 0.1]
    position: [0.5, 0.3, -0.5]
  - name: frame                # 1.0 wide, 0.9 high, 0.06 deep; opening x 0.38..1.1, z -0.37..0.37
    mesh: ../assets/window_frame.stl
    position: [0.3, 0.42, -0.45]

start:                         # the cable straight out of the base
  constraint: rest
goal:                          # B through the window, facing away from the base, attached to
  constraint: {x: 0.75, y: 0.9, z: 0.0, theta: 90, phi: 0}   # the frame's far side

bounds:                        # where the planner may put face B (in A's frame) [m, degrees]
  constraint:
    x: [0.2, 1.6]
    y: [-0.6, 1.3]
    z: [-0.3, 0.8]
    theta: [-180, 180]
    phi: [-80, 80]

planner:
  nodes_per_deformation: 1     # anchored: the rigid transform is fixed, one placement each
  neighbours: 5                # K, as in the paper
  enhancement_nodes: 20        # M
  seed: 1
  time_limit: 60               # [s]
  resolution: 0.5              # largest mass displacement per step / lattice spacing

render:
  width: 1280
  height: 720
  camera: {eye: [2.6, -1.6, 1.5], target: [0.6, 0.4, 0.0], up: [0, 0, 1], fov: 40}
  frames: 120
  snapshots: 6
  snapshot_style: overlay
