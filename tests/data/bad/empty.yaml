# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 1:1
# expect-key:
# expect-message: empty
# defect: nothing but this header
