# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 17:13
# expect-key: published[0].figure
# expect-message: expected tr_at_notch
# defect: a published figure of an unknown kind
isotune: 1
units: imperial
rotor: {blades: 4, speed: "424 rpm"}
bench:
  input: {weight: "280 lbf"}
  output: {weight: "1000 lbf"}
  unit:
    type: spring
    K: "59210 lbf/in"
published:
  - figure: bucket_depth
    value: 0.1
    tolerance: 0.01
