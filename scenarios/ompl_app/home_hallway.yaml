# OMPL.app's Home (assets/ompl_app/Home_env.dae, scaled to a 7.1 m house): a free 1 m pipe
# carried from the large lower room into the long hallway on the house's west side and up it.
#
# Frame: the file says Z_UP but its height runs along its -y (it was built for OMPL.app, which
# reads assimp's Y-up output as z up); rpy [-90, 0, 0] is assimp's turn, so that with scale 0.01
# these coordinates are OMPL.app's Home.cfg coordinates in hundredths (assets/ompl_app/README.md).
# The house has no roof: the ceiling box is ours (as l_hole's plate is), 6 mm above the walls'
# tops, so the pipe cannot be lifted over a wall.
#
# Measured in the mesh (metres, after the scale): floor top z = 0.236, walls' tops z = 1.417, so
# 1.18 m of height; the hallway runs along y between the outer wall's inner face x = -3.602 and
# an inner wall at x in [-2.775, -2.539], 0.83 m wide; that inner wall is solid for
# y in [-2.887, -0.286] and [-0.048, 2.452], so the hallway opens onto the lower room only at its
# south end (y < -2.887) and onto the north rooms at y > 2.452.
#
# What makes it hard: the goal is 3.3 m up the hallway from its south end, and the near way in is
# round the end of the inner wall (y = -2.887). The pipe (1.0 m) is longer than the hallway is
# wide (0.83 m), so it has to be turned to run along the hallway, north, while it goes round the
# wall's end, and then carried up a corridor 0.83 m wide and 1.18 m high without being turned
# back across it: a long, narrow, mostly two-dimensional passage. The deformation never needs to
# leave rest.
name: home_hallway
kind: plan

object:
  lattice: [21, 3, 3]
  size: [1.0, 0.05, 0.05]      # [m]; spacing 0.05 x 0.025 x 0.025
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

start:                         # lower room, lying along +x
  constraint: rest
  position: [-2.2, -2.0, 0.7]
  rpy: [0, 0, 0]
goal:                          # in the hallway, lying along it (+y)
  constraint: rest
  position: [-3.19, 0.4, 0.7]
  rpy: [0, 0, 90]

bounds:
  constraint:
    x: [0.8, 1.01]
    y: [-0.3, 0.3]
    z: [-0.3, 0.3]
    theta: [-60, 60]
    phi: [-60, 60]
  position:                    # the house, floor to ceiling (face A's origin)
    min: [-3.6, -3.7, 0.27]
    max: [1.28, 3.1, 1.39]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5
  corridor_fraction: 0.5
