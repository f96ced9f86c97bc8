# Independent check of generality (written after the planner's changes, settings copied from the
# shipped scenes and not tuned): OMPL.app's Twistycool world (the same as its Easy world: a closed
# box split by a wall with one square window), scaled so that the window is 0.19 m square.
#
# The mesh's file says Z_UP and its content is z up, so it needs no rotation. At scale 0.003918
# (metres): the free box x in [0.243, 1.791], y in [0.292, 1.978], z in [-0.039, 1.257]; the wall
# y in [1.151, 1.192]; the window x in [0.938, 1.128], z in [0.511, 0.704].
#
# What makes it hard: the free 1 m pipe (section 0.05 m, margin 0.01 m) starts lying along x in
# front of the wall and ends lying along x behind it; the rooms either side are 0.86 m and
# 0.79 m deep, less than the pipe is long, so it must turn end-on partly through the window,
# thread it, and turn back on the far side.
name: twistycool_pipe
kind: plan
object:
  lattice: [21, 3, 3]
  size: [1.0, 0.05, 0.05]
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5
limits: {strain: 0.15, curvature: 10, clearance: 0.01}
obstacles:
  - name: world
    mesh: ../../assets/ompl_app/Twistycool_env.dae
    scale: 0.003918
start: {constraint: rest, position: [0.53, 0.72, 0.607], rpy: [0, 0, 0]}
goal: {constraint: rest, position: [0.53, 1.6, 0.607], rpy: [0, 0, 0]}
bounds:
  constraint: {x: [0.75, 1.01], y: [-0.3, 0.3], z: [-0.3, 0.3], theta: [-60, 60], phi: [-60, 60]}
  position: {min: [0.28, 0.31, 0.0], max: [1.77, 1.96, 1.22]}
planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  time_limit: 120
  resolution: 0.5
