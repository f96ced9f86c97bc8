# OMPL.app's Home problem itself (Home.cfg's start and goal), with a free 1 m pipe in place of the
# table: from the open yard at the house's south-east to the north-east room.
#
# Frame and ceiling as in home_hallway.yaml: rpy [-90, 0, 0] and scale 0.01 make these
# coordinates Home.cfg's in hundredths (start (252.95, -214.95, 46.19) -> (2.53, -2.15, 0.46));
# the ceiling box is ours and closes the roofless house 6 mm above its walls.
#
# What makes it hard: OMPL.app's README calls Home "a version of the piano mover's problem with
# several homotopy classes; most planners will find the long path, but not the one going through
# the narrow passages". Measured in the mesh: the wall between the south rooms and the north ones
# (y in [-0.286, -0.050]) runs from x = -2.77 to the east edge with one doorway, 0.72 m wide at
# x in [-1.751, -1.031]; the east wall of the large south room (x in [1.303, 1.539]) has doorways
# at y in [-2.962, -2.475] (0.49 m) and [-1.893, -0.864] (1.03 m). Every route to the goal goes
# through at least two doorways and several metres of rooms, and the pipe is longer than the
# narrow doorways are wide: it has to pass each one within about 60 degrees of its normal.
name: home_rooms
kind: plan

object:
  lattice: [21, 3, 3]
  size: [1.0, 0.05, 0.05]      # [m]
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.01              # [m]

obstacles:
  - name: home
    mesh: ../../assets/ompl_app/Home_env.dae
    scale: 0.01
    rpy: [-90, 0, 0]
    position: [0, 0, 0]
  - name: ceiling
    box: [7.1, 7.1, 0.05]
    position: [-0.294, -0.168, 1.4485]
    opacity: 0.15

start:                         # Home.cfg's start, the pipe along +y
  constraint: rest
  position: [2.5295, -2.1495, 0.4619]
  rpy: [0, 0, 90]
goal:                          # Home.cfg's goal, the pipe along +y
  constraint: rest
  position: [2.6295, 0.2505, 0.4619]
  rpy: [0, 0, 90]

bounds:
  constraint:
    x: [0.8, 1.01]
    y: [-0.3, 0.3]
    z: [-0.3, 0.3]
    theta: [-60, 60]
    phi: [-60, 60]
  position:                    # Home.cfg's volume, floor to ceiling
    min: [-3.83, -3.71, 0.27]
    max: [3.2, 3.37, 1.39]     # x: face A stays west of the wall's east end (3.240)

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5
  corridor_fraction: 0.5
