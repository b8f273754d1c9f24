# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 22:14
# expect-key: bench.unit.notches
# expect-message: must be below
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
