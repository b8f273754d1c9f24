/* A YAML document as a tree of nodes that keep their source marks, built from
 * libyaml's event stream. Aliases point at their anchored node (no copies);
 * every node's "weight" counts its subtree with aliases expanded, so an
 * alias bomb is refused before anything walks it. */
#ifndef ISO_YAMLTREE_H
#define ISO_YAMLTREE_H

#include <stddef.h>

typedef enum { YN_SCALAR, YN_SEQ, YN_MAP } yn_type;

typedef struct ynode {
    yn_type type;
    int line, col;          /* 1-based */
    char *str;              /* scalar text (NUL-terminated) */
    size_t len;
    int plain;              /* scalar was unquoted */
    size_t n;               /* seq: items; map: pairs */
    size_t cap;
    struct ynode **items;   /* seq: n items; map: 2n (key, value) */
    unsigned char *used;    /* map: one flag per pair */
    size_t weight;          /* nodes in the subtree, aliases expanded */
    char *anchor;
    int aliased;            /* an alias (or a merge key) refers to it */
    int *via;               /* per item slot: the ydoc's via record + 1 that put it there, or 0 */
} ynode;

/* How a slot got its node when not written there: an alias (*name at
 * line:col), or a merge key (<<) at line:col, through *name if it named one. */
typedef struct {
    int line, col;
    int merge;
    char name[64];
} yvia;

typedef struct {
    ynode *root;
    ynode **all;            /* every node, for freeing */
    size_t n_all, cap_all;
    yvia *vias;
    size_t n_via, cap_via;
} ydoc;

/* YAML 1.1 merge keys are resolved while parsing: a mapping with "<<: *base"
 * (or "<<: [*a, *b]") gets every pair of the merged mappings whose key it
 * does not have itself, earlier sources first; the "<<" pair goes.
 *
 * Parse text. Returns 0 on success; otherwise 1 (syntax), 2 (structure:
 * empty, several documents, unknown alias, too large) or 3 (out of memory:
 * ours or libyaml's), with msg, *line and *col set. */
int ydoc_parse(ydoc *doc, const char *text, size_t len, size_t max_nodes, char *msg, size_t ms,
               int *line, int *col);
void ydoc_free(ydoc *doc);

/* The via record of item slot `slot` of container n (for a map, 2 i + 1 is
 * pair i's value), or NULL when the node was written there. */
const yvia *ydoc_via(const ydoc *doc, const ynode *n, size_t slot);

/* Map lookup by key (marks the pair used); NULL if absent. */
ynode *ymap_get(ynode *map, const char *key);

#endif
