# Fig. 4 of the paper: a pipe whose ends are pushed towards each other. The initial guess, the
# straight pipe (Fig. 4a), is an equilibrium but a saddle: the solver leaves it along the buckling
# mode and settles in the buckled minimum (Fig. 4b). `defvol figures` draws both.
#
# 8 % compression keeps this lattice's minimum free of inverted cells; at 15 % and more the
# paper's spring set lets a few cells near the middle fold flat (README "Model");
# pipe_compress_fem.yaml is the same pipe with the finite elements, smooth at 30 %.
name: pipe_compress
kind: shapes

object:
  lattice: [21, 3, 3]
  size: [1.0, 0.06, 0.06]      # [m]
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.15
  curvature: 10

shapes:
  - name: compressed           # face B moved from x = 1.0 to 0.92, both faces facing each other
    constraint: {x: 0.92, y: 0, z: 0, theta: 0, phi: 0}

render:
  width: 1280
  height: 720
  frames: 1
  snapshots: 2
  snapshot_style: panels
