# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 7:1
# expect-key: isolators
# expect-message: missing required key "isolators"
# defect: no isolators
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
