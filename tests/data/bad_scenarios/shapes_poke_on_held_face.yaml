# expect: 12:13: the poked mass is on a held face
name: shapes_poke_on_held_face
kind: shapes
object:
  lattice: [9, 9, 3]
  size: [0.4, 0.4, 0.08]
  material: {young: 2.0e6, poisson: 0.3}
shapes:
  - name: poked
    hold: [x-, x+]
    poke:
      mass: [0, 4, 2]
      offset: [0, 0, -0.02]
