# Value and gradient check of the travel quantity where the pulse unloads
# a preloaded element: six vertical springs at three heights under a lower
# body whose cg is 1.2 ft aft and 0.4 ft right of the mounts' centre, the
# hub 1.46 ft ahead of the aircraft's cg. At 1 g the lateral springs LAT-1
# and LON-1 take the lower body's lateral share one way (0.00085 in,
# 0.00048 in) and the untrimmed pulse moves them the other (0.0045 in,
# 0.0022 in per g). Constraints, per element: the static part alone, the
# pulse alone at two durations (which give the dominant mode's DAF), and
# both (1 g + 0.1 g): with opposite signs the travel is the far end of the
# envelope, |n_s s| + n_g (DAF - 1) |p|, never below the static deflection
# (it read 0.00040 in for LAT-1 at 1 g + 0.1 g, half its 1 g static).
# test_robust checks each element and the gradients against finite
# differences.
isotune: 1
name: "travel where the pulse unloads a preloaded element"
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
design:
  variables:
    - {name: Kv, field: K, elements: ["V-*"], range: [0.3, 3], scale: log}
    - {name: Kl, field: K, elements: ["LAT-*"], range: [0.3, 3], scale: log}
    - {name: zmid, field: z, elements: ["V-3", "V-4", "LON-*"], bounds: [1, 3]}
objective: {minimize: static_deflection}
constraints:
  - {quantity: travel, load_factor: 1, gust: 0, duration: "0.4 s", max: "1 in"}
  - {quantity: travel, load_factor: 0, gust: 0.1, duration: "0.4 s", max: "1 in"}
  - {quantity: travel, load_factor: 0, gust: 0.1, duration: "0.6 s", max: "1 in"}
  - {quantity: travel, load_factor: 1, gust: 0.1, duration: "0.4 s", max: "1 in"}
