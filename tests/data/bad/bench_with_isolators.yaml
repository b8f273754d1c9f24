# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 17:3
# expect-key: isolators
# expect-message: belongs to an aircraft spec
# defect: a bench spec with an isolators list
isotune: 1
units: imperial
rotor: {blades: 4, speed: "424 rpm"}
bench:
  input: {weight: "280 lbf"}
  output: {weight: "1000 lbf"}
  unit:
    type: spring
    K: "59210 lbf/in"
isolators:
  - type: spring
