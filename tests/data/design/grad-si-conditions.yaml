# Gradient-check problem (tests/test_objective.c): SI spec, damped (C total, eta) bars, rho with j: uniform, tune and K of lateral bars, mirrored y; five conditions (speed, mass fraction, cg shift, weights); min_effectivity band, worst and weighted items; instability_margin and travel over conditions
# Written for the design-variable review; the bundled problems do not exercise these fields.
isotune: 1
name: "s03 SI, conditions, min_effectivity band, damped bars, worst/weighted"
units: si
rotor: {blades: 4, speed: "258 rpm", speed_range: ["230 rpm", "270 rpm"]}
aircraft:
  weight: "74730 N"
  inertia: {xx: 13393, yy: 50128, zz: 47066}
  parallel_axis: full
upper:
  weight: "14946 N"
  inertia: {xx: 340, yy: 344, zz: 12.4}
  cg: [0.05, 0, 0.76]
hub: [0, 0, 1.07]
isolators:
  - type: bar
    name: V
    dir: z
    relative_to: upper_cg
    at: [[-0.9, -0.9, -0.6], [0.9, -0.9, -0.6], [0.9, 0.9, -0.6], [-0.9, 0.9, -0.6]]
    K: "2.9e6 N/m"
    C: "800 N*s/m"
    eta: 0.02
    rho: -5
    j: 12
    tune: N/rev
  - type: bar
    name: L
    dir: y
    relative_to: upper_cg
    at: [[0, -0.9, -0.6], [0, 0.9, -0.6]]
    K: "2.0e6 N/m"
    eta: 0.05
    rho: -5
    j: 12
    tune: N/rev
  - type: spring
    name: X
    dir: x
    relative_to: upper_cg
    at: [[-0.9, -0.9, -0.6], [0.9, 0.9, -0.6]]
    K: "6e6 N/m"
    eta: 0.1
design:
  conditions:
    - {name: nominal}
    - {name: slow, speed: 0.9}
    - {name: fuel, lower_mass_fraction: -0.15}
    - {name: aft, cg_shift: ["0.1 m", 0, 0], weight: 0.5}
    - {name: heavy, lower_mass: "200 kg", cg_shift: [-0.05, 0.02, 0], weight: 2}
  variables:
    - {name: Kv, field: K, elements: "V-*", range: [0.5, 2], scale: log}
    - {name: Cv, field: C, elements: "V-*", total: true, bounds: [400, 20000], scale: log}
    - {name: etaV, field: eta, elements: "V-*", bounds: [0, 0.1]}
    - {name: rhoV, field: rho, elements: "V-*", bounds: [-9, -3], j: uniform}
    - {name: tuneL, field: tune, elements: "L-*", bounds: ["15 Hz", "19 Hz"]}
    - {name: KL, field: K, elements: "L-*", range: [0.5, 2]}
    - {name: yV, field: y, elements: ["V-*"], mirror: true, relative_to: upper_cg, bounds: ["0.4 m", "1.4 m"]}
    - {name: yX, field: y, elements: ["X-*"], mirror: true, relative_to: upper_cg, bounds: [0.3, 1.5]}
objective:
  - {maximize: min_effectivity, at: N/rev, direction: z, speed_band: [0.88, 1.05], points: 9}
  - {maximize: effectivity, at: N/rev, direction: pitch, over: all, aggregate: worst, weight: 0.3}
  - {minimize: static_deflection, over: [fuel, heavy], aggregate: weighted, weight: 0.2}
constraints:
  - {quantity: static_deflection, max: "6 mm", over: all}
  - {quantity: isolator_weight, max: "500 N"}
  - {quantity: effectivity, at: [1/rev], directions: [x, z, pitch, roll], min: 0.85, over: all}
  - {quantity: effectivity, at: [2N/rev], directions: [z], min: 1.0, over: all, aggregate: weighted}
  - {quantity: natural_frequencies, min: 1.05, of: 1/rev, over: [nominal, slow]}
  - {quantity: frequency_separation, min: 0.04, of: 1/rev, over: [slow]}
  - {quantity: instability_margin, min: 0.05, over: all}
  - {quantity: travel, max: "10 mm", gust: 1.5, duration: "0.5 s", over: [heavy]}
