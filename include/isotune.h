/*
 * isotune.h — public C API of libisotune.
 *
 * isotune models a helicopter as two rigid bodies (upper body R: rotor and
 * transmission; lower body F: fuselage) joined by isolator elements (springs,
 * antiresonant bars such as Kaman's DAVI and Boeing's IRIS, dual-frequency
 * bars), and computes the steady-state response, the natural frequencies and
 * the effectivity of the isolation; it tunes isolators with NLopt and Ipopt.
 *
 * Data flow (the sections below follow it):
 *   spec (YAML, units) -> model definition -> model (M, K, C, K_I)
 *     -> analysis (solver, solution, transient, TR, resonance)
 *     -> design problem (quantities, exact gradients) -> optimize
 *     -> reports (JSON, text, CSV)
 *
 *   iso_spec *spec = iso_spec_create();
 *   if (iso_spec_load_file(spec, "case01.yaml", NULL) != ISO_OK)
 *       fprintf(stderr, "%s\n", iso_spec_message(spec)); // file:line:col: key: ...
 *   iso_model *model = iso_model_create();
 *   iso_model_build(model, iso_spec_model_def(spec));
 *   iso_solution sol;
 *   iso_solve(model, iso_spec_case(spec), NULL, &sol, NULL, 0);
 *   iso_report_solution_json(stdout, spec, &sol);
 *   iso_solution_free(&sol);
 *   iso_model_destroy(model);
 *   iso_spec_destroy(spec);
 *
 * Conventions
 *   - SI units everywhere in this API: kg, m, s, N, rad, rad/s. Conversion to
 *     and from the units of a spec file happens only in the iso_spec module.
 *   - Body axes: x forward, y right, z up; rotations roll (about x), pitch
 *     (about y), yaw (about z). Directions are indexed ISO_X..ISO_YAW.
 *   - Generalized coordinates q = [u_R(3) w_R(3) u_F(3) w_F(3) z3_1 ...]:
 *     translation and small rotation of each body at its own cg, then one
 *     relative coordinate per dual-frequency bar.
 *   - Matrices are dense, column-major, n x n with leading dimension n.
 *   - Handles are opaque: iso_x_create() / iso_x_destroy(); destroy accepts
 *     NULL. A function that fails returns an iso_status other than ISO_OK and
 *     leaves an explanation in the handle's message buffer (iso_x_message()).
 *   - The library never prints and never aborts. Its own state lives in the
 *     handles: every handle may be used from its own thread. What stays
 *     process-wide belongs to the optimizer libraries (see iso_optimize):
 *     the Ipopt library, loaded on first use (dlopen, once, under
 *     pthread_once; never at process start) and kept until exit; MUMPS
 *     inside Ipopt 3.11, which is not thread-safe, so run one Ipopt solve
 *     per process at a time; and NLopt's random seed (nlopt_srand), set
 *     before every NLopt run, so stochastic runs (GN_ISRES, MLSL) in two
 *     threads at once are not reproducible.
 */
#ifndef ISOTUNE_H
#define ISOTUNE_H

#include <stddef.h>
#include <stdio.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ISOTUNE_VERSION_STRING "0.1.0"
#define ISOTUNE_SPEC_VERSION 1

/* ------------------------------------------------------------------------ */
/* Status                                                                    */
/* ------------------------------------------------------------------------ */

/** "Could not run" codes. A computation that ran returns ISO_OK and reports
 *  how it ended in its result struct. */
typedef enum {
    ISO_OK = 0,
    ISO_ERR_NOMEM,       /**< allocation failed */
    ISO_ERR_IO,          /**< a file could not be read or written */
    ISO_ERR_SYNTAX,      /**< the YAML is malformed */
    ISO_ERR_SPEC,        /**< the spec is well-formed YAML but invalid */
    ISO_ERR_INVALID,     /**< an invalid argument to an API function */
    ISO_ERR_SINGULAR,    /**< the model cannot be solved (mechanism, modes spread too wide, singular matrix) */
    ISO_ERR_LAPACK,      /**< LAPACK reported a failure */
    ISO_ERR_UNSUPPORTED, /**< the request is valid but not supported for this model */
    ISO_STATUS_COUNT
} iso_status;

/** Static, one-line description of a status code. Never NULL. */
const char *iso_status_string(iso_status status);

/** Library version, e.g. "0.1.0". */
const char *iso_version(void);
/** The version and a hash of the sources it was built from ("0.1.0+"
 *  16 hex digits; static storage): equal for two builds of the same
 *  sources, different when the code differs. The resume keys of `batch`
 *  and `pareto --out` take it. */
const char *iso_build_id(void);

/** The handles, one per concept, in the order of the data flow; each
 *  section below has its create/destroy pair (destroy accepts NULL) and a
 *  message function. */
typedef struct iso_spec iso_spec;           /**< a loaded spec file */
typedef struct iso_model iso_model;         /**< assembled M, K, C, K_I */
typedef struct iso_solver iso_solver;       /**< modes, frequency response, effectivity */
typedef struct iso_transient iso_transient; /**< transient response */
typedef struct iso_tr iso_tr;               /**< transmissibility of one isolator */
typedef struct iso_problem iso_problem;     /**< a design problem */
typedef struct iso_pareto iso_pareto;       /**< a Pareto front of two quantities */

/* Every fixed limit of the API. Spec input limits (YAML nodes, elements) are
 * settings: iso_spec_settings. Workspaces are sized from the model and the
 * problem; nothing else is fixed. */
#define ISO_NAME_MAX 64      /**< element names, bytes with the NUL */
#define ISO_LABEL_MAX 24     /**< harmonic labels ("2N/rev", "28 Hz") */
#define ISO_MAX_HARMONICS 16 /**< harmonics a case reports */
#define ISO_TR_MAX_RES 32    /**< resonances an iso_tr_result lists */
/** Dual bars of a model (each adds a degree of freedom, the bodies have 12):
 *  the cost of a solve grows about as DOF^4 (measured, docs/limits.md:
 *  100 dual bars 0.4 s, 200 2.2 s, 300 13 s), so the spec reader refuses
 *  more, at the element's key, rather than let a 7 KB file hang a batch. */
#define ISO_MAX_DUAL_BARS 100
#define ISO_MAX_DOF (12 + ISO_MAX_DUAL_BARS) /**< degrees of freedom of a model */

/* ------------------------------------------------------------------------ */
/* Directions                                                                */
/* ------------------------------------------------------------------------ */

enum { ISO_X = 0, ISO_Y, ISO_Z, ISO_ROLL, ISO_PITCH, ISO_YAW, ISO_NDIR };

/** The class of a mode whose kinetic energy lies mostly in the dual bars'
 *  absorber coordinates, not in either body (iso_solver_mode_dominant). */
#define ISO_MODE_ABSORBER ISO_NDIR

/** "x", "y", "z", "roll", "pitch", "yaw"; "absorber" for ISO_MODE_ABSORBER;
 *  "?" out of range. */
const char *iso_direction_name(int direction);

/* ------------------------------------------------------------------------ */
/* Units                                                                     */
/* ------------------------------------------------------------------------ */

/* pi and the unit constants, defined once for the library, the command and
 * callers. All exact by definition unless said otherwise. */
/* pi to 21 significant digits (more than a double holds). */
#define ISO_PI 3.14159265358979323846

/* International yard and pound agreement (1959): ft = 0.3048 m, in = ft/12
 * = 0.0254 m, lb (mass) = 0.45359237 kg. */
#define ISO_FT 0.3048
#define ISO_IN 0.0254
#define ISO_LBM 0.45359237

/* Standard acceleration of gravity, g0 = 9.80665 m/s^2 (3rd CGPM, 1901). */
#define ISO_G0 9.80665

/* Pound-force: lbm x g0 = 0.45359237 x 9.80665 = 4.4482216152605 N (exact,
 * 13 decimals suffice). */
#define ISO_LBF 4.4482216152605

/* Slug: the mass that one lbf accelerates at 1 ft/s^2, lbf s^2/ft
 * (= 14.5939029372064 kg). */
#define ISO_SLUG (ISO_LBF / ISO_FT)

/* Angular frequency of 1 Hz and of 1 rpm, rad/s. */
#define ISO_HZ (2 * ISO_PI)
#define ISO_RPM (2 * ISO_PI / 60)

/** Physical dimension as exponents of mass, length and time. */
typedef struct { int m, l, t; } iso_dimension;

/**
 * Parse a quantity such as "383985.5 lbf/ft", "28 Hz" or "0.1296 slug" to SI.
 * A bare number is multiplied by bare_factor. Frequencies are angular:
 * "1 Hz" is 2 pi rad/s. Returns ISO_OK, or ISO_ERR_SPEC with msg explaining
 * (unknown unit, wrong dimension, not a number, not finite).
 */
iso_status iso_units_parse(const char *text, iso_dimension expected, double bare_factor,
                           double *si_value, char *msg, size_t msg_size);

/* ------------------------------------------------------------------------ */
/* Model definition (plain data): bodies, elements, case, bench rig          */
/* ------------------------------------------------------------------------ */

/** A rigid body. */
typedef struct {
    double mass;       /**< kg, > 0 */
    double inertia[9]; /**< kg m^2 about the body's own cg, column-major 3x3,
                            symmetric positive definite */
    double cg[3];      /**< m, in the datum frame */
} iso_body;

typedef enum {
    ISO_ELEMENT_SPRING = 0, /**< conventional spring between the bodies */
    ISO_ELEMENT_BAR,        /**< antiresonant bar with its spring (DAVI, IRIS) */
    ISO_ELEMENT_DUAL_BAR    /**< bar carrying a second mass M3 on a spring K3 */
} iso_element_kind;

/**
 * One isolator element acting along a unit direction e at a point P.
 * Its input side a = G(P - c_R, e) q_R is on the upper body, its output side
 * b = G(P - c_F, e) q_F on the lower body, with G(p, e) = [e^T, (p x e)^T].
 */
typedef struct {
    iso_element_kind kind;
    char name[ISO_NAME_MAX]; /**< for messages and reports */
    double point[3];         /**< P, m, datum frame */
    double dir[3];           /**< e, any non-zero vector; normalised on build */
    double k;                /**< spring rate K, N/m, > 0 */
    double c;                /**< viscous damping C, N s/m, >= 0 */
    double eta;              /**< structural loss factor, K(1 + i eta), >= 0 */
    /* Bars (ISO_ELEMENT_BAR, ISO_ELEMENT_DUAL_BAR) */
    double mass;             /**< tuning mass M, kg (ignored if tune_omega > 0) */
    double rho;              /**< R/r, from the input pivot; rho(rho-1) + j > 0 */
    double j;                /**< I0 / (M r^2), >= 0 */
    double tune_omega;       /**< rad/s; > 0: M is derived from the tuning rule
                                  omega_A^2 = K / (M [rho(rho-1) + j]) */
    int shares_mass_with;    /**< -1, or the index of an earlier element whose
                                  tuning mass this one shares (the lateral bar
                                  of a 1968 two-dimensional DAVI): the mass
                                  counts once in the isolator weight */
    /* Dual-frequency bar (ISO_ELEMENT_DUAL_BAR) */
    double m3;               /**< second mass M3, kg, > 0 */
    double k3;               /**< its spring K3, N/m, > 0 */
    double lambda;           /**< l/r, where M3 sits on the bar */
    double c3, eta3;         /**< damping of K3: N s/m, loss factor */
    /** Dual bar tuned by its two notches (rad/s, 0 < tune_omega <=
     *  tune_omega2): with m3 > 0 given, M and K3 are derived; with m3 = 0 and
     *  k3 > 0 given, M and M3 are derived (iso_dual_bar_tune). */
    double tune_omega2;
    /** Which root pairs with the bar: 0 (default) puts the bar's own notch
     *  K/mu on the lower target and the absorber's K3/M3 on the upper. */
    int absorber_below;
} iso_element;

/**
 * Closed-form tuning of a dual-frequency bar to notches w1 <= w2 (rad/s).
 * With s = omega^2, S = s1 + s2, P = s1 s2, c = lambda(lambda - 1),
 * a = K/mu (mu = M [rho(rho-1) + j]) and p = K3/M3, the notch quadratic
 * M3 mu s^2 - [K M3 + K3 (mu + M3 c)] s + K K3 = 0 has roots s1, s2 iff
 *   a p = P   and   a + p + c M3 p / mu = S.
 * Given M3 (m3 > 0): a and p are the roots of x^2 - (S - c M3 P / K) x + P = 0.
 * Given K3 (m3 = 0, k3 > 0): (1 + c K3 / K) a^2 - S a + P = 0, p = P / a.
 * e->absorber_below picks p < a ("below") instead of p > a. With M3 given
 * both exist whenever the targets are reachable; with K3 given "below"
 * needs c K3/K <= (sqrt(s2) - sqrt(s1))^2 / sqrt(s1 s2), stricter than
 * reachability, c K3/K <= (s2 - s1)^2 / (4 s1 s2).
 * On success writes the bar mass M (kg), M3 (kg) and K3 (N/m) and returns
 * ISO_OK; ISO_ERR_INVALID with the reason in msg when the targets are
 * unreachable (no real positive pair) or the asked branch does not exist,
 * naming the limit that binds (never the other branch instead).
 */
iso_status iso_dual_bar_tune(const iso_element *e, double w1, double w2, double *mass, double *m3,
                             double *k3, char *msg, size_t msg_size);

/** Defaults for an element: a spring along z at the origin, no damping,
 *  shares_mass_with = -1. */
void iso_element_default(iso_element *element, iso_element_kind kind);

/** Everything the model needs. The arrays are copied by iso_model_build(). */
typedef struct {
    iso_body upper;          /**< body R */
    iso_body lower;          /**< body F */
    iso_body reference;      /**< the unisolated aircraft (free rigid body) */
    double hub[3];           /**< m, datum frame: point of excitation on R */
    double response_point[3];/**< m, datum frame: where effectivity is read */
    size_t n_elements;
    const iso_element *elements;
} iso_model_def;

typedef enum {
    /** The 1968 convention: one unit hub force at a time in its own
     *  direction: Fx for x and pitch, Fy for y, roll and yaw, Fz for z. */
    ISO_EXCITATION_UNIT_HUB_FORCES = 0,
    /** One combined complex hub load for every direction. */
    ISO_EXCITATION_HUB_LOAD = 1
} iso_excitation_kind;

typedef struct {
    iso_excitation_kind kind;
    double force_re[3], force_im[3];   /**< N (ISO_EXCITATION_HUB_LOAD) */
    double moment_re[3], moment_im[3]; /**< N m */
} iso_excitation;

typedef struct {
    char label[ISO_LABEL_MAX]; /**< "1/rev", "N/rev", "2N/rev", "8/rev", "28 Hz" */
    double omega;              /**< rad/s */
} iso_harmonic;

/** Rotor and what to report. */
typedef struct {
    int blades;                /**< N >= 1 */
    double rotor_omega;        /**< rad/s, > 0 */
    double speed_range[2];     /**< rad/s; 0 0 if not given */
    double gravity;            /**< m/s^2, > 0 */
    size_t n_harmonics;
    iso_harmonic harmonics[ISO_MAX_HARMONICS];
    iso_excitation excitation;
    /** Blade lag (in-plane) natural frequency in the rotating frame at the
     *  operating speed, rad/s: 0 (not given) takes the 1968 report's
     *  0.200/rev (docs/transient.md, "Mechanical instability"). Given in the
     *  spec as rotor.lag_frequency, or computed from rotor.blade by
     *  iso_lag_frequency_ratio. */
    double lag_omega;
} iso_case;

/** Default blade lag frequency, per rev: the 1968 report's 0.200. */
#define ISO_LAG_PER_REV_DEFAULT 0.200

/**
 * Lag frequency of an articulated blade over the rotor speed, from the
 * centrifugal restoring moment about the lag hinge:
 *   nu / Omega = sqrt(a b m_b / I_b),
 * a: the hinge's offset from the rotor axis (m, >= 0), b: the blade cg's
 * distance outboard of the hinge (m, > 0), m_b: the blade mass (kg, > 0),
 * I_b: the blade's lag inertia about the hinge (kg m^2, > 0). For a uniform
 * blade of span L = R(1 - e) hinged at a = e R, b = L/2, I_b = m_b L^2/3:
 * nu/Omega = sqrt(3 e / (2 (1 - e))), 0.233 at e = 3.5 %. Returns NAN for
 * arguments out of range.
 */
double iso_lag_frequency_ratio(double a, double b, double m_b, double I_b);


/** Fill the default harmonics (1/rev, N/rev, 2N/rev, 3N/rev, 4N/rev) from
 *  blades and rotor_omega. */
void iso_case_default_harmonics(iso_case *c);

/** A bench rig: one isolator unit on one axis between the transmission-side
 *  mass M1 (driven) and the airframe-side mass M2 (free). */
typedef struct {
    double input_mass;   /**< M1, kg, > 0 */
    double output_mass;  /**< M2, kg, > 0 */
    iso_element unit;    /**< spring, bar or dual bar; point and dir unused */
} iso_bench_def;

/* ------------------------------------------------------------------------ */
/* Spec files (YAML): the start of the data flow                             */
/* ------------------------------------------------------------------------ */

/* A spec is read and validated once; every error has a location:
 *
 *   iso_spec *spec = iso_spec_create();
 *   iso_status st = iso_spec_load_file(spec, path, NULL);
 *   if (st != ISO_OK) {
 *       const iso_spec_location *at = iso_spec_location_of_error(spec);
 *       // at->file, at->line, at->column, at->key; iso_spec_message(spec)
 *   }
 *   const iso_model_def *def = iso_spec_model_def(spec); // owned by spec
 */

typedef enum { ISO_UNITS_IMPERIAL = 0, ISO_UNITS_SI = 1 } iso_unit_system;

typedef struct {
    size_t max_nodes;    /**< YAML nodes, aliases expanded; default 1,000,000 */
    size_t max_elements; /**< isolator elements after repetition; default 100,000 */
} iso_spec_settings;

void iso_spec_settings_default(iso_spec_settings *settings);

/** Where a spec error is. */
typedef struct {
    char file[256];
    int line, column;    /**< 1-based; 0 if unknown */
    char key[128];       /**< key path, e.g. "isolators[0].K" ("" if none) */
} iso_spec_location;

iso_spec *iso_spec_create(void);
void iso_spec_destroy(iso_spec *spec);

/**
 * Read and validate a spec. Errors: ISO_ERR_IO, ISO_ERR_SYNTAX, ISO_ERR_SPEC,
 * ISO_ERR_NOMEM; then iso_spec_message() is "file:line:col: key: what was
 * expected" and iso_spec_location() gives the parts. settings may be NULL.
 * path "-" reads standard input (named "<stdin>" in messages); any other
 * path must be a regular file: a FIFO, device or directory is refused with
 * ISO_ERR_IO before it is opened, so a FIFO with no writer cannot block.
 */
iso_status iso_spec_load_file(iso_spec *spec, const char *path, const iso_spec_settings *settings);
/** The same from memory; name is used in messages (e.g. "<stdin>"). */
iso_status iso_spec_load_string(iso_spec *spec, const char *text, size_t len,
                                const char *name, const iso_spec_settings *settings);

const char *iso_spec_message(const iso_spec *spec);
const iso_spec_location *iso_spec_location_of_error(const iso_spec *spec);

/** After a successful load: the model definition (owned by the spec). */
const iso_model_def *iso_spec_model_def(const iso_spec *spec);
/** After a successful load: rotor, harmonics, excitation, gravity. */
const iso_case *iso_spec_case(const iso_spec *spec);
const char *iso_spec_name(const iso_spec *spec);
iso_unit_system iso_spec_units(const iso_spec *spec);
/** The unit the reports show a quantity kind in for this spec: the unit the
 *  spec itself first wrote for that kind (a C written "30 lbf*s/in" makes
 *  damping "lbf*s/in"), else the unit system's (imperial: ft, in, lb, slug,
 *  lb/ft, lb s/ft, slug ft^2; SI: m, mm, N, kg, N/m, N s/m, kg m^2).
 *  kind: "length", "deflection", "force", "mass", "stiffness", "damping" or
 *  "inertia". *factor (may be NULL) gets the SI value of one such unit. The
 *  text is owned by the spec (or static); NULL for an unknown kind. */
const char *iso_spec_display_unit(const iso_spec *spec, const char *kind, double *factor);

/** After a successful load of a bench spec (top-level `bench:`): the rig,
 *  else NULL. A bench spec has no model definition. */
const iso_bench_def *iso_spec_bench(const iso_spec *spec);

/** Line (1-based) of an aircraft spec's `isolators:` list, and its column in
 *  *col (may be NULL); 0 for a bench spec or before a successful load. For
 *  messages that point the user at where to add an isolator (mechanisms). */
int iso_spec_isolators_line(const iso_spec *spec, int *col);

/** 1 after a successful load of a spec with a `design:` section (a design
 *  problem for iso_problem_setup), else 0. */
int iso_spec_has_design(const iso_spec *spec);

typedef enum { ISO_PUB_VALUE = 0, ISO_PUB_MIN, ISO_PUB_MAX } iso_published_kind;

/** A published figure a spec states about itself (`published:` list), so a
 *  problem file carries what it must reproduce. */
typedef struct {
    char figure[32];           /**< tr_at_notch, bucket_width_fraction, tr_at, effectivity */
    char element[ISO_NAME_MAX];/**< aircraft specs: element for TR figures ("" = first bar) */
    int notch;                 /**< 1 or 2 (tr_at_notch, bucket_width_fraction) */
    double at_omega;           /**< rad/s (tr_at, effectivity) */
    char at_label[ISO_LABEL_MAX];
    int direction;             /**< effectivity: ISO_X..ISO_YAW */
    iso_published_kind kind;   /**< value +- tolerance, or a bound */
    double value, tolerance;
    char source[200];
    int line;                  /**< where the entry is in the spec */
} iso_published;

size_t iso_spec_n_published(const iso_spec *spec);
const iso_published *iso_spec_published(const iso_spec *spec, size_t i);

/**
 * Evaluate a published figure for the loaded spec: model is the built model
 * of an aircraft spec, or NULL for a bench spec. *observed receives the
 * computed figure, *pass whether it meets the statement. Errors as the
 * analyses they run.
 */
iso_status iso_published_evaluate(const iso_spec *spec, const iso_model *model,
                                  const iso_published *p, double *observed, int *pass, char *msg,
                                  size_t msg_size);

/* ------------------------------------------------------------------------ */
/* Model (opaque): assembled M, K, C                                         */
/* ------------------------------------------------------------------------ */

/* Build once per design; rebuilding the same handle reuses its storage:
 *
 *   iso_model *m = iso_model_create();
 *   if (iso_model_build(m, def) != ISO_OK) puts(iso_model_message(m));
 *   const double *M = iso_model_mass_matrix(m); // n x n, column-major
 */

/** New empty model; NULL only when out of memory. */
iso_model *iso_model_create(void);
void iso_model_destroy(iso_model *model);
/** Last error message of this model ("" if none). Owned by the model. */
const char *iso_model_message(const iso_model *model);

/**
 * Validate def and assemble
 *   M = blkdiag(M_R, M_F) + sum_i A_i^T Mbar_i A_i,
 *   K = sum_i k_i A_i^T [1 -1; -1 1] A_i,   C likewise with c_i,
 *   K_I = sum_i eta_i k_i A_i^T [1 -1; -1 1] A_i (structural damping),
 * the unit hub load vectors and the response rows. Replaces any earlier
 * definition. Errors: ISO_ERR_INVALID (with the offending field named in the
 * message), ISO_ERR_NOMEM.
 */
iso_status iso_model_build(iso_model *model, const iso_model_def *def);

/** Number of generalized coordinates (12 + number of dual bars); 0 before a
 *  successful build. */
size_t iso_model_ndof(const iso_model *model);
/** Assembled matrices, column-major ndof x ndof, owned by the model. */
const double *iso_model_mass_matrix(const iso_model *model);      /* M   */
const double *iso_model_stiffness_matrix(const iso_model *model); /* K   */
const double *iso_model_damping_matrix(const iso_model *model);   /* C   */
const double *iso_model_loss_matrix(const iso_model *model);      /* K_I */
/** Elements as built (normalised directions, derived tuning masses). */
size_t iso_model_n_elements(const iso_model *model);
const iso_element *iso_model_element(const iso_model *model, size_t i);
/** Index of the element named `name` by the one lookup convention (docs/spec.md,
 *  "Element names"): an exact name first, else the first name that begins
 *  with `name`; NULL or "" gives the first bar. -1 if none (or no build). */
long iso_model_find_element(const iso_model *model, const char *name);
/** 1 if the model has any damping (C or K_I non-zero). */
int iso_model_is_damped(const iso_model *model);

/**
 * Unit hub load vector f (length ndof) for a unit hub force along axis
 * (ISO_X..ISO_Z) or a unit hub moment about it (axis ISO_ROLL..ISO_YAW).
 * Returns NULL for an invalid axis.
 */
const double *iso_model_hub_load(const iso_model *model, int axis);

/**
 * Row c_d (length ndof) whose product with q is the lower body's motion at
 * the response point in direction d: translations (m) of the point for
 * ISO_X..ISO_Z, rotations (rad) for ISO_ROLL..ISO_YAW.
 */
const double *iso_model_response_row(const iso_model *model, int direction);

/**
 * The unisolated reference: a free rigid body with the reference mass and
 * inertia, the same hub load, read at the response point:
 *   q_rigid = -(omega^2 M_S)^{-1} f_S,
 * For a generalized hub load (F, Mo) (N, N m) this gives the compliance h
 * (length 6, per direction) such that the rigid response at omega is
 * -h / omega^2. Errors: ISO_ERR_INVALID before a build.
 */
iso_status iso_model_rigid_compliance(const iso_model *model, const double force[3],
                                      const double moment[3], double h[ISO_NDIR]);

/** Tuning mass M of bar element i after build (kg; 0 for springs). */
double iso_model_bar_mass(const iso_model *model, size_t i);

/**
 * Notch (antiresonance) frequencies of element i, rad/s: one for a bar,
 *   omega_A^2 = K / (M [rho(rho-1) + j]),
 * two for a dual bar (roots of M3 mu s^2 - [K M3 + K3 (mu + M3 lambda(lambda-1))] s + K K3 = 0,
 * mu = M [rho(rho-1) + j]), none for a spring. Writes up to 2 values to out
 * and returns how many.
 */
int iso_model_notches(const iso_model *model, size_t i, double out[2]);

/** Total isolator (tuning) mass, kg: each bar's M once (shared masses counted
 *  once), plus M3 for dual bars. */
double iso_model_isolator_mass(const iso_model *model);

/** Total vertical spring rate sum_i k_i e_iz^2, N/m. */
double iso_model_vertical_rate(const iso_model *model);

/* ------------------------------------------------------------------------ */
/* Analysis settings                                                         */
/* ------------------------------------------------------------------------ */

typedef enum { ISO_METHOD_DIRECT = 0, ISO_METHOD_MODAL = 1 } iso_method;

typedef struct {
    /** An eigenvalue lambda <= rigid_mode_tol * lambda_max is a rigid-body
     *  (zero-frequency) mode, or a mechanism, if its motion also strains no
     *  element (strain_tol). Default 1e-9. */
    double rigid_mode_tol;
    /** A mode strains no element when every element's stretch (and every
     *  dual bar's K3 stretch) is at most strain_tol times the size of the
     *  mode's motion (rotations times the aircraft's radius of gyration).
     *  A mode below rigid_mode_tol that strains an element is elastic, however
     *  low: a near-rigid link (K 1e15 N/m) beside soft mounts, or a very heavy
     *  bar, puts real modes 1e-10 below the highest, and they are not
     *  mechanisms. Dimensionless; (0, 1), default 1e-4 (rigid-body modes strain
     *  the elements by 1e-7 or less even then, real modes by 1e-2 or more). */
    double strain_tol;
    /** The solver (and iso_model_mechanisms) refuse a model whose lowest
     *  elastic eigenvalue is below min_mode_ratio * lambda_max, with
     *  ISO_ERR_SINGULAR and a message that gives both frequencies: LAPACK's
     *  error on it, about 1e-16 lambda_max, would be over 1e-4 of it.
     *  Dimensionless; (0, 1e-2], default 1e-12. */
    double min_mode_ratio;
    /** The modal method is used only when Phi^T C Phi and Phi^T K_I Phi are
     *  diagonal to this relative tolerance (proportional damping). Default
     *  1e-9. */
    double proportional_tol;
    /** A direction is "not excited" when its rigid response is below this
     *  fraction of the largest (rotations scaled by the radius of gyration).
     *  Default 1e-12. */
    double excitation_tol;
    /** Effectivities above this are reported as infinite (a notch exactly on
     *  the frequency). Default 1e12. */
    double effectivity_max;
    /** iso_solve also computes each distinct notch's transmissibility figures
     *  (TR at the notch, bucket width at TR = 0.1) across the first bar that
     *  has it. Default 1. */
    int tr_figures;
    /** Lengths in messages (the mechanism advice: axis points, offsets):
     *  the unit's name and the SI value of one, e.g. "ft" and 0.3048 (what
     *  iso_spec_display_unit(spec, "length", &f) gives). Default "m", 1. */
    const char *length_unit;
    double length_factor;
    /** A mode whose dual-bar absorber coordinates hold more than this
     *  fraction of its kinetic energy (diagonal terms) is an absorber mode
     *  (ISO_MODE_ABSORBER): the bodies nearly still. Below it the mode is
     *  labelled by its largest body direction, so a hub mode that an
     *  absorber splits (half absorber) stays an in-plane hub mode for the
     *  instability check. (0.5, 1], default 0.9. */
    double absorber_mode_fraction;
} iso_analysis_settings;

void iso_analysis_settings_default(iso_analysis_settings *settings);
/** ISO_OK or ISO_ERR_INVALID with the bad field named in msg (msg may be
 *  NULL; msg_size bytes at most, NUL-terminated). */
iso_status iso_analysis_settings_validate(const iso_analysis_settings *settings,
                                          char *msg, size_t msg_size);

/* ------------------------------------------------------------------------ */
/* Solver (opaque): modes, frequency response, effectivity                   */
/* ------------------------------------------------------------------------ */

/* Allocate once, solve many times (no allocation per frequency):
 *
 *   iso_solver *sv = iso_solver_create(m, NULL, &c->excitation, &st, msg, sizeof msg);
 *   double E[ISO_NDIR];
 *   for (k = 0; k < n; k++) iso_solver_effectivity(sv, ISO_METHOD_MODAL, w[k], E, NULL);
 *   iso_solver_destroy(sv);
 */

/**
 * Creates a solver for a built model (which must outlive it): allocates all
 * workspace, solves the generalized eigenproblem K v = omega^2 M v (LAPACK
 * dsygv) and prepares the modal method when the damping allows it.
 * On failure returns NULL and, if status is non-NULL, the reason; msg (may
 * be NULL) receives the explanation. ISO_ERR_SINGULAR: the model has a
 * mechanism (more than six zero-frequency modes; the message names the free
 * relative motions, see iso_model_mechanisms), modes spread too wide to
 * solve (the lowest elastic eigenvalue below min_mode_ratio lambda_max, or
 * modes below rigid_mode_tol of which some strain an element and some do
 * not; the message gives the frequencies), or M is not positive definite
 * (the message names a bar that dwarfs the bodies); ISO_ERR_LAPACK;
 * ISO_ERR_INVALID; ISO_ERR_NOMEM.
 */
iso_solver *iso_solver_create(const iso_model *model, const iso_analysis_settings *settings,
                              const iso_excitation *excitation, iso_status *status,
                              char *msg, size_t msg_size);
void iso_solver_destroy(iso_solver *solver);
const char *iso_solver_message(const iso_solver *solver);

/**
 * Mechanisms of a built model, without a solver (iso_solver_create refuses
 * a model that has one): the relative motions of the upper body R with
 * respect to the lower body F that no isolator resists. They are the
 * zero-frequency modes (K v = omega^2 M v, lambda <= rigid_mode_tol
 * lambda_max, straining no element: strain_tol) left after the six rigid-body modes of the whole aircraft
 * (both bodies moving as one) are projected out, read as R's rotation
 * relative to F and R's translation relative to F at the aircraft cg, and
 * named by axis: pure translations x/y/z, rotations roll/pitch/yaw (about an
 * axis that the message locates). Example: four vertical bars and no
 * in-plane springs give x, y and yaw.
 * *count receives the number of mechanisms (0..6), directions[0..count-1]
 * their names (ISO_X..ISO_YAW, ascending). msg (may be NULL) receives the
 * explanation that iso_solver_create gives, with the kind of isolator that
 * would restrain each ("add a spring along x (an in-plane mount)"), or ""
 * when there are none. settings may be NULL (defaults).
 * ISO_OK when it ran (count may be 0); ISO_ERR_INVALID (NULL arguments, no
 * build, bad settings), ISO_ERR_SINGULAR (M not positive definite),
 * ISO_ERR_LAPACK, ISO_ERR_NOMEM. Allocates its own workspace.
 */
iso_status iso_model_mechanisms(const iso_model *model, const iso_analysis_settings *settings,
                                size_t *count, int directions[ISO_NDIR], char *msg,
                                size_t msg_size);

/** Number of modes (= ndof) and of rigid-body modes (6 for a valid model). */
size_t iso_solver_n_modes(const iso_solver *solver);
size_t iso_solver_n_rigid(const iso_solver *solver);
/** Eigenvalue omega_r^2 (rad^2/s^2) of mode r, ascending; rigid modes are
 *  returned as computed (near zero). */
double iso_solver_eigenvalue(const iso_solver *solver, size_t r);
/** Mass-normalised mode shape r (length ndof, Phi^T M Phi = I). */
const double *iso_solver_mode_shape(const iso_solver *solver, size_t r);
/** Dominant class of mode r by kinetic energy (the diagonal terms M_ii
 *  phi_i^2): the direction ISO_X..ISO_YAW whose energy, summed over both
 *  bodies, is the largest, or ISO_MODE_ABSORBER when the dual bars' absorber
 *  coordinates hold more than absorber_mode_fraction (0.9) of the whole (a
 *  mode of the absorbers, with the bodies nearly still). fractions (may be NULL)
 *  receives the six directions' shares of the whole kinetic energy, bodies
 *  and absorbers; they add to 1 less the absorbers' share (to 1 exactly on
 *  a model without dual bars). */
int iso_solver_mode_dominant(const iso_solver *solver, size_t r, double fractions[ISO_NDIR]);
/** 1 if the modal method is available (undamped or proportionally damped). */
int iso_solver_has_modal(const iso_solver *solver);

/**
 * Steady-state response to the generalized load f (length ndof, complex as
 * interleaved re/im pairs, N and N m) at omega (rad/s, > 0):
 *   (K + i omega C + i K_I - omega^2 M) q = f.
 * q (length ndof, interleaved complex) receives the response.
 * Direct: LU factorisation of A(omega) (LAPACK dgetrf/dgetrs when undamped,
 * zgetrf/zgetrs otherwise).
 * Modal: q = sum_r phi_r phi_r^T f / (omega_r^2 - omega^2 + i(omega c_r + k_r)).
 * Errors: ISO_ERR_SINGULAR (omega on a resonance of an undamped model),
 * ISO_ERR_UNSUPPORTED (modal method not available), ISO_ERR_INVALID.
 * No allocation.
 */
iso_status iso_solver_response(iso_solver *solver, iso_method method, double omega,
                               const double *f, double *q);

/** Effectivity of each direction at omega (rad/s) under the solver's
 *  excitation. E[d] is |rigid response| / |isolated lower-body response|;
 *  it is 0 with excited[d] = 0 when the direction is not excited, and
 *  INFINITY when it exceeds effectivity_max. excited may be NULL.
 *  No allocation. */
iso_status iso_solver_effectivity(iso_solver *solver, iso_method method, double omega,
                                  double E[ISO_NDIR], int excited[ISO_NDIR]);

/** Effectivity at n frequencies omega[0..n-1] (rad/s, > 0) into E (n x 6,
 *  row k = frequency k). Stops at the first failing point; *n_done (may be
 *  NULL) receives how many rows were written. No allocation. */
iso_status iso_solver_sweep(iso_solver *solver, iso_method method, size_t n,
                            const double *omega, double *E, size_t *n_done);

/* ------------------------------------------------------------------------ */
/* Solution (a value): everything `isotune solve` reports                    */
/* ------------------------------------------------------------------------ */

typedef struct {
    char name[ISO_NAME_MAX];
    iso_element_kind kind;
    double mass;               /**< kg tuning mass (0 for springs) */
    int n_notches;
    double notch_hz[2];
} iso_element_result;

typedef struct {
    size_t ndof;
    size_t n_rigid;               /**< 6 */
    size_t n_elastic;             /**< ndof - 6 */
    double *frequency_hz;         /**< n_elastic, ascending */
    int *dominant;                /**< n_elastic, ISO_X..ISO_YAW or ISO_MODE_ABSORBER */
    double *energy_fraction;      /**< n_elastic x 6, row-major per mode: the
                                       directions' shares of the whole kinetic
                                       energy (the rest is the absorbers') */
    size_t n_harmonics;
    iso_harmonic harmonics[ISO_MAX_HARMONICS];
    /** effectivity[h][d]; INFINITY at an exact notch; 0 with excited = 0
     *  where the direction is not excited. */
    double effectivity[ISO_MAX_HARMONICS][ISO_NDIR];
    int excited[ISO_MAX_HARMONICS][ISO_NDIR];
    double static_deflection_m;   /**< m_F g / sum k_i e_iz^2 */
    double isolator_mass_kg;
    double isolator_weight_n;     /**< isolator mass * g */
    double gross_weight_n;        /**< reference mass * g */
    double isolator_weight_fraction; /**< isolator weight / gross weight */
    double vertical_rate_n_per_m;
    size_t n_elements;
    iso_element_result *elements; /**< per element */
    size_t n_notches;
    double *notch_hz;             /**< all notch frequencies, ascending, distinct */
    /** Per distinct notch (NAN where not computed or not existing): |TR| at the
     *  notch and the bucket at TR = 0.1 across the first bar with that notch,
     *  under a unit hub force along the bar's axis. */
    double *tr_at_notch, *bucket_width_fraction, *bucket_lo_hz, *bucket_hi_hz;
    int modal_available;
    /** Mechanical instability (the 1968 Table XXIII pattern), all per rev
     *  of the operating rotor speed c->rotor_omega (NAN where there is no
     *  in-plane elastic mode):
     *   inplane_hub_frequency_per_rev: the lower of the lowest x/pitch-
     *     dominated and the lowest y/roll-dominated elastic mode
     *     (iso_solver_mode_dominant), over rotor_omega;
     *   inplane_hub_mode: its index in frequency_hz (-1: none);
     *   lag_frequency_per_rev: c->lag_omega / rotor_omega, or
     *     ISO_LAG_PER_REV_DEFAULT when c->lag_omega = 0 (lag_default = 1);
     *   center_per_rev = inplane + lag: the rotor speed at the center of
     *     mechanical instability over the operating speed (the lag
     *     frequency held at its operating value, as in 1968);
     *   operating_top_per_rev: speed_range[1] / rotor_omega if a range is
     *     given, else 1;
     *   margin = center_per_rev / operating_top_per_rev - 1: how far
     *     (fraction) the center lies above the top of the operating range;
     *     negative: inside or below it;
     *   operating_bottom_per_rev: speed_range[0] / rotor_omega if a range
     *     is given, else 1: the center lies inside the range when margin
     *     <= 0 and center_per_rev >= operating_bottom_per_rev, below it
     *     (crossed on run-up and shut-down, not at an operating speed)
     *     when center_per_rev < operating_bottom_per_rev
     *     (iso_instability_position). */
    double inplane_hub_frequency_per_rev;
    long inplane_hub_mode;
    double lag_frequency_per_rev;
    int lag_default;
    double instability_center_per_rev;
    double operating_top_per_rev;
    double instability_margin;
    double operating_bottom_per_rev;
} iso_solution;

/** Where the center of mechanical instability of a solution lies against
 *  the operating range: "above" (margin > 0), "inside" (from the bottom of
 *  the range to its top), "below" (under the bottom: crossed on run-up),
 *  or NULL when there is no center (no in-plane mode, no rotor speed). */
const char *iso_instability_position(const iso_solution *s);

/**
 * Full analysis of a built model: modes, effectivity at every harmonic of
 * the case, static deflection, weights, notches. out is overwritten (call
 * iso_solution_free() on it afterwards, also after a failure). msg (may be
 * NULL) receives the reason of a failure.
 */
iso_status iso_solve(const iso_model *model, const iso_case *c,
                     const iso_analysis_settings *settings, iso_solution *out,
                     char *msg, size_t msg_size);
void iso_solution_free(iso_solution *s);

/* ------------------------------------------------------------------------ */
/* Damping trade: notch depth and resonance peaks against isolator damping   */
/* (the 1968 Figure 29 family; `isotune damping`)                            */
/* ------------------------------------------------------------------------ */

#define ISO_DAMPING_MAX_PEAKS 8

typedef struct {
    /** 0: the values are structural loss factors eta (K(1 + i eta)); 1: the
     *  values are viscous dampers C, N s/m, per element. */
    int viscous;
    /** 0 (default): the values go to every bar and dual bar (the DAVI/IRIS
     *  springs); 1: to every element, springs too. Each value replaces the
     *  element's own eta (or c). */
    int all_elements;
    /** 1: each value also replaces every dual bar's absorber damping (eta3,
     *  or c3 when viscous), so the unit's whole damping is traded; 0
     *  (default): the absorbers keep the spec's eta3 and c3. */
    int absorbers;
    int direction;     /**< ISO_X..ISO_YAW; default ISO_Z */
    /** rad/s: the frequency of the effectivity figure (effectivity_notch),
     *  0 < omega <= 1e100; 0 (default): N/rev. It is the notch depth only
     *  where the bars notch: for bars tuned off N/rev, give their notch here
     *  (the CLI's --at). NaN or negative: ISO_ERR_INVALID. */
    double omega_notch;
    /** The sweep for the minimum and the resonance peaks: 2 <= n_points <= 1e8
     *  frequencies from f_lo_hz to f_hi_hz (> 0), geometric when log_spacing.
     *  0 0 (default): 0.1 to 3 x N/rev. Default 2000 points, log. */
    double f_lo_hz, f_hi_hz;
    size_t n_points;
    int log_spacing;
} iso_damping_settings;

void iso_damping_settings_default(iso_damping_settings *s);

/** One damping value's figures (direction s->direction). */
typedef struct {
    double value;             /**< the loss factor or C (N s/m) applied */
    /** E at omega_notch (N/rev by default), whether or not the bars notch
     *  there; INFINITY above effectivity_max (an exact notch there). The
     *  reports call it effectivity_at_frequency. */
    double effectivity_notch;
    double min_effectivity;   /**< the smallest E over the sweep */
    double min_hz;            /**< where */
    /** The resonance peaks: local minima of E over the sweep with E < 1
     *  (the isolated response above the unisolated one), ascending in
     *  frequency, the first ISO_DAMPING_MAX_PEAKS. */
    size_t n_peaks;
    double peak_hz[ISO_DAMPING_MAX_PEAKS];
    double peak_effectivity[ISO_DAMPING_MAX_PEAKS];
} iso_damping_point;

/**
 * The damping trade of the design def under case c: for each of values[0..n)
 * (loss factors or C, >= 0, finite), the design with that damping applied
 * (s), its effectivity at the notch frequency and its sweep's minimum and
 * resonance peaks, by the direct method (iso_solver_effectivity). out
 * (n entries) receives them. settings (may be NULL: defaults) are the
 * analysis settings. Errors: ISO_ERR_INVALID (arguments, a direction the
 * case does not excite), ISO_ERR_SINGULAR (an undamped sweep point on a
 * resonance, a mechanism), ISO_ERR_LAPACK, ISO_ERR_NOMEM; msg says which
 * value failed.
 */
iso_status iso_damping_trade(const iso_model_def *def, const iso_case *c,
                             const iso_analysis_settings *settings,
                             const iso_damping_settings *s, size_t n, const double *values,
                             iso_damping_point *out, char *msg, size_t msg_size);

/* ------------------------------------------------------------------------ */
/* Transient response: a hub load pulse or ramp (docs/transient.md)          */
/* ------------------------------------------------------------------------ */

/**
 * The load: a vertical hub force F(t) = n GW g(t) on the upper body of the
 * free two-body system (no gravity, no ground), GW = reference mass x the
 * case's gravity (the unisolated gross weight), n the load factor (g):
 *   ISO_TRANSIENT_SIN2: g(t) = sin^2(pi t / T) for 0 <= t <= T, then 0;
 *   ISO_TRANSIENT_RAMP: g(t) = t / T for 0 <= t <= T, then held at 1.
 */
typedef enum { ISO_TRANSIENT_SIN2 = 0, ISO_TRANSIENT_RAMP = 1 } iso_transient_input;

/**
 * Which generalized coordinates take part.
 *   ISO_TRANSIENT_DOF_ALL: every DOF of the model (12 + dual bars).
 *   ISO_TRANSIENT_DOF_Z_PITCH: the 1968 plane model, q_r = [z_R, pitch_R,
 *     z_F, pitch_F, z3_1 ...]. Each element acts through the vertical
 *     component of its direction only: its row on a body is
 *     e_z [1, -(P_x - c_x)] over (z, pitch), so for vertical elements M_r,
 *     K_r, C_r are exactly the z/pitch rows and columns of M, K, C; elements
 *     with |e_z| <= vertical_tol (a DAVI's lateral bars and longitudinal
 *     springs) drop out; the bodies keep m and I_yy. Rigid-body modes: 2
 *     (the whole aircraft's heave and pitch) instead of 6.
 */
typedef enum { ISO_TRANSIENT_DOF_ALL = 0, ISO_TRANSIENT_DOF_Z_PITCH = 1 } iso_transient_dofs;

/** Integration: AUTO takes MODAL when the damping is proportional (or
 *  absent), NEWMARK otherwise. MODAL is exact per mode (closed-form
 *  response to the load); NEWMARK is the average-acceleration scheme
 *  (beta = 1/4, gamma = 1/2), unconditionally stable, second order. */
typedef enum {
    ISO_TRANSIENT_AUTO = 0,
    ISO_TRANSIENT_MODAL = 1,
    ISO_TRANSIENT_NEWMARK = 2
} iso_transient_method;

typedef struct {
    iso_transient_input input; /**< default ISO_TRANSIENT_SIN2 */
    double duration_s;         /**< T, s, > 0; default 0.6 */
    double load_factor_g;      /**< n, g, finite (any sign); default 1 */
    /** Simulated time, s: 0 (default) applies the rule
     *  T + max(free_min_s, free_periods x the period of the lowest elastic
     *  mode retained); otherwise > T. */
    double sim_time_s;
    double free_min_s;         /**< s, >= 0; default 0.5 */
    double free_periods;       /**< >= 0; default 5 */
    /** Step rule: dt = T / ceil(T / (P_min / steps_per_period)), P_min the
     *  shortest period of the elastic modes retained, so t = T is a step.
     *  >= 2; default 20. */
    double steps_per_period;
    /** s, >= 0: 0 (default) applies the step rule; > 0 fixes the step
     *  instead, dt = T / ceil(T / fixed_dt_s) (e.g. to reproduce a fixed-step
     *  program's table, docs/transient.md). */
    double fixed_dt_s;
    iso_transient_dofs dofs;   /**< default ISO_TRANSIENT_DOF_ALL */
    iso_transient_method method; /**< default ISO_TRANSIENT_AUTO */
    /** Structural damping K_I has no exact time-domain form: it enters as the
     *  equivalent viscous damping K_I / eta_omega, rad/s (0, the default:
     *  the frequency of the elastic mode that carries the largest share of
     *  the load's static deflection; the result's eta_omega_rad_s); at most
     *  1e100. A small one makes the modes over-damped, which the modal
     *  method integrates exactly. */
    double eta_omega;
    double rigid_mode_tol;     /**< lambda <= tol lambda_max is rigid; default 1e-9 */
    double strain_tol;         /**< ... and strains no element beyond this (as
                                    iso_analysis_settings); (0, 1), default 1e-4 */
    double min_mode_ratio;     /**< lowest elastic lambda >= this lambda_max, else
                                    refused (as iso_analysis_settings); default 1e-12 */
    double proportional_tol;   /**< off-diagonal Phi^T C Phi relative limit; default 1e-9 */
    double vertical_tol;       /**< DOF_Z_PITCH: |e_z| <= tol drops an element; default 1e-9 */
    size_t max_steps;          /**< refuse longer runs; 2 to 1e9, default 10,000,000 */
    /** 1 (default): store the histories (time, deflections, pitch, energies);
     *  0: only the figures (for design loops). */
    int histories;
    /** 1 (default): MODAL peaks are refined by exact evaluation between the
     *  samples (golden section to peak_tol_s); 0: sampled values only. */
    int refine_peaks;
    double peak_tol_s;         /**< s, > 0; default 1e-9 */
    /** Which sampled local maxima are refined: of the 8 highest kept per
     *  figure (ranked by the parabola through three samples), those within
     *  peak_window (relative) of the best; 0 (the default):
     *  (2 pi dt / P_min)^4 / 8, twice the most the parabola can miss the
     *  peak of the fastest mode by. */
    double peak_window;
    /** MODAL steps each mode by the exact transition over dt plus its
     *  particular solution; a mode within |omega^2 - W^2 + i c W| <
     *  resonance_tol omega^2 of the pulse frequency W = 2 pi / T is evaluated
     *  in closed form at every step instead (no cancellation). Default 1e-3. */
    double resonance_tol;
    /** Relative tolerance under which two elements' |steady| tie for the
     *  governing element (the first wins). Default 1e-9. */
    double tie_rel_tol;
    /** The travel check's static share (iso_transient_travel): K_FF is
     *  diagonally scaled to a unit diagonal and split into eigenpairs; an
     *  eigenvalue at most travel_free_eig_tol times the largest is a free
     *  motion of the lower body (no isolator resists it), left out of the
     *  least-norm solution. Dimensionless, (0, 1); default 1e-10. Raised
     *  above a real stiffness eigenvalue, that motion is taken as free too
     *  (and the static share may become unknown). */
    double travel_free_eig_tol;
    /** ... and the static share is unknown (static_unknown) when the scaled
     *  weight S f has more than this fraction of its norm along the free
     *  motions, |P_free S f| > travel_free_load_tol |S f| (the lower body
     *  would fall). Dimensionless, [0, 1]; default 1e-8. 1 never calls it
     *  unknown (the least-norm share is taken whatever the free load); 0
     *  calls any component along a free motion unknown. */
    double travel_free_load_tol;
    /** `isotune transient --dofs z,pitch` compares the plane and the full
     *  model's quasi-static deflections under the held 1 g and warns when
     *  they differ (or a member the plane leaves out deflects) by more than
     *  this fraction of the largest kept deflection. Dimensionless, [0, 1];
     *  default 0.01. The analysis itself does not read it. */
    double plane_check_tol;
} iso_transient_settings;

void iso_transient_settings_default(iso_transient_settings *s);
/** ISO_OK or ISO_ERR_INVALID with the bad field named in msg (msg may be
 *  NULL; msg_size bytes at most). */
iso_status iso_transient_settings_validate(const iso_transient_settings *s, char *msg,
                                           size_t msg_size);

/**
 * What a run gives. Element deflection d_i(t) = t_i . q: the input-side
 * (upper-body) motion minus the output-side (lower-body) motion along the
 * element's direction e_i (m). Positive = the upper attachment moves along
 * +e relative to the lower one: for a vertical element with e = +z under the
 * upper body, extension (the isolator stretches). Relative pitch
 * theta(t) = pitch_R - pitch_F (rad, about +y; a rotation theta moves a point
 * p by theta x p, so positive theta lowers the +x end: nose down).
 * Per element i (arrays of n_elements) and for pitch:
 *   steady: SIN2: the signed value of the largest |d| while the input acts
 *     (0 <= t <= T); RAMP: the quasi-static value of the held load.
 *   vibratory: the amplitude of the free vibration after the input, the
 *     largest |d(t) - d_held| over T < t <= sim_time (d_held = 0 for SIN2).
 *   vibratory_bound: MODAL only: the sum over the elastic modes of
 *     |t_i . phi_r| x A_r, A_r the mode's amplitude from its state at t = T
 *     (undamped: sqrt(eta^2 + (eta'/omega)^2)); an upper bound of vibratory
 *     over all time. NAN for NEWMARK.
 *   travel: the largest |d| over the whole run.
 * MODAL figures are refined between samples (refine_peaks); NEWMARK figures
 * are the sampled ones. The arrays are owned by the result.
 */
typedef struct {
    iso_transient_method method; /**< the method used (MODAL or NEWMARK) */
    iso_transient_dofs dofs;
    iso_transient_input input;
    size_t ndof, n_rigid, n_elastic; /**< of the retained system */
    double lowest_hz, highest_hz; /**< elastic modes retained */
    /** The equivalent frequency omega_eq of structural damping, C += K_I /
     *  omega_eq (rad/s): settings.eta_omega, or by default the elastic mode
     *  with the largest share (phi_r . f)^2 / omega_r^2 of the load's static
     *  deflection. NAN when the retained system has no structural damping. */
    double eta_omega_rad_s;
    double duration_s, sim_time_s, dt_s;
    size_t n_steps;               /**< samples, t_k = k dt, k = 0 .. n_steps - 1 */
    size_t pulse_steps;           /**< t_k = T at k = pulse_steps */
    double gross_weight_n;        /**< GW */
    double load_n;                /**< n GW, the peak hub force (signed) */
    /* Histories (NULL when settings.histories = 0) */
    double *time_s;               /**< n_steps */
    double *deflection_m;         /**< n_elements x n_steps: element i at [i n_steps + k] */
    double *pitch_rad;            /**< n_steps: relative pitch */
    /** Energies of the retained system, J (n_steps each): kinetic 1/2 q'^T M q',
     *  strain 1/2 q^T K q, work of the load sum (f_k + f_k+1)/2 . (q_k+1 - q_k),
     *  dissipated sum dt v^T C v at v = (q'_k + q'_k+1)/2. NEWMARK: work =
     *  kinetic + strain + dissipated to rounding at every step; MODAL (exact
     *  states): the same within O(dt^2) of the work quadrature. */
    double *kinetic_j, *strain_j, *work_j, *dissipated_j;
    /* Figures */
    size_t n_elements;
    int *in_model;                /**< 0: dropped by DOF_Z_PITCH (not in the plane
                                       model: its history and figures are 0) */
    double *steady_deflection_m, *vibratory_deflection_m, *vibratory_bound_m, *travel_m;
    double steady_pitch_rad, vibratory_pitch_rad, vibratory_bound_pitch_rad, travel_pitch_rad;
    /** Per element: the signed deflection d at the largest |d| of the run
     *  (travel_m = |excursion_m|). Its sign can differ from the steady
     *  figure's: after a short pulse the ringing's largest lobe can be on
     *  the other side. */
    double *excursion_m;
    /** Overall: the element with the largest |steady| (in the model), and its
     *  figures; elements within tie_rel_tol of each other (symmetric twins) are
     *  ties, and the first of them governs. */
    size_t governing;
    double steady_m, vibratory_m;
} iso_transient_result;

/** New transient analyser; NULL only when out of memory. It keeps its
 *  workspace between runs (a run on a model of the same size allocates
 *  only the result). */
iso_transient *iso_transient_create(void);
void iso_transient_destroy(iso_transient *t);
/** Last error message ("" if none); owned by t. */
const char *iso_transient_message(const iso_transient *t);

/**
 * Run the transient analysis of a built model m under case c (for the
 * gravity that defines GW; c->gravity > 0) with settings s (NULL:
 * defaults). out is overwritten; free it with iso_transient_result_free
 * (also after a failure). Errors: ISO_ERR_INVALID (arguments, settings, a
 * run longer than max_steps), ISO_ERR_SINGULAR (a mechanism: more
 * zero-frequency modes than the rigid ones of the DOF set; modes spread too
 * wide, as iso_solver_create; M not positive definite), ISO_ERR_UNSUPPORTED (MODAL asked for a non-proportionally
 * damped model), ISO_ERR_LAPACK, ISO_ERR_NOMEM. The time loop allocates
 * nothing.
 */
iso_status iso_transient_run(iso_transient *t, const iso_model *m, const iso_case *c,
                             const iso_transient_settings *s, iso_transient_result *out);
void iso_transient_result_free(iso_transient_result *r);

/**
 * The spec's optional `transient:` section (docs/spec.md): the inputs of
 * `isotune transient` (the command-line flags override them) and the
 * isolators' allowed travel. Each *_given flag is 1 when the key was
 * written; the value is then in SI (duration s, travel m).
 */
typedef struct {
    int present;
    int input_given, duration_given, load_given, dofs_given, method_given, steps_given;
    iso_transient_input input;
    double duration_s;
    double load_factor_g;
    iso_transient_dofs dofs;
    iso_transient_method method;
    double steps_per_period;
    /** eta_frequency: omega_eq of structural damping in the time domain
     *  (rad/s, > 0; iso_transient_settings.eta_omega); 0: not given. */
    double eta_omega;
    /** Allowed travel (stroke to the stops) of each isolator, m, either way
     *  from its unloaded (0 g) position; 0: not given. */
    double allowed_travel_m;
} iso_spec_transient;

/** The spec's transient section (present = 0 when it has none); owned by
 *  the spec, NULL only for a NULL spec. */
const iso_spec_transient *iso_spec_transient_section(const iso_spec *spec);

/** The stated load factors of the travel check (g). */
#define ISO_TRAVEL_ENVELOPE_G 2.0
#define ISO_TRAVEL_GUST_UP_G 3.0
#define ISO_TRAVEL_GUST_DOWN_G (-0.5)

/**
 * Travel of element i against its allowed stroke, at the stated load
 * factors, all signed deflections d = t_i . q (m) from the unloaded position:
 *   static_1g_m: element i's static deflection at 1 g, the lower body
 *     hanging under its weight from the upper body: K_FF u = (0, 0, -m_F g,
 *     0, 0, 0) over the lower body's 6 DOF (the upper fixed), d_i = -g_F,i . u;
 *     delta_s e_z,i on a symmetric layout, delta_s = m_F g / sum_k k_k
 *     e_z,k^2 the static deflection of iso_solution;
 *   envelope_m = ISO_TRAVEL_ENVELOPE_G x static_1g_m: the top of the 0-2 g
 *     steady envelope (0 g gives 0);
 *   gust_up_m, gust_down_m: the run's largest excursion (excursion_m, the
 *     signed d at the largest |d|), scaled by the model's linearity from
 *     the run's load factor n to ISO_TRAVEL_GUST_UP_G / _DOWN_G (the 1968
 *     tables' +3.0 / -0.5 g, applied as the run's input shape);
 *   required_m: the largest |.| of the three;
 *   margin_m = allowed_m - required_m (NAN when allowed_m = 0);
 *   bottoms: 1 when required_m > allowed_m, 0 when clear, -1 when no
 *     allowed travel is given or the element is not in the retained model.
 * r must come from iso_transient_run on m with c; n != 0. s: the run's
 * settings (travel_free_eig_tol, travel_free_load_tol; NULL: the defaults).
 * ISO_ERR_INVALID for bad arguments, settings that
 * iso_transient_settings_validate refuses included. K_FF may be singular
 * where no isolator resists a motion (vertical isolators only, which the
 * z,pitch model runs; eigenvalues of the scaled K_FF up to
 * travel_free_eig_tol of the largest): such a motion deflects no isolator,
 * and u is the least-norm solution.
 * When the weight itself has a component along such a free motion (more
 * than travel_free_load_tol of the scaled weight's norm: nothing holds the
 * lower body up, all vertical isolators on one line beside its cg) or
 * LAPACK fails, static_unknown = 1: static_1g_m and
 * envelope_m are NAN, required_m is the gusts' alone (a lower bound of
 * what is required), and bottoms is 1 when the gusts exceed allowed_m,
 * else -1 (never "clear").
 */
typedef struct {
    double static_1g_m, envelope_m, gust_up_m, gust_down_m, required_m;
    double allowed_m, margin_m;
    int bottoms;
    int static_unknown;
} iso_travel_check;
iso_status iso_transient_travel(const iso_model *m, const iso_case *c,
                                const iso_transient_result *r, size_t i, double allowed_m,
                                const iso_transient_settings *s, iso_travel_check *out);


/* ------------------------------------------------------------------------ */
/* Transmissibility (bench analysis of one isolator)                         */
/* ------------------------------------------------------------------------ */

/** Settings of the notch/bucket analysis. */
typedef struct {
    double tr_level;      /**< bucket edge level, default 0.1 */
    double search_ratio;  /**< edges are sought within [f_n / r, f_n r] and not
                               past the geometric mid-point to another notch;
                               default 1.5 */
    double step_ratio;    /**< marching step of the edge search, default 1.0005 */
    double rel_tol;       /**< edge frequency tolerance (relative), default 1e-12 */
} iso_tr_settings;

void iso_tr_settings_default(iso_tr_settings *s);
iso_status iso_tr_settings_validate(const iso_tr_settings *s, char *msg, size_t msg_size);

/** What a bench engineer reads off a TR plot. NAN marks a figure that does
 *  not exist (a bucket edge outside the search range, an infinite peak). */
typedef struct {
    int n_notches;
    double notch_hz[2];             /**< closed-form (undamped) notches, ascending */
    double tr_at_notch[2];          /**< |TR| there (0 undamped, finite damped) */
    double bucket_lo_hz[2], bucket_hi_hz[2]; /**< where |TR| = tr_level */
    double bucket_width_fraction[2];/**< (hi - lo) / notch; 0 if |TR(notch)| > level */
    size_t n_resonances;
    double resonance_hz[ISO_TR_MAX_RES];   /**< bench: TR poles (input held);
                                                aircraft element: elastic modes */
    double tr_at_resonance[ISO_TR_MAX_RES];/**< NAN if infinite (undamped) */
} iso_tr_result;

/** New transmissibility evaluator; NULL only when out of memory. */
iso_tr *iso_tr_create(void);
void iso_tr_destroy(iso_tr *tr);
const char *iso_tr_message(const iso_tr *tr);

/** Set up a bench rig: TR(omega) = b / a, with a the input-side motion and
 *  b the free output mass's motion. The unit is validated and tuned (copied).
 *  Errors: ISO_ERR_INVALID. */
iso_status iso_tr_setup_bench(iso_tr *tr, const iso_bench_def *def);

/** Set up element `element` of a built aircraft model (which must outlive
 *  tr): TR = b / a across that element under a unit hub force along
 *  load_axis (ISO_X..ISO_Z, or -1 for the axis nearest the element's
 *  direction). Errors: ISO_ERR_INVALID, ISO_ERR_SINGULAR, ISO_ERR_NOMEM. */
iso_status iso_tr_setup_element(iso_tr *tr, const iso_model *model, size_t element,
                                int load_axis);

/** The unit as prepared (tuned masses filled in), or NULL before setup. */
const iso_element *iso_tr_unit(const iso_tr *tr);

/** Complex TR at omega (rad/s > 0): tr[0] = Re, tr[1] = Im. No allocation. */
iso_status iso_tr_eval(iso_tr *tr, double omega, double out[2]);

/** TR at n frequencies into out (2n doubles, re/im). No allocation. */
iso_status iso_tr_sweep(iso_tr *tr, size_t n, const double *omega, double *out);

/** Notches, TR at each, bucket edges and widths, resonances. settings may be
 *  NULL (defaults). */
iso_status iso_tr_analyze(iso_tr *tr, const iso_tr_settings *settings, iso_tr_result *out);

/* ------------------------------------------------------------------------ */
/* Design problems (opaque): variables, objective, constraints, gradients    */
/* ------------------------------------------------------------------------ */

/* Set up once from a spec with a design: section, then evaluate, update and
 * copy without new allocations:
 *
 *   iso_problem *p = iso_problem_create();
 *   if (iso_problem_setup(p, spec) != ISO_OK) puts(iso_problem_message(p));
 *   size_t n = iso_problem_n_vars(p);
 *   iso_problem_eval(p, x, &f, grad, g, jac); // exact gradients
 */

/**
 * A design problem in the form every optimizer sees:
 *   minimise f(x)  subject to  g_i(x) <= 0 (i < m),  lo <= x <= hi,
 * with x the n scaled design variables. A problem comes from a spec's
 * `design:`, `objective:` and `constraints:` sections (iso_problem_setup),
 * or from user callbacks (iso_problem_setup_callback).
 */

/** f at x, and when grad/g/jac are non-NULL: grad f (n), g (m), and the
 *  Jacobian of g (m x n, row-major: jac[i*n + k] = d g_i / d x_k).
 *  Return 0 on success, nonzero if x cannot be evaluated. */
typedef int (*iso_problem_fn)(void *user, const double *x, double *f, double *grad, double *g,
                              double *jac);

iso_problem *iso_problem_create(void);
void iso_problem_destroy(iso_problem *p);
const char *iso_problem_message(const iso_problem *p);

/** Build the problem of a loaded spec that has a `design:` section. The spec
 *  must outlive the problem (it is shared read-only). Errors: ISO_ERR_SPEC
 *  with "file:line:col: key: ..." for what the spec causes (the spec reader
 *  refuses every such design first, so `isotune check` and setup agree;
 *  setup adds a start design whose objective terms or constraints are not
 *  finite, at the item's line); ISO_ERR_INVALID (no design section);
 *  ISO_ERR_NOMEM; the model's status when the start design does not build
 *  or A(omega) is singular there. Setup is the only call that allocates. */
iso_status iso_problem_setup(iso_problem *p, const iso_spec *spec);

/** A problem from callbacks: names may be NULL ("x0", "g0", ...); lo, hi, x0
 *  are copied. */
iso_status iso_problem_setup_callback(iso_problem *p, size_t n, size_t m, const double *lo,
                                      const double *hi, const double *x0, iso_problem_fn fn,
                                      void *user);

size_t iso_problem_n_vars(const iso_problem *p);
size_t iso_problem_n_constraints(const iso_problem *p);
const char *iso_problem_var_name(const iso_problem *p, size_t k);
const char *iso_problem_constraint_name(const iso_problem *p, size_t i);
/** Scaled bounds and start (the spec's own design), n values each. */
void iso_problem_bounds(const iso_problem *p, double *lo, double *hi);
void iso_problem_start(const iso_problem *p, double *x0);

/** Evaluate (see iso_problem_fn). Counts evaluations. No allocation for
 *  spec problems after setup. x must be finite (ISO_ERR_INVALID, with the
 *  variable named in the message, otherwise). A spec problem evaluates at x
 *  projected onto the bounds [0, 1] of its scaled variables (an optimizer
 *  may step a rounding past a bound): f, g and their gradients are all those
 *  of the projected point. Errors: ISO_ERR_SINGULAR (a design the model
 *  cannot solve), ISO_ERR_INVALID (NULL p, x or f; x not finite; the
 *  problem not set up). */
iso_status iso_problem_eval(iso_problem *p, const double *x, double *f, double *grad, double *g,
                            double *jac);
size_t iso_problem_evaluations(const iso_problem *p);

/** For spec problems: the unscaled SI value of variable k at scaled x_k, and
 *  each constraint's limit and value in its own units (for reports). */
double iso_problem_var_value(const iso_problem *p, size_t k, double x_k);
const char *iso_problem_var_unit(const iso_problem *p, size_t k);
/** SI value of one display unit of variable k (e.g. 0.3048 for ft). */
double iso_problem_var_unit_factor(const iso_problem *p, size_t k);
/** Constraint i at constraint values g: its value and limit in report units
 *  (the spec's: in or mm, lbf or N, Hz; effectivity plain) and whether the
 *  limit is a lower one. The scaled g_i is value/limit - 1 for upper limits,
 *  ln(limit/value) for effectivities, 1 - (value/limit)^2 for frequencies, and
 *  1 - value/limit for the other lower limits (frequency_separation,
 *  bucket_width, instability_margin, the dual-bar reachability margin). */
void iso_problem_constraint_report(const iso_problem *p, size_t i, const double *g, double *value,
                                   double *limit, int *is_lower_limit);

/** Write the spec's model with design x applied, as a tuned spec that
 *  `isotune solve` accepts: the spec's own text with each changed value
 *  replaced at its scalar, in the unit written there (comments, lists and
 *  units kept; the design section kept), checked by reloading it; or, when
 *  a value is not one scalar of the source, the full form (every element,
 *  the system's units, the design sections not repeated) with the reason in
 *  its header (docs/units.md). ISO_ERR_NOMEM, ISO_ERR_IO on failure. */
iso_status iso_problem_write_spec(iso_problem *p, const double *x, FILE *out);

/** After iso_problem_eval (spec problems): the model built for the last
 *  evaluated x (owned by the problem; valid until the next evaluation), and
 *  the objective in SI (sum of weight x term: N for a weight, m for a
 *  deflection, -ln E for an effectivity). NULL / NAN for callback problems. */
const iso_model *iso_problem_model(const iso_problem *p);
double iso_problem_objective_si(const iso_problem *p);

/* Updating and copying a problem (OSQP's split: setup and the calls that
 * set up anew - add_constraint, copy - allocate; the update functions do
 * not allocate and leave every workspace as it is, so they are cheap
 * between the points of a sweep). Each update clears the message; on
 * ISO_ERR_INVALID nothing changes. The next evaluation sees the update.
 *
 *   size_t i = iso_problem_find_constraint(p, "static_deflection");
 *   if (i == ISO_NOT_FOUND) iso_problem_add_constraint(p, "static_deflection", eps, &i);
 *   for (each eps) { iso_problem_update_constraint_limit(p, i, eps);
 *                    iso_problem_update_start(p, x_previous); iso_optimize(p, ...); }
 */

/** "Not found" from the find functions. */
#define ISO_NOT_FOUND ((size_t)-1)

/** The `solve --json` key of a design quantity's figure, by the quantity's
 *  spec key ("isolator_weight" -> "isolator_weight_n", "static_deflection"
 *  -> "static_deflection_m", "natural_frequencies" ->
 *  "natural_frequencies_hz", "bucket_width" -> "bucket_width_fraction"); NULL
 *  for an unknown quantity or one solve does not report. */
const char *iso_quantity_json_key(const char *quantity);

/** Objective terms of a spec problem (the spec's order), 0 otherwise. */
size_t iso_problem_n_objective_terms(const iso_problem *p);
/** The first objective term, or constraint (scalar index i as in
 *  iso_problem_constraint_name), on a quantity named by its spec key
 *  ("isolator_weight", "static_deflection", "effectivity",
 *  "natural_frequencies", ...); ISO_NOT_FOUND if none (or a callback
 *  problem). Scalars of one item are consecutive. */
size_t iso_problem_find_objective_term(const iso_problem *p, const char *quantity);
size_t iso_problem_find_constraint(const iso_problem *p, const char *quantity);
/** Constraint i's quantity (spec key, "" for the automatic dual-bar
 *  reachability and callback problems) and its limit in SI: m (deflection,
 *  bar length, stroke), N (weight), rad/s (natural_frequencies: the bound on
 *  each mode, ratio x `of`), plain (effectivity, separation fraction,
 *  bucket width fraction, TR). NAN if it has none. */
const char *iso_problem_constraint_quantity(const iso_problem *p, size_t i);
double iso_problem_constraint_limit(const iso_problem *p, size_t i);

/** Weight w (finite, >= 0; 0 switches the term off) of objective term
 *  `term`: f = sum_t w_t term_t / scale_t (scale: the term's size at the
 *  spec's start for weights, deflections, bucket widths and TRs; 1 for log
 *  and relative terms). Errors: ISO_ERR_INVALID. No allocation. */
iso_status iso_problem_update_objective_weight(iso_problem *p, size_t term, double w);
/** The limit (SI, as iso_problem_constraint_limit; finite and positive,
 *  below 0.5 for a separation) of the constraint ITEM that scalar
 *  constraint i belongs to: every scalar of that item takes it (all modes of
 *  a natural_frequencies item, all bars of a stroke item, each notch of a
 *  bucket item). Renames the item's constraints. Errors: ISO_ERR_INVALID
 *  (callback problems, the automatic dual-bar reachability). No allocation. */
iso_status iso_problem_update_constraint_limit(iso_problem *p, size_t i, double limit_si);
/** Bounds of variable k in SI (the spec's: on |coordinate| for mirrored
 *  ones). The scaled x_k in [0, 1] then maps onto [lo, hi] (log: lo > 0);
 *  the start keeps its SI value, clipped into the bounds. Callback problems:
 *  the bounds of x_k as given. Errors: ISO_ERR_INVALID. No allocation. */
iso_status iso_problem_update_bounds(iso_problem *p, size_t k, double lo_si, double hi_si);
/** The start, n scaled values within the bounds (e.g. a neighbour's
 *  optimum: a warm start). Errors: ISO_ERR_INVALID. No allocation. */
iso_status iso_problem_update_start(iso_problem *p, const double *x0);
/** Add an upper or lower limit (the quantity's sense, SI as above) on a
 *  quantity that needs no other keys (isolator_weight, static_deflection,
 *  bar_length with design.pivot_spacing; bench: bucket_width and tr_at_notch
 *  over every notch). Sets the problem up anew from its own description
 *  (allocates; keeps the updates made so far, the start and the objective's
 *  scales); *first (may be NULL) gets the new item's first scalar index.
 *  Errors: ISO_ERR_INVALID (unknown, not a constraint of this form, needs
 *  keys), ISO_ERR_NOMEM; on error p is unchanged. */
iso_status iso_problem_add_constraint(iso_problem *p, const char *quantity, double limit_si, size_t *first);
/** Add an objective term (the quantity's sense: weights, deflections and
 *  TRs minimised, bucket widths maximised) with weight w >= 0, on a quantity
 *  that needs no other keys (isolator_weight, static_deflection; bench:
 *  isolator_weight, bucket_width, tr_at_notch). With the other terms'
 *  weights set to 0 this minimises the quantity alone (the ends of a Pareto
 *  sweep). Scaled like the spec's own terms (by its size at the start).
 *  Sets the problem up anew (allocates), as iso_problem_add_constraint;
 *  *term (may be NULL) gets its index. Errors: ISO_ERR_INVALID,
 *  ISO_ERR_NOMEM; on error p is unchanged. */
iso_status iso_problem_add_objective_term(iso_problem *p, const char *quantity, double weight, size_t *term);
/** A deep copy with its own workspaces, evaluating bit-identically to p and
 *  safe to evaluate from another thread than p (the spec stays shared,
 *  read-only: it must outlive both; a callback problem's user pointer is
 *  shared). The copy's evaluation count starts at 0. NULL on error, with *st
 *  (may be NULL) ISO_ERR_INVALID or ISO_ERR_NOMEM. Free with
 *  iso_problem_destroy. */
iso_problem *iso_problem_copy(const iso_problem *p, iso_status *st);

/* ------------------------------------------------------------------------ */
/* Optimizers: NLopt and Ipopt, certified results                            */
/* ------------------------------------------------------------------------ */

/* Run, then read how it ended (the status says only whether it could run):
 *
 *   iso_opt_settings os;
 *   iso_spec_optimizer_settings(spec, &os);
 *   iso_opt_result r;
 *   if (iso_optimize(p, &os, &r, msg, sizeof msg) == ISO_OK && r.outcome == ISO_OPT_OPTIMAL)
 *       iso_problem_write_spec(p, r.x, out);
 *   iso_opt_result_free(&r);
 */

typedef struct {
    /** "ipopt", or "nlopt:LD_MMA", "nlopt:LD_SLSQP", "nlopt:LN_COBYLA",
     *  "nlopt:GN_ISRES" and "nlopt:GN_DIRECT_L" (both polished by
     *  local_algorithm), "nlopt:AUGLAG" (local_algorithm solves its
     *  subproblems), "nlopt:MLSL" (NLopt's multistart, local_algorithm),
     *  "multistart" (isotune's: local_algorithm from seeded low-discrepancy
     *  starts, every start certified, the distinct optima kept; see the
     *  multistart_* settings). Default "nlopt:LD_SLSQP". */
    char algorithm[32];
    /** polish / inner solver: "nlopt:LD_MMA", "nlopt:LD_SLSQP" (default) or
     *  "nlopt:LN_COBYLA"; also the restart after the feasibility phase of
     *  the algorithms that are not local themselves */
    char local_algorithm[32];
    double xtol_rel;          /**< [0, 1), default 1e-8 */
    double ftol_rel;          /**< [0, 1), default 1e-10 */
    double constraint_tol;    /**< feasibility tolerance on g (scaled), (0, 1),
                                   default 1e-8 */
    int max_evaluations;      /**< the optimizer's evaluations, restarts included
                                   (Ipopt: its iterations); >= 0, default 0:
                                   the method's own, 2000 for a local method,
                                   global_max_evaluations for a global one */
    double max_seconds;       /**< > 0, default 60 */
    unsigned seed;            /**< for stochastic algorithms, default 1 */
    int population;           /**< GN_ISRES / MLSL population, >= 0, 0 = NLopt default */
    FILE *log;                /**< progress lines (one per iteration), or NULL */
    int verbose;              /**< Ipopt print level 5 into log when set */
    /* Thresholds of the layer (each validated by iso_opt_settings_validate). */
    int global_max_evaluations; /**< the budget of a global algorithm (GN_ISRES,
                                     GN_DIRECT_L, MLSL) whose max_evaluations is
                                     0 (not given); default 20000, > 0 */
    double polish_fraction;   /**< global algorithms: share of the budget and of
                                   max_seconds kept for the local polish, in
                                   (0, 1); default 0.1 */
    double penalty_rho;       /**< GN_DIRECT_L and MLSL minimise f + rho sum
                                   max(0, g_i)^2 (scaled units); > 0, default 1e6 */
    int global_log_every;     /**< global phases log one line per this many
                                   evaluations; > 0, default 100 */
    double ipopt_tol;         /**< Ipopt's convergence tolerance "tol", in (0, 1);
                                   default 1e-8 */
    int feasibility_phase;    /**< 1 (default): before reporting "infeasible",
                                   minimise the violation sum max(0, g_i +
                                   feasibility_margin)^2 over the bounds from the
                                   optimizer's last point and from the start
                                   (L-BFGS), then over the whole box (DIRECT-L),
                                   stopping at the first feasible point, and
                                   restart the local method from it; 0: off */
    int feasibility_max_evaluations; /**< per feasibility start point, in addition to
                                     max_evaluations (each start also gets its own
                                     max_seconds); > 0, default 500 */
    int feasibility_global_evaluations; /**< when both local starts fail: DIRECT-L on
                                     the same violation over the bounds (finite
                                     bounds only), up to this many evaluations;
                                     >= 0 (0: no global stage), default 2000 */
    double feasibility_margin; /**< the phase minimises the violation of g_i <=
                                    -margin (scaled), so that its steps cross into
                                    the feasible set instead of creeping up to its
                                    edge; it stops at the first point with max g_i
                                    <= constraint_tol. [0, 1), default 1e-4 */
    int stall_evaluations;    /**< a local algorithm (SLSQP, MMA, COBYLA) whose run
                                   ends within this many evaluations with its best
                                   point still the start has stalled: `stalled`
                                   is set and the reason says so. >= 0, default 10 */
    int restart_after_phase;  /**< 1 (default): rerun the local algorithm once from
                                   the feasibility phase's point, within what is
                                   left of max_evaluations and max_seconds; 0: report
                                   that point ("feasible") */
    /* algorithm "multistart": local_algorithm from the problem's start, then
     * from scrambled Halton points of the box (seeded by seed). Each start is
     * one certified local run with max_evaluations and max_seconds of its own
     * (its feasibility phase without the DIRECT-L stage: the starts are the
     * global search). Needs finite bounds. */
    int multistart_max_starts;   /**< at most this many starts, >= 1; default 64 */
    int multistart_stall_starts; /**< stop once an optimum exists and the last k
                                      starts found none better than the best by more
                                      than multistart_f_tol; >= 0 (0: run all
                                      multistart_max_starts); default 20 */
    double multistart_x_tol;     /**< two optima are one if every |x_a - x_b| <=
                                      x_tol (hi - lo) in the scaled variables ... (0,
                                      1), default 1e-3 */
    double multistart_f_tol;     /**< ... and |f_a - f_b| <= f_tol max(|f_a|, |f_b|);
                                      (0, 1), default 1e-6 */
    double multistart_kkt_tol;   /**< an optimum is "optimal" only if its KKT
                                      residual (iso_opt_optimum.kkt_residual) is at
                                      most this, else "feasible"; (0, 1), default
                                      1e-6 */
    /* The interrupt seam. The library installs no signal handler: a caller
     * that wants Ctrl-C to stop a run cleanly sets a flag in its own handler
     * and returns it from this callback (the CLI does; src/cli/signals.c). */
    int (*interrupt)(void *ctx); /**< NULL (default): never interrupted. Else
                                      called before every evaluation (and by
                                      multistart between starts); nonzero stops
                                      the run at once: NLopt by nlopt_force_stop
                                      (NLOPT_FORCED_STOP), Ipopt at its next
                                      iteration (the intermediate callback
                                      returns FALSE: User_Requested_Stop), the
                                      feasibility phase, the restart, the polish,
                                      the remaining starts and Pareto points are
                                      skipped. The result's outcome is then
                                      ISO_OPT_INTERRUPTED. Must be cheap and
                                      must not call back into the library; a run
                                      evaluates nothing more once it returned
                                      nonzero */
    void *interrupt_ctx;         /**< passed to interrupt (not owned) */
    /* Certification of every run that ends "optimal" */
    double kkt_tol;              /**< a run whose optimizer reports convergence ends
                                      "optimal" only if the KKT residual at the
                                      reported point (iso_opt_result.kkt_residual)
                                      is at most this, else "feasible" with the
                                      residual in the reason; (0, 1), default 1e-6
                                      (multistart's optima use multistart_kkt_tol;
                                      derivative-free runs get no check). Also the
                                      bound on the violation's stationarity residual
                                      that makes a broken-down run with no feasible
                                      point "infeasible" rather than "failed"
                                      (ISO_OPT_INFEASIBLE) */
    /* Result flags (iso_opt_result.vars, flat directions) */
    double bound_tol;            /**< a variable is "at" a bound when |x - bound| <=
                                      bound_tol (hi - lo) (scaled); [0, 1),
                                      default 1e-6 */
    double flat_tol;             /**< a direction is flat when its singular value
                                      of the scaled Jacobian of [objective; active
                                      constraints] is <= flat_tol times the
                                      largest (or the Jacobian is all zero);
                                      [0, 1), default 1e-6 */
} iso_opt_settings;

void iso_opt_settings_default(iso_opt_settings *s);
/** ISO_OK, or ISO_ERR_INVALID with the bad setting named in msg. Clears
 *  msg first; loads nothing (Ipopt is not looked for here). */
iso_status iso_opt_settings_validate(const iso_opt_settings *s, char *msg, size_t msg_size);

/** 1 if Ipopt can be used in this process, else 0 with the reason in msg
 *  (may be NULL). The first call (or the first "ipopt" run) loads libipopt
 *  with dlopen, exactly once per process under pthread_once, so any number
 *  of threads may call this at once; the library stays loaded until exit.
 *  Nothing loads Ipopt at process start. */
int iso_opt_ipopt_available(char *msg, size_t msg_size);

/** How a run ended (it ran: this is not a status). */
typedef enum {
    ISO_OPT_OPTIMAL = 0, /**< feasible, the optimizer reports convergence and the
                              point passes the KKT check (settings.kkt_tol);
                              a derivative-free run (COBYLA, or a global method
                              polished by it) asks for no gradients and is
                              optimal on its convergence claim alone
                              (kkt_residual NAN) */
    ISO_OPT_FEASIBLE,    /**< feasible, but stopped on a limit or without a proof
                              (including a convergence claim that fails the KKT
                              check) */
    ISO_OPT_INFEASIBLE,  /**< no feasible point found: whatever the algorithm,
                              also where the optimizer broke down (roundoff)
                              if the violation sum max(0, g_i)^2 is stationary
                              over the bounds at x (residual within kkt_tol) */
    ISO_OPT_FAILED,      /**< the optimizer failed (reason says why): it did
                              not run properly, x cannot be evaluated, or it
                              broke down with no feasible point seen where the
                              violation is not stationary (infeasibility not
                              established) */
    ISO_OPT_INTERRUPTED  /**< stopped by settings.interrupt (a signal): x is the
                              best point seen so far, certified (re-evaluated)
                              as for any other stop: the best feasible point,
                              or the least infeasible when none was feasible
                              (max_violation says which) */
} iso_opt_outcome;

const char *iso_opt_outcome_name(iso_opt_outcome o); /* "optimal", ... */

/** One distinct local optimum of a multistart run (owned by its result). */
typedef struct {
    double *x;                /**< n scaled values: the lowest f of its group */
    double f;                 /**< scaled objective at x (re-evaluated) */
    double max_violation;     /**< max(0, g_i) at x */
    iso_opt_outcome outcome;  /**< optimal: feasible, the local method converged,
                                   a local run started at x stays there (x within
                                   multistart_x_tol, f within f_tol) and the KKT
                                   residual is within multistart_kkt_tol;
                                   feasible: without that proof */
    size_t count;             /**< starts that ended at this optimum */
    size_t first_start;       /**< 0-based start that found it first (0: the
                                   problem's own start) */
    size_t value_index;       /**< which distinct objective value it has (0: the
                                   best; see iso_opt_result.n_values) */
    double kkt_residual;      /**< first-order check at x (scaled variables and
                                   objective): ||grad f + sum lambda_i grad g_i
                                   -+ mu_k e_k||_inf / max(s, ||grad f||_inf), s
                                   the objective's size (sum |w_t|), the
                                   multipliers >= 0 of the active constraints
                                   (g_i >= -1e-5) and bounds by nonnegative least
                                   squares; above multistart_kkt_tol the optimum
                                   is "feasible", not "optimal". NAN if it cannot
                                   be computed */
} iso_opt_optimum;

typedef struct {
    iso_opt_outcome outcome;
    char reason[1024];        /**< the optimizer's own return codes and texts, then
                                   what the layer did (stall, feasibility phase,
                                   restart) and why the outcome is what it is */
    char algorithm[32];
    size_t n, m;
    double f;                 /**< objective at x (re-evaluated) */
    double *x;                /**< n: the best feasible point seen (or the least
                                   infeasible when none is feasible) */
    double *g;                /**< m: constraints at x */
    double *multipliers;      /**< m: Ipopt's multipliers (NAN for NLopt) */
    double max_violation;     /**< max(0, g_i) at x */
    size_t evaluations;       /**< all of them: optimizer, feasibility phase, restart */
    double seconds;
    int stalled;              /**< the local method ended within stall_evaluations
                                   without improving on the start */
    int feasibility_phase_used;  /**< no feasible point was seen: the feasibility
                                      phase ran */
    int feasibility_phase_found; /**< ... and found a feasible point */
    size_t feasibility_evaluations; /**< evaluations spent in that phase */
    size_t restarts;          /**< 1 when the local method was rerun from the
                                   phase's feasible point, else 0 */
    /* multistart only (0 / NULL for the other algorithms) */
    size_t starts;            /**< local runs made */
    size_t n_optima;          /**< distinct feasible optima (optimal or feasible) */
    iso_opt_optimum *optima;  /**< n_optima, best (lowest f) first; optima[0] is
                                   the reported x; freed by iso_opt_result_free */
    size_t starts_infeasible; /**< starts that ended infeasible or failed */
    size_t starts_unconfirmed; /**< feasible ends that did not re-solve to themselves
                                    within 3 further local runs (kept as
                                    "feasible") */
    size_t optima_not_kkt;    /**< optima whose local run converged but that fail
                                   the KKT check (kept as "feasible") */
    double kkt_residual;      /**< the KKT residual at x (scaled; see
                                   iso_opt_optimum.kkt_residual and kkt_tol) when x
                                   is feasible; multistart: optima[0]'s; NAN when
                                   x is not feasible or it cannot be computed */
    size_t n_values;          /**< distinct objective values among the optima (f
                                   within multistart_f_tol): fewer than n_optima
                                   when optima differ only along a flat set */
    char stop_rule[96];       /**< why the starts stopped: "no better optimum in the
                                   last k starts" or "multistart_max_starts (N)
                                   reached" or "interrupted after N starts" */
    /* Where the reported x lies: filled by iso_opt_result_flags (NULL / 0
     * until then; freed by iso_opt_result_free). */
    int *at_bound;            /**< n: -1 at its lower bound, +1 at its upper (within
                                   bound_tol of the width), 0 inside or fixed */
    int *fixed;               /**< n: 1 when lo == hi (the variable is fixed; NLopt
                                   and Ipopt take lo == hi, and so does multistart) */
    size_t n_flat;            /**< flat directions at x: along them neither the
                                   objective nor any active constraint (g_i >=
                                   -1e-5, scaled) changes */
    double *flat;             /**< n_flat x n, column-major per direction:
                                   flat[j n + k] is variable k's weight in direction j,
                                   a unit vector in range-scaled variables (x_k /
                                   (hi_k - lo_k)), largest weight positive; 0 for
                                   fixed and at-bound variables. Found as right
                                   singular vectors (dgesvd) whose singular value is
                                   <= flat_tol x the largest of the range-scaled,
                                   row-normalised Jacobian of [f; active g] stacked at
                                   x and at x +- 1 % of the range along each
                                   candidate null direction of J(x) (so that an
                                   interior minimum, whose gradient is zero, is not
                                   flat: its gradient changes) */
    int *flat_whole_range;    /**< n_flat: 1 when direction j is one variable and f
                                   and the active constraints are the same (f within
                                   1e-9 relative, g within constraint_tol) at both of
                                   its bounds: any value in [lo, hi] is optimal */
    /* The travel constraints' figures by time integration at x: filled by
     * iso_opt_result_travel (NULL / 0 until then; freed by
     * iso_opt_result_free). */
    size_t n_travel;          /**< travel constraint scalars (rows of travel) */
    struct iso_opt_travel *travel; /**< n_travel rows, in constraint order */
    size_t travel_exceeds;    /**< rows whose integrated figure exceeds the limit */
    double travel_steps_per_period; /**< the integration's step rule (see
                                         iso_opt_result_travel) */
    size_t travel_rounds;     /**< iso_optimize_travel: the re-runs made with
                                   the travel scalars calibrated (0: none needed) */
    int travel_unchecked;     /**< 1: the problem has travel constraints and
                                   their check could not run (travel NULL) */
    char travel_unchecked_why[256]; /**< ... and why */
} iso_opt_result;

/** One `travel` constraint scalar at the reported design, checked by time
 *  integration. The constraint's value is a closed-form envelope, exact
 *  where one mode carries the element and an estimate where modes of
 *  opposite shares meet in it (docs/spec.md, `travel`); this is the same
 *  figure, m_S g max_t |n_s s_i + n_g d_i(t)/F|, with d_i(t) the element's
 *  deflection in the transient module's response to the 1/2 sin^2 pulse
 *  (every DOF, the model's damping: what `isotune transient --dofs all`
 *  computes, per unit hub force F) under the scalar's condition, taken at
 *  the integration's samples over its simulated time. */
typedef struct iso_opt_travel {
    size_t constraint;    /**< the scalar constraint (iso_problem_constraint_name) */
    double envelope_m;    /**< the constraint's value: the closed-form envelope, m */
    double integrated_m;  /**< the same figure by time integration, m
                               (aggregate: weighted: the conditions' weighted mean) */
    double at_s;          /**< when it peaks, s from the pulse's start (0: at the
                               start, the static part; NAN for a weighted mean) */
    double limit_m;       /**< the constraint's limit, m */
    int exceeds;          /**< integrated_m > limit_m (1 + constraint_tol) */
    double kappa;         /**< the calibration the optimizer's last run held
                               the scalar to, kappa x envelope_m <= limit_m
                               (iso_optimize_travel; 1: none) */
} iso_opt_travel;

/** Run the optimizer from the problem's start (settings NULL: defaults).
 *  out must be freed with iso_opt_result_free (also after a failure). The
 *  result is certified: re-evaluated after return, the best feasible point
 *  seen is kept, and "converged but infeasible" is reported as infeasible.
 *  "infeasible" comes only after the feasibility phase (settings
 *  feasibility_phase) has failed too: it minimises the violation from the
 *  optimizer's last point, from the start and over the bounds, and from a
 *  feasible point it finds the local method is restarted (fields
 *  feasibility_phase_*, restarts). A local method that ends within
 *  stall_evaluations without improving on its start is reported as
 *  stalled. The phase can still miss a small feasible region that DIRECT-L
 *  does not sample within feasibility_global_evaluations, and with an
 *  infinite bound it has only its two local starts.
 *  "multistart" runs that certified local run from each of its starts and
 *  reports the best distinct optimum (fields starts ... stop_rule; evaluations
 *  and seconds are the totals); it is deterministic for a given seed.
 *  settings.interrupt (the seam for a caller's signal handler) stops any of
 *  them at the next evaluation: outcome ISO_OPT_INTERRUPTED, x the best point
 *  seen so far, certified as for any other stop (multistart: the best optimum
 *  of the finished starts, stop_rule "interrupted after K starts").
 *  ISO_OK whenever it ran; other statuses only when it could not run:
 *  ISO_ERR_INVALID (settings, problem not set up: message names the field;
 *  multistart with an infinite bound),
 *  ISO_ERR_UNSUPPORTED (Ipopt not available, problem too large),
 *  ISO_ERR_NOMEM ("out of memory"). msg (may be NULL) receives the reason.
 *  Thread safety: one problem per thread; "ipopt" runs must not overlap in
 *  one process (MUMPS), and NLopt's seed is process-wide (see the top of
 *  this header). */
iso_status iso_optimize(iso_problem *p, const iso_opt_settings *settings, iso_opt_result *out,
                        char *msg, size_t msg_size);
void iso_opt_result_free(iso_opt_result *r);
/** Fill r's at_bound, fixed and flat directions (see iso_opt_result) for r's
 *  x on p (the problem r came from; settings NULL: defaults; bound_tol,
 *  flat_tol and constraint_tol are used). Evaluates p at x with derivatives,
 *  at x +- 1 % of the range along each candidate direction and, for a
 *  one-variable flat direction, at both of its bounds; those evaluations are
 *  not in r->evaluations. Leaves p's model at x.
 *  Errors: ISO_ERR_INVALID (r not p's, x does not evaluate), ISO_ERR_NOMEM
 *  (the fields stay NULL). A sample that cannot be evaluated or a LAPACK
 *  failure only leaves n_flat = 0. */
iso_status iso_opt_result_flags(iso_problem *p, const iso_opt_settings *settings, iso_opt_result *r);

/** Check r's design against each `travel` constraint by time integration
 *  (iso_opt_travel): fills r->n_travel, r->travel, r->travel_exceeds and
 *  r->travel_steps_per_period. ts: the transient settings (NULL: the
 *  defaults with steps_per_period = ISO_OPT_TRAVEL_STEPS); its input,
 *  duration, load factor, DOF set and histories are each constraint's own
 *  (sin2, the item's duration, 1 g scaled by the item's gust, all DOF);
 *  an eta_omega of 0 takes the spec's transient.eta_frequency when it
 *  gives one (as `isotune transient` does).
 *  settings: constraint_tol is the tolerance of `exceeds` (NULL: the
 *  defaults). One transient run per (travel item, model variant). A problem
 *  with no travel constraint (or a bench or callback problem) gives
 *  n_travel = 0 and ISO_OK. Leaves p's model at r->x.
 *  Errors: ISO_ERR_INVALID (r not p's, settings invalid), the transient
 *  run's status (ISO_ERR_SINGULAR, ISO_ERR_LAPACK, ...; iso_problem_message
 *  says which constraint), ISO_ERR_NOMEM; the fields then stay empty. */
#define ISO_OPT_TRAVEL_STEPS 100.0

/** iso_optimize, then the travel constraints checked at the result
 *  (iso_opt_result_travel) and, while some figure exceeds its limit by time
 *  integration, calibrated and run again: each exceeding scalar's value
 *  becomes kappa x its envelope, kappa = max(kappa, (1 + max(2 constraint_tol,
 *  ISO_OPT_TRAVEL_MARGIN)) integrated / envelope) (never below 1: an envelope above the integrated
 *  figure stays as it is), and the local method restarts from the last
 *  result (a global algorithm's re-runs are its local_algorithm's, not
 *  the global search again; the result keeps the algorithm's name and its
 *  reason says so), at most ISO_OPT_TRAVEL_ROUNDS times and within the
 *  settings' budget for the whole: a given max_evaluations and max_seconds
 *  bound the runs together (each re-run has what is left; none left: the
 *  last result stands, its reason says so). The result is the last run's
 *  (evaluations and seconds summed over the runs; travel_rounds says how
 *  many re-runs; reason says so), certified for the calibrated problem; its
 *  travel check is filled, and travel_exceeds > 0 only when the rounds ran
 *  out or the re-run ended neither optimal nor feasible. The calibration
 *  stays on p (later evaluations see it). "multistart" is only checked,
 *  not calibrated. A problem without travel constraints is iso_optimize.
 *  Errors: as iso_optimize; a check that cannot run leaves the result
 *  unchecked (travel NULL, iso_problem_message says why) with ISO_OK. */
#define ISO_OPT_TRAVEL_ROUNDS 4
#define ISO_OPT_TRAVEL_MARGIN 1e-4
iso_status iso_optimize_travel(iso_problem *p, const iso_opt_settings *settings,
                               const iso_transient_settings *ts, iso_opt_result *out, char *msg,
                               size_t msg_size);
iso_status iso_opt_result_travel(iso_problem *p, const iso_opt_settings *settings,
                                 const iso_transient_settings *ts, iso_opt_result *r);

/** How a certified optimum moves with each constraint's limit. */
typedef struct {
    double multiplier;      /**< lambda_i >= 0 of the KKT check (nonnegative
                                 least squares on the scaled problem, as
                                 kkt_residual); 0 for an inactive constraint */
    double d_objective;     /**< d f* / d L_i: the scaled objective (as
                                 iso_opt_result.f) per SI unit of the limit
                                 L_i (iso_problem_constraint_limit) */
    double d_objective_si;  /**< d F* / d L_i with F the objective in SI
                                 (iso_problem_objective_si), when the
                                 objective has one term of non-zero weight;
                                 NAN otherwise */
    double elasticity;      /**< (L_i / f*) d f* / d L_i: the fraction f*
                                 changes by per fraction L_i grows (-0.8: 1 %
                                 more L_i, 0.8 % less objective); NAN when
                                 f* <= 0 */
} iso_opt_sensitivity;

/** The sensitivity of an optimal result's objective to each constraint's
 *  limit (out: m entries), by the envelope theorem: at a KKT point x* of
 *  min f s.t. g_i(x, L_i) <= 0, d f* / d L_i = lambda_i dg_i / dL_i, with
 *  the multipliers of the KKT check. A first-order figure: it holds while
 *  the active set stays the same. Where the active constraints' gradients
 *  are dependent (the multipliers are not unique) it is one valid split:
 *  the sum over the dependent constraints is what is determined. An item
 *  over several operating conditions has one limit for all of its scalars:
 *  its sensitivity is the sum over them.
 *  Evaluates p at r->x with derivatives (leaves p's model there).
 *  Errors: ISO_ERR_INVALID (not a spec problem, r not p's, r->outcome not
 *  optimal, x does not evaluate), ISO_ERR_NOMEM. Allocates (once per call). */
iso_status iso_opt_sensitivities(iso_problem *p, const iso_opt_result *r, iso_opt_sensitivity *out);

/* Multistart in steps, for callers that run the starts elsewhere (the CLI's
 * worker processes, -j). iso_optimize with algorithm "multistart" is exactly
 *
 *   iso_multistart *ms = iso_multistart_create(p, s, &st, msg, size);
 *   for (k = 0; ; k++) { iso_multistart_run_start(ms, p, k, &rk, ...);
 *                        stop = iso_multistart_add(ms, &rk); iso_opt_result_free(&rk);
 *                        if (stop) break; }
 *   iso_multistart_finish(ms, p, out, ...); iso_multistart_destroy(ms);
 *
 * Start k's result depends only on p, the settings and k, so starts may run
 * in any process holding a copy of p (iso_problem_copy, or fork); adding them
 * in start order gives the same result bit for bit (except seconds). */
typedef struct iso_multistart iso_multistart;
/** A run with settings s (algorithm need not be "multistart"; the multistart_*
 *  settings, local_algorithm and seed are used). NULL on error with *st (may
 *  be NULL): ISO_ERR_INVALID (settings, problem not set up, an infinite
 *  bound), ISO_ERR_NOMEM; msg says why. Copies s; p is only read. */
iso_multistart *iso_multistart_create(const iso_problem *p, const iso_opt_settings *s,
                                      iso_status *st, char *msg, size_t msg_size);
/** Run start k (0: p's start; k >= 1: scrambled Halton point k) on p (the
 *  handle's problem or a copy): the certified local run and its confirmation
 *  runs. rk (free with iso_opt_result_free) gets that start's result: starts
 *  1, starts_infeasible / starts_unconfirmed 0 or 1, its evaluations. Errors
 *  as iso_optimize ("could not run"). Does not change the handle, so calls
 *  for different k may run at once on different copies of p. */
iso_status iso_multistart_run_start(iso_multistart *ms, iso_problem *p, size_t k,
                                    iso_opt_result *rk, char *msg, size_t msg_size);
/** Add the next start's result (starts 0, 1, ... in order; rk is copied).
 *  Returns 1 when the run stops here (the stall rule or
 *  multistart_max_starts), 0 to go on, -1 on a bad argument or out of
 *  memory. */
int iso_multistart_add(iso_multistart *ms, const iso_opt_result *rk);
/** The run's result (as iso_optimize's; free with iso_opt_result_free) from
 *  the starts added so far (at least one). Evaluates p at the reported x.
 *  Afterwards the handle can only be destroyed. */
iso_status iso_multistart_finish(iso_multistart *ms, iso_problem *p, iso_opt_result *out,
                                 char *msg, size_t msg_size);
void iso_multistart_destroy(iso_multistart *ms);

/** The spec's `optimizer:` section over iso_opt_settings_default(). */
void iso_spec_optimizer_settings(const iso_spec *spec, iso_opt_settings *out);

/* ------------------------------------------------------------------------ */
/* Pareto fronts of two design quantities (epsilon-constraint sweep)        */
/* ------------------------------------------------------------------------ */

/*
 * A front of two quantities A (objectives[0], minimised) and B
 * (objectives[1], swept): for each limit eps_i of an evenly spaced sweep
 * over [lo, hi],
 *   minimise A(x)  subject to  B(x) <= eps_i  and every other constraint of
 *   the problem,
 * certified as iso_optimize certifies. The sweep's limit replaces the
 * problem's own constraint on B if it has one (the summary names it); the
 * objective is A alone (every other term gets weight 0; A is added as a term
 * if the spec does not minimise it). With no range the ends come from the
 * two anchors: A alone (B unconstrained: hi = B there) and B alone (weight
 * of B as the objective: lo = B there). Both quantities must be minimised
 * scalars that take an upper limit with no other keys: isolator_weight and
 * static_deflection (aircraft specs).
 *
 * Determinism: the points are split into fixed chains of `chain` points
 * (independent of any process count). Each chain starts from the design
 * interpolated (scaled x) between the two anchors' optima at its first
 * limit (or the nearer anchor: settings.chain_start), warm-starts each next
 * point from the previous optimum through iso_problem_update_start, and
 * runs on its own copy of the post-anchor problem, so a chain gives the
 * same bits in this process, in a forked worker, or on another rank. The
 * repair (iso_pareto_finish) runs in the calling process after all chains,
 * so the result does not depend on how the chains were spread.
 *
 * Monotone front: any computed design with B <= eps_i is feasible for
 * point i, so after the repair A is non-increasing in the limit over the
 * feasible points. Each point is still a local optimum only.
 *
 *   iso_pareto *pa = iso_pareto_create();
 *   iso_pareto_setup(pa, problem, &settings);       (copies the problem)
 *   iso_pareto_anchors(pa);                          (the range, the starts)
 *   for (c < iso_pareto_n_chains(pa)) iso_pareto_run_chain(pa, c);
 *   iso_pareto_finish(pa);                           (front, hypervolume, knee)
 * or iso_pareto_run(pa) for all of it; a chain computed in another process
 * travels as text (iso_pareto_chain_write / iso_pareto_chain_read, exact).
 */
/** The start of each chain (only the two anchors are known then: the
 *  chains run in parallel). */
typedef enum {
    ISO_PARETO_START_INTERPOLATE = 0,  /**< scaled x interpolated between the two
                                            anchors' optima at the chain's first limit */
    ISO_PARETO_START_NEAREST_ANCHOR,   /**< the anchor optimum whose B is nearer
                                            the chain's first limit */
} iso_pareto_start;

typedef struct {
    char objectives[2][32]; /**< spec keys: [0] minimised, [1] swept by its limit;
                                 default isolator_weight, static_deflection */
    int points;             /**< limits in the sweep, 2..10000, default 21 */
    double range[2];        /**< SI (the quantity's: m, N), lo < hi, both > 0;
                                 NAN NAN (default): from the anchors */
    int chain;              /**< points per warm-start chain, >= 1, default 8 */
    double reference[2];    /**< hypervolume reference point, SI; NAN NAN
                                 (default): 1.1 x the worst value of each
                                 objective over the front */
    double active_tol;      /**< the sweep limit is active when its scaled g
                                 (B/eps - 1) >= -active_tol; default 1e-6 */
    int repair_passes;      /**< passes of the repair (iso_pareto_finish): a point
                                 whose optimum is worse than a computed design
                                 that is feasible for its limit is re-run from
                                 that design; 0..100, default 4 (0: off) */
    iso_pareto_start chain_start; /**< where each chain starts; default
                                 ISO_PARETO_START_INTERPOLATE */
    iso_opt_settings opt;   /**< every run (anchors and points) */
} iso_pareto_settings;

/** Defaults (opt: iso_opt_settings_default). */
void iso_pareto_settings_default(iso_pareto_settings *s);
/** ISO_OK, or ISO_ERR_INVALID with the bad field named in msg (may be NULL). */
iso_status iso_pareto_settings_validate(const iso_pareto_settings *s, char *msg, size_t msg_size);
/** The spec's `study: {pareto: {...}}` and `optimizer:` sections over the
 *  defaults (range in SI). Returns 1 if the spec has a study.pareto section. */
int iso_spec_pareto_settings(const iso_spec *spec, iso_pareto_settings *out);

/** One point of the sweep. */
typedef struct {
    double limit;             /**< eps, SI */
    int ran;                  /**< 0 until its chain has run (or been read) */
    iso_opt_outcome outcome;  /**< as iso_optimize's result */
    double value[2];          /**< A and B at x, SI (N, m), from the problem's
                                   evaluation at x */
    double g_limit;           /**< scaled g of the sweep constraint at x */
    int duplicate;            /**< the limit is not active (g_limit < -active_tol):
                                   usually the unconstrained optimum again */
    int on_front;             /**< feasible, not dominated, and first of equal
                                   points (binding ones, then the best
                                   duplicate, then the others, each by index) */
    int repaired;             /**< 1: the repair replaced the chain's result (the
                                   chain's optimum was worse than a computed
                                   design feasible for this limit) */
    size_t repaired_from;     /**< the design the repaired point started from: a
                                   point index, ISO_PARETO_FROM_ANCHOR(k) (anchor
                                   k), ISO_NOT_FOUND when not repaired */
    double value_chain[2];    /**< A and B of the chain's own result (SI; NAN
                                   when it was not feasible); = value unless repaired */
    size_t evaluations;       /**< the chain's run and the point's repair runs */
    double *x;                /**< n scaled variables (owned by the handle) */
    double trade;             /**< dA/dB along the front at the point, SI (A's
                                   unit per B's: N/m for weight against
                                   deflection), from the KKT multipliers of the
                                   sweep's limit (iso_opt_sensitivities: dA* / dL
                                   with B = L where the limit binds); NAN unless
                                   the point is optimal with its limit active.
                                   Where A is a worst case over operating
                                   conditions (the optimizer minimises its
                                   soft-max, not the true worst of value[0]):
                                   the central difference of the point
                                   re-optimised at L (1 +- 1e-3) (one-sided
                                   at an end of the front), the
                                   runs counted in the summary's evaluations */
    /** The spec's `travel` constraints checked by time integration at the
     *  point's design (iso_opt_travel, 100 steps per shortest period,
     *  constraint_tol of the sweep's optimizer settings): the number of
     *  travel scalars beyond their limit there; -1 when not checked (no
     *  travel constraint, not on the front, or the check could not run) */
    long travel_exceeds;
} iso_pareto_point;
/** repaired_from of a point repaired from anchor k (0: A alone, 1: B alone). */
#define ISO_PARETO_FROM_ANCHOR(k) ((size_t)-2 - (size_t)(k))

/** How many names iso_pareto_summary keeps of the other constraints on B. */
#define ISO_PARETO_MAX_KEPT 8

typedef struct {
    size_t n_points, n_chains, n_front, n_duplicates, n_not_feasible;
    double range[2];           /**< SI, as swept */
    int range_from_anchors;
    iso_opt_outcome anchor_outcome[2]; /**< [0]: A alone, [1]: B alone */
    double anchor_value[2][2]; /**< anchor k's (A, B), SI */
    char replaced[96];         /**< the constraint the sweep replaced ("" none) */
    double replaced_limit;     /**< its limit, SI (NAN none) */
    size_t n_kept;             /**< other constraint items of the spec on B,
                                    which stay in force (the front stops where
                                    they bind): how many (an item over
                                    operating conditions counts once) */
    char kept[ISO_PARETO_MAX_KEPT][96]; /**< the first min(n_kept,
                                    ISO_PARETO_MAX_KEPT) of their names (an
                                    item over conditions: "... [worst of N
                                    conditions]") */
    double reference[2];       /**< SI */
    int reference_default;     /**< 1: 1.1 x the worst over the front */
    double hypervolume;        /**< exact 2-D, of the front against reference,
                                  SI product (N m); NAN with no front */
    size_t knee;               /**< point index, ISO_NOT_FOUND with < 3 front points */
    double knee_distance;      /**< from the line through the two extreme front
                                  points, in objectives normalised to [0, 1]
                                  over the front */
    size_t n_repaired;         /**< points the repair improved */
    size_t repair_runs;        /**< re-runs the repair made (kept or not) */
    size_t repair_passes;      /**< passes made (the last one improved nothing,
                                    unless settings.repair_passes ran out) */
    size_t evaluations;        /**< anchors and points (repair runs included) */
    int interrupted;           /**< settings.opt.interrupt stopped the sweep: in an
                                    anchor (the handle is then not anchored, no
                                    point ran) or at a point (that point has
                                    outcome ISO_OPT_INTERRUPTED and ran = 1, the
                                    later points of its chain and the later
                                    chains of iso_pareto_run did not run) */
    size_t n_front_travel_exceeds; /**< front points with travel_exceeds > 0 */
    /** front points whose travel check could not run (the transient failed:
     *  travel_exceeds -1 as for a spec without travel constraints), and
     *  the first one's reason ("" when none) */
    size_t n_front_travel_unchecked;
    char travel_unchecked_why[512];
} iso_pareto_summary;


/** NULL only when out of memory. */
iso_pareto *iso_pareto_create(void);
void iso_pareto_destroy(iso_pareto *pa);
const char *iso_pareto_message(const iso_pareto *pa);

/** Copy p (a spec problem, set up; p is not changed and may be destroyed
 *  afterwards, its spec must outlive pa) and prepare the sweep: A's term
 *  (found or added), the constraint on B (found: replaced; else added), B's
 *  term (added with weight 0 for its anchor). Errors: ISO_ERR_INVALID
 *  (settings, quantities that cannot be swept: the message says which and
 *  why), ISO_ERR_NOMEM. */
iso_status iso_pareto_setup(iso_pareto *pa, const iso_problem *p, const iso_pareto_settings *s);
/** Run the two anchors and fix the limits. ISO_OK when they ran (an anchor
 *  may end infeasible: its outcome is in the summary; an interrupted anchor
 *  returns ISO_OK at once with summary.interrupted set, and nothing else can
 *  run); ISO_ERR_INVALID when
 *  no range is given and an anchor gave no feasible point (the message says
 *  so: give a range), or the range is empty; errors of iso_optimize. */
iso_status iso_pareto_anchors(iso_pareto *pa);
size_t iso_pareto_n_points(const iso_pareto *pa);
size_t iso_pareto_n_chains(const iso_pareto *pa);
/** Points [*first, *first + *count) of chain c. */
void iso_pareto_chain_span(const iso_pareto *pa, size_t c, size_t *first, size_t *count);
/** Run chain c (after iso_pareto_anchors). ISO_OK when it ran (points may be
 *  infeasible; an interrupted point ends the chain there and sets
 *  summary.interrupted, the points before it stand); errors of iso_optimize
 *  / iso_problem_copy. */
iso_status iso_pareto_run_chain(iso_pareto *pa, size_t c);
/** Chain c's points as text (hexadecimal floats: exact), and back into
 *  another handle set up the same way. Errors: ISO_ERR_IO (write error;
 *  read: malformed or another sweep's chain), ISO_ERR_INVALID. */
iso_status iso_pareto_chain_write(const iso_pareto *pa, size_t c, FILE *out);
iso_status iso_pareto_chain_read(iso_pareto *pa, size_t c, FILE *in);
/** The repair, then non-dominance, duplicates, hypervolume and knee over
 *  the points that ran. The repair (settings.repair_passes > 0, not after an
 *  interrupt): for each point i in limit order, the best feasible computed
 *  design j (another point, or an anchor) with B_j <= eps_i (scaled g within
 *  opt.constraint_tol) and A_j < A_i (1e-9 relative) re-runs point i from j's
 *  design (certified as every run); the better result stands, and if the
 *  re-run ends worse than A_j, j's design itself (outcome ISO_OPT_FEASIBLE:
 *  feasible, not certified optimal for this limit). Passes repeat until none
 *  improves a point, at most repair_passes. So over the feasible points A is
 *  non-increasing in the limit. The repair runs in the calling process, after
 *  the chains: its result does not depend on how the chains were spread.
 *  An interrupt in a repair run keeps the point as it was and sets
 *  summary.interrupted. Errors: those of iso_optimize, ISO_ERR_NOMEM. A
 *  second call repeats no repair (until a chain runs or is read again). */
iso_status iso_pareto_finish(iso_pareto *pa);
/** anchors, every chain in order, finish (with the repair); an interrupt stops the chains
 *  (summary.interrupted) and finish runs over the points that ran, the
 *  interrupted one never on the front (not an optimum). Interrupted in the
 *  anchors: ISO_OK, no finish. */
iso_status iso_pareto_run(iso_pareto *pa);

const iso_pareto_point *iso_pareto_point_at(const iso_pareto *pa, size_t i);
const iso_pareto_summary *iso_pareto_summary_of(const iso_pareto *pa);
/** The settings as set up (objectives, range as given). */
const iso_pareto_settings *iso_pareto_settings_of(const iso_pareto *pa);
/** The handle's problem (post-anchor state: for names, units and
 *  iso_problem_write_spec; evaluating it changes its last model only). */
iso_problem *iso_pareto_problem(iso_pareto *pa);
/** JSON key of variable k with its SI unit: "K_n_per_m", "z_m", "R_over_r"
 *  (plain). Written into buf (size bytes). */
void iso_pareto_var_key(const iso_pareto *pa, size_t k, char *buf, size_t size);
/** Point i's tuned spec (a header comment, then iso_problem_write_spec of
 *  its design, with the point's limit on B), which `isotune solve`
 *  reproduces. Errors as write_spec, and ISO_ERR_INVALID for a point that
 *  did not run or was interrupted (it has no design). */
iso_status iso_pareto_write_point_spec(iso_pareto *pa, size_t i, FILE *out);

/* ------------------------------------------------------------------------ */
/* A new aircraft from its gross weight (`isotune new`; docs/new.md)         */
/* ------------------------------------------------------------------------ */

/* The 1968 Kaman DAVI family (38 cases, tests/data/kaman1968/inputs.csv,
 * compiled into the library as a table) gives statistical relations
 * y = c GW^b, GW the gross weight in lb, fitted by least squares of ln y on
 * ln GW over one point per distinct aircraft (cases that differ only in the
 * blade count or the isolator design count once). From them and a few
 * rules (docs/new.md) iso_newac_write_spec writes a complete, commented
 * starting spec with a design section:
 *
 *   iso_newac_settings s;
 *   iso_newac_settings_default(&s);
 *   iso_newac_parse_gross_weight("16800 lbf", &s.gross_weight, msg, sizeof msg);
 *   s.blades = 4;
 *   if (iso_newac_write_spec(&s, stdout, msg, sizeof msg) != ISO_OK) ...
 *
 * No handle: the functions keep no state (the fits are recomputed from the
 * table on every call; 11 relations over at most 5 points each). */

typedef enum { ISO_NEWAC_RT = 0, ISO_NEWAC_RET = 1 } iso_newac_config;

/** The fitted relations. */
typedef enum {
    ISO_NEWAC_ROTOR_RPM = 0,   /**< rotor speed, rpm */
    ISO_NEWAC_UPPER_WEIGHT,    /**< upper-body weight, lb (per config) */
    ISO_NEWAC_I_SX,            /**< aircraft inertia about its cg, slug ft^2 */
    ISO_NEWAC_I_SY,
    ISO_NEWAC_I_SZ,
    ISO_NEWAC_I_RX,            /**< upper-body inertia about its cg, slug ft^2 (per config) */
    ISO_NEWAC_I_RY,
    ISO_NEWAC_I_RZ,
    ISO_NEWAC_HUB_Z,           /**< hub height above the aircraft cg, ft */
    ISO_NEWAC_HUB_ABOVE_UPPER, /**< hub height above the upper-body cg, ft */
    ISO_NEWAC_ISO_SPACING,     /**< isolator half spacing a (points at +-a, +-a, -a), ft */
    ISO_NEWAC_N_RELATIONS
} iso_newac_relation;

/** One relation y = coefficient * GW^exponent (GW in lb, y in `unit`). */
typedef struct {
    const char *name;     /**< "rotor speed", static */
    const char *column;   /**< the inputs.csv column(s) it fits, static */
    const char *unit;     /**< of y: "rpm", "lb", "slug ft^2", "ft" */
    double coefficient, exponent;
    /** rms over the n points of ln(y_i / fit(GW_i)) (divided by n, not
     *  n - 2); exp(scatter) - 1 is the +-% factor. 0 when n = 1. */
    double scatter;
    size_t n;             /**< distinct aircraft in the fit */
    double gw_min_lb, gw_max_lb; /**< their gross-weight range */
    /** 1: one aircraft only (the compound family): the exponent is the
     *  helicopters' and the coefficient puts the line through the point. */
    int exponent_borrowed;
} iso_newac_fit;

/** Fit relation r for the upper-body config and the family (compound 0:
 *  the helicopters, codes HS; 1: the compound, codes CS). Config matters
 *  only for ISO_NEWAC_UPPER_WEIGHT and ISO_NEWAC_I_R*. ISO_OK, or
 *  ISO_ERR_INVALID (bad r or config, msg says). msg may be NULL. */
iso_status iso_newac_fit_relation(iso_newac_relation r, iso_newac_config config, int compound,
                                  iso_newac_fit *out, char *msg, size_t msg_size);
/** coefficient * gw_lb^exponent. */
double iso_newac_fit_eval(const iso_newac_fit *fit, double gw_lb); /* NAN for a NULL fit */

typedef struct {
    double gross_weight;      /**< N, 1 lbf ... 1e9 lbf; no default (0: unset, invalid) */
    int blades;               /**< 1 ... 64 (the spec's range); no default (0: unset, invalid) */
    double rotor_omega;       /**< rad/s; 0 (default): the family's rpm relation */
    iso_newac_config config;  /**< upper body: RT (default) or RET */
    int compound;             /**< 0 (default) helicopter; 1 compound (the 1968 CS cases) */
    double static_deflection; /**< m, > 0, <= 1 m; default 0.10 in: sets K */
} iso_newac_settings;

void iso_newac_settings_default(iso_newac_settings *s);
/** ISO_OK or ISO_ERR_INVALID with the field named in msg (may be NULL). */
iso_status iso_newac_settings_validate(const iso_newac_settings *s, char *msg, size_t msg_size);

/**
 * A gross weight from text: a force ("16800 lbf", "74.7 kN", "16800 lb"),
 * kilogram-force ("7620 kgf", 1 kgf = 9.80665 N), a mass ("7620 kg",
 * times standard gravity 9.80665 m/s^2), or a bare number in lb (lbf).
 * *newtons receives the weight in N. ISO_OK, or ISO_ERR_INVALID with msg
 * saying what was expected (msg may be NULL).
 */
iso_status iso_newac_parse_gross_weight(const char *text, double *newtons, char *msg, size_t msg_size);

/** The starting design, SI (what the spec states, before rounding to the
 *  printed digits). */
typedef struct {
    iso_newac_fit fit[ISO_NEWAC_N_RELATIONS]; /**< the relations used */
    double gross_weight_n;
    double gravity;            /**< m/s^2: the family's 32.2 ft/s^2 */
    double rotor_omega;        /**< rad/s (given, or the relation's) */
    double rotor_omega_fit;    /**< rad/s: the relation's value */
    int rotor_omega_given;
    double upper_weight_n, lower_weight_n;
    double aircraft_inertia[3]; /**< kg m^2, xx yy zz about the aircraft cg */
    double upper_inertia[3];    /**< kg m^2, about the upper cg */
    double hub_z;              /**< m above the aircraft cg */
    double upper_cg_z;         /**< m above the aircraft cg: hub_z - hub above upper */
    double spacing;            /**< m: the isolators at (+-a, +-a, -a) from the upper cg */
    double k;                  /**< N/m per DAVI, vertical and lateral: W_F / (4 delta_s) */
    double kx;                 /**< N/m per DAVI, longitudinal: 4 kx = m_e omega_x^2,
                                    m_e = m_R m_F / (m_R + m_F), omega_x =
                                    sqrt(1.05 N / sqrt 2) x the rotor speed,
                                    held within 0.02 ... 50 x k */
    double rho, j;             /**< R/r (the family's most common) and (1 - rho)^2/3 */
    int rho_cases;             /**< how many of the 38 cases use rho */
    double tune_omega;         /**< rad/s: N/rev, or 0.925 N/rev (compound) */
    double bar_mass;           /**< kg per DAVI: K / (omega_t^2 [rho(rho-1) + j]) */
    double static_deflection;  /**< m */
    int extrapolated;          /**< gross weight outside the family's range */
    /** "" or the warnings, "; "-separated (extrapolation, blade count). */
    char warning[512];
} iso_newac_design;

/** Compute the starting design of validated settings. ISO_OK, or
 *  ISO_ERR_INVALID (settings, msg says). out is overwritten. */
iso_status iso_newac_design_make(const iso_newac_settings *s, iso_newac_design *out, char *msg,
                                 size_t msg_size);

/**
 * Write the commented starting spec (imperial units, the 1968 form) to out:
 * a header with the settings, the warnings and how each value was made,
 * each fit (coefficient, exponent, scatter, n) in a comment next to the
 * value it produced, and a design section (R/r, K, Kx, isolator height;
 * minimise the bar weight under the 1968 criteria; compound: the 85-100 %
 * rpm range as conditions). The text is built in memory and written with
 * one fwrite. Errors: ISO_ERR_INVALID (settings), ISO_ERR_NOMEM ("out of
 * memory"), ISO_ERR_IO (the write failed). msg may be NULL.
 */
iso_status iso_newac_write_spec(const iso_newac_settings *s, FILE *out, char *msg, size_t msg_size);
/** The same text into *text (malloc'd, NUL-terminated, the caller frees;
 *  NULL on failure) and its length in *len (may be NULL). */
iso_status iso_newac_spec_text(const iso_newac_settings *s, char **text, size_t *len, char *msg,
                               size_t msg_size);

/* ------------------------------------------------------------------------ */
/* Reports                                                                   */
/* ------------------------------------------------------------------------ */

/* One renderer per format over the library's own values; JSON is SI with
 * the unit in every key, text follows the spec's units:
 *
 *   iso_report_solution_json(stdout, spec, &sol);
 *   iso_report_solution_text(stdout, spec, &sol);
 */

/*
 * Every report is a pure renderer of library values to a FILE: JSON (SI, the
 * unit in each key's name; docs/json.md), text in the spec's own units
 * (imperial or SI), CSV in SI. Nothing is printed elsewhere. Common rules:
 *   - out must be open for writing; the caller keeps ownership of every
 *     argument and closes out.
 *   - Errors: ISO_ERR_INVALID (a NULL or inconsistent argument), ISO_ERR_IO
 *     (a write error on out), ISO_ERR_NOMEM (out of memory); a report may be
 *     partly written when it fails.
 *   - JSON numbers are written by one exact writer: the shortest of %.15g,
 *     %.16g and %.17g that reads back (strtod) to the same double (-0 is
 *     written -0.0, which JSON readers keep as a negative zero). A
 *     non-finite number is written as null only where docs/json.md
 *     documents it (a direction not excited, an exact notch, a bucket edge or
 *     peak that does not exist, a figure that could not be computed).
 *   - Pretty JSON documents end with one newline; sweeps (sweep, TR) are one
 *     line. '/' is never escaped.
 *
 *   iso_solution sol;
 *   if (iso_solve(model, iso_spec_case(spec), NULL, &sol, msg, sizeof msg) == ISO_OK)
 *       iso_report_solve_json(stdout, spec, model, &sol);
 *   iso_solution_free(&sol);
 */

/** A solution as JSON (the keys of docs/json.md, without "published").
 *  spec may be NULL (no name). */
iso_status iso_report_solution_json(FILE *out, const iso_spec *spec, const iso_solution *s);
/** Human-readable solution report in the spec's units (spec may be NULL: SI). */
iso_status iso_report_solution_text(FILE *out, const iso_spec *spec, const iso_solution *s);

/** The document of `isotune solve --json` on an aircraft spec: the solution
 *  JSON plus "published", the spec's published figures evaluated on model
 *  (the spec's built model). */
iso_status iso_report_solve_json(FILE *out, const iso_spec *spec, const iso_model *model,
                                 const iso_solution *s);
/** `isotune solve` text: the solution text plus the published figures. */
iso_status iso_report_solve_text(FILE *out, const iso_spec *spec, const iso_model *model,
                                 const iso_solution *s);
/** The spec's published figures (model: its built model, NULL for a bench
 *  spec), one line each with "ok", "DIFFERS" or "could not evaluate"; nothing
 *  when it states none. n_differ (may be NULL) receives how many do not hold. */
iso_status iso_report_published_text(FILE *out, const iso_spec *spec, const iso_model *model,
                                     int *n_differ);

/** Natural frequencies and mass-normalised mode shapes (solver: of the
 *  solution's model, same ndof) with "dof_order" naming each coordinate of q. */
iso_status iso_report_modes_json(FILE *out, const iso_solver *solver, const iso_solution *s);
/** Natural frequencies with their kinetic-energy fractions (six, and the
 *  dual bars' absorbers' share on a model with dual bars). */
iso_status iso_report_modes_text(FILE *out, const iso_spec *spec, const iso_solution *s);
/** `isotune modes` text: iso_report_modes_text, then the mode shapes (solver:
 *  of the solution's model, same ndof), one row per elastic mode over the
 *  coordinates of q (U./L. upper/lower body, z3#k dual bars), translations in
 *  the spec's length unit and rotations in rad, each mode scaled so that its
 *  largest entry is +1. */
iso_status iso_report_modes_shapes_text(FILE *out, const iso_spec *spec, const iso_solver *solver,
                                        const iso_solution *s);

/** An effectivity sweep: n frequencies omega (rad/s; written in Hz), E the
 *  n x 6 rows of iso_solver_sweep, excited the six flags of
 *  iso_solver_effectivity. JSON: "frequency_hz", "effectivity" (per direction,
 *  null where not excited, the cap effectivity_max at an exact notch),
 *  "effectivity_notches" ([{"index": k, "direction": d}], k the point),
 *  "method". CSV: columns
 *  frequency_hz,E_x,...,E_yaw, each number the shortest decimal that reads
 *  back to the same double (docs/output.md), an empty field where not
 *  excited, "inf" at an exact notch. Text: a table in Hz. */
iso_status iso_report_sweep_json(FILE *out, iso_method method, size_t n, const double *omega,
                                 const double *E, const int excited[ISO_NDIR]);
iso_status iso_report_sweep_csv(FILE *out, size_t n, const double *omega, const double *E,
                                const int excited[ISO_NDIR]);
/** The rows of iso_report_sweep_csv without its header line, with the
 *  frequencies given in Hz (hz, n values, written as they are: a sweep to
 *  30 Hz ends on "30", where omega / (2 pi) may read 29.999999999999996),
 *  for a sweep computed and written in pieces (`isotune sweep` writes 1,024
 *  points at a time, so that its arrays stay in cache). */
iso_status iso_report_sweep_csv_rows(FILE *out, size_t n, const double *hz, const double *E,
                                     const int excited[ISO_NDIR]);
/** The most bytes one row of the sweep CSV takes (seven numbers, six
 *  commas and the newline). */
#define ISO_SWEEP_CSV_ROW_MAX 232
/** The rows of iso_report_sweep_csv_rows formatted into buf instead of a
 *  stream, for callers that format pieces of a sweep in parallel and write
 *  them in order (`isotune sweep -j`). buf (caller-owned) must hold
 *  n * ISO_SWEEP_CSV_ROW_MAX bytes; no NUL is added. Returns the bytes
 *  written, the same bytes iso_report_sweep_csv_rows writes; 0 when n is 0
 *  or an argument is NULL. Thread-safe: it touches only its arguments. */
size_t iso_report_sweep_csv_format(char *buf, size_t n, const double *hz, const double *E,
                                   const int excited[ISO_NDIR]);
/** iso_report_sweep_json with the frequencies given in Hz (hz, n values,
 *  written as they are; omega is not needed). */
iso_status iso_report_sweep_json_hz(FILE *out, iso_method method, size_t n, const double *hz,
                                    const double *E, const int excited[ISO_NDIR]);
iso_status iso_report_sweep_text(FILE *out, const iso_spec *spec, iso_method method, size_t n,
                                 const double *omega, const double *E, const int excited[ISO_NDIR]);

/** A TR sweep and its figures: r from iso_tr_analyze, n frequencies omega
 *  (rad/s, ascending) and tr the 2n re/im values of iso_tr_sweep. element
 *  names the unit (may be NULL). JSON: the figures of docs/json.md plus
 *  "frequency_hz", "tr", "phase_deg". CSV: frequency_hz,tr,phase_deg. Text:
 *  notches, buckets, resonances within the sweep and its lowest TR (n >= 1). */
iso_status iso_report_tr_json(FILE *out, const char *element, const iso_tr_result *r, size_t n,
                              const double *omega, const double *tr);
iso_status iso_report_tr_csv(FILE *out, size_t n, const double *omega, const double *tr);
/** The same two with the frequency column given in Hz as asked for (the
 *  CLI's grid: `--to 30` ends on 30, not on 2 pi 30 / 2 pi); omega is still
 *  what TR was computed at and what the figures use. */
iso_status iso_report_tr_csv_hz(FILE *out, size_t n, const double *hz, const double *tr);
iso_status iso_report_tr_json_hz(FILE *out, const char *element, const iso_tr_result *r, size_t n,
                                 const double *hz, const double *tr);
iso_status iso_report_tr_text(FILE *out, const iso_spec *spec, const char *element,
                              const iso_tr_result *r, size_t n, const double *omega,
                              const double *tr);

/** `isotune solve` on a bench spec: the rig, its unit as prepared by tr
 *  (iso_tr_setup_bench of the spec's rig), the figures r and the published
 *  figures. JSON adds "name", "bar_mass_kg" (kg), "m3_kg", "k3_n_per_m". */
iso_status iso_report_bench_json(FILE *out, const iso_spec *spec, const iso_tr *tr,
                                 const iso_tr_result *r);
iso_status iso_report_bench_text(FILE *out, const iso_spec *spec, const iso_tr *tr,
                                 const iso_tr_result *r);

/** An optimizer result r of problem p (set up from spec): outcome, reason,
 *  design at the start and at r->x in SI (JSON) or the spec's units (text),
 *  each constraint with value, limit, margin, g, activity and multiplier
 *  (JSON: value and limit in the report unit that its "unit" names, in/mm,
 *  lbf/N, Hz or "" -- not SI), and the natural frequencies, effectivities,
 *  static deflection and isolator weight at the result (docs/json.md lists
 *  every key). The report evaluates p at its start and
 *  at r->x (p's model is then r->x's; the evaluation count grows). */
iso_status iso_report_optimize_json(FILE *out, const iso_spec *spec, iso_problem *p,
                                    const iso_opt_result *r);
iso_status iso_report_optimize_text(FILE *out, const iso_spec *spec, iso_problem *p,
                                    const iso_opt_result *r);
/** A Pareto front (after iso_pareto_finish) as `isotune pareto` prints it.
 *  spec_paths (may be NULL; n_points entries, NULL entries allowed) are the
 *  points' tuned specs. JSON: "isotune_version", "name", "method",
 *  "status" ("complete" or "interrupted"), "objectives", "range"
 *  ("lo_<unit>", "hi_<unit>" SI, "from"), "anchors",
 *  "replaced_constraint" (null if none), "kept_constraints" (the other
 *  constraints on B, in force, the first 4 names; [] if none), "reference_point", "hypervolume"
 *  (SI product, "hypervolume_units"), "knee" (null if none), the counts
 *  "n_points", "n_front", "n_duplicates", "n_not_feasible", "n_repaired",
 *  "repair_runs", "evaluations", and "points", each with "index", "status",
 *  "limit_<unit>" (SI), "on_front", "duplicate", the two values under
 *  solve's keys, "g_limit", "repaired", "repaired_from", "chain_result",
 *  "evaluations", "design" (SI, unit in each key) and "spec". No timings:
 *  the document is the same for any process count.
 *  CSV: one row per point, SI, units in the column names, shortest
 *  round-trip numbers (docs/output.md), empty where a value does not exist. Text: a table in the spec's
 *  units (deflections in in or mm, weights in lb or N). */
iso_status iso_report_pareto_json(FILE *out, const iso_spec *spec, iso_pareto *pa, const char *const *spec_paths);
iso_status iso_report_pareto_csv(FILE *out, iso_pareto *pa, const char *const *spec_paths);
iso_status iso_report_pareto_text(FILE *out, const iso_spec *spec, iso_pareto *pa, const char *const *spec_paths);
/** `isotune transient`: the run's settings and figures, one entry per
 *  element (with its travel check against allowed_travel_m, m, 0: none:
 *  "static_1g_m", "envelope_2g_m", "gust_plus_3g_m", "gust_minus_0_5g_m",
 *  "required_m", "allowed_m", "margin_m", "status") and the histories (JSON,
 *  SI, the unit in each key; docs/transient.md lists every key); text in the
 *  spec's units;
 *  CSV: the history (time_s, pitch_deg, one <name>_m column per element in
 *  the retained model). ISO_ERR_INVALID without histories for CSV. */
iso_status iso_report_transient_json(FILE *out, const iso_spec *spec, const iso_model *model,
                                     const iso_transient_settings *s,
                                     const iso_transient_result *r, double allowed_travel_m);
iso_status iso_report_transient_text(FILE *out, const iso_spec *spec, const iso_model *model,
                                     const iso_transient_settings *s,
                                     const iso_transient_result *r, double allowed_travel_m);
iso_status iso_report_transient_csv(FILE *out, const iso_model *model,
                                    const iso_transient_result *r);

/** `isotune damping`: the damping trade's settings s and points p[0..n)
 *  (JSON in SI, the unit in each key: "settings" with "damping", "applied_to",
 *  "absorbers", "direction", "effectivity_frequency_hz", "from_hz", "to_hz",
 *  "points", "log"; "points", each with "loss_factor" or "c_n_s_per_m",
 *  "effectivity_at_frequency" (the cap 1e12 at an exact notch), "notch",
 *  "min_effectivity", "min_hz", "resonance_peaks"; CSV one row per value,
 *  inf at an exact notch; text a table). */
iso_status iso_report_damping_json(FILE *out, const iso_spec *spec, const iso_case *c,
                                   const iso_damping_settings *s, size_t n,
                                   const iso_damping_point *p);
iso_status iso_report_damping_csv(FILE *out, const iso_damping_settings *s, size_t n,
                                  const iso_damping_point *p);
iso_status iso_report_damping_text(FILE *out, const iso_spec *spec, const iso_case *c,
                                   const iso_damping_settings *s, size_t n,
                                   const iso_damping_point *p);

/** YAML comment lines ("# ...") recording how a tuned spec was made: isotune
 *  version, outcome, algorithm, objective (SI and scaled), max violation,
 *  evaluations, seconds and the optimizer's reason. Written before
 *  iso_problem_write_spec's output in a tuned spec. Evaluates p at r->x. */
iso_status iso_report_optimize_header(FILE *out, iso_problem *p, const iso_opt_result *r);

/* ------------------------------------------------------------------------ */
/* Ground resonance: the damped Coleman eigenproblem (N >= 3) or Floquet's  */
/* monodromy of individual blades (N = 2) (docs/resonance.md)               */
/* ------------------------------------------------------------------------ */

typedef struct iso_resonance iso_resonance; /**< ground-resonance analyser */

/** One landing-gear point on the lower body: a ground spring and damper in
 *  each datum direction x, y, z (N/m, N s/m, >= 0). */
typedef struct {
    double point[3]; /**< m, datum frame */
    double k[3];     /**< N/m */
    double c[3];     /**< N s/m */
} iso_gear;

/** The rotor's lag inputs and the gear: what the Coleman analysis adds to a
 *  model. Blades per blade: first moment S = blade_mass cg_from_hinge,
 *  inertia I about the lag hinge, lag spring and damper at the hinge. */
typedef struct {
    int blades;            /**< N_b >= 2 (2: Floquet; 1 is refused) */
    double blade_mass;     /**< m_b, kg, > 0 */
    double hinge_offset;   /**< e, m, >= 0 */
    double cg_from_hinge;  /**< b, m, > 0 */
    double inertia;        /**< I, kg m^2, about the lag hinge, >= m_b b^2 */
    double lag_stiffness;  /**< K_zeta, N m/rad, >= 0 */
    double lag_damping;    /**< C_zeta, N m s/rad, >= 0 */
    size_t n_gear;         /**< 0: free-free (in flight) */
    const iso_gear *gear;  /**< copied by iso_resonance_setup */
} iso_resonance_def;

/** How the rotor enters: the cyclic (Coleman) coordinates, constant
 *  coefficients, N >= 3; or N individual blades in the rotating frame,
 *  periodic coefficients, solved by Floquet's monodromy over one revolution
 *  (any N >= 2). AUTO: Coleman for N >= 3, Floquet for N = 2. */
typedef enum {
    ISO_RESONANCE_AUTO = 0,
    ISO_RESONANCE_COLEMAN = 1,
    ISO_RESONANCE_FLOQUET = 2
} iso_resonance_method;

typedef struct {
    /** Rotor speeds of the sweep, as fractions of the operating speed:
     *  default 0.3 to 1.5, points (>= 2) default 241, evenly spaced. */
    double from, to;
    size_t points;
    /** An eigenvalue with |lambda| <= zero_tol max|lambda| is a rigid-body
     *  mode (lambda = 0) and is left out; default 1e-7. */
    double zero_tol;
    /** Unstable: Re lambda > growth_tol |lambda|; default 1e-9. */
    double growth_tol;
    /** Edges of unstable ranges by bisection to edge_tol times the operating
     *  speed; default 1e-7. */
    double edge_tol;
    /** > 0: the isolators' loss factors enter as viscous K_I / eta_omega
     *  (eta_omega in rad/s); 0 (default): they are left out, which can only
     *  lower the damping (conservative). */
    double eta_omega;
    /** A mode is a regressing-lag mode when 0 < Im lambda < max(Omega,
     *  w_zeta) (w_zeta = nu Omega, the rotating lag frequency at that speed)
     *  and its lag coordinates hold at least lag_share of its kinetic norm;
     *  default 0.2. None: lag_zeta is NaN. */
    double lag_share;
    /** iso_resonance_method; default AUTO */
    int method;
    /** Floquet: fixed steps per revolution of the monodromy matrix's
     *  integrator (4th-order Magnus at the 2 Gauss-Legendre nodes, each step a
     *  matrix exponential: exact for constant coefficients; rounded up to a
     *  multiple of N_b, as only 1/N_b of a revolution is integrated); 16 to
     *  1e6, default 256 */
    size_t floquet_steps;
} iso_resonance_settings;

void iso_resonance_settings_default(iso_resonance_settings *s);
/** ISO_OK or ISO_ERR_INVALID with the bad field named in msg (may be NULL). */
iso_status iso_resonance_settings_validate(const iso_resonance_settings *s, char *msg, size_t ms);

/** New analyser; NULL only when out of memory. */
iso_resonance *iso_resonance_create(void);
void iso_resonance_destroy(iso_resonance *r);
const char *iso_resonance_message(const iso_resonance *r);

/**
 * Set up the coupled (structure + cyclic lag) system of a built model m:
 * M, C, K of the model plus the gear's ground springs and dampers on the
 * lower body, the hub's in-plane rows, and the rotor def. Allocates once;
 * iso_resonance_eigen and iso_resonance_sweep then allocate nothing per
 * speed. N_b >= 3: the cyclic (Coleman) system; N_b = 2 (or the setting
 * method FLOQUET): N_b individual blades, Floquet. Errors: ISO_ERR_INVALID
 * (arguments, N_b < 2, N_b < 3 with method COLEMAN, blade out of range,
 * settings), ISO_ERR_SINGULAR (the coupled mass matrix is not positive
 * definite: the blades' N m_b must be in the upper body), ISO_ERR_NOMEM.
 */
iso_status iso_resonance_setup(iso_resonance *r, const iso_model *m, const iso_resonance_def *def,
                               const iso_resonance_settings *s);
/**
 * The same for a structure given as matrices: n DOF, M, C, K (n x n,
 * column-major, M symmetric positive definite), G_h (2 x n, row-major: the
 * hub's x and y displacement rows), n from 1 to 5000. def's gear is
 * ignored. No loss factors.
 */
iso_status iso_resonance_setup_system(iso_resonance *r, size_t n, const double *M,
                                      const double *C, const double *K, const double *Gh,
                                      const iso_resonance_def *def,
                                      const iso_resonance_settings *s);
/** The size of the coupled system: n + 2 (Coleman), n + N_b (Floquet); 0
 *  before a setup. The eigenvalue count is twice that. */
size_t iso_resonance_size(const iso_resonance *r);
/** 1 when the setup chose Floquet (individual blades), 0 for Coleman. */
int iso_resonance_is_floquet(const iso_resonance *r);

/** One rotor speed's eigen-summary. */
typedef struct {
    double omega;          /**< rotor speed, rad/s */
    double max_re;         /**< max Re lambda over the non-rigid modes, 1/s */
    double max_re_im;      /**< |Im lambda| of that mode, rad/s (Floquet:
                                the principal value, in [0, Omega/2], rotating
                                frame, defined only modulo Omega) */
    int unstable;          /**< some mode has Re lambda > growth_tol |lambda| */
    double lag_zeta;       /**< least damping ratio -Re/|lambda| of the
                                regressing-lag modes (NaN if none; always NaN
                                for Floquet, see docs/resonance.md) */
    double lag_freq;       /**< Im lambda of that mode, rad/s */
    double lag_share;      /**< its lag share */
    size_t n_rigid;        /**< eigenvalues left out as rigid */
    /** In a sweep's points: how many modes iso_resonance_result.modes holds
     *  for this speed (0 from iso_resonance_eigen) */
    size_t n_modes;
} iso_resonance_point;

/** One mode at a rotor speed (fixed frame): one entry per conjugate pair
 *  (the eigenvalue of positive imaginary part) and one per real root; the
 *  rigid-body eigenvalues (zero_tol) are left out. Floquet: one entry per
 *  Floquet exponent lambda = ln(mu) / T of Im lambda >= 0 (principal
 *  logarithm: Im lambda in [0, Omega/2], rotating frame, defined modulo
 *  Omega), zeta and lag_share NaN. */
typedef struct {
    double freq;      /**< Im lambda, rad/s, >= 0 (0: a real root) */
    double re;        /**< Re lambda, 1/s (> 0: growing) */
    double zeta;      /**< damping ratio -Re lambda / |lambda| (Floquet: NaN) */
    double lag_share; /**< the cyclic lag coordinates' share of its kinetic norm (Floquet: NaN) */
} iso_resonance_mode;

/**
 * Eigenvalues at rotor speed omega (rad/s, > 0): lambda_re, lambda_im (each
 * 2 iso_resonance_size(r), may be NULL) and the summary pt (may be NULL).
 * LAPACK dgeev's steps on the first-order form (Coleman), or on the
 * monodromy matrix, whose eigenvalues mu give the Floquet exponents
 * lambda = ln(mu) / T, T = 2 pi / omega, Im lambda the principal value in
 * (-omega/2, omega/2]. Errors: ISO_ERR_INVALID, ISO_ERR_LAPACK,
 * ISO_ERR_SINGULAR (Floquet: the mass matrix at some azimuth).
 */
iso_status iso_resonance_eigen(iso_resonance *r, double omega, double *lambda_re,
                               double *lambda_im, iso_resonance_point *pt);
/**
 * The same, with every mode at omega into modes (cap >= 2
 * iso_resonance_size(r), the eigenvalue count; else ISO_ERR_INVALID), ascending by frequency (then by
 * Re lambda), their number in *n_modes (may be NULL) and in pt->n_modes.
 * Allocates nothing.
 */
iso_status iso_resonance_modes(iso_resonance *r, double omega, iso_resonance_mode *modes, size_t cap,
                               size_t *n_modes, iso_resonance_point *pt);

#define ISO_RESONANCE_MAX_RANGES 16

/** A rotor-speed sweep: points, unstable ranges, the operating range. */
typedef struct {
    size_t n_points;
    /** n_points, ascending omega: the sweep's evenly spaced speeds and the
     *  operating range's speeds (41, or the operating speed) inside it */
    iso_resonance_point *points;
    /** Every mode at each of the points: point i's points[i].n_modes modes
     *  start at modes + i * mode_stride (iso_resonance_modes' order) */
    iso_resonance_mode *modes;
    size_t mode_stride;
    size_t n_ranges;                  /**< unstable ranges (at most MAX) */
    int ranges_truncated;             /**< more ranges than kept */
    double range_lo[ISO_RESONANCE_MAX_RANGES], range_hi[ISO_RESONANCE_MAX_RANGES]; /**< rad/s */
    /** 1: the edge is the sweep's end (unstable there), not a found edge */
    int range_lo_open[ISO_RESONANCE_MAX_RANGES], range_hi_open[ISO_RESONANCE_MAX_RANGES];
    double range_peak[ISO_RESONANCE_MAX_RANGES];     /**< max Re lambda in it, 1/s */
    double range_peak_omega[ISO_RESONANCE_MAX_RANGES]; /**< where, rad/s */
    double operating_omega;           /**< rad/s */
    double operating_lo, operating_hi; /**< the operating range, rad/s */
    int unstable_in_operating;        /**< a range meets the operating range,
                                           or an operating speed is unstable */
    /** The least regressing-lag damping ratio over the operating range and
     *  where (rad/s), with its mode's frequency (rad/s); NaN if none (always
     *  for Floquet). */
    double operating_lag_zeta, operating_lag_zeta_omega, operating_lag_freq;
    /** The largest max Re lambda over the operating range (1/s: minus the
     *  least decay rate) and where (rad/s): both methods */
    double operating_max_re, operating_max_re_omega;
    int floquet;                      /**< 1: Floquet (individual blades) */
    size_t floquet_steps;             /**< the setting used (Floquet) */
    /** The nearest unstable range's distance from the operating range,
     *  rad/s (0 when they meet; INFINITY when there is none), and that
     *  range's index (-1: none, or a range past the ISO_RESONANCE_MAX_RANGES
     *  listed, which the margin also covers). */
    double margin_omega;
    long margin_range;
    /** 1: that range's edge toward the operating range is the sweep's end
     *  (an operating range outside the sweep), so margin_omega is only an
     *  upper bound: the range may reach nearer outside the sweep */
    int margin_upper_bound;
    double lag_nu;                    /**< nu at the operating speed (per rev) */
    int ground;                       /**< landing gear given */
    double eta_omega;                 /**< the setting used (see settings) */
} iso_resonance_result;

/** Sweep the rotor speed over [from, to] x c->rotor_omega, find the
 *  unstable ranges' edges by bisection and the operating range's figures
 *  (c->speed_range, else the operating speed). out is overwritten; free it
 *  with iso_resonance_result_free (also after a failure). */
iso_status iso_resonance_sweep(iso_resonance *r, const iso_case *c, iso_resonance_result *out);
void iso_resonance_result_free(iso_resonance_result *out);

/** The spec's ground-resonance inputs: rotor.blade (with lag_stiffness,
 *  lag_damper) and landing_gear (docs/spec.md). present = 0 without
 *  rotor.blade; NULL only for a NULL spec. */
typedef struct {
    int present;           /**< rotor.blade given */
    iso_resonance_def def; /**< SI; gear owned by the spec */
    int damper_given;      /**< rotor.blade.lag_damper written */
    int stiffness_given;   /**< rotor.blade.lag_stiffness written */
} iso_spec_resonance;
const iso_spec_resonance *iso_spec_resonance_section(const iso_spec *spec);

/** `isotune resonance`: the sweep r of spec's model (JSON in SI, the unit in
 *  each key, docs/json.md; text in the spec's units). */
iso_status iso_report_resonance_json(FILE *out, const iso_spec *spec, const iso_resonance_def *def,
                                     const iso_resonance_settings *s,
                                     const iso_resonance_result *r);
iso_status iso_report_resonance_text(FILE *out, const iso_spec *spec, const iso_resonance_def *def,
                                     const iso_resonance_settings *s,
                                     const iso_resonance_result *r);

#ifdef __cplusplus
}
#endif
#endif /* ISOTUNE_H */
