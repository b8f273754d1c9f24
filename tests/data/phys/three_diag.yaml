# Independent-check spec: three davi2d isolators (a tripod), the 1968 form
# with parallel_axis: diagonal and products of inertia given on both bodies,
# the aircraft cg off the origin, points in the aircraft_cg and lower_cg
# frames, kN/mm units, bars beyond the output pivot (rho > 1), 4 blades.
isotune: 1
name: "tripod, diagonal parallel axes"
units: si
rotor: {blades: 4, speed: "27 rad/s"}
harmonics: ["1 /rev", "N/rev", "3*N/rev", "2/rev"]
aircraft:
  mass: "5200 kg"
  inertia: {xx: 6000, yy: 21000, zz: 19000, xy: 300, xz: -900, yz: 150}
  cg: [0.25, 0.02, 0.1]
  parallel_axis: diagonal
upper:
  mass: "1100 kg"
  inertia: {xx: 500, yy: 600, zz: 180, xy: -10, xz: 30, yz: 5}
  cg: [0.5, 0.0, 1.6]
hub: {relative_to: aircraft_cg, at: [0.4, 0.05, 2.6]}
response_point: {relative_to: aircraft_cg, at: [-5.0, 0, -0.6]}
isolators:
  - type: davi2d
    name: T
    relative_to: lower_cg
    at: [[1.5, 0, 0.9], [-0.8, 1.2, 0.9], [-0.8, -1.2, 0.9]]
    K: "3.5 kN/mm"
    Kx: "20 kN/mm"
    rho: 1.8
    j: 0.1
    tune: "N/rev"
