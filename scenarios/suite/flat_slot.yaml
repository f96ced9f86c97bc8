# A free flat strip through a long thin slot in a wall: it passes only turned end-on and rolled
# flat, its width along the slot.
#
# The wall (assets/slot_wall.obj): in the y-z plane, 0.1 thick (x in [-0.05, 0.05]), 2.4 x 2.4,
# centred on the origin, with a slot 0.3 long (y in [-0.15, 0.15]) and 0.07 high (z in
# [-0.035, 0.035]) through its centre. The object is a strip 0.8 long, 0.2 wide and 0.03 thick
# (a 17 x 5 x 2 lattice). Face A is bounded to |y|, |z| <= 0.3, and no point of the strip is
# farther than 0.81 from face A's centre, so none gets within 0.09 of the wall's edge
# (0.3 + 0.81 < 1.2): the slot is the only way through.
#
# What makes it hard: three of the strip's orientation angles are bounded at once. Seen end-on,
# its section (0.2 x 0.03) rolled by r about its axis is 0.2 sin(r) + 0.03 cos(r) high, which
# fits the slot's 0.07 only for r <= 11.7 degrees from flat; and a straight strip of thickness t
# crosses a slot of height h and depth d = 0.1 tilted by a from the slot's axis only if
# d sin(a) + t <= h cos(a): a <= 20.8 degrees in pitch (t = 0.03, h = 0.07) and 32.3 in yaw
# (t = 0.2, h = 0.3). The start stands the strip on its edge (rolled 90 degrees) along y in front
# of the wall, the goal lays it flat along -y behind: it has to be rolled flat, turned end-on,
# lined up with the slot within those angles (a window 0.02 wide in z beyond the strip's
# section), pushed through and turned back. Bending is not needed: straight and flat, centred
# in the slot, it has 0.05 on each side and 0.02 above and below (tests/test_scenario.cpp
# checks this configuration, and that rolled by 15 degrees it collides).
name: flat_slot
kind: plan

object:
  lattice: [17, 5, 2]
  size: [0.8, 0.2, 0.03]       # [m]; spacing 0.05 x 0.05 x 0.03
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: wall
    mesh: ../../assets/slot_wall.obj
    position: [0, 0, 0]
    opacity: 0.5

start:                         # in front of the wall, on its edge, along +y
  constraint: rest
  position: [-0.45, -0.3, 0.1]
  rpy: [90, 0, 90]
goal:                          # behind it, flat, along -y
  constraint: rest
  position: [0.45, 0.3, -0.1]
  rpy: [0, 0, -90]

bounds:
  constraint:
    x: [0.6, 0.81]
    y: [-0.3, 0.3]
    z: [-0.3, 0.3]
    theta: [-60, 60]
    phi: [-60, 60]
  position:
    min: [-0.9, -0.3, -0.3]
    max: [0.9, 0.3, 0.3]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  bridge_fraction: 0.5         # the slot is a narrow passage for placements
  # The way through is a rigid motion of the start's own shape (the start and the goal are both
  # the rest shape), so end shapes are what the roadmap needs: the default 0.2 left the slot's
  # straddling placements too few to join up (seed 1 unsolved in 120 s; with 0.5, 30 s). Laid
  # deformations bend the strip along the route's approach to the slot, and a bent strip does
  # not pass (0 of 7 laid and valid were free), so fewer of them.
  corridor_fraction: 0.3
  end_shape_fraction: 0.5
