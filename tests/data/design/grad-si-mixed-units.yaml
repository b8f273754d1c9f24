# Gradient-check problem (tests/test_objective.c): SI spec with kN/m, N*s/mm, lbm, mm and rpm in the source and bounds in lbf/in, lbf*s/ft, kg and Hz
# Written for the design-variable review; the bundled problems do not exercise these fields.
isotune: 1
name: "w2 SI with mixed units"
units: si
rotor: {blades: 4, speed: "258 rpm"}
aircraft:
  weight: "74730 N"
  inertia: {xx: 13393, yy: 50128, zz: 47066}
upper:
  weight: "14946 N"
  inertia: {xx: 340, yy: 344, zz: 12.4}
  cg: ["50 mm", 0, "760 mm"]
hub: [0, 0, 1.07]
isolators:
  - type: bar
    name: V
    dir: z
    relative_to: upper_cg
    at: [["-900 mm", "-900 mm", "-600 mm"], ["900 mm", "-900 mm", "-600 mm"], ["900 mm", "900 mm", "-600 mm"], ["-900 mm", "900 mm", "-600 mm"]]
    K: "2900 kN/m"
    C: "0.8 N*s/mm"
    rho: -5
    j: 12
    mass: "4 lbm"
  - type: bar
    name: L
    dir: y
    relative_to: upper_cg
    at: [[0.5, -0.9, -0.6], [-0.5, 0.9, -0.6]]
    K: "11420 lbf/in"
    rho: -5
    j: 12
    tune: "1100 rpm"
  - type: spring
    name: X
    dir: x
    relative_to: upper_cg
    at: [[-0.9, -0.9, -0.6], [0.9, 0.9, -0.6]]
    K: "6e6 N/m"
    eta: 0.1
design:
  variables:
    - {name: Kv, field: K, elements: "V-*", bounds: ["8000 lbf/in", "30000 lbf/in"], scale: log}
    - {name: Cv, field: C, elements: "V-*", bounds: ["1 lbf*s/ft", "100 lbf*s/ft"]}
    - {name: Mv, field: mass, elements: "V-*", bounds: ["1 kg", "5 kg"]}
    - {name: tL, field: tune, elements: "L-*", bounds: ["15 Hz", "19 Hz"]}
    - {name: KL, field: K, elements: "L-*", range: [0.5, 2]}
    - {name: zV, field: x, elements: ["V-*"], mirror: true, relative_to: upper_cg, bounds: ["300 mm", "3 ft"]}
objective:
  - {maximize: effectivity, at: N/rev, direction: pitch}
constraints:
  - {quantity: static_deflection, max: "6 mm"}
  - {quantity: effectivity, at: [1/rev], directions: [x, z, pitch, roll], min: 0.7}
