# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 22:14
# expect-key: bench.unit.notches
# expect-message: with M3 = 6.2112 slug, lambda = 3, K = 59210 lbf/in: M3 lambda(lambda-1) is too large (for these targets M3 must be below 0.93855 slug
# defect: dual-bar notch targets unreachable with this M3 (the model build refuses it)
isotune: 1
name: dual unreachable
units: imperial
gravity: "32.2 ft/s^2"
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
    weight3: "200 lbf"
    notches: [4/rev, 8/rev]
