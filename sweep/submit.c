/* --slurm: the sweep as a Slurm job array. One array task per shard runs
 * `pitchx sweep FILE --out DIR --shard I/N --resume` into the shared results folder; sbatch
 * (found on PATH, SLURM_CONF passed on through the environment) submits it, --wait blocks
 * until every task ended. */
#include "exec_internal.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

int sweep_which(const char *prog, char *buf, size_t n) {
  const char *path = getenv("PATH");
  if (!path) path = "/usr/bin:/bin";
  while (*path) {
    size_t l = strcspn(path, ":");
    snprintf(buf, n, "%.*s/%s", (int)l, path, prog);
    if (l && access(buf, X_OK) == 0) return 1;
    path += l + (path[l] == ':');
  }
  return 0;
}

/* prog argv, its standard output into out (size n, terminated; NULL: inherited); returns its
 * exit status, -1 when it could not start */
static int spawn(const char *prog, char *const argv[], char *out, size_t n, px_err *err) {
  int fd[2] = {-1, -1};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (out && pipe(fd) == 0) {
    posix_spawn_file_actions_adddup2(&fa, fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&fa, fd[0]);
  }
  pid_t pid;
  fflush(stdout);
  fflush(stderr);
  int e = posix_spawn(&pid, prog, &fa, NULL, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (fd[1] >= 0) close(fd[1]);
  if (e) {
    if (fd[0] >= 0) close(fd[0]);
    return px_errorf(err, PX_ERUN, "%s: cannot start: %s", prog, strerror(e)), -1;
  }
  px_signals_register_child(pid);
  size_t used = 0;
  for (ssize_t got; fd[0] >= 0 && (got = read(fd[0], out + used, n - 1 - used)) != 0;)
    if (got > 0 && (used += (size_t)got) >= n - 1)
      break;
    else if (got < 0 && errno != EINTR)
      break;
  if (out) out[used] = '\0';
  if (fd[0] >= 0) close(fd[0]);
  int ws = 0;
  while (waitpid(pid, &ws, 0) < 0 && errno == EINTR)
    ;
  px_signals_unregister_child(pid);
  return WIFEXITED(ws) ? WEXITSTATUS(ws) : 128 + (WIFSIGNALED(ws) ? WTERMSIG(ws) : 0);
}

/* prog argv with its output discarded, for at most timeout_s: its exit status, 124 when it
 * ran out of time (killed), -1 when it could not start */
static int spawn_quiet(const char *prog, char *const argv[], double timeout_s) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid;
  int e = posix_spawn(&pid, prog, &fa, NULL, argv, environ);
  posix_spawn_file_actions_destroy(&fa);
  if (e) return -1;
  px_signals_register_child(pid);
  int ws = 0, st = 124;
  for (double t = 0; t < timeout_s; t += 0.05) {
    pid_t got = waitpid(pid, &ws, WNOHANG);
    if (got == pid) {
      st = WIFEXITED(ws) ? WEXITSTATUS(ws) : 128 + (WIFSIGNALED(ws) ? WTERMSIG(ws) : 0);
      break;
    }
    nanosleep(&(struct timespec){0, 50000000}, NULL);
  }
  if (st == 124) {
    kill(pid, SIGKILL);
    while (waitpid(pid, &ws, 0) < 0 && errno == EINTR)
      ;
  }
  px_signals_unregister_child(pid);
  return st;
}

#define SLURM_WHAT_TO_DO                                                                           \
  "accepted: a machine whose Slurm client reaches a controller: export SLURM_CONF=PATH of the "    \
  "cluster's slurm.conf (scripts/slurm-local start makes a one-node cluster here, and "            \
  "scripts/slurm-local env prints its SLURM_CONF), or run the sweep here with --jobs N"

int sweep_slurm_ping(px_err *err) {
  const char *conf = getenv("SLURM_CONF");
  struct stat st;
  if (conf && conf[0] && (stat(conf, &st) != 0 || !S_ISREG(st.st_mode)))
    return px_errorf(err, PX_EINPUT, "--slurm: SLURM_CONF='%.300s' is not a file (%s); %s", conf,
                     stat(conf, &st) != 0 ? strerror(errno) : "not a regular file",
                     SLURM_WHAT_TO_DO);
  char scontrol[4200];
  if (!sweep_which("scontrol", scontrol, sizeof scontrol)) return PX_OK; /* sbatch will say */
  char *argv[] = {(char *)"scontrol", (char *)"ping", NULL};
  int rc = spawn_quiet(scontrol, argv, 20.0);
  if (rc == 0 || rc < 0) return PX_OK;
  return px_errorf(err, PX_EINPUT,
                   "--slurm: no Slurm controller answers (scontrol ping: %s; nothing was "
                   "submitted); %s",
                   rc == 124 ? "no answer in 20 s" : "it failed", SLURM_WHAT_TO_DO);
}

/* until no task of job id is pending or running, asking squeue every 0.25 s (sbatch --wait
 * asks at 2, 10 and 42 s: a 4-s sweep waited 10 s); 0, or squeue's status when it fails */
static int wait_job(const char *id, px_err *err) {
  char squeue[4200], out[4096];
  if (!sweep_which("squeue", squeue, sizeof squeue))
    return px_errorf(err, PX_ERUN, "--slurm --wait: no squeue on PATH"), -1;
  char *argv[] = {(char *)"squeue", (char *)"-h", (char *)"-j", (char *)id,
                  (char *)"-o",     (char *)"%i", NULL};
  for (;;) {
    int st = spawn(squeue, argv, out, sizeof out, err);
    if (st != 0) return st; /* an id squeue no longer knows has ended too */
    if (!out[strspn(out, " \n")]) return 0;
    nanosleep(&(struct timespec){0, 250000000}, NULL);
  }
}
int sweep_slurm_submit(const sweep_spec *s, int nshards, const char *const *argv, int argc,
                       const char *dir, int wait, int dry_run, px_err *err) {
  char logs[4200], script_path[4400], sbatch[4200];
  static char script[65536];
  int rc = px_path_join(logs, sizeof logs, dir, "slurm", err);
  if (rc) return rc;
  if ((rc = sweep_slurm_script(&s->slurm, nshards, argv, argc, logs, script, sizeof script, err)))
    return rc;
  if (dry_run) {
    fputs(script, stdout);
    return fflush(stdout) == 0 ? PX_OK : px_errorf(err, PX_ERUN, "stdout: write failed");
  }
  if (!sweep_which("sbatch", sbatch, sizeof sbatch))
    return px_errorf(err, PX_EINPUT,
                     "--slurm: no sbatch on PATH (install slurm-wlm, or run "
                     "with --jobs N on this machine)");
  if ((rc = px_path_join(script_path, sizeof script_path, logs, "job.sh", err))) return rc;
  if ((rc = px_mkdir_parents(script_path, err))) return rc;
  mkdir(logs, 0777);
  px_out o;
  if ((rc = px_out_open(&o, script_path, err))) return rc;
  fputs(script, o.f);
  if ((rc = px_out_finish(&o, PX_OK, err))) return rc;
  char shown[4 * sizeof script_path + 1];
  px_eprintf("pitchx sweep: submitting %d array tasks (%s)%s\n", nshards,
             px_escape(script_path, shown, sizeof shown), wait ? "; waiting for them" : "");
  char *sb[] = {(char *)"sbatch", (char *)"--parsable", script_path, NULL}, id[256];
  int st = spawn(sbatch, sb, wait ? id : NULL, sizeof id, err);
  if (st < 0) return PX_ERUN;
  if (st) /* sbatch submitted nothing: no case ran */
    return px_errorf(err, PX_EINPUT,
                     "--slurm: sbatch %s: exit status %d, nothing was submitted; %s", script_path,
                     st, SLURM_WHAT_TO_DO);
  if (!wait) return PX_OK;
  id[strcspn(id, ";\n")] = '\0'; /* --parsable: "ID" or "ID;CLUSTER" */
  px_eprintf("pitchx sweep: job %s submitted; waiting for its tasks\n",
             px_escape(id, shown, sizeof shown));
  st = wait_job(id, err);
  if (st < 0) return PX_ERUN;
  if (st)
    px_eprintf("pitchx sweep: squeue -j %s: exit status %d (taken as ended)\n",
               px_escape(id, shown, sizeof shown), st);
  return PX_OK;
}
