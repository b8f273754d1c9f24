# Independent-check spec (tools/indep_resonance.py, Floquet): hub_far_asym_gear.yaml
# with two blades and the hub at (0.7, 0.4, 2.5) ft from the upper cg (6 ft up, two
# blades make the coupled mass matrix indefinite: the 3.56 slug ft^2 upper body does
# not hold the blades 6 ft away), the asymmetric gear kept.
aircraft:
  inertia:
    xx: 140
    yy: 524
    zz: 492
  mass: 62.11 slug
  parallel_axis: diagonal
gravity: 32.2 ft/s^2
hub:
- 0.7
- 0.4
- 2.5
isolators:
- K: 95996.375 lbf/ft
  Kx: 5000000 lbf/ft
  at:
  - - -1
    - -1
    - -1
  - - 1
    - -1
    - -1
  - - 1
    - 1
    - -1
  - - -1
    - 1
    - -1
  j: 16.333
  name: DAVI
  relative_to: upper_cg
  rho: -6
  type: davi2d
  weight: 3.145 lbf
isotune: 1
landing_gear:
- Cx: 150 lbf s/ft
  Cy: 150 lbf s/ft
  Cz: 30 lbf s/ft
  Kx: 3000 lbf/ft
  Ky: 1500 lbf/ft
  Kz: 2500 lbf/ft
  at:
  - 3
  - -3.5
  - -4
  name: front left
  relative_to: lower_cg
- Cx: 150 lbf s/ft
  Cy: 40 lbf s/ft
  Cz: 30 lbf s/ft
  Kx: 1500 lbf/ft
  Ky: 1500 lbf/ft
  Kz: 2500 lbf/ft
  at:
  - 3
  - 3.5
  - -4
  name: front right
  relative_to: lower_cg
- Cx: 150 lbf s/ft
  Cy: 150 lbf s/ft
  Cz: 30 lbf s/ft
  Kx: 1500 lbf/ft
  Ky: 1500 lbf/ft
  Kz: 2500 lbf/ft
  at:
  - -2.5
  - -3.0
  - -4.5
  name: rear left
  relative_to: lower_cg
- Cx: 150 lbf s/ft
  Cy: 150 lbf s/ft
  Cz: 30 lbf s/ft
  Kx: 1500 lbf/ft
  Ky: 1500 lbf/ft
  Kz: 2500 lbf/ft
  at:
  - -3
  - 3.5
  - -4
  name: rear right
  relative_to: lower_cg
name: 'Kaman 1968 case 2 on skids: ground resonance (illustrative blade, damper and
  gear)'
rotor:
  blade:
    cg_from_hinge: 6 ft
    hinge_offset: 0.5 ft
    inertia: 48 slug ft^2
    lag_damper: 60 lbf ft s/rad
    mass: 0.9 slug
  blades: 2
  speed: 413 rpm
units: imperial
upper:
  cg:
  - 0
  - 0
  - 1.5
  inertia:
    xx: 3.56
    yy: 3.6
    zz: 0.13
  mass: 12.42 slug
