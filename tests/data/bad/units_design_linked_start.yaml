# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 38:37
# expect-key: design.variables[0].elements
# expect-message: the selected elements start with different K (8000 lbf/in and 9000 lbf/in)
# defect: imperial spec, one design variable linking two springs written with different K (lbf/in): the two start values are in lbf/in as written, not N/m (1.40102e+06, 1.57614e+06)
isotune: 1
name: units in error messages, linked variable with two start values
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}
upper:
  mass: "12.42 slug"
  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}
  cg: [0, 0, 1.5]
hub: [0, 0, 2]
isolators:
  - type: spring
    name: S1
    at: [1, 0, 1]
    dir: z
    K: "8000 lbf/in"
  - type: spring
    name: S2
    at: [-1, 0, 1]
    dir: z
    K: "9000 lbf/in"
  - type: spring
    name: L
    at: [0, 0, 1]
    dir: x
    K: "9000 lbf/in"
design:
  variables:
    - {name: K, field: K, elements: "S*", range: [0.5, 2]}
objective: isolator_weight
