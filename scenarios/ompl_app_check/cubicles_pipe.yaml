# Independent check of generality (written after the planner's changes, settings copied from the
# shipped scenes and not tuned): OMPL.app's cubicles, an office storey of partitions and desks
# under another, at 1:100, with OMPL.app's start, goal and volume (cubicles.cfg).
#
# Frame: the file says Z_UP, but its content is y up (the storeys are stacked along the file's
# y), so the roll of 90 degrees stands it on its floor: the world's (x, y, z) is the file's
# (x, -z, y). The lower storey's floor is at z = -1.01, its ceiling (the upper storey's floor, a
# slab) from -0.098 to 0; the upper storey's roof is at 1.24. Two shafts through the slab join
# the storeys, and the floors are surfaces with holes, not solids.
#
# What makes it hard: the goal's room is closed on the lower storey. The free 0.8 m pipe
# (section 0.04 m, margin 0.01 m) goes from OMPL.app's start to its goal 2 m along x by a route
# of about 16 m: out of its room, round the partitions, up one shaft, along the upper storey and
# down the other shaft into the goal's room. Face A is bounded to OMPL.app's volume.
# (Until session 8 this scene bounded face A below the slab, z <= -0.18, which left the goal's
# room unreachable; the corridor search then ran under the open floor, outside the bounds.)
name: cubicles_pipe
kind: plan
object:
  lattice: [21, 3, 3]
  size: [0.8, 0.04, 0.04]
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5
limits: {strain: 0.15, curvature: 10, clearance: 0.01}
obstacles:
  - name: office
    mesh: ../../assets/ompl_app/cubicles_env.dae
    scale: 0.01
    rpy: [90, 0, 0]
start: {constraint: rest, position: [-0.45, 0.4062, -0.7057], rpy: [0, 0, 0]}
goal: {constraint: rest, position: [1.6, 0.4062, -0.7057], rpy: [0, 0, 0]}
bounds:
  constraint: {x: [0.6, 0.81], y: [-0.3, 0.3], z: [-0.3, 0.3], theta: [-60, 60], phi: [-60, 60]}
  position: {min: [-5.0, -5.3, -0.98], max: [3.1, 2.2, 1.2]}
planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  time_limit: 120
  resolution: 0.5
