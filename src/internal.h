/* Private declarations shared by the library's modules. */
#ifndef ISO_INTERNAL_H
#define ISO_INTERNAL_H

#include "isotune.h"
#include "frf.h"

#include <stdarg.h>

#define ISO_MSG_MAX 1024
#define ISO_BODY_DOF 6
/* The largest frequency the solvers take (rad/s): omega^2 M must stay
 * finite (above ~1e154 omega^2 overflows and the response is NaN). */
#define ISO_OMEGA_MAX 1e100

/* printf into a bounded buffer (no-op when buf is NULL). */
void iso_fmt(char *buf, size_t size, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
void iso_vfmt(char *buf, size_t size, const char *fmt, va_list ap);

/* Allocation used by the spec reader, the YAML tree and the model (and any
 * module that wants the test hook): malloc/calloc/realloc, except that after
 * iso_alloc_fail_after(n) the calling thread's first n calls succeed and
 * every later one returns NULL (n < 0: off, the default). Tests use it to
 * show that every allocation failure is reported as ISO_ERR_NOMEM "out of
 * memory". Memory is released with free(). */
void *iso_malloc(size_t size);
void *iso_calloc(size_t n, size_t size);
void *iso_realloc(void *p, size_t size);
void iso_alloc_fail_after(long n);

/* 1 if the three entries are finite. */
int iso_finite3(const double v[3]);

/* Vector helpers (3-vectors). */
void iso_cross(const double a[3], const double b[3], double out[3]);
double iso_dot3(const double a[3], const double b[3]);

/* G(p, e) = [e^T, (p x e)^T]: motion along e of the point at offset p from
 * a body's cg, as a row over that body's 6 DOF. */
void iso_G(const double p[3], const double e[3], double row[6]);

/* Cholesky test: 1 if the symmetric 3x3 column-major matrix is positive
 * definite. */
int iso_spd3(const double a[9]);

/* Combine two bodies into one rigid body (mass, cg, inertia about the
 * combined cg by the parallel-axis theorem). */
void iso_body_combine(const iso_body *a, const iso_body *b, iso_body *out);
/* A body's radius of gyration, sqrt(trace(I) / m) (m): the length that puts
 * rotations beside translations in one norm. */
double iso_body_gyration(const iso_body *b);

/* Parallel axis: inertia of a point mass m at offset d, added to I. */
void iso_parallel_axis_add(double I[9], double m, const double d[3]);

/* Validate one element, normalise its direction and derive tuned masses
 * (bar tuning rule, dual-bar notch targets). i is used in messages. */
iso_status iso_element_prepare(iso_element *e, size_t i, char *msg, size_t msg_size);

/* Recompute modes and modal data of a solver after its model was rebuilt in
 * place with the same number of DOF (no allocation). */
iso_status iso_solver_refresh(iso_solver *s);

/* Derivatives of a rig unit's parameters along one design direction. */
typedef struct {
    double dk, dc, deta, dM, drho, dj, dlam, dm3, dk3, dc3, deta3;
} dparb;

/* The rig's TR (bench.c, the one implementation) and its derivative along
 * (dt, dw) at omega w, forward mode: out = [Re TR, Im TR, Re dTR, Im dTR]. */
void iso_bench_tr_dual(const iso_bench_def *b, const iso_element *u, double w, const dparb *dt,
                       double dw, double out[4]);

/* Notches (rad/s) of a prepared element; returns how many (0-2). */
int iso_element_notches(const iso_element *e, double out[2]);

/* solver.c: the zero-frequency modes of K phi = lambda M phi (lambda
 * ascending, Phi column-major M-orthonormal n x n): the leading modes with
 * lambda <= tol lambda_max whose motion strains no element, strain(ctx, phi)
 * <= strain_tol. A low mode that strains an element is elastic, however low.
 * *spread != 0 when the modes cannot be trusted: 1, the lowest elastic one
 * is below min_ratio lambda_max; 2, a later mode is again below tol and
 * unstrained. iso_spread_message says which (nr: the count returned). */
size_t iso_zero_modes(const double *lambda, const double *Phi, size_t n, double tol,
                      double strain_tol, double min_ratio,
                      double (*strain)(const void *ctx, const double *phi), const void *ctx,
                      int *spread);
void iso_spread_message(int spread, const double *lambda, size_t n, size_t nr, double tol,
                        double min_ratio, char *msg, size_t ms);
/* solver.c: the message for dsygv's info > n on model m's M, after
 * prefix: names the bar whose mass terms dwarf the bodies, if one does. */
void iso_mass_not_pd_message(const iso_model *m, const char *prefix, int info, char *msg, size_t ms);
/* solver.c: 1 and a note in buf naming the bar whose mass terms dwarf the
 * bodies (over 1e6 times the lighter body), else 0 and "". */
int iso_heavy_bar_note(const iso_model *m, char *buf, size_t bs);
/* solver.c: the largest stretch of model m's elements (and of its dual
 * bars' K3) in motion q, over the size of q (rotations times the reference
 * radius of gyration): iso_zero_modes' strain for a model (ctx = m). */
double iso_model_strain(const void *m, const double *q);

/* element.c: the rows of element e on the two bodies, for cg's cR (upper)
 * and cF (lower): ga = G(P - c_R, e) over q_R, gb = G(P - c_F, e) over q_F,
 * so the element's stretch is ga q_R - gb q_F. */
void iso_element_rows(const iso_element *e, const double cR[3], const double cF[3], double ga[6],
                      double gb[6]);

/* element.c: the one element-name lookup (docs/spec.md, "Element names"):
 * the first of el[0..n) whose name equals name; failing that, the first whose
 * name begins with name (so "DAVI-1" finds "DAVI-1 vert"); NULL or "" finds
 * the first bar (any kind but a spring). Returns the index, or -1. */
long iso_element_find(const iso_element *el, size_t n, const char *name);

/* element.c: the M3-given dual-bar tuning (iso_dual_bar_tune) and its
 * derivative, for the one closed form: a, the bar's own notch^2, is the upper
 * (upper != 0: absorber below) or lower root of x^2 - B x + P = 0 with
 * B = S - c M3 P / K; *dadB (may be NULL) gets d a / d B. Returns 0 when the
 * roots are not real and positive. */
int iso_dual_bar_root(double B, double P, int upper, double *a, double *dadB);

struct iso_model {
    char msg[ISO_MSG_MAX];
    size_t n;            /* ndof */
    size_t n_el;
    iso_element *el;     /* as built */
    size_t *dual_dof;    /* per element: index of its z3 DOF, or 0 */
    double *M, *K, *C, *KI;   /* n x n column-major */
    double *hub_load;    /* 6 x n: unit hub forces/moments */
    double *resp_row;    /* 6 x n: response rows */
    double *scratch;     /* 3 n: assembly rows */
    iso_model_def def;   /* copy (elements pointer = el) */
    int damped;
    /* Unisolated reference: 6x6 mass matrix inverse at its cg. */
    double Ms_inv[36];
};

struct iso_solver {
    char msg[ISO_MSG_MAX];
    const iso_model *model;
    iso_analysis_settings set;
    iso_excitation exc;
    size_t n;
    size_t n_rigid;
    double *lambda;      /* eigenvalues, ascending */
    double *Phi;         /* mass-normalised modes, column-major n x n */
    double *modal_c;     /* diag of Phi^T C Phi */
    double *modal_k;     /* diag of Phi^T K_I Phi */
    int has_modal;
    /* Load cases: nload complex load vectors (interleaved), and which load
     * drives each direction. */
    int nload;
    double *load;        /* nload x n complex interleaved (2n doubles each) */
    double rigid_h[ISO_NDIR]; /* |rigid compliance| per direction (x omega^-2) */
    int excited[ISO_NDIR];
    /* Poles: the modes grouped by their denominator (lambda, c, k), identical
     * for the six rigid modes. pole_of[r] is mode r's pole; pole_ar/pole_ai
     * (n_pole x ISO_NDIR) sum the modal coefficients
     * (c_d . phi_r)(phi_r . f_load(d)) of its modes. pole_damped = 0 when every
     * c and k is zero (the real kernel). */
    size_t n_pole;
    int pole_damped;
    size_t *pole_of;
    double *pole_lam, *pole_c, *pole_k, *pole_ar, *pole_ai;
    /* The modal kernel's copy for this CPU (solver.c modal_block_body). */
    void (*modal_kern)(const struct iso_solver *, size_t, const double *, double *);
    /* Direct method: A(omega) factors and right-hand sides (nload columns) */
    iso_frf frf;
    double *work, *Mc;   /* dsygv workspace (lwork) and a copy of M */
    int lwork;
};

#endif
