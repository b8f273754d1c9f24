# examples/ground-resonance.yaml written in SI (every value converted with ft = 0.3048 m,
# lbf = 4.4482216152605 N, slug = lbf s^2/ft, gravity 32.2 ft/s^2 = 9.81456 m/s^2):
# test_resonance checks that its eigenvalues are the imperial file's to 1e-12.
aircraft:
  inertia:
    xx: 189.81451276639604 kg m^2
    yy: 710.44860492565374 kg m^2
    zz: 667.06243057904908 kg m^2
  mass: 906.42731142988714 kg
  parallel_axis: diagonal
gravity: 9.8145600000000019 m/s^2
hub:
- 0.0
- 0.0
- 0.6096
isolators:
- K: 1400961.7790736635 N/m
  Kx: 72969514.686031818 N/m
  at:
  - - -0.3048
    - -0.3048
    - -0.3048
  - - 0.3048
    - -0.3048
    - -0.3048
  - - 0.3048
    - 0.3048
    - -0.3048
  - - -0.3048
    - 0.3048
    - -0.3048
  j: 16.333
  name: DAVI
  relative_to: upper_cg
  rho: -6
  type: davi2d
  weight: 13.989656979994271 N
isotune: 1
landing_gear:
- Cx: 2189.0854405809546 N s/m
  Cy: 2189.0854405809546 N s/m
  Cz: 437.81708811619092 N s/m
  Kx: 21890.854405809543 N/m
  Ky: 21890.854405809543 N/m
  Kz: 36484.75734301591 N/m
  at:
  - 0.9144000000000001
  - -1.0668
  - -1.2192
  name: front left
  relative_to: lower_cg
- Cx: 2189.0854405809546 N s/m
  Cy: 2189.0854405809546 N s/m
  Cz: 437.81708811619092 N s/m
  Kx: 21890.854405809543 N/m
  Ky: 21890.854405809543 N/m
  Kz: 36484.75734301591 N/m
  at:
  - 0.9144000000000001
  - 1.0668
  - -1.2192
  name: front right
  relative_to: lower_cg
- Cx: 2189.0854405809546 N s/m
  Cy: 2189.0854405809546 N s/m
  Cz: 437.81708811619092 N s/m
  Kx: 21890.854405809543 N/m
  Ky: 21890.854405809543 N/m
  Kz: 36484.75734301591 N/m
  at:
  - -0.9144000000000001
  - -1.0668
  - -1.2192
  name: rear left
  relative_to: lower_cg
- Cx: 2189.0854405809546 N s/m
  Cy: 2189.0854405809546 N s/m
  Cz: 437.81708811619092 N s/m
  Kx: 21890.854405809543 N/m
  Ky: 21890.854405809543 N/m
  Kz: 36484.75734301591 N/m
  at:
  - -0.9144000000000001
  - 1.0668
  - -1.2192
  name: rear right
  relative_to: lower_cg
name: 'Kaman 1968 case 2 on skids: ground resonance (illustrative blade, damper and
  gear)'
rotor:
  blade:
    cg_from_hinge: 1.8288000000000002 m
    hinge_offset: 0.15240000000000001 m
    inertia: 65.079261519907206 kg m^2
    lag_damper: 81.349076899884025 N m s/rad
    mass: 13.134512643485726 kg
  blades: 3
  speed: 413 rpm
units: si
upper:
  cg:
  - 0.0
  - 0.0
  - 0.45720000000000005
  inertia:
    xx: 4.826711896059785 kg m^2
    yy: 4.8809446139930408 kg m^2
    zz: 0.17625633328308205 kg m^2
  mass: 181.25627448010303 kg
