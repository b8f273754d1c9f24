# The travel envelope on a heavy 6-mount spring layout with the mounts at
# three heights, the lower cg 1.2 ft aft and 0.4 ft right of their centre
# and the hub 0.5 ft ahead (written by a review, 2026-12-24). Each vertical
# mount is carried by one mode, and its travel under a 0.4 s pulse is the
# transient module's peak or above it by at most r^2/(1 - r^2); the
# longitudinal springs meet modes of opposite shares, where the figure is an
# estimate (docs/spec.md, "travel"). test_robust checks the vertical mounts
# against iso_transient_run (all DOF, 200 steps per period) and the
# gradients against finite differences.
isotune: 1
name: "heavy 6-mount spring-only, offset cg, mounts at different heights"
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
  - type: spring
    name: V
    dir: z
    at: [[2.5, -2, 2.5], [2.5, 2, 2.5], [0, -2.2, 2.0], [0, 2.2, 2.0], [-2.5, -2, 2.8], [-2.5, 2, 2.8]]
    K: "60000 lbf/in"
    eta: 0.05
  - type: spring
    name: LAT
    dir: y
    at: [[2.5, 0, 2.5], [-2.5, 0, 2.8]]
    K: "40000 lbf/in"
  - type: spring
    name: LON
    dir: -x
    at: [[0, -2.2, 2.0], [0, 2.2, 2.0]]
    K: "80000 lbf/in"
transient: {input: sin2, duration: "0.4 s", load_factor: 2.5, allowed_travel: "0.5 in"}
design:
  variables:
    - {name: Kv, field: K, elements: ["V-*"], range: [0.3, 3], scale: log}
    - {name: Kl, field: K, elements: ["LAT-*"], range: [0.3, 3], scale: log}
    - {name: zmid, field: z, elements: ["V-3", "V-4", "LON-*"], bounds: [1, 3]}
objective: {minimize: static_deflection}
constraints:
  - {quantity: travel, load_factor: 0, gust: 1, duration: "0.4 s", max: "1 in"}
