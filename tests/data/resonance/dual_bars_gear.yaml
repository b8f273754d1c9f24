# Independent-check spec: tests/data/phys/dual_aircraft.yaml (dual bars: absorber DOF,
# products of inertia, eta and C) with a blade, a lag spring and damper, 5 blades
# and a 3-point asymmetric gear.
excitation:
  force:
  - - 100
    - 20
  - -30
  - - 250
    - -40
  moment:
  - 500 lbf*ft
  - 0
  - - 0
    - -200 lbf ft
gravity: 32.2 ft/s^2
harmonics:
- 1/rev
- N/rev
- 2N/rev
- 9/rev
hub:
- 0.3
- 0
- 4.0
isolators:
- C: 20 lbf*s/in
  C3: 1 lbf*s/in
  K: 40000 lbf/in
  K3: 9000 lbf/in
  at:
  - - 1.2
    - 1.0
    - -1.0
  - - 1.2
    - -1.0
    - -1.0
  - - -1.2
    - -1.0
    - -1.0
  - - -1.2
    - 1.0
    - -1.0
  dir:
  - 0.1
  - -0.2
  - 1
  eta: 0.03
  eta3: 0.01
  j: 0.5
  lambda: 3
  mass: 0.9 slug
  name: dv
  relative_to: upper_cg
  rho: -4
  type: dual_bar
  weight3: 10 lbf
- K: 25000 lbf/in
  K3: 3000 lbf/in
  M3: 0.2 slug
  at:
  - 0
  - 0
  - -1.0
  dir: y
  j: 0
  lambda: 0.4
  mass: 0.7 slug
  name: dl
  relative_to: upper_cg
  rho: -3
  type: dual_bar
- I0: 0.05 slug ft^2
  K: 15000 lbf/in
  at:
  - - 1.2
    - 1.0
    - -1.0
  - - -1.2
    - -1.0
    - -1.0
  dir: x
  mass: 0.3 slug
  name: bx
  r: 0.5 ft
  relative_to: upper_cg
  rho: 2.5
  type: bar
isotune: 1
landing_gear:
- Cx: 200 lbf s/ft
  Cy: 150 lbf s/ft
  Kx: 3000 lbf/ft
  Ky: 2500 lbf/ft
  Kz: 9000 lbf/ft
  at:
  - 4
  - -3
  - -3
- Cz: 100 lbf s/ft
  Kx: 3000 lbf/ft
  Ky: 2500 lbf/ft
  Kz: 9000 lbf/ft
  at:
  - 4
  - 3.5
  - -3
- Cx: 50 lbf s/ft
  Cy: 300 lbf s/ft
  Kx: 1000 lbf/ft
  Ky: 4000 lbf/ft
  Kz: 7000 lbf/ft
  at:
  - -6
  - 0
  - -3.2
lower:
  cg:
  - 0.5
  - 0.1
  - 0
  inertia:
    xx: 1400
    xz: 120
    yy: 5200
    zz: 4800
  weight: 6000 lbf
name: dual bars in an aircraft
response_point:
- -4
- 1.5
- -1
rotor:
  blade:
    cg_from_hinge: 7 ft
    hinge_offset: 0.6 ft
    inertia: 70 slug ft^2
    lag_damper: 300 lbf ft s/rad
    lag_stiffness: 2000 lbf ft/rad
    mass: 1.2 slug
  blades: 5
  speed: 300 rpm
units: imperial
upper:
  cg:
  - 0.2
  - 0
  - 2.2
  inertia:
    xx: 60
    xy: 2
    yy: 70
    yz: -3
    zz: 15
  weight: 1500 lbf
