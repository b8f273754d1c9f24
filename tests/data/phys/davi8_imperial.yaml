# Independent-check spec: the 1968 form (aircraft + upper) with products of
# inertia on both, the aircraft cg off the datum origin, full parallel axes,
# eight davi2d in mixed units and frames, 7 blades, harmonics written freely.
isotune: 1
name: "eight DAVIs, mixed units"
units: imperial
gravity: "32.174 ft/s^2"
rotor: {blades: 7, speed: "185 rpm"}
harmonics: ["1/rev", "N/rev", "2 N/rev", "3/rev", "28 Hz"]
aircraft:
  weight: "38000 lbf"
  inertia: {xx: "40000 slug ft^2", yy: 160000, zz: 150000, xy: 1500, xz: -6000, yz: 400}
  cg: ["12 in", "-3 in", 0.5]
upper:
  mass: "3000 kg"
  inertia: {xx: "2600 kg m^2", yy: "2900 kg*m^2", zz: "700 kg m^2", xz: "120 kg m^2"}
  cg: [1.3, -0.2, 5.0]
hub: {relative_to: upper_cg, at: ["0.3 m", 0, "2.1 m"]}
response_point: {relative_to: lower_cg, at: [12, 3, -2]}
isolators:
  - type: davi2d
    name: D
    relative_to: upper_cg
    at: [[-3, -3, -2.5], [3, -3, -2.5], [3, 3, -2.5], [-3, 3, -2.5],
         [-1, -3.5, "-30 in"], [1, -3.5, "-30 in"], [1, 3.5, "-30 in"], [-1, 3.5, "-30 in"]]
    K: "22000 lbf/in"
    C: "35 lbf*s/in"
    eta: 0.015
    Kx: "1.5e7 N/m"
    Cx: "2000 N s/m"
    eta_x: 0.05
    rho: -7
    j: 21.3333
    tune: "N/rev"
