# l_hole (Fig. 6 of the paper) with the pipe refined along its length: 41 x 3 x 3 masses instead
# of 21 x 3 x 3, the same pipe (0.6 m, section 0.04 m, E 2 MPa), the same block and planner
# settings. The free counterpart of cable_frame_fine: the model gives the same shapes at both
# resolutions (README "Model"), so the plan should cost about twice as much per minimization and
# need about as many of them (README "Planning", Measured). The geometry, the corner bound and
# the bent passage are l_hole.yaml's.
name: l_hole_fine
kind: plan

object:
  lattice: [41, 3, 3]          # refined 2x along the pipe (the paper: 21 x 3 x 3)
  size: [0.6, 0.04, 0.04]      # [m]; spacing 0.015 x 0.02 x 0.02
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10                # [1/m]
  clearance: 0.005             # [m]

obstacles:
  - name: block
    mesh: ../assets/l_hole_block.obj
    opacity: 0.35              # drawn see-through, so that the tunnel inside shows

start:                         # above the tunnel's mouth, hanging straight down
  constraint: rest
  position: [0, 0, 1.1]
  rpy: [0, 90, 0]              # roll, pitch, yaw [deg]: the pipe's +x turned to -z
goal:                          # out of the cube's +x face, lying along +x
  constraint: rest
  position: [0.55, 0, 0]
  rpy: [0, 0, 0]

bounds:
  constraint:                  # face B in face A's frame [m, degrees]
    x: [0.3, 0.61]
    y: [-0.45, 0.45]
    z: [-0.45, 0.45]
    theta: [-110, 110]
    phi: [-90, 90]
  position:                    # face A's origin in the world [m]
    min: [-0.6, -0.6, -0.3]
    max: [0.6, 0.6, 1.2]

planner:
  nodes_per_deformation: 20    # N (the paper: 200)
  neighbours: 10               # K (the paper: 20)
  enhancement_nodes: 10        # M
  seed: 1
  time_limit: 600              # [s]
  resolution: 0.5              # a step moves no mass more than 1 cm
  corridor_fraction: 0.5       # deformations laid along the start-to-goal corridor
  end_shape_fraction: 0        # the start's and goal's shapes are straight, and a straight pipe
                               # cannot round the corner (the bound above): re-placing them adds
                               # nodes that cannot help (seeds 1-5: 4-53 s, median 10 s, without
                               # them; seed 2 took 114 s with the default 0.2)

render:
  width: 1280
  height: 720
  camera: {eye: [1.9, -2.2, 1.25], target: [0.15, 0, 0.2], up: [0, 0, 1], fov: 38}
  frames: 150
  snapshots: 6
  snapshot_style: overlay
