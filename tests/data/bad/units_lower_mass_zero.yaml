# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 16:11
# expect-key: upper.weight
# expect-message: the upper body (62.1118 slug) is not lighter than the aircraft (62.1118 slug)
# defect: imperial spec, both bodies given by weight (lbf): the upper body weighs as much as the aircraft, so the derived lower-body mass is 0; the masses are in slug (the system's, no mass unit written), not kg (906.5)
isotune: 1
name: units in error messages, zero lower-body mass
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  weight: "2000 lbf"
  inertia: {xx: 140, yy: 524, zz: 492}
upper:
  weight: "2000 lbf"
  inertia: {xx: 10, yy: 3.6, zz: 0.13}
  cg: [0, 0, 1.5]
hub: [0, 0, 2]
isolators:
  - type: spring
    name: S
    at: [0, 0, 1]
    K: "8000 lbf/in"
