# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 23:9
# expect-key: isolators[0].at
# expect-message: expected a list of 3 numbers [x, y, z]
# defect: spring at: with 2 coordinates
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
  - type: bar
    name: B
    relative_to: upper_cg
    at: [0, -1]
    dir: z
    K: "383985.5 lbf/ft"
    rho: -8
    j: 27
    weight: "16.6796 lbf"
  - type: spring
    name: S
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    dir: [1, 1, 0]
    K: "5000000 lbf/ft"
  - type: spring
    name: T
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    dir: [1, -1, 0]
    K: "5000000 lbf/ft"
