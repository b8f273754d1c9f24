/* MPI behind cli_mpi_* (see mpi.h). */
#include "mpi.h"

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#ifdef ISOTUNE_HAVE_MPI
#include <dlfcn.h>
#include <mpi.h>
#include <pthread.h>

/* Open MPI is loaded (dlopen) only when a launcher started the process, not
 * linked: the dynamic linking of libmpi and its dependency chain cost every
 * isotune command ~5 ms of start-up (a 100,000-point sweep --csv is ~25 ms in
 * all), for the two commands that use it under mpirun/srun. mpi.h gives the
 * types and constants only; its handles (MPI_COMM_WORLD, MPI_LONG, MPI_INT)
 * are addresses of libmpi's predefined objects, so they come from dlsym too.
 * The table is filled once (pthread_once) and never changes afterwards. */
typedef int (*fn_init)(int *, char ***);
typedef int (*fn_void)(void);
typedef int (*fn_comm_int)(MPI_Comm, int *);
typedef int (*fn_abort)(MPI_Comm, int);
typedef int (*fn_send)(const void *, int, MPI_Datatype, int, int, MPI_Comm);
typedef int (*fn_iprobe)(int, int, MPI_Comm, int *, MPI_Status *);
typedef int (*fn_recv)(void *, int, MPI_Datatype, int, int, MPI_Comm, MPI_Status *);
typedef int (*fn_bcast)(void *, int, MPI_Datatype, int, MPI_Comm);

static struct {
    fn_init init;
    fn_void finalize;
    fn_comm_int rank, size;
    fn_abort abort;
    fn_send send;
    fn_iprobe iprobe;
    fn_recv recv;
    fn_bcast bcast;
    MPI_Comm world;
    MPI_Datatype t_long, t_int;
    int ok;
} mpi;
static char mpi_why[512];
static pthread_once_t mpi_once = PTHREAD_ONCE_INIT;

static void mpi_load_once(void)
{
    static const char *const names[] = {"libmpi.so.40", "libmpi.so", NULL};
    void *h = NULL;
    /* RTLD_GLOBAL: Open MPI's own components (dlopen'd by libmpi) resolve
     * libmpi's symbols through the global scope. */
    char first[400] = "not found"; /* the reason for the versioned name */
    for (int i = 0; names[i] && !h; i++) {
        h = dlopen(names[i], RTLD_NOW | RTLD_GLOBAL);
        const char *e = h ? NULL : dlerror();
        if (i == 0 && e) snprintf(first, sizeof first, "%s", e);
    }
    if (!h) {
        snprintf(mpi_why, sizeof mpi_why, "MPI is not available (dlopen libmpi.so.40: %s)", first);
        return;
    }
    *(void **)&mpi.init = dlsym(h, "MPI_Init");
    *(void **)&mpi.finalize = dlsym(h, "MPI_Finalize");
    *(void **)&mpi.rank = dlsym(h, "MPI_Comm_rank");
    *(void **)&mpi.size = dlsym(h, "MPI_Comm_size");
    *(void **)&mpi.abort = dlsym(h, "MPI_Abort");
    *(void **)&mpi.send = dlsym(h, "MPI_Send");
    *(void **)&mpi.iprobe = dlsym(h, "MPI_Iprobe");
    *(void **)&mpi.recv = dlsym(h, "MPI_Recv");
    *(void **)&mpi.bcast = dlsym(h, "MPI_Bcast");
    mpi.world = (MPI_Comm)dlsym(h, "ompi_mpi_comm_world");
    mpi.t_long = (MPI_Datatype)dlsym(h, "ompi_mpi_long");
    mpi.t_int = (MPI_Datatype)dlsym(h, "ompi_mpi_int");
    if (!mpi.init || !mpi.finalize || !mpi.rank || !mpi.size || !mpi.abort || !mpi.send ||
        !mpi.iprobe || !mpi.recv || !mpi.bcast || !mpi.world || !mpi.t_long || !mpi.t_int) {
        snprintf(mpi_why, sizeof mpi_why,
                 "MPI is not available (libmpi.so.40 lacks an Open MPI symbol isotune uses)");
        return;
    }
    mpi.ok = 1;
}

static int g_init, g_rank, g_size = 1, g_abort_code = -1;

static void finalize(void)
{
    if (!g_init) return;
    fflush(NULL);
    if (g_abort_code >= 0) mpi.abort(mpi.world, g_abort_code);
    else mpi.finalize();
}

/* mpirun (Open MPI), PMIx launchers (srun --mpi=pmix) and PMI-1/2 launchers
 * (srun --mpi=pmi2, MPICH's hydra) each set one of these. */
static int launched(void)
{
    static const char *const vars[] = {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"};
    for (size_t i = 0; i < sizeof vars / sizeof vars[0]; i++)
        if (getenv(vars[i])) return 1;
    return 0;
}

int cli_mpi_init(void)
{
    if (g_init || !launched()) return 0;
    /* Under a launcher every rank would run the whole command alone: refuse
     * rather than repeat the work once per rank. */
    if (pthread_once(&mpi_once, mpi_load_once) != 0 || !mpi.ok) {
        fprintf(stderr, "isotune: launched by mpirun/srun, but %s\n",
                mpi_why[0] ? mpi_why : "MPI could not be loaded (pthread_once failed)");
        exit(1);
    }
    if (mpi.init(NULL, NULL) != MPI_SUCCESS) {
        fprintf(stderr, "isotune: MPI_Init failed; running without MPI\n");
        return -1;
    }
    g_init = 1;
    mpi.rank(mpi.world, &g_rank);
    mpi.size(mpi.world, &g_size);
    atexit(finalize);
    if (g_rank != 0) {
        fflush(stdout);
        int fd = open("/dev/null", O_WRONLY);
        if (fd >= 0) {
            dup2(fd, STDOUT_FILENO);
            close(fd);
        }
    }
    return 0;
}

int cli_mpi_rank(void) { return g_rank; }
int cli_mpi_size(void) { return g_size; }
int cli_mpi_built(void) { return 1; }

void cli_mpi_send(int dst, int tag, long a, long b)
{
    if (!g_init) return;
    long m[2] = {a, b};
    mpi.send(m, 2, mpi.t_long, dst, tag, mpi.world);
}

int cli_mpi_poll(int *src, int *tag, long *a, long *b)
{
    int flag = 0;
    MPI_Status st;
    if (!g_init) return 0;
    mpi.iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, mpi.world, &flag, &st);
    if (!flag) return 0;
    long m[2];
    mpi.recv(m, 2, mpi.t_long, st.MPI_SOURCE, st.MPI_TAG, mpi.world, MPI_STATUS_IGNORE);
    *src = st.MPI_SOURCE;
    *tag = st.MPI_TAG;
    *a = m[0];
    *b = m[1];
    return 1;
}

long *cli_mpi_bcast_list(long *v, size_t *n)
{
    if (!g_init || g_size == 1) return v;
    long len = (long)*n;
    mpi.bcast(&len, 1, mpi.t_long, 0, mpi.world);
    if (g_rank != 0) {
        v = malloc((len ? (size_t)len : 1) * sizeof *v);
        if (!v) {
            mpi.abort(mpi.world, 4);
            return NULL;
        }
        *n = (size_t)len;
    }
    if (len) mpi.bcast(v, (int)len, mpi.t_long, 0, mpi.world);
    return v;
}

void cli_mpi_bcast_results(int *rc, size_t n, int *sig)
{
    if (!g_init || g_size == 1) return;
    if (n) mpi.bcast(rc, (int)n, mpi.t_int, 0, mpi.world);
    mpi.bcast(sig, 1, mpi.t_int, 0, mpi.world);
}

void cli_mpi_abort(int code)
{
    if (g_init) mpi.abort(mpi.world, code);
}

void cli_mpi_abort_at_exit(int code) { g_abort_code = code; }

#else /* no MPI: one process */

int cli_mpi_init(void) { return 0; }
int cli_mpi_rank(void) { return 0; }
int cli_mpi_size(void) { return 1; }
int cli_mpi_built(void) { return 0; }
void cli_mpi_send(int dst, int tag, long a, long b) { (void)dst, (void)tag, (void)a, (void)b; }
int cli_mpi_poll(int *src, int *tag, long *a, long *b)
{
    (void)src, (void)tag, (void)a, (void)b;
    return 0;
}
long *cli_mpi_bcast_list(long *v, size_t *n)
{
    (void)n;
    return v;
}
void cli_mpi_bcast_results(int *rc, size_t n, int *sig) { (void)rc, (void)n, (void)sig; }
void cli_mpi_abort(int code) { (void)code; }
void cli_mpi_abort_at_exit(int code) { (void)code; }

#endif
