# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 22:3
# expect-key: isolators
# expect-message: shares its tuning mass with DAVI-V-1, but its M is
# defect: a bar sharing the tuning mass of another with a different mass of its own: the dynamics used 8 lbf, the isolator weight counted the 4.17 lbf of the other
isotune: 1
name: "Kaman 1968 case 1 (HS, RT, 2000 lb)"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
aircraft:
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}     # slug ft^2 about the aircraft cg
  parallel_axis: diagonal                  # the 1968 program: no products of inertia from cg offsets
upper:
  mass: "12.42 slug"
  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}
  cg: [0, 0, 1.5]                          # ft from the aircraft cg
hub: [0, 0, 2]
isolators:
  - type: bar
    name: DAVI-V
    dir: z
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"
    rho: -8
    j: 27
    weight: "4.1699 lbf"
  - type: bar
    name: DAVI-L-1
    dir: y
    relative_to: upper_cg
    at: [-1, -1, -1]
    K: "95996.375 lbf/ft"
    rho: -8
    j: 27
    weight: "8 lbf"
    shares_mass_with: DAVI-V-1
  - type: spring
    name: DAVI-X
    dir: x
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "5000000 lbf/ft"
