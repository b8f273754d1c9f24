# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 46:41
# expect-key: design.variables[0].elements
# expect-message: its notches are fixed targets, not design fields
# defect: a dual bar's tune (its first notch target) was accepted as a design field in an aircraft; its
# tangent is not the single-frequency bar's M = K / (w^2 f) (both notches move M and K3)

isotune: 1
name: "dual bar notch target as a design variable"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}     # slug ft^2 about the aircraft cg
  parallel_axis: diagonal                  # the 1968 program: no products of inertia from cg offsets
upper:
  mass: "12.42 slug"
  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}
  cg: [0, 0, 1.5]                          # ft from the aircraft cg
hub: [0, 0, 2]
isolators:
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"
    Kx: "5000000 lbf/ft"
    rho: -8
    j: 27
    tune: N/rev
  - type: dual_bar
    name: iris
    dir: z
    relative_to: upper_cg
    at: [0, 0, -1]
    K: "5000 lbf/in"
    rho: -4
    j: 0
    lambda: 3
    weight3: "2 lbf"
    notches: [N/rev, 2N/rev]
design:
  variables:
    - {name: w1, field: tune, elements: [iris], bounds: [12, 15]}
objective: isolator_weight
