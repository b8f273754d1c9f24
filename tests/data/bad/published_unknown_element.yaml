# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 32:46
# expect-key: published[0].element
# expect-message: no isolator element is named "NOPE"
# defect: a published figure of an unknown element passed check; solve computed NaN without a location
isotune: 1
name: "t"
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
published:
  - {figure: bucket_width_fraction, element: NOPE, min: 0.01}
