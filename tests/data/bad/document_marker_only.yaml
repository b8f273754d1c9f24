# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 8:1
# expect-key:
# expect-message: empty
# defect: an explicit empty document
---
...
