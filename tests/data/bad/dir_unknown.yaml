# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 24:10
# expect-key: isolators[0].dir
# expect-message: expected x, y, z (or -x, -y, -z) or a vector
# defect: direction "up"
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
    at: [0, 0, -1]
    dir: up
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
