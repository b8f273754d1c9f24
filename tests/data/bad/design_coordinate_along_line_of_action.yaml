# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 45:24
# expect-key: design.variables[0].field
# expect-message: moving it along its own line of action changes nothing
# defect: z of vertical bars alone (each moved along its own line of action) was accepted as a design variable that changes no matrix of the model; optimize could only report it flat afterwards
isotune: 1
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}
  parallel_axis: diagonal
upper:
  mass: "12.42 slug"
  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}
  cg: [0, 0, 1.5]
hub: [0, 0, 2]
name: "z of the vertical bars only"
isolators:
  - type: bar
    name: V
    dir: z
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996 lbf/ft"
    rho: -6
    j: 16.333
    tune: N/rev
  - type: spring
    name: H
    dir: [1, 1, 0]
    relative_to: upper_cg
    at: [[-1, 1, -1], [1, -1, -1]]
    K: "500000 lbf/ft"
  - type: spring
    name: G
    dir: [1, -1, 0]
    relative_to: upper_cg
    at: [[1, 1, -1], [-1, -1, -1]]
    K: "500000 lbf/ft"
design:
  variables:
    - {name: z, field: z, elements: ["V-*"], relative_to: upper_cg, bounds: [-3, 0]}
objective: isolator_weight
constraints:
  - {quantity: static_deflection, max: "0.10 in"}
