/* What isotune batch and isotune collect share (src/cli/cmd_collect.c):
 * the files of a batch directory, the case record (.done), the headline
 * figures of each task and the summary rows.
 *
 * A batch directory DIR holds, per case <stem>:
 *   <stem>.json        what `isotune TASK SPEC --json` prints (the command
 *                      exited 0, 8, 10 or 11 (resonance unstable), or
 *                      optimize exited 5/6 with its report)
 *   <stem>.error.json  a failed, timed-out, crashed or interrupted case:
 *                      case (= stem), spec, path, status, exit code, message
 *   <stem>.done        the case record, written last: a case is finished
 *                      iff it exists and its hash matches the spec today
 * and summary.csv over every case. Every file is written atomically (a
 * temporary ".<name>.XXXXXX" in DIR, fsync, rename). */
#ifndef ISO_CLI_BATCH_H
#define ISO_CLI_BATCH_H

#include <stdint.h>
#include <stdio.h>

/* FNV-1a, 64 bits: h = (h ^ byte) * 0x100000001b3, from 0xcbf29ce484222325. */
#define BATCH_FNV_INIT 0xcbf29ce484222325ULL
uint64_t batch_fnv1a(uint64_t h, const void *p, size_t n);
/* The case's hash: the spec file's bytes, then the task and the isotune
 * version (each after a NUL). 0 on success, -1 when the file cannot be read. */
int batch_spec_hash(const char *spec, const char *task, uint64_t *h);

/* The same with the version given (collect checks a record against the
 * version that wrote it, not its own). */
int batch_spec_hash_version(const char *spec, const char *task, const char *version, uint64_t *h);
/* A spec's identity in a batch directory: its absolute path (realpath), or
 * the path as given when it cannot be resolved. */
void batch_spec_id(const char *spec, char *buf, size_t n);

/* A worker's exit code for a case that ended with none of the command's
 * codes, or exited 0, 8 or 10 without a valid JSON report: status
 * "crashed" (a worker's exit status, hence below 126). */
#define BATCH_RC_CRASHED 125

/* The case record DIR/<stem>.done. */
typedef struct {
    uint64_t hash;
    char task[16];
    char status[32];
    int exit_code;
    char spec[4096];    /* as given to batch */
    char path[4096];    /* its identity (batch_spec_id); "" in older records */
    char version[64];
    char message[4096]; /* the command's stderr (8, 10: why), newlines as "; " */
} batch_done;
/* 0 when DIR/<stem>.done exists and parses, else -1. */
int batch_read_done(const char *dir, const char *stem, batch_done *d);
/* DIR/<stem>.error.json when it is case <stem>'s error file (its "case" is
 * <stem>; the result of a case "<stem>.error" from an older isotune is
 * not), as a json_object * (caller puts it), else NULL. */
void *batch_read_error(const char *dir, const char *stem);

/* Status word of a case's exit code (0 "ok", 2 "invalid_input", 5
 * "infeasible", ...; the pool's CLI_TASK_* codes: "pending", "killed",
 * "timeout", "fork_failed"). */
const char *batch_status_name(int rc);

/* One summary row: the case, its spec, task, status, exit code (INT_MIN:
 * none), the result file's name (or NULL) and the error message (or NULL);
 * the figures are read from DIR/<stem>.json. */
typedef struct {
    char *text; /* NULL: no value (null / empty cell) */
    int is_string;
    /* an effectivity at an exact notch: text is the JSON cap (1e12), which
     * the JSON summary keeps and the CSV writes as inf (docs/output.md) */
    int is_notch;
} batch_cell;

typedef struct {
    const char *stem, *spec, *task, *status;
    int exit_code;
    int has_result, has_error;
    char *message;     /* owned: the error message, or NULL */
    batch_cell *cells; /* owned: the figures of tasks_mask, in column order */
    char *own[3];      /* owned: spec, task and status read from the files */
} batch_row;

/* The row of case r->stem as the files in dir give it; summary.csv and
 * collect both use this, so they show a case alike. A record (.done)
 * gives the status and exit code, and only then are the result's figures
 * read: a result without a record is from an unfinished run. A record
 * whose hash is not the spec's today is stale: status "pending", nothing
 * loaded. hash: the spec's hash today, or NULL to hash the spec the record
 * names with the record's task and version (a spec that cannot be read
 * leaves the record trusted). Without a record, the case's own error file
 * (a timeout, a crash, an interrupted case) gives the status. r->spec and
 * r->task are kept when set; r->status is kept when no file tells. Returns
 * 1 when a record or an error file tells the status, else 0. Replaces what
 * was loaded. */
int batch_row_from_dir(const char *dir, batch_row *r, unsigned tasks_mask, const uint64_t *hash);
void batch_row_free(batch_row *r);

/* The CSV header and rows: fixed columns, then the headline figures of
 * every task in tasks_mask (1 solve, 2 optimize, 4 pareto, 8 resonance). */
int batch_task_bit(const char *task);
void batch_csv_header(FILE *f, unsigned tasks_mask);
void batch_csv_row(FILE *f, const batch_row *r, unsigned tasks_mask);
/* The same row as a JSON object (json_object *; NULL when out of memory). */
void *batch_json_row(const batch_row *r, unsigned tasks_mask);

/* The whole file as a NUL-terminated string (malloc'd), NULL if unreadable. */
char *batch_read_text(const char *path);
/* Write text to path atomically (a temporary file renamed over it); with
 * durable, fsynced before the rename and the directory after it. 0 or
 * EXIT_OUTPUT (message printed). */
int batch_write_file(const char *path, const char *text, int durable);

/* Print the CSV (or JSON) over rows to path (NULL: stdout), atomically;
 * durable: fsync before the rename (else only the rename). */
int batch_write_summary(const char *path, const char *cmd, batch_row *rows, size_t n, unsigned tasks_mask,
                        int json, int durable);

#endif
