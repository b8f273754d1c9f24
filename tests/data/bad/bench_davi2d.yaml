# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 14:11
# expect-key: bench.unit.type
# expect-message: one axis
# defect: a bench unit cannot be a two-dimensional DAVI
isotune: 1
units: imperial
rotor: {blades: 4, speed: "424 rpm"}
bench:
  input: {weight: "280 lbf"}
  output: {weight: "1000 lbf"}
  unit:
    type: davi2d
    K: "59210 lbf/in"
