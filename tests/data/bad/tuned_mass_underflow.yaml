# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 28:11
# expect-key: isolators[0].tune
# expect-message: the tuned bar mass K/(omega^2 (rho(rho-1) + j)) is 1.35004e-64 slug: out of the range isotune accepts (6.85218e-62 to 6.85218e+58 slug)
# defect: issue 10: a derived bar mass out of range was an unlocated model error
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
    K: "1e-58 lbf/ft"
    Kx: "5000000 lbf/ft"
    rho: -8
    j: 27
    tune: N/rev
