# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 24:8
# expect-key: isolators[0].K
# expect-message: (the value of the alias *m, whose anchor &m is at 15:9)
# defect: K: *m, an alias of the upper body's mass: the error was put at the anchor (upper.mass's line) under the key isolators[0].K; it is at the alias, and names the anchor
isotune: 1
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}
upper:
  mass: &m "12.42 slug"
  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}
  cg: [0, 0, 1.5]
hub: [0, 0, 2]
isolators:
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: *m
    Kx: "5000000 lbf/ft"
    rho: -8
    j: 27
    weight: "4.1699 lbf"
