# A small, fast scenario (the test suite's): a short anchored pipe swings its free end from
# straight ahead to the side, past a post. The straight-line motion sweeps the pipe's end through
# the post, so a plan has to lift the end over it or pull it back around it.
name: small_post
kind: plan

object:
  lattice: [10, 3, 3]
  size: [0.45, 0.04, 0.04]     # [m]; spacing 0.05 x 0.02 x 0.02
  material: {young: 2.0e6, poisson: 0.3}

limits:
  strain: 0.2
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

anchor:
  position: [0, 0, 0]
  rpy: [0, 0, 0]

obstacles:
  - name: post                 # upright, radius 2.5 cm, top at z = 0.1
    cylinder: {radius: 0.025, height: 0.3}
    position: [0.39, 0.15, -0.05]

start:
  constraint: rest             # straight along +x
goal:
  constraint: {x: 0.3, y: 0.28, z: 0, theta: 70, phi: 0}

bounds:
  constraint:
    x: [0.1, 0.46]
    y: [-0.1, 0.4]
    z: [-0.1, 0.3]
    theta: [-30, 150]
    phi: [-60, 60]

planner:
  nodes_per_deformation: 1
  neighbours: 8
  enhancement_nodes: 10
  seed: 1
  time_limit: 20               # [s]
  resolution: 0.25

render:
  width: 320
  height: 240
  camera: {eye: [0.9, -0.6, 0.6], target: [0.25, 0.12, 0.0], up: [0, 0, 1], fov: 40}
  frames: 24
  snapshots: 4
