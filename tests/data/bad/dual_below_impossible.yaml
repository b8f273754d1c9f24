# expect-status: ISO_ERR_SPEC
# expect-exit: 2
# expect-where: 22:15
# expect-key: bench.unit.absorber
# expect-message: absorber below is impossible for dual-bar notches at 10 Hz and 20 Hz with K3 = 27000 N/m, lambda = 2, K = 100000 N/m: c K3 / K = 0.54
# defect: reachable targets (c K3/K = 0.54 <= 0.5625) but both roots put the absorber above the bar (0.54 > 0.5); "below" came out "above"
isotune: 1
name: dual bar, absorber below between the two bounds
units: si
rotor: {blades: 4, speed: "150 rpm"}
bench:
  input: {mass: 100}
  output: {mass: 500}
  unit:
    type: dual_bar
    K: "1e5 N/m"
    rho: -4
    j: 0
    lambda: 2
    K3: "27000 N/m"
    notches: ["10 Hz", "20 Hz"]
    absorber: below
