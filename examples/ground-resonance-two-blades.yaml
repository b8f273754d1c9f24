isotune: 1
name: "Kaman 1968 case 1 on skids, two blades: ground resonance by Floquet (illustrative blade, damper and gear)"
units: imperial
gravity: "32.2 ft/s^2"
rotor:
  blades: 2                                # two-bladed: not isotropic, so Floquet (docs/resonance.md)
  speed: "413 rpm"
  blade:                                   # illustrative: examples/ground-resonance.yaml's blade
    mass: "0.9 slug"
    hinge_offset: "0.5 ft"
    cg_from_hinge: "6 ft"
    inertia: "48 slug ft^2"                # about the lag hinge
    lag_damper: "60 lbf ft s/rad"          # per blade
aircraft:                                  # problems/kaman1968/case01.yaml
  mass: "62.11 slug"
  inertia: {xx: 140, yy: 524, zz: 492}     # slug ft^2 about the aircraft cg
  parallel_axis: diagonal                  # the 1968 program: no products of inertia from cg offsets
upper:
  mass: "12.42 slug"
  inertia: {xx: 3.56, yy: 3.6, zz: 0.13}
  cg: [0, 0, 1.5]                          # ft from the aircraft cg
hub: [0, 0, 2]
isolators:
  - type: davi2d
    name: DAVI
    relative_to: upper_cg
    at: [[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1]]
    K: "95996.375 lbf/ft"                  # each, vertical and lateral; total 383985.5 lbf/ft over 4
    Kx: "5000000 lbf/ft"                   # each, longitudinal; total 20000000 lbf/ft over 4
    rho: -8
    j: 27
    weight: "4.1699 lbf"                   # printed total 16.6796 lb over 4
landing_gear:                              # examples/ground-resonance.yaml's skid contacts
  - {name: front left, relative_to: lower_cg, at: [3, -3.5, -4], Kx: "1500 lbf/ft", Ky: "1500 lbf/ft", Kz: "2500 lbf/ft", Cx: "150 lbf s/ft", Cy: "150 lbf s/ft", Cz: "30 lbf s/ft"}
  - {name: front right, relative_to: lower_cg, at: [3, 3.5, -4], Kx: "1500 lbf/ft", Ky: "1500 lbf/ft", Kz: "2500 lbf/ft", Cx: "150 lbf s/ft", Cy: "150 lbf s/ft", Cz: "30 lbf s/ft"}
  - {name: rear left, relative_to: lower_cg, at: [-3, -3.5, -4], Kx: "1500 lbf/ft", Ky: "1500 lbf/ft", Kz: "2500 lbf/ft", Cx: "150 lbf s/ft", Cy: "150 lbf s/ft", Cz: "30 lbf s/ft"}
  - {name: rear right, relative_to: lower_cg, at: [-3, 3.5, -4], Kx: "1500 lbf/ft", Ky: "1500 lbf/ft", Kz: "2500 lbf/ft", Cx: "150 lbf s/ft", Cy: "150 lbf s/ft", Cz: "30 lbf s/ft"}
