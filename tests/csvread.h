/* A small CSV reader for the reference tables (RFC 4180 quoting). */
#ifndef ISO_CSVREAD_H
#define ISO_CSVREAD_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define CSV_MAX_FIELDS 40
#define CSV_FIELD_MAX 512

typedef struct {
    int n;
    char f[CSV_MAX_FIELDS][CSV_FIELD_MAX];
} csv_row;

/* Read one record; returns 0 at end of file. */
static int csv_next(FILE *fp, csv_row *r)
{
    int c, q = 0, k = 0;
    r->n = 0;
    c = fgetc(fp);
    if (c == EOF) return 0;
    char *cur = r->f[0];
    for (;; c = fgetc(fp)) {
        if (c == EOF) break;
        if (q) {
            if (c == '"') {
                int d = fgetc(fp);
                if (d == '"') {
                    if (k < CSV_FIELD_MAX - 1) cur[k++] = '"';
                    continue;
                }
                q = 0;
                c = d;
            } else {
                if (k < CSV_FIELD_MAX - 1) cur[k++] = (char)c;
                continue;
            }
        }
        if (c == '"') {
            q = 1;
            continue;
        }
        if (c == ',' || c == '\n' || c == EOF) {
            cur[k] = 0;
            if (r->n < CSV_MAX_FIELDS - 1) r->n++;
            if (c != ',') break;
            cur = r->f[r->n];
            k = 0;
            continue;
        }
        if (c == '\r') continue;
        if (k < CSV_FIELD_MAX - 1) cur[k++] = (char)c;
    }
    if (c == EOF) {
        cur[k] = 0;
        r->n++;
    }
    return 1;
}

/* Column index of name in a header row, or -1. */
static int csv_col(const csv_row *h, const char *name)
{
    for (int i = 0; i < h->n; i++)
        if (strcmp(h->f[i], name) == 0) return i;
    return -1;
}

#endif
