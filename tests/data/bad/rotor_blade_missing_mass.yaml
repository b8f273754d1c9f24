# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 11:39
# expect-key: rotor.blade.mass
# expect-message: rotor.blade.mass: missing required key "mass"
# defect: the path of a missing blade key was doubled (rotor.blade.mass.mass)
isotune: 1
name: "t"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: 413, blade: {hinge_offset: 0.5, cg_from_hinge: 5, inertia: 40}}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}
  parallel_axis: diagonal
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
    j: 27
    weight: "4.1699 lbf"
