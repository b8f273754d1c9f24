/* LAPACK's error handler, for the statically linked reference LAPACK
 * (meson.build, option static_deps).
 *
 * The reference XERBLA prints a message and executes STOP, which ends the
 * process: a library that "never prints and never aborts" cannot keep it.
 * LAPACK sets INFO = -i before it calls XERBLA and returns when XERBLA
 * returns, so this one only returns, and the caller's check of `info`
 * (every call in src/ has one) turns the argument error into a status.
 *
 * Hidden: the static LAPACK inside libisotune.so resolves to it at link
 * time, and a host program's own LAPACK keeps its own XERBLA. */
#include <stddef.h>

__attribute__((visibility("hidden"))) void xerbla_(const char *srname, const int *info, size_t len);

void xerbla_(const char *srname, const int *info, size_t len)
{
    (void)srname;
    (void)info;
    (void)len;
}
