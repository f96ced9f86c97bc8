# expect: 12:20: mass[2]: 3 is out of range
name: shapes_poke_out_of_lattice
kind: shapes
object:
  lattice: [9, 9, 3]
  size: [0.4, 0.4, 0.08]
  material: {young: 2.0e6, poisson: 0.3}
shapes:
  - name: poked
    hold: [x-, x+]
    poke:
      mass: [4, 4, 3]
      offset: [0, 0, -0.02]
