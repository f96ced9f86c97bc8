# Independent check of generality (written in session 8 after the planner's changes, settings
# copied from the other check scenes and not tuned): OMPL.app's Apartment (its piano problem's
# world), an apartment of rooms, doors and furniture, at 1:39.37 (inches to metres).
#
# Frame: the file says Z_UP, but its content is y up with the floor at y = 0 and the ceiling at
# y = -90, so the roll of -90 degrees stands it on its floor: the world's (x, y, z) is the
# file's (x, z, -y), OMPL.app's frame for this world. Scaled, the apartment spans x in
# [-1.87, 7.51], y in [-4.56, 4.27], the ceiling is at 2.29 m.
#
# What makes it hard: a free 1.5 m pipe (section 0.05 m, margin 0.01 m) carried from where
# OMPL.app's piano starts, in the passage on the east side, to where it ends, in the living room
# at the south-west, about 10 m: down the passage, through the opening into the living room and
# across it between the sofa, the table and chairs, at 0.93 m above the floor, turning from
# lying north-south to lying east-west on the way.
name: apartment_pipe
kind: plan
object:
  lattice: [31, 3, 3]
  size: [1.5, 0.05, 0.05]
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5
limits: {strain: 0.15, curvature: 10, clearance: 0.01}
obstacles:
  - name: apartment
    mesh: ../../assets/ompl_app/Apartment_env.dae
    scale: 0.0254
    rpy: [-90, 0, 0]
start: {constraint: rest, position: [6.142, 3.446, 0.926], rpy: [0, 0, -90]}
goal: {constraint: rest, position: [-1.542, -2.536, 0.926], rpy: [0, 0, 0]}
bounds:
  constraint: {x: [1.2, 1.51], y: [-0.4, 0.4], z: [-0.4, 0.4], theta: [-60, 60], phi: [-60, 60]}
  position: {min: [-1.87, -4.56, 0.05], max: [7.51, 4.27, 2.2]}
planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  time_limit: 120
  resolution: 0.5
