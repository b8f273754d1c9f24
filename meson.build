project('isotune', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>= 1.0.0',
  default_options : ['c_std=c11', 'warning_level=2', 'buildtype=release', 'b_ndebug=if-release'])

cc = meson.get_compiler('c')
add_project_arguments('-D_POSIX_C_SOURCE=200809L', language : 'c')

m_dep = cc.find_library('m', required : true)
lapack_dep = dependency('lapack', required : false)
if not lapack_dep.found()
  lapack_dep = cc.find_library('lapack', required : true)
endif
yaml_dep = dependency('yaml-0.1')
json_dep = dependency('json-c')
nlopt_dep = dependency('nlopt')
ipopt_dep = dependency('ipopt').partial_dependency(compile_args : true)
dl_dep = cc.find_library('dl', required : false)
threads_dep = dependency('threads')

inc = include_directories('include')

lib_src = files(
  'src/util.c',
  'src/units.c',
  'src/spec_units.c',
  'src/model.c',
  'src/element.c',
  'src/frf.c',
  'src/solver.c',
  'src/analysis.c',
  'src/yamltree.c',
  'src/spec_read.c',
  'src/spec_model.c',
  'src/spec_bench.c',
  'src/spec_published.c',
  'src/spec_transient.c',
  'src/spec_design.c',
  'src/spec_study.c',
  'src/report.c',
  'src/dtoa.c',
  'src/report_json.c',
  'src/report_text.c',
  'src/bench.c',
  'src/published.c',
  'src/problem.c',
  'src/quantity.c',
  'src/objective.c',
  'src/spec_write.c',
  'src/optimize.c',
  'src/opt_nlopt.c',
  'src/opt_ipopt.c',
  'src/opt_multistart.c',
  'src/transient.c',
  'src/pareto.c',
  'src/newac.c',
)

# -fno-math-errno: the library never reads errno after a math call, and with
# errno out of the way sqrt and the division of the modal sweep kernel
# vectorise (src/solver.c modal_block_body; docs/speed.md). The results do not
# change: sqrt is correctly rounded either way.
libisotune = library('isotune', lib_src,
  include_directories : inc,
  c_args : ['-fno-math-errno'],
  dependencies : [m_dep, lapack_dep, yaml_dep, json_dep, nlopt_dep, ipopt_dep, dl_dep, threads_dep],
  version : meson.project_version(),
  install : true)

isotune_dep = declare_dependency(link_with : libisotune, include_directories : inc,
  dependencies : [m_dep])

install_headers('include/isotune.h')
pkg = import('pkgconfig')
pkg.generate(libisotune, description : 'Helicopter rotor-isolation design and tuning',
  name : 'isotune')

cli_src = files('src/cli/main.c', 'src/cli/util.c', 'src/cli/cmd_solve.c',
  'src/cli/cmd_modes.c', 'src/cli/cmd_sweep.c', 'src/cli/cmd_tr.c', 'src/cli/cmd_check.c',
  'src/cli/cmd_optimize.c', 'src/cli/cmd_bench.c', 'src/cli/cmd_pareto.c', 'src/cli/pool.c',
  'src/cli/signals.c',
  'src/cli/mpi.c', 'src/cli/cmd_batch.c', 'src/cli/cmd_collect.c')
cli_src += files('src/cli/cmd_transient.c', 'src/cli/cmd_damping.c')
cli_src += files('src/cli/plot.c', 'src/cli/cmd_plot.c') # figures (docs/plots.md)
cli_src += files('src/cli/cmd_new.c')
# MPI only for the command (batch, pareto), never for the library; and only
# its headers: src/cli/mpi.c loads libmpi (dlopen) when a launcher started the
# process, so the other commands do not pay its dynamic linking (~5 ms).
mpi_dep = dependency('mpi', language : 'c', required : get_option('mpi'))
cli_args = mpi_dep.found() ? ['-DISOTUNE_HAVE_MPI'] : []
mpi_hdr_dep = mpi_dep.found() ? [mpi_dep.partial_dependency(compile_args : true, includes : true), dl_dep, threads_dep] : []
isotune_exe = executable('isotune', cli_src,
  dependencies : [isotune_dep, json_dep, mpi_hdr_dep, threads_dep],
  c_args : cli_args,
  install : true)

subdir('tests')
subdir('examples')
