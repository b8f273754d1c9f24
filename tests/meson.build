# One test program per module (docs/testing.md). Each prints observed vs
# expected on failure and ends with "N passed, N failed".
srcroot = meson.project_source_root()

test_util = static_library('testutil', 'testutil.c', include_directories : inc)

tests = {
  'units' : 'test_units.c',
  'model' : 'test_model.c',
  'solver' : 'test_solver.c',
  'frf' : 'test_frf.c',
  'spec' : 'test_spec.c',
  'kaman1968' : 'test_kaman1968.c',
  'bench' : 'test_bench.c',
  'objective' : 'test_objective.c',
  'optimize' : 'test_optimize.c',
  'report' : 'test_report.c',
  'problem' : 'test_problem.c',
  'spec_write' : 'test_spec_write.c',
  'output_units' : 'test_output_units.c',
  'transient' : 'test_transient.c',
  'pareto' : 'test_pareto.c',
  'instability' : 'test_instability.c',
  'robust' : 'test_robust.c',
  'newac' : 'test_newac.c',
  'resonance' : 'test_resonance.c',
}
foreach name, src : tests
  exe = executable('test_' + name, src,
    link_with : [libisotune, test_util],
    include_directories : [inc, include_directories('../src')],
    dependencies : [m_dep, json_dep, yaml_dep, lapack_dep])
  test(name, exe, args : [srcroot], timeout : 300)
endforeach

# Test-only fault injection for the CLI's "failed" outcome (LD_PRELOAD).
fault_nlopt = shared_module('fault_nlopt', 'fault_nlopt.c', dependencies : [nlopt_dep])
test('pareto_repair', find_program('test_pareto_repair.sh'), args : [isotune_exe.full_path(), srcroot], depends : [isotune_exe], timeout : 120)
test('cli', find_program('test_cli.sh'), args : [isotune_exe.full_path(), srcroot],
  env : ['FAULT_NLOPT=' + fault_nlopt.full_path()],
  depends : [isotune_exe, fault_nlopt], timeout : 300)
test('generator', find_program('python3', required : false).found() ?
  find_program('python3') : find_program('true'),
  args : [srcroot / 'tools' / 'gen_kaman1968.py', '--check'])

benchmark('sweep', isotune_exe, args : ['bench', srcroot / 'problems/kaman1968/case01.yaml'])

bench_transient = executable('bench_transient', 'bench_transient.c',
  link_with : [libisotune], include_directories : [inc], dependencies : [m_dep])
benchmark('transient', bench_transient, args : [srcroot])
# issue 8: a 51-point weight-deflection front of case 6 (free R/r), the whole
# process (target <= 0.19 s; README "Trade studies").
benchmark('pareto51', isotune_exe, args : ['pareto', srcroot / 'problems/kaman1968/pareto-case06-free.yaml',
  '--points', '51', '--range', '0.05 in:0.125 in', '--json'])

bench_robust = executable('bench_robust', 'bench_robust.c',
  link_with : [libisotune, test_util], include_directories : [inc], dependencies : [m_dep])
benchmark('robust', bench_robust, args : [srcroot])
benchmark('batch', find_program('../scripts/bench_batch.sh'), args : [isotune_exe.full_path(), srcroot],
  depends : isotune_exe, timeout : 600)

# issue 10: the fuzz harness as a plain program (gcc, no libFuzzer) over the
# regression corpus (every input the fuzzer ever crashed on), the bad specs and
# the bundled problems; an invariant aborts (tests/fuzz/fuzz_spec.c).
fuzz_regress = executable('fuzz_regress', '../tests/fuzz/fuzz_spec.c',
  c_args : ['-DISO_FUZZ_MAIN'],
  link_with : [libisotune], include_directories : [inc, include_directories('../src')],
  dependencies : [m_dep])
test('fuzz_regressions', fuzz_regress,
  args : [srcroot / 'tests/fuzz/regressions', srcroot / 'tests/data/bad', srcroot / 'problems'],
  env : ['ISOTUNE_FUZZ_STRICT=1'], timeout : 300)

# issue 10: extreme-number mutations of the bundled problems (sampling rule and
# allow-list of known failures in the script).
test('mutation', find_program('test_mutation.sh'), args : [isotune_exe.full_path(), srcroot],
  depends : [isotune_exe], timeout : 300)

# issue 10: `meson test -C build --setup valgrind [TESTS]` runs the tests under
# memcheck (0 errors, 0 definite/indirect leaks). Not in the default CI run
# (too slow); README "Fuzzing and memory checks" lists the tests it covers.
add_test_setup('valgrind',
  exe_wrapper : ['valgrind', '--error-exitcode=1', '--leak-check=full',
    '--errors-for-leak-kinds=definite,indirect', '--show-leak-kinds=definite,indirect',
    '--track-origins=yes', '--quiet'],
  timeout_multiplier : 20)
test('readme', find_program('python3'), args : [files('test_readme.py'), isotune_exe.full_path(), srcroot],
  depends : [isotune_exe], timeout : 120)

# issue 10: SIGINT / SIGTERM during optimize, pareto and batch (a slowed
# objective by LD_PRELOAD, so that the signal lands mid-run).
slow_nlopt = shared_module('slow_nlopt', 'slow_nlopt.c', dependencies : [nlopt_dep, dl_dep])
# batch: the slowed objective for a SIGTERM to mpirun while ranks are mid-case
test('batch', find_program('test_batch.sh'), args : [isotune_exe.full_path(), srcroot],
  env : ['SLOW_NLOPT=' + slow_nlopt.full_path()],
  depends : [isotune_exe, slow_nlopt], timeout : 300, is_parallel : false)
test('signals', find_program('test_signals.sh'), args : [isotune_exe.full_path(), srcroot],
  env : ['SLOW_NLOPT=' + slow_nlopt.full_path()],
  depends : [isotune_exe, slow_nlopt], timeout : 300, is_parallel : false)

# issue 11: optimize's result flags (bounds, fixed, flat directions), text and JSON.
test('opt_flags', find_program('test_opt_flags.sh'), args : [isotune_exe.full_path(), srcroot],
  depends : [isotune_exe], timeout : 300)

# issue 11: the figures (gnuplot; skipped with 77 where gnuplot or python3 is missing).
test('plot', find_program('test_plot.sh'), args : [isotune_exe.full_path(), srcroot],
  depends : isotune_exe, timeout : 300)

# issue 11: isotune new (docs/new.md), and the generated family table of
# src/newac.c against its generator.
test('new', find_program('test_new.sh'), args : [isotune_exe.full_path(), srcroot],
  depends : [isotune_exe], timeout : 300)
test('newac_table', find_program('python3', required : false).found() ?
  find_program('python3') : find_program('true'),
  args : [srcroot / 'tools' / 'gen_newac_table.py', '--check'])

# The worked tutorial of examples/tutorial.md, step by step with its checks.
test('tutorial', find_program('../examples/tutorial.sh'), args : [isotune_exe.full_path(), srcroot],
  depends : [isotune_exe], timeout : 300)
test('units_cli', find_program('test_units_cli.sh'), args : [isotune_exe.full_path(), srcroot], depends : [isotune_exe], timeout : 300)

# issue 11: the shortest round-trip number writer (src/dtoa.c) on 10^7 random
# doubles; 10^6 under the sanitizers (ISOTUNE_DTOA_COUNT).
test_dtoa = executable('test_dtoa', 'test_dtoa.c', link_with : [libisotune, test_util],
  include_directories : [inc, include_directories('../src')], dependencies : [m_dep])
test('dtoa', test_dtoa, args : [srcroot], timeout : 300,
  env : get_option('b_sanitize') != 'none' ? ['ISOTUNE_DTOA_COUNT=1000000'] : [])

# issues 10 and 11: write errors of every command (/dev/full, a file that
# cannot grow), --out over the input spec, out-of-range frequencies, sweep
# --json under an address-space limit, sweep defaults, the number format.
test('cli_io', find_program('test_cli_io.sh'), args : [isotune_exe.full_path(), srcroot],
  env : get_option('b_sanitize') != 'none' ? ['ISOTUNE_SANITIZED=1'] : [],
  depends : [isotune_exe], timeout : 600, is_parallel : false)

# issue 11 "Big outputs, fast": the whole process of a 100,000-point sweep
# --csv against its numpy reference (figures only).
benchmark('sweep_csv', find_program('../bench/sweep_csv.sh'), args : [isotune_exe.full_path(), srcroot],
  depends : isotune_exe, timeout : 600)
# src/dtoa_table.h is what tools/gen_dtoa_table.py generates.
test('dtoa_table', find_program('python3', required : false).found() ?
  find_program('python3') : find_program('true'),
  args : [srcroot / 'tools' / 'gen_dtoa_table.py', '--check', srcroot / 'src' / 'dtoa_table.h'])
test('indep', find_program('test_indep.sh'), args : [isotune_exe.full_path(), srcroot],
  depends : [isotune_exe], timeout : 120)
