# Fig. 4 with the finite-element model: the pipe of pipe_compress.yaml pushed together by 10, 20
# and 30 %. The straight pipe is a saddle each time; the solver leaves it along the buckling mode.
# The neo-Hookean elements buckle into one smooth arch with no cell folded, where the paper's
# springs fold cells flat from 15 % (README, "Model").
name: pipe_compress_fem
kind: shapes

object:
  lattice: [21, 3, 3]
  size: [1.0, 0.06, 0.06]      # [m]
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5
  model: fem
  law: neo-hookean

limits:
  strain: 0.35                 # the Green-Lagrange strain at the arch's crown and clamped ends:
  curvature: 10                # 0.13, 0.21 and 0.29 at 10, 20 and 30 %

shapes:
  - name: 10 percent           # face B moved from x = 1.0 to 0.9
    constraint: {x: 0.9, y: 0, z: 0, theta: 0, phi: 0}
  - name: 20 percent
    constraint: {x: 0.8, y: 0, z: 0, theta: 0, phi: 0}
  - name: 30 percent
    constraint: {x: 0.7, y: 0, z: 0, theta: 0, phi: 0}

render:
  width: 1280
  height: 720
  frames: 1
  snapshots: 3
  snapshot_style: panels
  camera: {eye: [0.5, -1.9, 1.1], target: [0.5, 0, 0.05], up: [0, 0, 1], fov: 40}
