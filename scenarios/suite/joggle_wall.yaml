# A free pipe through a Z-shaped tunnel in a thick wall: two right-angled corners it can only
# turn by bending (l_hole's corner, twice, in the horizontal plane).
#
# The wall (assets/joggle_wall.obj): 2.6 wide (x), 0.8 thick (y in [-0.4, 0.4]), 2.6 high (z),
# centred on the origin. The tunnel has a square section w = 0.22 (z in [-0.11, 0.11]): in
# through the -y face at x in [-0.51, -0.29], along +x at y in [-0.11, 0.11] from x = -0.51 to
# 0.51, out through the +y face at x in [0.29, 0.51]. Face A is bounded to |x|, |z| <= 0.6; with
# the pipe 0.6 long no point of it gets within 0.08 of the wall's edges (1.3), so the tunnel is
# the only way from the start (y < -0.4) to the goal (y > 0.4).
#
# Corner bound (why the pipe cannot pass rigidly), as in l_hole.yaml: a rigid bar of length L and
# thickness t turns a right-angled corner between corridors of width w only if
#     L <= 2 (sqrt(2) w - t) = 2 (0.3111 - 0.04) = 0.542 m,
# and tilting it across the tunnel's height gains at most (w - t) = 0.18 m:
#     L <= sqrt(0.542^2 + 0.18^2) = 0.571 m.
# The 45-degree end points lie about 1.5 w = 0.33 m from a corner's centre; each leg is at least
# 0.40 long to the corner's centre (the in and out legs from the wall's faces, the middle one
# 0.8 between the corners), so neither the legs' ends nor the other corner help. The pipe is
# L = 0.60 m > 0.571 m: it must bend, twice.
#
# Bent, it fits: l_hole's corner configuration carried to the first corner, face A at
# (-0.475, -0.284, 0) pointing +y (quaternion [0.5, 0.5, 0.5, 0.5]) and face B at
# (x 0.359, z 0.359, phi 90) in A's frame, B pointing along the middle leg (+x), is valid with
# strain 0.083 (limit 0.15) and 0.014 m of clearance; so is the same configuration turned to the
# second corner (tests/test_scenario.cpp checks both).
name: joggle_wall
kind: plan

object:
  lattice: [21, 3, 3]
  size: [0.6, 0.04, 0.04]      # [m]; l_hole's pipe
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: wall
    mesh: ../../assets/joggle_wall.obj
    position: [0, 0, 0]
    opacity: 0.35

start:                         # in front of the tunnel's mouth, pointing into it (+y)
  constraint: rest
  position: [-0.4, -1.25, 0]
  rpy: [0, 0, 90]
goal:                          # out of the far mouth, pointing away (+y)
  constraint: rest
  position: [0.4, 0.62, 0]
  rpy: [0, 0, 90]

bounds:
  constraint:
    x: [0.3, 0.61]
    y: [-0.45, 0.45]
    z: [-0.45, 0.45]
    theta: [-110, 110]
    phi: [-90, 90]
  position:
    min: [-0.6, -1.3, -0.6]
    max: [0.6, 1.3, 0.6]

planner:
  nodes_per_deformation: 20
  neighbours: 10
  enhancement_nodes: 10
  seed: 1
  time_limit: 120              # [s]
  resolution: 0.5
  corridor_fraction: 0.5       # deformations laid along the tunnel
