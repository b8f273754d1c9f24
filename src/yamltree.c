/* YAML event stream -> node tree with marks (see yamltree.h). */
#include "yamltree.h"
#include "internal.h"

#include <stdlib.h>
#include <string.h>
#include <yaml.h>

static ynode *node_new(ydoc *d, yn_type t, const yaml_mark_t *mk)
{
    if (d->n_all == d->cap_all) {
        size_t nc = d->cap_all ? 2 * d->cap_all : 64;
        ynode **na = iso_realloc(d->all, nc * sizeof *na);
        if (!na) return NULL;
        d->all = na;
        d->cap_all = nc;
    }
    ynode *n = iso_calloc(1, sizeof *n);
    if (!n) return NULL;
    n->type = t;
    n->line = (int)mk->line + 1;
    n->col = (int)mk->column + 1;
    n->weight = 1;
    d->all[d->n_all++] = n;
    return n;
}

/* Append child as the next item slot (for maps: key, value, key, ...). The
 * slot count is kept in cap's companion n while building: n counts slots. */
static int push_slot(ynode *parent, ynode *child, int via)
{
    if (parent->n == parent->cap) {
        size_t nc = parent->cap ? 2 * parent->cap : 8;
        ynode **ni = iso_realloc(parent->items, nc * sizeof *ni);
        if (!ni) return 0;
        parent->items = ni;
        int *nv = iso_realloc(parent->via, nc * sizeof *nv);
        if (!nv) return 0;
        parent->via = nv;
        parent->cap = nc;
    }
    parent->via[parent->n] = via;
    parent->items[parent->n++] = child;
    return 1;
}

/* A new via record; its index + 1, or 0 out of memory. */
static int via_new(ydoc *d, int line, int col, int merge, const char *name)
{
    if (d->n_via == d->cap_via) {
        size_t nc = d->cap_via ? 2 * d->cap_via : 16;
        yvia *nv = iso_realloc(d->vias, nc * sizeof *nv);
        if (!nv) return 0;
        d->vias = nv;
        d->cap_via = nc;
    }
    yvia *v = &d->vias[d->n_via++];
    v->line = line;
    v->col = col;
    v->merge = merge;
    iso_fmt(v->name, sizeof v->name, "%s", name ? name : "");
    return (int)d->n_via;
}

const yvia *ydoc_via(const ydoc *doc, const ynode *n, size_t slot)
{
    if (!doc || !n || n->type == YN_SCALAR || !n->via) return NULL;
    size_t ns = n->type == YN_MAP ? 2 * n->n : n->n;
    if (slot >= ns || n->via[slot] <= 0 || (size_t)n->via[slot] > doc->n_via) return NULL;
    return &doc->vias[n->via[slot] - 1];
}

static char *dupstr(const char *s, size_t len)
{
    char *r = iso_malloc(len + 1);
    if (!r) return NULL;
    memcpy(r, s, len);
    r[len] = 0;
    return r;
}

#define MAX_DEPTH 256

static int has_key(ynode **slots, size_t nslots, const char *key)
{
    for (size_t i = 0; i < nslots; i += 2)
        if (slots[i]->type == YN_SCALAR && strcmp(slots[i]->str, key) == 0) return 1;
    return 0;
}

static int is_merge_key(const ynode *k) { return k->type == YN_SCALAR && k->plain && strcmp(k->str, "<<") == 0; }

/* Resolve the merge keys of map m (its n still counts slots, its sources
 * are complete: their n counts pairs). Returns 0, 2 (an error at *bad: not
 * a mapping or a list of mappings), 3 (out of memory) or 4 (too large). */
static int merge_map(ydoc *d, ynode *m, const ynode **bad, const char **bad_what)
{
    size_t nm = 0;
    for (size_t i = 0; i + 1 < m->n; i += 2) nm += is_merge_key(m->items[i]);
    if (!nm) return 0;
    size_t extra = 0;
    for (size_t i = 0; i + 1 < m->n; i += 2) {
        if (!is_merge_key(m->items[i])) continue;
        ynode *v = m->items[i + 1];
        /* An error is put at the "<<" key, where the merge is written (the
         * value may be an alias of a node far away); *bad_what says what
         * was found. */
        if (v->type == YN_MAP) extra += v->n;
        else if (v->type == YN_SEQ) {
            for (size_t k = 0; k < v->n; k++) {
                if (v->items[k]->type != YN_MAP) {
                    *bad = m->items[i];
                    *bad_what = v->items[k]->type == YN_SCALAR ? "a list with a scalar in it" : "a list with a list in it";
                    return 2;
                }
                extra += v->items[k]->n;
            }
        } else {
            *bad = m->items[i];
            *bad_what = "a scalar";
            return 2;
        }
    }
    /* Each merged key is looked up among the pairs so far: bound the work
     * (a spec's mappings have tens of keys). */
    if ((double)extra * (double)(m->n / 2 + extra) > 1e8) {
        *bad = m;
        return 4;
    }
    size_t cap = m->n + 2 * extra + 1;
    ynode **out = iso_malloc(cap * sizeof *out);
    int *ov = iso_malloc(cap * sizeof *ov);
    if (!out || !ov) {
        free(out);
        free(ov);
        return 3;
    }
    size_t o = 0;
    for (size_t i = 0; i + 1 < m->n; i += 2)
        if (!is_merge_key(m->items[i])) {
            ov[o] = m->via[i];
            out[o++] = m->items[i];
            ov[o] = m->via[i + 1];
            out[o++] = m->items[i + 1];
        }
    for (size_t i = 0; i + 1 < m->n; i += 2) {
        if (!is_merge_key(m->items[i])) continue;
        ynode *v = m->items[i + 1];
        size_t ns = v->type == YN_MAP ? 1 : v->n;
        for (size_t k = 0; k < ns; k++) {
            ynode *src = v->type == YN_MAP ? v : v->items[k];
            src->aliased = 1;
            /* Where the merged pairs came from: the alias (*base) that names
             * the source, else the merge key itself. */
            const yvia *a = ydoc_via(d, v->type == YN_MAP ? m : v, v->type == YN_MAP ? i + 1 : k);
            int rec = a ? via_new(d, a->line, a->col, 1, a->name)
                        : via_new(d, m->items[i]->line, m->items[i]->col, 1, NULL);
            if (!rec) {
                free(out);
                free(ov);
                return 3;
            }
            for (size_t j = 0; j < src->n; j++) {
                ynode *key = src->items[2 * j];
                if (key->type == YN_SCALAR && has_key(out, o, key->str)) continue;
                ov[o] = rec;
                out[o++] = key;
                ov[o] = rec;
                out[o++] = src->items[2 * j + 1];
            }
        }
    }
    free(m->items);
    free(m->via);
    m->items = out;
    m->via = ov;
    m->n = o;
    m->cap = cap;
    return 0;
}

/* Is there, within the five lines before line `before` (0-based), a line with
 * an odd number of double quotes outside comments? Sets *line, *col (1-based)
 * to its last quote. */
static int unclosed_quote_before(const char *text, size_t len, size_t before, int *line, int *col)
{
    size_t ln = 0, i = 0;
    int found = 0;
    while (i < len && ln <= before) {
        size_t start = i;
        int quotes = 0, last = -1, in_single = 0;
        for (; i < len && text[i] != '\n'; i++) {
            char ch = text[i];
            if (ch == '#' && !(quotes & 1) && !in_single && (i == start || text[i - 1] == ' ')) {
                while (i < len && text[i] != '\n') i++;
                break;
            }
            if (ch == '\'' && !(quotes & 1)) in_single = !in_single;
            if (ch == '"' && !in_single && (i == start || text[i - 1] != '\\')) {
                quotes++;
                last = (int)(i - start);
            }
        }
        if (ln < before && ln + 5 >= before && (quotes & 1)) {
            *line = (int)ln + 1;
            *col = last + 1;
            found = 1;
        }
        i++;
        ln++;
    }
    return found;
}

int ydoc_parse(ydoc *doc, const char *text, size_t len, size_t max_nodes, char *msg, size_t ms,
               int *line, int *col)
{
    memset(doc, 0, sizeof *doc);
    *line = *col = 0;
    yaml_parser_t p;
    if (!yaml_parser_initialize(&p)) {
        iso_fmt(msg, ms, "out of memory");
        return 3;
    }
    yaml_parser_set_input_string(&p, (const unsigned char *)text, len);
    ynode *stack[MAX_DEPTH];
    int depth = 0, ndocs = 0, rc = 0, done = 0;
    /* Anchors: (name, node) pairs, registered when the node is complete so an
     * alias can never point into its own unfinished subtree (no cycles). */
    struct anc {
        char *name;
        ynode *node;
    } *anchors = NULL;
    size_t n_anc = 0, cap_anc = 0;
    size_t total = 0;

    while (!done) {
        yaml_event_t ev;
        if (!yaml_parser_parse(&p, &ev)) {
            if (p.error == YAML_MEMORY_ERROR) {
                rc = 3;
                break;
            }
            int pl = (int)p.problem_mark.line + 1, pc = (int)p.problem_mark.column + 1;
            const char *prob = p.problem ? p.problem : "malformed YAML";
            size_t at = p.problem_mark.index;
            if (p.error == YAML_READER_ERROR) {
                /* The reader (encoding, control bytes) reports a byte offset and
                 * leaves the mark at 1:1: locate the byte in the text. */
                at = p.problem_offset < len ? p.problem_offset : len;
                pl = 1;
                pc = 1;
                for (size_t i = 0; i < at; i++) {
                    if (text[i] == '\n') {
                        pl++;
                        pc = 1;
                    } else if (((unsigned char)text[i] & 0xC0) != 0x80)
                        pc++; /* columns count characters, not UTF-8 continuation bytes */
                }
            }
            *line = pl;
            *col = pc;
            if (p.error == YAML_READER_ERROR) {
                iso_fmt(msg, ms, "YAML syntax error: %s (byte 0x%02x); a spec is UTF-8 text", prob,
                        (unsigned)(p.problem_value & 0xff));
            } else if (at < len && text[at] == '\t') {
                iso_fmt(msg, ms, "YAML syntax error: a tab character; YAML indents with spaces only");
            } else if (p.context && (strstr(p.context, "flow") || strstr(p.context, "quoted")) &&
                       p.context_mark.line < p.problem_mark.line) {
                /* An unclosed bracket or quote: point where it opened, which is what
                 * the writer has to fix; the scanner only notices lines later. */
                *line = (int)p.context_mark.line + 1;
                *col = (int)p.context_mark.column + 1;
                iso_fmt(msg, ms, "YAML syntax error: %s here is never closed (%s; noticed at %d:%d)",
                        strstr(p.context, "quoted") ? "the quote" : "the bracket", prob, pl, pc);
            } else if (unclosed_quote_before(text, len, p.problem_mark.line, line, col)) {
                /* A double-quoted scalar may span lines, so libyaml only trips
                 * over what follows the missing quote. */
                iso_fmt(msg, ms, "YAML syntax error: this quote is never closed on its line (%s; "
                        "noticed at %d:%d)", prob, pl, pc);
            } else {
                iso_fmt(msg, ms, "YAML syntax error: %s%s%s", prob, p.context ? " " : "",
                        p.context ? p.context : "");
            }
            rc = 1;
            break;
        }
        ynode *made = NULL;    /* a finished node to attach to the parent */
        int alias_via = 0;     /* its via record + 1 when an alias put it here */
        const char *anchor = NULL;
        switch (ev.type) {
        case YAML_STREAM_END_EVENT:
            done = 1;
            break;
        case YAML_DOCUMENT_START_EVENT:
            if (++ndocs > 1) {
                *line = (int)ev.start_mark.line + 1;
                *col = (int)ev.start_mark.column + 1;
                iso_fmt(msg, ms, "a spec is one YAML document; found a second one");
                rc = 2;
            }
            break;
        case YAML_SCALAR_EVENT: {
            made = node_new(doc, YN_SCALAR, &ev.start_mark);
            if (!made || !(made->str = dupstr((const char *)ev.data.scalar.value,
                                              ev.data.scalar.length))) {
                rc = 3;
                break;
            }
            made->len = ev.data.scalar.length;
            made->plain = ev.data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
            /* A block scalar (| or >) keeps its final line break: "27\n" is
             * no number, and a name or a value never means one. */
            if (ev.data.scalar.style == YAML_LITERAL_SCALAR_STYLE || ev.data.scalar.style == YAML_FOLDED_SCALAR_STYLE)
                while (made->len && (made->str[made->len - 1] == '\n' || made->str[made->len - 1] == '\r'))
                    made->str[--made->len] = 0;
            anchor = (const char *)ev.data.scalar.anchor;
            break;
        }
        case YAML_SEQUENCE_START_EVENT:
        case YAML_MAPPING_START_EVENT: {
            if (depth >= MAX_DEPTH) {
                *line = (int)ev.start_mark.line + 1;
                *col = (int)ev.start_mark.column + 1;
                iso_fmt(msg, ms, "nesting deeper than %d levels", MAX_DEPTH);
                rc = 2;
                break;
            }
            ynode *c = node_new(doc, ev.type == YAML_SEQUENCE_START_EVENT ? YN_SEQ : YN_MAP,
                                &ev.start_mark);
            if (!c) {
                rc = 3;
                break;
            }
            const yaml_char_t *a = ev.type == YAML_SEQUENCE_START_EVENT
                                       ? ev.data.sequence_start.anchor
                                       : ev.data.mapping_start.anchor;
            if (a && !(c->anchor = dupstr((const char *)a, strlen((const char *)a)))) {
                rc = 3;
                break;
            }
            stack[depth++] = c;
            break;
        }
        case YAML_SEQUENCE_END_EVENT:
        case YAML_MAPPING_END_EVENT: {
            made = stack[--depth];
            if (made->type == YN_MAP) {
                const ynode *bad = NULL;
                const char *bad_what = "";
                int mr = merge_map(doc, made, &bad, &bad_what);
                if (mr == 2) {
                    *line = bad->line;
                    *col = bad->col;
                    iso_fmt(msg, ms, "a merge key (<<) takes a mapping or a list of mappings (e.g. <<: *base), "
                            "got %s", bad_what);
                    rc = 2;
                    break;
                }
                if (mr == 4) {
                    *line = bad->line;
                    *col = bad->col;
                    iso_fmt(msg, ms, "document too large: the merge keys (<<) of this mapping merge too many keys");
                    rc = 2;
                    break;
                }
                if (mr == 3) {
                    rc = 3;
                    break;
                }
                made->n /= 2; /* slots -> pairs */
                made->used = iso_calloc(made->n ? made->n : 1, 1);
                if (!made->used) rc = 3;
            }
            anchor = made->anchor;
            break;
        }
        case YAML_ALIAS_EVENT: {
            const char *nm = (const char *)ev.data.alias.anchor;
            ynode *target = NULL;
            for (size_t i = n_anc; i-- > 0;)
                if (strcmp(anchors[i].name, nm) == 0) {
                    target = anchors[i].node;
                    break;
                }
            if (!target) {
                *line = (int)ev.start_mark.line + 1;
                *col = (int)ev.start_mark.column + 1;
                iso_fmt(msg, ms, "alias *%s refers to no complete anchored node", nm);
                rc = 2;
                break;
            }
            target->aliased = 1;
            made = target;
            alias_via = via_new(doc, (int)ev.start_mark.line + 1, (int)ev.start_mark.column + 1, 0, nm);
            if (!alias_via) rc = 3;
            break;
        }
        default:
            break;
        }
        if (rc == 0 && made) {
            if (anchor && ev.type != YAML_ALIAS_EVENT) {
                if (n_anc == cap_anc) {
                    size_t nc = cap_anc ? 2 * cap_anc : 16;
                    struct anc *na = iso_realloc(anchors, nc * sizeof *na);
                    if (!na) rc = 3;
                    else {
                        anchors = na;
                        cap_anc = nc;
                    }
                }
                if (rc == 0) {
                    anchors[n_anc].name = dupstr(anchor, strlen(anchor));
                    anchors[n_anc].node = made;
                    if (!anchors[n_anc].name) rc = 3;
                    else n_anc++;
                }
            }
            if (rc == 0) {
                if (depth == 0) {
                    doc->root = made;
                    total = made->weight;
                } else {
                    ynode *par = stack[depth - 1];
                    if (!push_slot(par, made, alias_via)) rc = 3;
                    par->weight += made->weight;
                    if (rc == 0 && par->weight > max_nodes) {
                        *line = (int)ev.start_mark.line + 1;
                        *col = (int)ev.start_mark.column + 1;
                        iso_fmt(msg, ms,
                                "document too large: more than %zu nodes with aliases "
                                "expanded (alias bomb or huge list?)",
                                max_nodes);
                        rc = 2;
                    }
                }
            }
        }
        if (rc == 0 && doc->n_all > max_nodes) {
            *line = (int)ev.start_mark.line + 1;
            *col = (int)ev.start_mark.column + 1;
            iso_fmt(msg, ms, "document too large: more than %zu nodes", max_nodes);
            rc = 2;
        }
        yaml_event_delete(&ev);
        if (rc) break;
    }
    (void)total;
    yaml_parser_delete(&p);
    for (size_t i = 0; i < n_anc; i++) free(anchors[i].name);
    free(anchors);
    /* Unwind open containers: their slot counts were never halved. */
    while (rc && depth > 0) {
        ynode *c = stack[--depth];
        if (c->type == YN_MAP) c->n = 0;
    }
    if (rc == 3) iso_fmt(msg, ms, "out of memory");
    if (rc == 0 && !doc->root) {
        iso_fmt(msg, ms, "the spec is empty (no YAML document)");
        *line = 1;
        *col = 1;
        rc = 2;
    }
    if (rc) {
        ydoc_free(doc);
        doc->root = NULL;
    }
    return rc;
}

void ydoc_free(ydoc *doc)
{
    for (size_t i = 0; i < doc->n_all; i++) {
        free(doc->all[i]->str);
        free(doc->all[i]->items);
        free(doc->all[i]->used);
        free(doc->all[i]->anchor);
        free(doc->all[i]->via);
        free(doc->all[i]);
    }
    free(doc->all);
    free(doc->vias);
    memset(doc, 0, sizeof *doc);
}

ynode *ymap_get(ynode *map, const char *key)
{
    if (!map || map->type != YN_MAP) return NULL;
    for (size_t i = 0; i < map->n; i++) {
        ynode *k = map->items[2 * i];
        if (k->type == YN_SCALAR && strcmp(k->str, key) == 0) {
            map->used[i] = 1;
            return map->items[2 * i + 1];
        }
    }
    return NULL;
}
