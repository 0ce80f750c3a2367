/* MPI call counter (PMPI interposer) for the communication model in docs/performance.md.
 * Counts, per rank, the calls of each kind made by mpsflow, PETSc and hypre, and the bytes of
 * point-to-point sends, and the wall time spent inside the blocking calls and the waits
 * (MPI_Wait*, where non-blocking exchanges spend theirs); written at MPI_Finalize to
 * $MPI_COUNT_OUT.<rank> (nothing if unset). The time includes waiting for the other ranks.
 * With MPI_COUNT_TRACE=1 every timed call of a collective or a wait is also recorded in order,
 * as "kind seconds" lines in $MPI_COUNT_OUT.trace.<rank>: the k-th collective of one rank is
 * the k-th of every other, so the smallest of their times is what the call costs the rank
 * that arrives last, i.e. the call without the waiting (scripts/bench/bench_comm.py --trace).
 *
 *   mpicc -O2 -shared -fPIC -o /tmp/libmpi_count.so scripts/bench/mpi_count.c
 *   scripts/mpirun.sh -n 2 -x LD_PRELOAD=/tmp/libmpi_count.so -x MPI_COUNT_OUT=/tmp/c mpsflow run ...
 *
 * Collectives implemented inside Open MPI do not call MPI_Isend, so nothing is counted twice.
 */
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

enum { ALLREDUCE, IALLREDUCE, REDUCE, BCAST, ALLGATHER, ALLGATHERV, ALLTOALL, ALLTOALLV, SCAN,
       EXSCAN, BARRIER, GATHER, ISEND, SEND, IRECV, RECV, WAIT, WAITALL, WAITANY, WAITSOME,
       KINDS };
static const char *names[KINDS] = {"Allreduce", "Iallreduce", "Reduce", "Bcast", "Allgather",
                                   "Allgatherv", "Alltoall", "Alltoallv", "Scan", "Exscan",
                                   "Barrier", "Gather", "Isend", "Send", "Irecv", "Recv", "Wait",
                                   "Waitall", "Waitany", "Waitsome"};
static long long calls[KINDS];
static double seconds[KINDS];

/* The trace (MPI_COUNT_TRACE=1): kind and duration of every timed call, in call order. */
static int trace_on = -1;
static unsigned char *trace_kind;
static double *trace_seconds;
static size_t trace_n, trace_cap;

static void record(int kind, double s)
{
    if (trace_on < 0) {
        const char *e = getenv("MPI_COUNT_TRACE");
        trace_on = e && e[0] == '1';
    }
    if (!trace_on || kind == ISEND || kind == IRECV) return;
    if (trace_n == trace_cap) {
        const size_t cap = trace_cap ? 2 * trace_cap : 65536;
        unsigned char *k = realloc(trace_kind, cap);
        double *d = realloc(trace_seconds, cap * sizeof *d);
        if (!k || !d) { trace_on = 0; return; }
        trace_kind = k;
        trace_seconds = d;
        trace_cap = cap;
    }
    trace_kind[trace_n] = (unsigned char)kind;
    trace_seconds[trace_n++] = s;
}

/* Count the call of `kind` and time `call` (an expression returning the MPI error code). */
#define TIMED(kind, call)                                                                       \
    do {                                                                                        \
        ++calls[kind];                                                                          \
        const double t0_ = PMPI_Wtime();                                                        \
        const int rc_ = (call);                                                                 \
        const double s_ = PMPI_Wtime() - t0_;                                                   \
        seconds[kind] += s_;                                                                    \
        record(kind, s_);                                                                       \
        return rc_;                                                                             \
    } while (0)
static long long send_bytes, send_to_self;

static void sent(int count, MPI_Datatype type, int dest, MPI_Comm comm)
{
    int size = 0, me = -1;
    PMPI_Type_size(type, &size);
    PMPI_Comm_rank(comm, &me);
    if (dest == me) ++send_to_self;
    send_bytes += (long long)count * size;
}

int MPI_Allreduce(const void *s, void *r, int n, MPI_Datatype t, MPI_Op o, MPI_Comm c)
{ TIMED(ALLREDUCE, PMPI_Allreduce(s, r, n, t, o, c)); }
int MPI_Iallreduce(const void *s, void *r, int n, MPI_Datatype t, MPI_Op o, MPI_Comm c, MPI_Request *q)
{ TIMED(IALLREDUCE, PMPI_Iallreduce(s, r, n, t, o, c, q)); }
int MPI_Reduce(const void *s, void *r, int n, MPI_Datatype t, MPI_Op o, int root, MPI_Comm c)
{ TIMED(REDUCE, PMPI_Reduce(s, r, n, t, o, root, c)); }
int MPI_Bcast(void *b, int n, MPI_Datatype t, int root, MPI_Comm c)
{ TIMED(BCAST, PMPI_Bcast(b, n, t, root, c)); }
int MPI_Allgather(const void *s, int sn, MPI_Datatype st, void *r, int rn, MPI_Datatype rt, MPI_Comm c)
{ TIMED(ALLGATHER, PMPI_Allgather(s, sn, st, r, rn, rt, c)); }
int MPI_Allgatherv(const void *s, int sn, MPI_Datatype st, void *r, const int *rc, const int *d,
                   MPI_Datatype rt, MPI_Comm c)
{ TIMED(ALLGATHERV, PMPI_Allgatherv(s, sn, st, r, rc, d, rt, c)); }
int MPI_Alltoall(const void *s, int sn, MPI_Datatype st, void *r, int rn, MPI_Datatype rt, MPI_Comm c)
{ TIMED(ALLTOALL, PMPI_Alltoall(s, sn, st, r, rn, rt, c)); }
int MPI_Alltoallv(const void *s, const int *sc, const int *sd, MPI_Datatype st, void *r,
                  const int *rc, const int *rd, MPI_Datatype rt, MPI_Comm c)
{ TIMED(ALLTOALLV, PMPI_Alltoallv(s, sc, sd, st, r, rc, rd, rt, c)); }
int MPI_Scan(const void *s, void *r, int n, MPI_Datatype t, MPI_Op o, MPI_Comm c)
{ TIMED(SCAN, PMPI_Scan(s, r, n, t, o, c)); }
int MPI_Exscan(const void *s, void *r, int n, MPI_Datatype t, MPI_Op o, MPI_Comm c)
{ TIMED(EXSCAN, PMPI_Exscan(s, r, n, t, o, c)); }
int MPI_Barrier(MPI_Comm c) { TIMED(BARRIER, PMPI_Barrier(c)); }
int MPI_Gather(const void *s, int sn, MPI_Datatype st, void *r, int rn, MPI_Datatype rt, int root,
               MPI_Comm c)
{ TIMED(GATHER, PMPI_Gather(s, sn, st, r, rn, rt, root, c)); }
int MPI_Isend(const void *b, int n, MPI_Datatype t, int d, int tag, MPI_Comm c, MPI_Request *q)
{ sent(n, t, d, c); TIMED(ISEND, PMPI_Isend(b, n, t, d, tag, c, q)); }
int MPI_Send(const void *b, int n, MPI_Datatype t, int d, int tag, MPI_Comm c)
{ sent(n, t, d, c); TIMED(SEND, PMPI_Send(b, n, t, d, tag, c)); }
int MPI_Irecv(void *b, int n, MPI_Datatype t, int s, int tag, MPI_Comm c, MPI_Request *q)
{ TIMED(IRECV, PMPI_Irecv(b, n, t, s, tag, c, q)); }
int MPI_Recv(void *b, int n, MPI_Datatype t, int s, int tag, MPI_Comm c, MPI_Status *st)
{ TIMED(RECV, PMPI_Recv(b, n, t, s, tag, c, st)); }

int MPI_Wait(MPI_Request *q, MPI_Status *st) { TIMED(WAIT, PMPI_Wait(q, st)); }
int MPI_Waitall(int n, MPI_Request *q, MPI_Status *st) { TIMED(WAITALL, PMPI_Waitall(n, q, st)); }
int MPI_Waitany(int n, MPI_Request *q, int *i, MPI_Status *st)
{ TIMED(WAITANY, PMPI_Waitany(n, q, i, st)); }
int MPI_Waitsome(int n, MPI_Request *q, int *m, int *i, MPI_Status *st)
{ TIMED(WAITSOME, PMPI_Waitsome(n, q, m, i, st)); }

int MPI_Finalize(void)
{
    const char *out = getenv("MPI_COUNT_OUT");
    if (out) {
        int rank = 0;
        PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
        char path[4096];
        snprintf(path, sizeof path, "%s.%d", out, rank);
        FILE *f = fopen(path, "w");
        if (f) {
            for (int k = 0; k < KINDS; ++k) fprintf(f, "%s %lld\n", names[k], calls[k]);
            for (int k = 0; k < KINDS; ++k) fprintf(f, "seconds_%s %.6f\n", names[k], seconds[k]);
            fprintf(f, "send_bytes %lld\nsend_to_self %lld\n", send_bytes, send_to_self);
            fclose(f);
        }
        if (trace_n) {
            snprintf(path, sizeof path, "%s.trace.%d", out, rank);
            f = fopen(path, "w");
            if (f) {
                for (size_t i = 0; i < trace_n; ++i)
                    fprintf(f, "%s %.9f\n", names[trace_kind[i]], trace_seconds[i]);
                fclose(f);
            }
        }
    }
    return PMPI_Finalize();
}
