# Gradient-check problem (tests/test_objective.c): four inclined dual bars (dir [0.1, -0.2, 1]) tuned by their notches (N/rev and 2N/rev, M3 given), damped (eta), on explicit bodies with products of inertia and an offset lower cg; lateral springs and longitudinal plain bars
# Variables on the dual bars' rho, K, lambda, M3 and x, the lateral rate; the inclined bars' quantities as constraints (the feature review's hand-made aircraft: optimal in 9 evaluations; without the pivot/travel/separation/2N-rev rows, 8 evaluations and the tuned spec's bar mass 8.71326 kg matches an independent two-notch solve of the bar's reaction). No N/rev effectivity row: E_pitch(N/rev) is 166 at the start, so near the notch that the 4-point difference at h = 1e-4 is off by 5e-6 there (it converges to the exact 55.2219 at smaller h)
isotune: 1
name: "inclined dual bars tuned by their notches, explicit bodies, offset cg"
units: imperial
gravity: "32.2 ft/s^2"
rotor: {blades: 5, speed: "300 rpm"}
upper:
  weight: "1500 lbf"
  inertia: {xx: 60, yy: 70, zz: 15, xy: 2, yz: -3}
  cg: [0.2, 0, 2.2]
lower:
  weight: "6000 lbf"
  inertia: {xx: 1400, yy: 5200, zz: 4800, xz: 120}
  cg: [0.5, 0.1, 0]
hub: [0.3, 0, 4.0]
response_point: [-4, 1.5, -1]
harmonics: ["1/rev", "N/rev", "2N/rev"]
isolators:
  - type: dual_bar
    name: dv
    dir: [0.1, -0.2, 1]
    relative_to: upper_cg
    at: [[1.2, 1.0, -1.0], [1.2, -1.0, -1.0], [-1.2, -1.0, -1.0], [-1.2, 1.0, -1.0]]
    K: "40000 lbf/in"
    eta: 0.02
    rho: -4
    j: 0.5
    lambda: 3
    weight3: "7 lbf"
    notches: [N/rev, 2N/rev]
  - type: spring
    name: lat
    dir: y
    relative_to: upper_cg
    at: [[0, 0.5, -1.0], [0, -0.5, -1.0]]
    K: "25000 lbf/in"
  - type: bar
    name: bx
    dir: x
    relative_to: upper_cg
    at: [[1.2, 1.0, -1.0], [-1.2, -1.0, -1.0]]
    K: "15000 lbf/in"
    rho: 2.5
    j: 0
    mass: "0.3 slug"
design:
  pivot_spacing: "3 in"
  variables:
    - {name: rhoV, field: rho, elements: ["dv-*"], bounds: [-6, -2.5]}
    - {name: KV, field: K, elements: ["dv-*"], range: [0.6, 1.5], scale: log}
    - {name: lamV, field: lambda, elements: ["dv-*"], bounds: [2.2, 3.2]}
    - {name: M3V, field: M3, elements: ["dv-*"], bounds: ["0.15 slug", "0.3 slug"], scale: log}
    - {name: KL, field: K, elements: ["lat-*"], range: [0.5, 2], scale: log}
    - {name: xV, field: x, elements: ["dv-1", "dv-2"], relative_to: upper_cg, bounds: ["1.0 ft", "1.4 ft"]}
objective: isolator_weight
constraints:
  - {quantity: static_deflection, max: "0.05 in"}
  - {quantity: effectivity, at: [1/rev], directions: [x, y, z], min: 0.8}
  - {quantity: natural_frequencies, min: 1.3, of: 1/rev}
  - {quantity: stroke, max: "0.5 in", load_factor: 2.5}
  - {quantity: effectivity, at: [2N/rev], directions: [pitch, roll], min: 1.0}
  - {quantity: travel, max: "0.5 in", gust: 1.5, duration: "0.5 s"}
  - {quantity: bar_length, max: "40 in"}
  - {quantity: frequency_separation, min: 0.02, of: N/rev}
optimizer: {algorithm: "nlopt:LD_SLSQP", xtol_rel: 1e-10, ftol_rel: 1e-12, constraint_tol: 1e-6}
