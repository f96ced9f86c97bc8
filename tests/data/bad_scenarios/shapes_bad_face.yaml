# expect: 10:16: 'x' is not allowed
name: shapes_bad_face
kind: shapes
object:
  lattice: [9, 9, 3]
  size: [0.4, 0.4, 0.08]
  material: {young: 2.0e6, poisson: 0.3}
shapes:
  - name: poked
    hold: [x-, x]
    poke:
      mass: [4, 4, 2]
      offset: [0, 0, -0.02]
