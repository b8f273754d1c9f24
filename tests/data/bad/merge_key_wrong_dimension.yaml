# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 20:58
# expect-key: isolators[0].rho
# expect-message: (read through the merge key <<: *davi at 22:9)
# defect: rho read through a merge key (<<: *davi) is a length: the error is at the value in the base mapping and names the merge key that brought it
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
defaults:
  davi: &davi {type: davi2d, relative_to: upper_cg, rho: "-8 ft", j: 27}
isolators:
  - <<: *davi
    name: DAVI
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"
    Kx: "5000000 lbf/ft"
    weight: "4.1699 lbf"
