# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 7:1
# expect-key:
# expect-message: got a list
# defect: the top level is a list
- isotune: 1
- rotor: {blades: 2, speed: 413}
