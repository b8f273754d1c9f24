/* isotune optimize: tune a design with NLopt or Ipopt, certified. */
#include "cli.h"
#include "pool.h"
#include "signals.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *alg, *outp;
static int json, out_always;
static long maxev = -1, seed = -1, jobs = 1;
static const cli_opt opts[] = {
    {"--algorithm", CLI_STRING, &alg, 0, 0, 0, NULL, NULL},
    {"--out", CLI_STRING, &outp, 0, 0, 0, NULL, NULL},
    {"--out-always", CLI_FLAG, &out_always, 0, 0, 0, NULL, NULL},
    {"--json", CLI_FLAG, &json, 0, 0, 0, NULL, NULL},
    {"--max-evaluations", CLI_INT, &maxev, 1, 100000000, 0, NULL, NULL},
    {"--seed", CLI_INT, &seed, 0, UINT_MAX, 0, NULL, NULL},
    {"-j", CLI_INT, &jobs, 1, 256, 0, NULL, NULL},
    {"--jobs", CLI_INT, &jobs, 1, 256, 0, NULL, NULL},
};
const cli_command cli_optimize_cmd = {
    "optimize",
    "SPEC [--algorithm ipopt|nlopt:LD_SLSQP|nlopt:LD_MMA|nlopt:LN_COBYLA|\n"
    "             nlopt:GN_ISRES|nlopt:GN_DIRECT_L|nlopt:AUGLAG|nlopt:MLSL|multistart]\n"
    "             [--out TUNED.yaml] [--out-always] [--json] [--max-evaluations N] [--seed N]\n"
    "             [-j N]",
    "tune the design: variables, objective, constraints. --out writes the tuned spec (with\n"
    "      its status in a header comment) only for an optimal or feasible result, unless\n"
    "      --out-always. -j N runs multistart's starts in N worker processes, with the same\n"
    "      result as -j 1 (other algorithms run in one process). SIGINT/SIGTERM stop the run:\n"
    "      the best point so far is printed with status interrupted, exit 130/143 (--out only\n"
    "      with --out-always); a second signal exits at once",
    opts, sizeof opts / sizeof opts[0], 1, 1};

/* Multistart over worker processes. Start k's result depends only on the
 * problem, the settings and k (iso_multistart_run_start), so each child (a
 * fork: it has the parent's problem) runs one start and writes its result to
 * DIR/k (temporary name, then rename: no partial file is ever read); the
 * parent adds the results in start order, which is what makes -j N equal to
 * -j 1. Starts run in batches of 4 N, and those past the stopping point are
 * discarded. */
typedef struct {
    iso_multistart *ms;
    iso_problem *p;
    const char *dir;
    size_t k0;
} ms_job;

typedef struct {
    int32_t outcome, unconfirmed, infeasible, status;
    double f, max_violation;
    uint64_t evaluations, n, m;
    char reason[sizeof ((iso_opt_result *)0)->reason];
} ms_record;

static void ms_path(char *b, size_t size, const char *dir, size_t k, int tmp)
{
    int w = snprintf(b, size, "%s/%zu%s", dir, k, tmp ? ".tmp" : "");
    if (w < 0 || (size_t)w >= size) b[0] = 0; /* then fopen fails: a located error */
}

static int ms_task(size_t t, void *user)
{
    ms_job *j = user;
    size_t k = j->k0 + t;
    /* The pool forwards a stop as SIGTERM: the start stops at its next
     * evaluation and its (interrupted) result is still written. */
    cli_signals_begin(CLI_SIG_TASK);
    iso_opt_result r;
    ms_record h;
    memset(&h, 0, sizeof h);
    iso_status st = iso_multistart_run_start(j->ms, j->p, k, &r, h.reason, sizeof h.reason);
    h.status = (int32_t)st;
    if (st == ISO_OK) {
        h.outcome = (int32_t)r.outcome;
        h.unconfirmed = (int32_t)r.starts_unconfirmed;
        h.infeasible = (int32_t)r.starts_infeasible;
        h.f = r.f;
        h.max_violation = r.max_violation;
        h.evaluations = r.evaluations;
        h.n = r.n;
        h.m = r.m;
        memcpy(h.reason, r.reason, sizeof h.reason);
    }
    char tmp[4096], fin[4096];
    ms_path(tmp, sizeof tmp, j->dir, k, 1);
    ms_path(fin, sizeof fin, j->dir, k, 0);
    FILE *f = fopen(tmp, "wb");
    size_t m1 = r.m ? r.m : 1;
    int ok = f && fwrite(&h, sizeof h, 1, f) == 1;
    if (ok && st == ISO_OK)
        ok = fwrite(r.x, sizeof *r.x, r.n, f) == r.n && fwrite(r.g, sizeof *r.g, m1, f) == m1 &&
             fwrite(r.multipliers, sizeof *r.multipliers, m1, f) == m1;
    if (f && fclose(f) != 0) ok = 0;
    iso_opt_result_free(&r);
    if (!ok || rename(tmp, fin) != 0) return EXIT_OUTPUT;
    return 0;
}

/* Read start k's result into r (owned); ISO_OK, its run's status (message
 * in msg), or ISO_ERR_IO. */
static iso_status ms_read(const char *dir, size_t k, iso_opt_result *r, char *msg, size_t ms)
{
    char path[4096];
    ms_path(path, sizeof path, dir, k, 0);
    memset(r, 0, sizeof *r);
    FILE *f = fopen(path, "rb");
    ms_record h;
    if (!f || fread(&h, sizeof h, 1, f) != 1) {
        snprintf(msg, ms, "cannot read the result of start %zu: %s", k, f ? "short file" : strerror(errno));
        if (f) fclose(f);
        return ISO_ERR_IO;
    }
    h.reason[sizeof h.reason - 1] = 0;
    if (h.status != ISO_OK) {
        fclose(f);
        snprintf(msg, ms, "multistart, start %zu: %.960s", k, h.reason);
        return (iso_status)h.status;
    }
    size_t n = (size_t)h.n, m1 = h.m ? (size_t)h.m : 1;
    r->outcome = (iso_opt_outcome)h.outcome;
    r->starts = 1;
    r->starts_unconfirmed = (size_t)h.unconfirmed;
    r->starts_infeasible = (size_t)h.infeasible;
    r->f = h.f;
    r->max_violation = h.max_violation;
    r->evaluations = (size_t)h.evaluations;
    r->n = n;
    r->m = (size_t)h.m;
    memcpy(r->reason, h.reason, sizeof r->reason);
    r->x = malloc(n * sizeof *r->x);
    r->g = malloc(m1 * sizeof *r->g);
    r->multipliers = malloc(m1 * sizeof *r->multipliers);
    int ok = r->x && r->g && r->multipliers && fread(r->x, sizeof *r->x, n, f) == n &&
             fread(r->g, sizeof *r->g, m1, f) == m1 && fread(r->multipliers, sizeof *r->multipliers, m1, f) == m1;
    fclose(f);
    if (!ok) {
        iso_opt_result_free(r);
        snprintf(msg, ms, "cannot read the result of start %zu", k);
        return ISO_ERR_IO;
    }
    return ISO_OK;
}

static iso_status multistart_jobs(iso_problem *p, const iso_opt_settings *set, iso_opt_result *r, char *msg,
                                  size_t ms)
{
    iso_status st;
    memset(r, 0, sizeof *r);
    iso_multistart *h = iso_multistart_create(p, set, &st, msg, ms);
    if (!h) return st;
    const char *td = getenv("TMPDIR");
    char dir[1024];
    int w = snprintf(dir, sizeof dir, "%s/isotune-multistart.XXXXXX", td && td[0] ? td : "/tmp");
    if (w < 0 || (size_t)w >= sizeof dir || !mkdtemp(dir)) {
        snprintf(msg, ms, "cannot make a temporary directory for -j: %s", strerror(errno));
        iso_multistart_destroy(h);
        return ISO_ERR_IO;
    }
    size_t batch = 4 * (size_t)jobs, total = (size_t)set->multistart_max_starts;
    int *rc = malloc(batch * sizeof *rc);
    ms_job job = {h, p, dir, 0};
    cli_pool_opts po = {(int)jobs, 0, NULL, NULL, 0};
    int stop = rc ? 0 : -1;
    st = rc ? ISO_OK : ISO_ERR_NOMEM;
    if (!rc) snprintf(msg, ms, "out of memory");
    while (stop == 0 && job.k0 < total) {
        size_t nt = total - job.k0 < batch ? total - job.k0 : batch;
        int sig = cli_pool_run(nt, ms_task, &job, &po, rc);
        if (sig) {
            /* A second signal: at once. The first: the starts that finished
             * (in order, up to the first that did not) make the result. */
            if (cli_pool_signals() > 1) _exit(EXIT_SIGNAL + sig);
            cli_signal_note(sig);
        }
        for (size_t t = 0; t < nt; t++) {
            char path[4096];
            if (stop == 0 && sig && rc[t] != 0) stop = 2;
            if (stop == 0) {
                iso_opt_result rk;
                st = rc[t] == 0 ? ms_read(dir, job.k0 + t, &rk, msg, ms) : ISO_ERR_IO;
                if (rc[t] != 0) snprintf(msg, ms, "start %zu: its worker ended with %d", job.k0 + t, rc[t]);
                if (st == ISO_OK) {
                    stop = iso_multistart_add(h, &rk);
                    if (stop < 0) {
                        st = ISO_ERR_NOMEM;
                        snprintf(msg, ms, "out of memory");
                    }
                } else
                    stop = -1;
                iso_opt_result_free(&rk);
            }
            ms_path(path, sizeof path, dir, job.k0 + t, 0);
            unlink(path);
            ms_path(path, sizeof path, dir, job.k0 + t, 1);
            unlink(path);
        }
        if (sig && stop >= 0) stop = stop ? stop : 2;
        job.k0 += nt;
    }
    free(rc);
    rmdir(dir);
    if (stop >= 0) st = iso_multistart_finish(h, p, r, msg, ms);
    if (stop >= 0 && st != ISO_OK && cli_signal_pending()) {
        snprintf(msg, ms, "interrupted (signal %d) before any start finished: no point to report",
                 cli_signal_pending());
        st = ISO_ERR_INVALID;
    }
    iso_multistart_destroy(h);
    return st;
}

/* The tuned spec: how it was made, as YAML comments, then the spec. */
static int write_tuned(iso_problem *p, const iso_opt_result *r)
{
    cli_out out;
    int rc = cli_out_open(&out, "optimize", outp);
    if (rc) return rc;
    iso_status st = iso_report_optimize_header(out.f, p, r);
    if (st == ISO_OK) st = iso_problem_write_spec(p, r->x, out.f);
    if (st != ISO_OK && st != ISO_ERR_IO && st != ISO_ERR_NOMEM) {
        fprintf(stderr, "isotune optimize: cannot write %s: %s\n", outp, iso_problem_message(p));
        cli_out_commit(&out, "optimize", 0);
        return cli_exit_code(st);
    }
    return cli_out_finish(&out, "optimize", st);
}

int cmd_optimize(int argc, char **argv)
{
    const char *path;
    int rc = cli_parse(&cli_optimize_cmd, argc, argv, &path);
    if (rc) return rc < 0 ? EXIT_OK : rc;
    if (out_always && !outp) return cli_usage_error(&cli_optimize_cmd, "--out-always needs --out FILE");
    iso_spec *spec;
    iso_model *model;
    if ((rc = cli_load(path, &spec, &model))) return rc;
    iso_opt_result r;
    memset(&r, 0, sizeof r);
    iso_status st;
    iso_problem *p = cli_problem_setup("optimize", path, spec, &rc);
    if (!p) goto done;
    /* The spec's settings are input (exit 2 if invalid), the command line's
     * overrides are usage (exit 1). */
    iso_opt_settings set;
    char msg[1024];
    iso_spec_optimizer_settings(spec, &set);
    if ((st = iso_opt_settings_validate(&set, msg, sizeof msg)) != ISO_OK) {
        fprintf(stderr, "isotune optimize: %s: optimizer: %s\n", path, msg);
        rc = cli_exit_code(st);
        goto done;
    }
    if (alg) snprintf(set.algorithm, sizeof set.algorithm, "%s", alg);
    if (maxev > 0) set.max_evaluations = (int)maxev;
    if (seed >= 0) set.seed = (unsigned)seed;
    if (isatty(STDERR_FILENO)) set.log = stderr;
    set.interrupt = cli_signals_interrupt;
    if (iso_opt_settings_validate(&set, msg, sizeof msg) != ISO_OK || (alg && strlen(alg) >= sizeof set.algorithm)) {
        rc = cli_usage_error(&cli_optimize_cmd, "%s", alg && strlen(alg) >= sizeof set.algorithm ? "--algorithm: name too long" : msg);
        goto done;
    }
    /* From here SIGINT/SIGTERM stop the optimizer (signals.h); not in a
     * batch case, which dies by the signal and is recomputed. */
    cli_signals_begin(CLI_SIG_TOP);
    /* The travel constraints: checked by time integration at the result,
     * and (one process) calibrated and re-run while one exceeds. */
    int ms_jobs = jobs > 1 && strcmp(set.algorithm, "multistart") == 0;
    if (ms_jobs)
        st = multistart_jobs(p, &set, &r, msg, sizeof msg);
    else
        st = iso_optimize_travel(p, &set, NULL, &r, msg, sizeof msg);
    if (st != ISO_OK) {
        fprintf(stderr, "isotune optimize: %s: %s\n", path, msg);
        rc = cli_signal_pending() ? EXIT_SIGNAL + cli_signal_pending() : cli_exit_code(st);
        goto done;
    }
    int interrupted = r.outcome == ISO_OPT_INTERRUPTED;
    /* The flags of the reported point (bounds, fixed, flat directions);
     * without them the report simply has none. */
    if (r.outcome != ISO_OPT_FAILED) (void)iso_opt_result_flags(p, &set, &r);
    /* The travel constraints' envelope, checked by time integration at a
     * design worth reporting (an estimate where modes of opposite shares
     * meet: a design that meets it can still exceed the limit). */
    int designed = r.outcome == ISO_OPT_OPTIMAL || r.outcome == ISO_OPT_FEASIBLE;
    if (designed && ms_jobs && iso_problem_n_constraints(p)) (void)iso_opt_result_travel(p, &set, NULL, &r);
    if (designed && r.travel_unchecked)
        fprintf(stderr, "isotune optimize: %s: warning: the travel constraints are not checked by time integration: %s\n",
                path, r.travel_unchecked_why);
    cli_out out;
    if ((rc = cli_out_open(&out, "optimize", NULL))) goto done;
    st = json ? iso_report_optimize_json(out.f, spec, p, &r) : iso_report_optimize_text(out.f, spec, p, &r);
    if ((rc = cli_out_finish(&out, "optimize", st))) goto done;
    int ok = r.outcome == ISO_OPT_OPTIMAL || r.outcome == ISO_OPT_FEASIBLE;
    if (outp && (ok || out_always)) {
        if ((rc = write_tuned(p, &r))) goto done;
    } else if (outp) {
        fprintf(stderr, "isotune optimize: %s not written: the result is %s (--out-always writes it anyway)\n",
                outp, iso_opt_outcome_name(r.outcome));
    }
    if (interrupted) {
        fprintf(stderr, "isotune optimize: interrupted by signal %d: the best point so far is reported (%s)\n",
                cli_signal_pending(), r.reason);
        rc = EXIT_SIGNAL + (cli_signal_pending() ? cli_signal_pending() : SIGINT);
    } else {
        rc = cli_outcome_exit(r.outcome, r.reason);
        if (designed && r.travel_exceeds) {
            for (size_t i = 0; i < r.n_travel; i++) {
                const iso_opt_travel *t = &r.travel[i];
                if (!t->exceeds) continue;
                fprintf(stderr,
                        "isotune optimize: %s: %zu of %zu travel figures exceed their limit by time integration "
                        "(first: %s: the time integration is %.4g %% over the limit, %.4g %% above the "
                        "envelope the optimizer met)\n",
                        path, r.travel_exceeds, r.n_travel, iso_problem_constraint_name(p, t->constraint),
                        100 * (t->integrated_m / t->limit_m - 1), 100 * (t->integrated_m / t->envelope_m - 1));
                break;
            }
            rc = EXIT_TRAVEL_EXCEEDS;
        }
    }
done:
    cli_signals_end();
    iso_opt_result_free(&r);
    iso_problem_destroy(p);
    iso_model_destroy(model);
    iso_spec_destroy(spec);
    return rc;
}
