# Fig. 3 of the paper: a thick elastic plate held on two opposite sides (every mass of faces
# x- and x+ kept at rest) and poked on a third face: the centre mass of the top face (z+) is
# pushed down by 2.5 cm. The rest of the plate takes its minimum-energy shape.
name: plate_poke
kind: shapes

object:
  lattice: [9, 9, 3]           # masses along x, y, z
  size: [0.4, 0.4, 0.08]       # [m]; spacing 0.05 x 0.05 x 0.04
  material: {young: 2.0e6, poisson: 0.3}
  zeta: 0.5

limits:
  strain: 0.2
  curvature: 10

shapes:
  - name: poked
    hold: [x-, x+]             # faces: x- is i = 0, x+ is i = nx - 1; likewise y-, y+, z-, z+
    poke:
      mass: [4, 4, 2]          # lattice index [i, j, k]: the top face's centre
      offset: [0, 0, -0.025]   # its displacement from rest [m]

render:
  width: 1280
  height: 720
  frames: 1
  snapshots: 1
