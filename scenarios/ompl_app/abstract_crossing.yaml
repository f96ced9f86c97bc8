# OMPL.app's Abstract problem (Abstract.cfg's start and goal), with a free 0.8 m pipe in place of
# its robot: across a room corner full of floating shapes.
#
# Frame: like Home, the file says Z_UP but its height runs along its -y; rpy [-90, 0, 0] is
# assimp's turn, so that with scale 0.005 these coordinates are Abstract.cfg's times 0.005
# (start (84.98, -60.0, 180.16) -> (0.425, -0.300, 0.901)); see assets/ompl_app/README.md.
#
# The world, after the scale: a floor (top z = 0.098), two walls (x <= -1.048, y <= -0.993) and,
# between them, bars, frames and blocks hanging in the air up to z = 2.34; OMPL.app's README
# describes it as having "several homotopy classes of solution paths".
#
# What makes it hard: the start point is boxed in. Measured from it (metres, after the scale):
# shapes 0.18 m to the west and 0.41 m to the east (x in [0.190, 0.249] and [0.831, 0.890]),
# 0.25 m to the south and 0.29 m to the north (y in [-0.610, -0.550] and [-0.007, 0.053]), and,
# 0.03 m to the side, a bar 0.56 m above it (z in [1.457, 1.575]). Of 32 orientations tried
# (yaw every 45 degrees, pitch +-30 and +-60) only two leave the 0.8 m pipe free there; the
# start is one of them, pointing south and 60 degrees down with 0.029 m of clearance. The pipe
# has to be worked out of that pocket before it can cross 1.0 m west to the goal.
name: abstract_crossing
kind: plan

object:
  lattice: [17, 3, 3]
  size: [0.8, 0.04, 0.04]      # [m]; spacing 0.05 x 0.02 x 0.02
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: abstract
    mesh: ../../assets/ompl_app/Abstract_env.dae
    scale: 0.005               # OMPL.app's units to metres: a 2.4 m room corner
    rpy: [-90, 0, 0]           # stands the SketchUp model on its floor
    position: [0, 0, 0]

start:                         # Abstract.cfg's start, the pipe pointing south and 60 degrees down
  constraint: rest
  position: [0.4249, -0.3, 0.9008]
  rpy: [0, 60, 270]
goal:                          # Abstract.cfg's goal, the pipe along +y
  constraint: rest
  position: [-0.6051, 0.06, 0.7658]
  rpy: [0, 0, 90]

bounds:
  constraint:
    x: [0.6, 0.81]
    y: [-0.3, 0.3]
    z: [-0.3, 0.3]
    theta: [-60, 60]
    phi: [-60, 60]
  position:                    # Abstract.cfg's volume
    min: [-1.03, -0.98, 0.12]
    max: [1.2, 1.25, 2.34]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5
  corridor_fraction: 0.5
