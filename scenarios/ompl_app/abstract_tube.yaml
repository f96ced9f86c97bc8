# A free 0.8 m pipe pushed into the bore of a tube lying on its side in OMPL.app's Abstract world.
#
# Frame and scale as in abstract_crossing.yaml (rpy [-90, 0, 0], scale 0.005). Measured in the
# mesh (metres, after the scale): among Abstract's shapes is a tube with its axis along y, at
# x = -0.61, z = 0.83, from y = -0.612 to 0.764 (1.38 m long), its bore 0.233 in radius (the wall
# about 0.05 thick). Abstract.cfg's own goal lies in it.
#
# What makes it hard: the goal has the whole pipe inside the bore, on its axis. Fully inside, a
# straight pipe of length L = 0.8 and thickness t = 0.04 is tilted from the tube's axis by at most
#     alpha with L sin(alpha) + t cos(alpha) <= 2 r = 0.466:  alpha <= 32.7 degrees,
# so it has to be turned to the axis outside, lined up with one of the two
# mouths (0.47 m across, among the world's other shapes), and pushed in end first. The start
# lies 1.5 m away, east of the tube and across its axis (along x), 0.048 m from the nearest
# shape.
name: abstract_tube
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

start:                         # east of the room's centre, lying along +x
  constraint: rest
  position: [0.3, 0.7, 0.5]
  rpy: [0, 0, 0]
goal:                          # in the bore, on its axis, y from -0.4 to 0.4
  constraint: rest
  position: [-0.61, -0.4, 0.83]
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
