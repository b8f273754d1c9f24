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

# Start-up (docs/speed.md): loading liblapack.so pulls in libblas,
# libgfortran, libquadmath and libgcc_s, ~1 ms of every command's start on
# the reference machine, for a few 12 x 12 factorisations. So where Debian's
# static archives are installed (liblapack-dev, libblas-dev, libyaml-dev and
# libjson-c-dev ship them), they are linked into libisotune and the command,
# their symbols kept private (--exclude-libs). The LAPACK routines isotune
# calls need no Fortran run time once src/xerbla.c replaces XERBLA (whose
# reference version prints and STOPs); the link test below checks exactly
# that, and a LAPACK that does need it (OpenBLAS's archive, say) falls back
# to the shared libraries.
static_lapack = false
lapack_link_dep = lapack_dep
yaml_link_dep = yaml_dep
json_link_dep = json_dep
if not get_option('static_deps').disabled()
  lapack_a = cc.find_library('lapack', static : true, required : false)
  blas_a = cc.find_library('blas', static : true, required : false)
  if lapack_a.found() and blas_a.found()
    static_lapack = cc.links('''
      #include <stddef.h>
      void xerbla_(const char *s, const int *i, size_t n) { (void)s; (void)i; (void)n; }
      void dsygv_(void); void dsyev_(void); void dgetrf_(void); void dgetrs_(void);
      void zgetrf_(void); void zgetrs_(void); void dpotrf_(void); void dpotrs_(void);
      void dgebrd_(void); void dorgbr_(void); void dbdsqr_(void);
      void dgebal_(void); void dgehrd_(void); void dorghr_(void); void dlahqr_(void);
      void dtrevc_(void); void dgebak_(void);
      int main(int argc, char **argv) {
        (void)argv;
        if (argc > 99) { dsygv_(); dsyev_(); dgetrf_(); dgetrs_(); zgetrf_(); zgetrs_();
                         dpotrf_(); dpotrs_(); dgebrd_(); dorgbr_(); dbdsqr_();
                         dgebal_(); dgehrd_(); dorghr_(); dlahqr_(); dtrevc_(); dgebak_(); }
        return 0;
      }''', dependencies : [lapack_a, blas_a, m_dep],
      name : 'static reference LAPACK without the Fortran run time')
  endif
  yaml_a = dependency('yaml-0.1', static : true, required : false)
  json_a = dependency('json-c', static : true, required : false)
  if static_lapack and yaml_a.found() and json_a.found()
    lapack_link_dep = declare_dependency(dependencies : [lapack_a, blas_a])
    yaml_link_dep = yaml_a
    json_link_dep = json_a
  else
    static_lapack = false
    if get_option('static_deps').enabled()
      error('static_deps: the static LAPACK/BLAS (needing no libgfortran), libyaml or json-c archive is missing')
    endif
  endif
endif
summary('static LAPACK, BLAS, libyaml, json-c', static_lapack)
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
  'src/spec_resonance.c',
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
  'src/opt_kkt.c',
  'src/transient.c',
  'src/pareto.c',
  'src/newac.c',
  'src/resonance.c',
  'src/report_resonance.c',
)

# -fno-math-errno: the library never reads errno after a math call, and with
# errno out of the way sqrt and the division of the modal sweep kernel
# vectorise (src/solver.c modal_block_body; docs/speed.md). The results do not
# change: sqrt is correctly rounded either way.
if static_lapack
  lib_src += files('src/xerbla.c')
endif
# The command-line tool's sources (its executable is defined below).
cli_src = files('src/cli/main.c', 'src/cli/util.c', 'src/cli/cmd_solve.c',
  'src/cli/cmd_modes.c', 'src/cli/cmd_sweep.c', 'src/cli/cmd_tr.c', 'src/cli/cmd_check.c',
  'src/cli/cmd_optimize.c', 'src/cli/cmd_bench.c', 'src/cli/cmd_pareto.c', 'src/cli/pool.c',
  'src/cli/signals.c',
  'src/cli/mpi.c', 'src/cli/cmd_batch.c', 'src/cli/cmd_collect.c')
cli_src += files('src/cli/cmd_transient.c', 'src/cli/cmd_damping.c')
cli_src += files('src/cli/plot.c', 'src/cli/cmd_plot.c') # figures (docs/plots.md)
cli_src += files('src/cli/cmd_new.c')
cli_src += files('src/cli/cmd_resonance.c')

# The sources' hash (iso_build_id: the resume keys of batch and pareto).
lib_headers = files('include/isotune.h', 'src/design.h', 'src/dtoa.h', 'src/dtoa_table.h', 'src/frf.h',
  'src/internal.h', 'src/json_build.h', 'src/lapack.h', 'src/newac_table.h', 'src/optimize_internal.h',
  'src/problem.h', 'src/quantity.h', 'src/report.h', 'src/spec_internal.h', 'src/spec_units.h',
  'src/transient_internal.h', 'src/yamltree.h', 'src/cli/batch.h', 'src/cli/cli.h', 'src/cli/mpi.h',
  'src/cli/plot.h', 'src/cli/pool.h', 'src/cli/signals.h')
build_id_h = custom_target('build_id',
  input : lib_src + lib_headers + cli_src,
  output : 'build_id.h',
  command : [find_program('python3'), files('scripts/build_id.py'), '@OUTPUT@', '@INPUT@'])
libisotune = library('isotune', lib_src + [build_id_h],
  include_directories : inc,
  c_args : ['-fno-math-errno'],
  link_args : static_lapack ? ['-Wl,--exclude-libs,ALL'] : [],
  dependencies : [m_dep, lapack_link_dep, yaml_link_dep, json_link_dep, nlopt_dep, ipopt_dep, dl_dep, threads_dep],
  version : meson.project_version(),
  install : true)

isotune_dep = declare_dependency(link_with : libisotune, include_directories : inc,
  dependencies : [m_dep])

install_headers('include/isotune.h')
pkg = import('pkgconfig')
pkg.generate(libisotune, description : 'Helicopter rotor-isolation design and tuning',
  name : 'isotune')

# MPI only for the command (batch, pareto), never for the library; and only
# its headers: src/cli/mpi.c loads libmpi (dlopen) when a launcher started the
# process, so the other commands do not pay its dynamic linking (~5 ms).
mpi_dep = dependency('mpi', language : 'c', required : get_option('mpi'))
cli_args = mpi_dep.found() ? ['-DISOTUNE_HAVE_MPI'] : []
mpi_hdr_dep = mpi_dep.found() ? [mpi_dep.partial_dependency(compile_args : true, includes : true), dl_dep, threads_dep] : []
# The command links the library's own objects, not libisotune.so: one
# shared object fewer to load and relocate at every start, and no PLT hop
# into the sweep kernel (docs/speed.md, "Start-up").
isotune_exe = executable('isotune', cli_src,
  include_directories : inc,
  objects : libisotune.extract_all_objects(recursive : false),
  dependencies : [m_dep, lapack_link_dep, yaml_link_dep, json_link_dep, nlopt_dep, dl_dep, mpi_hdr_dep, threads_dep],
  c_args : cli_args,
  install : true)

subdir('tests')
subdir('examples')
