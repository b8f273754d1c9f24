/* Private: the iso_problem struct, shared by problem.c (generic face),
 * spec_write.c (the tuned-spec writer, through iso_design_view),
 * objective.c (spec problems: physics and exact gradients) and optimize.c. */
#ifndef ISO_PROBLEM_H
#define ISO_PROBLEM_H

#include "design.h"
#include "internal.h"

enum { PROBLEM_NONE = 0, PROBLEM_CALLBACK, PROBLEM_SPEC };

typedef struct iso_objective iso_objective; /* objective.c */

struct iso_problem {
    char msg[ISO_MSG_MAX];
    int mode;
    size_t n, m;
    double *lo, *hi, *x0;    /* scaled */
    char (*vname)[64];
    char (*cname)[96];
    iso_problem_fn fn;       /* PROBLEM_CALLBACK */
    void *user;
    size_t evals;
    iso_objective *obj;      /* PROBLEM_SPEC */
};

iso_status iso_problem_alloc(iso_problem *p, size_t n, size_t m);
/* Free everything of a set-up problem (back to PROBLEM_NONE). */
void iso_problem_clear(iso_problem *p);

/* objective.c */
void iso_objective_clear(iso_problem *p);
iso_status iso_objective_eval(iso_problem *p, const double *x, double *f, double *grad, double *g,
                              double *jac);
double iso_objective_var_value(const iso_problem *p, size_t k, double xk);
const char *iso_objective_var_unit(const iso_problem *p, size_t k);
/* A spec problem's design after an evaluation, for the tuned-spec writer
 * (spec_write.c). Pointers into the problem: valid until the next call. */
typedef struct {
    const iso_spec *spec;
    const iso_case *cas;
    const design_desc *d;
    size_t nv, ne;
    const double *v;            /* nv SI values of the variables */
    const iso_model_def *def;   /* the model definition, designed elements */
    const iso_element *el;      /* ne, as designed (tune targets, not derived masses) */
    const iso_model *model;     /* built for the design (aircraft problems) */
    int bench_mode;
    const iso_bench_def *bench; /* the rig (bench problems) */
} iso_design_view;
void iso_objective_view(const iso_problem *p, iso_design_view *v);
/* The size of the scaled objective, sum_t |w_t| (each term is O(1) in its
 * scaled form: 1 at the start for weights, ln E for effectivities): the
 * KKT check's unit for the objective's gradient. 1 for callback problems. */
double iso_objective_size(const iso_problem *p);
/* The objective terms with a non-zero weight (0 for callback problems). */
size_t iso_objective_active_terms(const iso_problem *p);
/* Constraint i's L dg_i/dL_i at g_i = g (iso_quantity_dg_dlnlimit); NAN
 * without a limit (callback problems, the dual-bar reachability). */
double iso_problem_constraint_dg_dlnlimit(const iso_problem *p, size_t i, double g);
/* After an evaluation: objective term t's value in SI (sense x quantity);
 * for a worst-case term over conditions the true worst, not its soft-max.
 * ISO_ERR_INVALID for bench and callback problems. */
iso_status iso_objective_term_worst(iso_problem *p, size_t t, double *value);
/* 1 when objective term t is a worst case over several operating conditions
 * (the soft-max of over_conditions), 0 otherwise (bench and callback
 * problems included). */
int iso_objective_term_softmax(const iso_problem *p, size_t t);
/* After an evaluation: the largest value (SI) and g over the scalars of the
 * constraint item that scalar s belongs to (its operating conditions), and
 * their count; ISO_ERR_INVALID for bench and callback problems. */
iso_status iso_objective_constraint_item_worst(iso_problem *p, size_t s, double *value, double *gmax,
                                               size_t *count);
/* The check's transient settings: *ts, or (NULL) the defaults with
 * ISO_OPT_TRAVEL_STEPS steps per period (optimize's and pareto's rule). */
void iso_objective_travel_settings(const iso_transient_settings *ts, iso_transient_settings *s);
/* Each travel constraint scalar at x by time integration (objective.c;
 * iso_opt_result_travel): rows up to cap, *n_rows the count of travel
 * scalars (0 for bench and callback problems); ts as above. Evaluates p at
 * x. */
iso_status iso_objective_travel_verify(iso_problem *p, const double *x, const iso_transient_settings *ts, double tol,
                                       iso_opt_travel *rows, size_t cap, size_t *n_rows);
/* The travel calibration (iso_optimize_travel): travel scalar s's value is
 * kappa (>= 1, finite) x its envelope from the next evaluation on
 * (ISO_ERR_INVALID for another quantity or a bad kappa); _kappa reads it
 * (1 when none was set). */
iso_status iso_objective_travel_calibrate(iso_problem *p, size_t s, double kappa);
double iso_objective_travel_kappa(const iso_problem *p, size_t s);
void iso_objective_constraint_report(const iso_problem *p, size_t i, const double *g,
                                     double *value, double *limit, int *is_lower);

#endif
