# A travel constraint whose closed-form envelope is met while the time
# integration at the design exceeds it (test_cli: optimize exits 12). The
# heavy 6-mount layout of tests/data/design/travel-heavy6.yaml (lower cg
# 1.2 ft aft and 0.4 ft right, hub 0.5 ft ahead, mounts at three heights)
# with a soft rear pair and a 0.2 s pulse: the front mounts' envelope is
# below their undamped peak, where the pitch and heave modes' shares in
# them have opposite signs (docs/spec.md, "travel"). The one variable (the
# lateral springs) moves neither the objective nor the travel much.
isotune: 1
name: "6 mounts, soft rear pair: the travel envelope below the time integration"
units: imperial
gravity: "32.174 ft/s^2"
rotor: {blades: 5, speed: "180 rpm"}
upper:
  weight: "9000 lbf"
  inertia: {xx: 2500, yy: 3000, zz: 900}
  cg: [0, 0, 4]
lower:
  weight: "36000 lbf"
  inertia: {xx: 30000, yy: 160000, zz: 150000, xz: 4000}
  cg: [-1.2, 0.4, 0]
hub: [0.5, 0, 8]
isolators:
  - {type: spring, name: VF, dir: z, at: [[2.5, -2, 2.5], [2.5, 2, 2.5]], K: "200000 lbf/in"}
  - {type: spring, name: VM, dir: z, at: [[0, -2.2, 2.0], [0, 2.2, 2.0]], K: "600000 lbf/in"}
  - {type: spring, name: VR, dir: z, at: [[-2.5, -2, 2.8], [-2.5, 2, 2.8]], K: "20000 lbf/in"}
  - {type: spring, name: LAT, dir: y, at: [[2.5, 0, 2.5], [-2.5, 0, 2.8]], K: "80000 lbf/in"}
  - {type: spring, name: LON, dir: -x, at: [[0, -2.2, 2.0], [0, 2.2, 2.0]], K: "20000 lbf/in"}
design:
  variables:
    - {name: Kl, field: K, elements: ["LAT-*"], range: [0.5, 2], scale: log}
objective: {minimize: static_deflection}
constraints:
  - {quantity: travel, load_factor: 0, gust: 1, duration: "0.2 s", max: "0.0228 in"}
