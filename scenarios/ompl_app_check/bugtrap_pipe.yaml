# Independent check of generality (written after the planner's changes, settings copied from the
# shipped scenes and not tuned): OMPL.app's bug trap at 1:10, a closed shell about 2.7 m across
# (x in [0.30, 3.00], y in [-1.33, 1.33], z in [-1.75, 1.76]) whose only exit is a tube pointing
# inwards from its bottom: its top opens at z = -0.18 and its bore is 0.14-0.22 m across over
# its upper 0.8 m before it flares out below the shell.
#
# The mesh's file says Z_UP and its content is z up, so it needs no rotation.
#
# What makes it hard: the free 1 m pipe (section 0.04 m, margin 0.01 m) starts lying along x
# inside the shell, above the tube, and must go down it end first, held within a few degrees
# of the tube's axis over its whole length, then lie down outside, below and beside the shell.
name: bugtrap_pipe
kind: plan
object:
  lattice: [21, 3, 3]
  size: [1.0, 0.04, 0.04]
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5
limits: {strain: 0.15, curvature: 10, clearance: 0.01}
obstacles:
  - name: trap
    mesh: ../../assets/ompl_app/bugtrap_env.dae
    scale: 0.1
start: {constraint: rest, position: [1.15, 0.0, 0.5], rpy: [0, 0, 0]}
goal: {constraint: rest, position: [3.6, 0.0, -2.6], rpy: [0, 0, 0]}
bounds:
  constraint: {x: [0.75, 1.01], y: [-0.3, 0.3], z: [-0.3, 0.3], theta: [-60, 60], phi: [-60, 60]}
  position: {min: [0.4, -1.5, -4.4], max: [5.6, 1.3, 1.5]}
planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  time_limit: 120
  resolution: 0.5
