# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 27:5
# expect-key: isolators[0].r
# expect-message: r (the pivot spacing) is used only with I0 and has no effect with j
# defect: davi2d with j and r (r was validated and then ignored)
isotune: 1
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
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"
    Kx: "5000000 lbf/ft"
    rho: -8
    r: "0.1 ft"
    j: 27
    weight: "4.1699 lbf"
