# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 21:11
# expect-key: bench.unit.mass
# expect-message: derived from the notch targets
# defect: a dual bar tuned by notches must not also give the bar mass
isotune: 1
units: imperial
rotor: {blades: 4, speed: "424 rpm"}
bench:
  input: {weight: "280 lbf"}
  output: {weight: "1000 lbf"}
  unit:
    type: dual_bar
    K: "59210 lbf/in"
    rho: -4
    j: 0
    lambda: 3
    weight3: "12 lbf"
    notches: [4/rev, 8/rev]
    mass: "1 slug"
