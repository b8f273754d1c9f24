# Independent-check spec: hub_far_asym_gear.yaml without landing_gear (free-free:
# the 12 rigid eigenvalues left out; air resonance without aerodynamics).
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
- 6.0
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
name: 'Kaman 1968 case 2 on skids: ground resonance (illustrative blade, damper and
  gear)'
rotor:
  blade:
    cg_from_hinge: 6 ft
    hinge_offset: 0.5 ft
    inertia: 48 slug ft^2
    lag_damper: 60 lbf ft s/rad
    mass: 0.9 slug
  blades: 3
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
