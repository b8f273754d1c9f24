# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 26:11
# expect-key: isolators[1].name
# expect-message: element name "mount-1" is already taken by isolators[0]
# defect: two items of one name (a copy-paste): the second was unreachable by name (--element, published element:, shares_mass_with picked the first), silently
isotune: 1
units: si
rotor: {blades: 4, speed: "300 rpm"}
upper: {mass: 1000, inertia: {xx: 300, yy: 400, zz: 100}, cg: [0, 0, 1.5]}
lower: {mass: 4000, inertia: {xx: 3000, yy: 9000, zz: 8000}, cg: [0, 0, 0]}
hub: [0, 0, 3]
isolators:
  - type: bar
    name: mount
    dir: z
    relative_to: upper_cg
    at: [[1, 1, -1], [1, -1, -1], [-1, -1, -1], [-1, 1, -1]]
    K: 3e6
    rho: -6
    j: 2
    tune: N/rev
  - type: spring
    dir: [1, 0.2, 0]
    relative_to: upper_cg
    name: mount
    at: [[1, 1, -1], [-1, -1, -1], [1, -1, -1]]
    K: 3e7
