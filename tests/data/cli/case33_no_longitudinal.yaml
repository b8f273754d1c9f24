# Case 33 (problems/kaman1968/case33.yaml) without its longitudinal springs:
# vertical and lateral bars only, so the full model has an x mechanism. The
# z/pitch transient (the 1968 plane model) drops the in-plane members and
# runs; all DOF is refused at the isolators (tests/test_cli.sh).

isotune: 1
name: "Kaman 1968 case 33 (HT, RT, 2000 lb)"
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
    name: V
    dir: z
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"
    rho: -8
    j: 27
    weight: "4.1699 lbf"
  - type: bar
    name: L
    dir: y
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"
    rho: -8
    j: 27
    weight: "4.1699 lbf"
