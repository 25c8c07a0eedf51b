/* pitchx sweep --mpi: rank 0 hands out case ids one at a time to whichever rank asks next
 * (dynamic: a slow case does not hold up a fixed share) and runs cases itself between the
 * answers, so `mpirun -np N` runs N cases at a time; the other ranks run theirs
 * (sweep_exec_case, each case in its own process) and ask again. Once every rank has been
 * told to stop, rank 0 gathers DIR/cases/ like any other way of running the sweep. */
#include "sweep_mpi.h"

#include <errno.h>
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#define TAG_ASK 1
#define TAG_ID 2
#define POLL_NS 5000000 /* 5 ms: a blocking call spins (Open MPI busy-waits) and takes a core */

int sweep_mpi_available(void) {
  return 1;
}

/* rank 0's bookkeeping: the next id to hand out, and the progress lines */
typedef struct dispenser {
  const sweep_plan *p;
  const sweep_exec_opts *o;
  int next, done, todo;
  double t0;
} dispenser;

/* the next case to run (skipping the complete ones on --resume), or -1 when none is left */
static int take(dispenser *d) {
  while (d->next < d->p->ncases && d->o->resume && sweep_case_done(d->p, d->o->dir, d->next))
    d->next++;
  return d->next < d->p->ncases ? d->next++ : -1;
}

static void finished(dispenser *d, int id, int rank) {
  if (id < 0 || !d->o->progress) return;
  d->done++;
  double el = px_now() - d->t0;
  px_eprintf("pitchx sweep: case %d of %d (id %d, rank %d): done, %.1f s elapsed, ~%.0f s left\n",
             d->done, d->todo, id, rank, el, el / d->done * (d->todo - d->done));
}

/* one request from another rank, if one has come: answered with the next id, or -1 (that
 * rank stops); returns 1 when it answered */
static int answer(dispenser *d, MPI_Request *rq, int *posted, int *last, int *stopped) {
  if (!*posted) {
    MPI_Irecv(last, 1, MPI_INT, MPI_ANY_SOURCE, TAG_ASK, MPI_COMM_WORLD, rq);
    *posted = 1;
  }
  int got = 0;
  MPI_Status st;
  MPI_Test(rq, &got, &st);
  if (!got) return 0;
  *posted = 0;
  finished(d, *last, st.MPI_SOURCE);
  int id = take(d);
  *stopped += id < 0;
  MPI_Send(&id, 1, MPI_INT, st.MPI_SOURCE, TAG_ID, MPI_COMM_WORLD);
  return 1;
}

/* rank 0: answers every request, and keeps one case of its own running while ids are left */
static int dispense(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o, int size) {
  dispenser d = {p, o, 0, 0, 0, px_now()};
  for (int i = 0; i < p->ncases; i++)
    d.todo += !(o->resume && sweep_case_done(p, o->dir, i));
  MPI_Request rq;
  int posted = 0, last = -1, stopped = 0, own_id = -1, none_left = 0;
  pid_t own = 0;
  while (stopped < size - 1 || own > 0 || !none_left) {
    int busy = stopped < size - 1 && answer(&d, &rq, &posted, &last, &stopped);
    if (own > 0) {
      int ws = 0;
      pid_t r = waitpid(own, &ws, WNOHANG);
      if (r == own || (r < 0 && errno != EINTR)) {
        sweep_exec_reap(p, o, own_id, own, ws);
        finished(&d, own_id, 0);
        own = 0, busy = 1;
      }
    }
    if (own == 0 && !none_left) {
      own_id = take(&d);
      none_left = own_id < 0;
      if (!none_left) {
        own = sweep_exec_start(s, p, o, own_id);
        if (own < 0) finished(&d, own_id, 0), own = 0; /* its error file is written */
      }
      busy = 1;
    }
    if (!busy) nanosleep(&(struct timespec){0, POLL_NS}, NULL);
  }
  return PX_OK;
}

static void work(const sweep_spec *s, const sweep_plan *p, const sweep_exec_opts *o) {
  int last = -1;
  for (;;) {
    int id;
    MPI_Send(&last, 1, MPI_INT, 0, TAG_ASK, MPI_COMM_WORLD);
    MPI_Recv(&id, 1, MPI_INT, 0, TAG_ID, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (id < 0) break;
    sweep_exec_case(s, p, o, id);
    last = id;
  }
}

int sweep_mpi_main(int *argc, char ***argv, const sweep_spec *s, const sweep_plan *p,
                   const sweep_exec_opts *o, int partial, const char *axes, px_err *err) {
  int rank = 0, size = 1, rc = PX_OK;
  MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  sweep_exec_opts mine = *o;
  px_lock lock = {.fd = -1};
  if (rank == 0) {
    /* the folder's writer lock (docs/hardening.md): rank 0 holds it for all ranks, which it
       coordinates, until the sweep is gathered */
    char probe[4200];
    snprintf(probe, sizeof probe, "%s/%s", o->dir, SWEEP_LOCK_FILE);
    rc = px_lock_take(&lock, o->dir, probe, NULL, 0, err);
    snprintf(probe, sizeof probe, "%s/cases/0.json", o->dir);
    if (!rc) rc = px_mkdir_parents(probe, err);
    if (!rc && !o->resume) sweep_clear_cases(o->dir);
  }
  MPI_Bcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (rc) goto done;
  if (size == 1) {
    rc = sweep_exec(s, p, &mine, err); /* one rank: this process is the pool */
  } else if (rank == 0) {
    rc = dispense(s, p, &mine, size);
  } else {
    mine.progress = 0;
    work(s, p, &mine);
  }
  /* every rank polls the barrier (a blocking one would spin on a core) */
  MPI_Request rq;
  MPI_Ibarrier(MPI_COMM_WORLD, &rq);
  for (int done = 0; !done;) {
    MPI_Test(&rq, &done, MPI_STATUS_IGNORE);
    if (!done) nanosleep(&(struct timespec){0, POLL_NS}, NULL);
  }
  if (rank == 0 && rc == PX_OK) rc = sweep_gather(s, p, &mine, partial, axes, NULL, err);
done:
  px_lock_release(&lock);
  MPI_Finalize();
  return rank == 0 ? rc : -1; /* a worker rank: nothing to report */
}
