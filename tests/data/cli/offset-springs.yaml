# Four equal vertical springs at x, y = +-1 ft under a lower body whose cg is
# 0.3 ft aft and 0.1 ft left of their centre; in-plane springs at the lower
# cg's height. The z,pitch (1968 plane) model leaves out the roll that the
# lateral offset brings (test_cli: transient warns; test_robust has the same
# aircraft inline for the travel lever rule).
isotune: 1
name: offset springs
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 2, speed: "413 rpm"}
upper: {mass: "12.42 slug", inertia: {xx: 3.56, yy: 3.6, zz: 0.13}, cg: [0, 0, 1.5]}
lower: {mass: "49.69 slug", inertia: {xx: 101.5, yy: 485.5, zz: 491.9}, cg: [0.3, -0.1, -0.375]}
hub: [0, 0, 2]
isolators:
  - {type: spring, name: V, dir: z, K: "100000 lbf/ft", at: [[-1, -1, 0.5], [1, -1, 0.5], [1, 1, 0.5], [-1, 1, 0.5]]}
  - {type: spring, name: X, dir: x, K: "50000 lbf/ft", at: [[0, 1, -0.375], [0, -1, -0.375]]}
  - {type: spring, name: Y, dir: y, K: "50000 lbf/ft", at: [[1, 0, -0.375], [-1, 0, -0.375]]}
design:
  variables:
    - {name: K, field: K, elements: ["V-*"], range: [0.5, 2], scale: log}
objective:
  - {minimize: static_deflection}
constraints:
  - {quantity: travel, load_factor: 1, gust: 0, duration: "0.6 s", max: "1 in"}
