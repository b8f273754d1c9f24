/* Private: building a JSON document with json-c (report_json.c,
 * report_resonance.c). */
#ifndef ISO_JSON_BUILD_H
#define ISO_JSON_BUILD_H

#include "report.h"

#include <math.h>

/* json-c allocation failures are collected in *oom rather than checked at
 * every call: a renderer builds its whole document, then returns
 * ISO_ERR_NOMEM if any allocation failed. A NULL value is JSON null, and
 * only iso_json_num's non-finite numbers and the documented cases give it. */
static inline json_object *num_(int *oom, double v)
{
    json_object *o = iso_json_num(v);
    if (!o && isfinite(v)) *oom = 1;
    return o;
}
static inline json_object *chk_(int *oom, json_object *o)
{
    if (!o) *oom = 1;
    return o;
}
static inline void add_(int *oom, json_object *o, const char *k, json_object *v)
{
    if (!o || json_object_object_add(o, k, v) != 0) {
        *oom = 1;
        json_object_put(v);
    }
}
static inline void push_(int *oom, json_object *a, json_object *v)
{
    if (!a || json_object_array_add(a, v) != 0) {
        *oom = 1;
        json_object_put(v);
    }
}
#define NUM(v) num_(oom, (v))
#define STR(s) chk_(oom, json_object_new_string(s))
#define OBJ() chk_(oom, json_object_new_object())
#define ARR() chk_(oom, json_object_new_array())
#define ARRN(n) chk_(oom, json_object_new_array_ext((int)(n)))
#define BOOL(b) chk_(oom, json_object_new_boolean(b))
#define INT(i) chk_(oom, json_object_new_int(i))
#define INT64(i) chk_(oom, json_object_new_int64(i))
#define ADD(o, k, v) add_(oom, (o), (k), (v))
#define PUSH(a, v) push_(oom, (a), (v))

#endif
