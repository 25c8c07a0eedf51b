/* pitchx sweep: every case of a sweep file a complete run (settle, every model, compare,
 * verdict), on this machine (--jobs), as a Slurm job array (--slurm) or under MPI (--mpi);
 * each case's result in DIR/cases/ID.json as it finishes, then sweep.csv, sweep.json,
 * junit.xml and sweep.html (sweep/, docs/sweep.md). */
#include "args.h"
#include "commands.h"
#include "sweep.h"
#include "sweep_mpi.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

enum {
  O_JOBS,
  O_DET,
  O_RESUME,
  O_PARTIAL,
  O_KEEP,
  O_MAXC,
  O_SHARD,
  O_SLURM,
  O_WAIT,
  O_DRY,
  O_MPI,
  O_AXES,
  O_GATHER,
  O_N
};

static const cli_option options[O_N] = {
    {"--jobs", "N",
     "cases at once on this machine (default: the number of cores); with "
     "--slurm, the number of array tasks"},
    {"--deterministic", NULL,
     "write every time as 0, so that any way of running the sweep gives "
     "byte-identical sweep.csv, sweep.json and junit.xml"},
    {"--resume", NULL,
     "skip every case whose result DIR/cases/ID.json is complete and was made from the same "
     "config (its config_digest); re-run the others"},
    {"--partial", NULL, "summarize although some cases have no result (they are listed)"},
    {"--keep-runs", NULL,
     "keep every case's full run report under DIR/runs/ID/ (default: the "
     "worst and the failed cases only)"},
    {"--max-cases", "N", "the case limit, instead of [sweep] max_cases"},
    {"--shard", "I/N",
     "run only shard I of N (case ids I, I+N, ...) and do not summarize; "
     "what each Slurm array task runs"},
    {"--slurm", NULL, "submit the sweep as a Slurm job array through sbatch ([slurm] section)"},
    {"--wait", NULL, "with --slurm: wait until every array task ended, then summarize"},
    {"--dry-run", NULL, "with --slurm: print the batch script and submit nothing"},
    {"--mpi", NULL,
     "run under mpirun -np N: every rank runs cases, one at a time (N = cores); rank 0 also "
     "hands them out and summarizes"},
    {"--axes", "KEY,KEY",
     "the two factors of the heat maps, two different factor keys of the sweep file (default: "
     "the first two)"},
    {"--gather", NULL,
     "run no case: summarize DIR/cases/ as it is (after --shard or Slurm "
     "tasks); a case file made from another config is refused (exit 2)"},
};

static const cli_spec spec = {
    .name = "sweep",
    .operands = "SWEEP.ini",
    .summary = "Run every case of a sweep (grid, lhs or morris over config keys) as a complete "
               "run, in parallel, and write the envelope: sweep.csv, sweep.json, junit.xml and "
               "sweep.html with heat maps, the worst case and the sensitivity of each criterion.",
    .min_operands = 1,
    .max_operands = 1,
    .out_metavar = "DIR",
    .out_help = "results folder (default out/sweep/<sweep file name>): new, empty, or an earlier "
                "sweep's; cases/ID.json, runs/ID/, sweep.*",
    .options = options,
    .noptions = O_N,
    .allow_long = 1,
    .details = "Before any case runs, every case's config goes through the run's cost guard and "
               "the whole sweep's estimate (the cases' times added up, at most 1e5 s; memory, "
               "at most 2 GB; bytes written, at most 4 GB) is checked: above a limit the sweep "
               "is refused (exit 2) unless --allow-long, which the Slurm tasks and MPI ranks "
               "inherit. Each case file records the digest of its resolved config: --resume "
               "re-runs a case whose base, --set or terrain file changed, --gather refuses it "
               "(exit 2). Exit status 3 when any case could not complete (the others still run "
               "and are reported); docs/sweep.md has the details.\n",
    .verifies = "a case failed its tolerances",
};

/* ---------------------------------------------------------------- helpers */

static int parse_count(const char *opt, const char *text, long lo, long hi, long *out,
                       px_err *err) {
  char *end;
  long v = strtol(text, &end, 10);
  if (!text[0] || *end || v < lo || v > hi)
    return px_errorf(err, PX_EINPUT, "%s: read '%.40s'; accepted: an integer in [%ld, %ld]", opt,
                     text, lo, hi);
  *out = v;
  return PX_OK;
}

/* a folder whose manifest says another command wrote it (run, compare, ...): a sweep would
   mix its files with that output's, as `run` would with a sweep's */
static int other_command(const char *dir, px_err *err) {
  char path[4200], text[4096], cmd[600];
  if (px_path_join(path, sizeof path, dir, PX_MANIFEST, err)) return PX_EINPUT;
  int fd = open(path, O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return PX_OK; /* no manifest: an older sweep's folder holds cases/ */
  ssize_t n = read(fd, text, sizeof text - 1);
  close(fd);
  text[n > 0 ? n : 0] = '\0';
  const char *c = strstr(text, "\ncommand: ");
  if (!c || (strstr(text, "\ncommand: pitchx sweep\n") && strstr(text, "\nentry: cases/\n")))
    return PX_OK;
  c += 10;
  snprintf(cmd, sizeof cmd, "%.*s", (int)strcspn(c, "\n"), c);
  px_shorten(text, 200, cmd);
  return px_errorf(err, PX_EINPUT,
                   "--out: '%s' is the output folder of '%s' (its %s says so), not a sweep's; "
                   "accepted: a new or empty folder, or the folder of an earlier sweep (choose "
                   "another --out, or remove that output yourself)",
                   dir, text, PX_MANIFEST);
}

/* dry_run: the checks only; a --dry-run writes nothing, not even the folder */
static int check_out(const char *dir, const char *file, int dry_run, px_err *err) {
  struct stat sd, sf;
  int rc0 = px_out_names_fit(dir, err); /* a name too long was refused only by the lock file */
  if (rc0) return rc0;
  if (stat(dir, &sd) == 0 && !S_ISDIR(sd.st_mode)) {
    if (stat(file, &sf) == 0 && sd.st_ino == sf.st_ino && sd.st_dev == sf.st_dev)
      return px_errorf(err, PX_EINPUT, "--out: '%s' is the sweep file itself; accepted: a folder",
                       dir);
    return px_errorf(err, PX_EINPUT, "--out: '%s' is %s; accepted: a folder", dir,
                     px_kind_name(sd.st_mode));
  }
  /* a sweep adds to its folder case by case (--resume), so it never replaces one; but it
     writes only into a folder that is new, empty, or a sweep's own (PX_MANIFEST or cases/) */
  DIR *d = opendir(dir);
  if (!d && errno != ENOENT) return PX_OK; /* the first write says why */
  int foreign = 0, own = 0;
  for (struct dirent *e; d && (e = readdir(d));) {
    if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
    /* a pitchx temporary is another rank or shard writing the manifest at this moment */
    if (!strcmp(e->d_name, PX_MANIFEST) || !strcmp(e->d_name, "cases") ||
        !strncmp(e->d_name, ".pxt-", 5))
      own = 1;
    foreign = 1;
  }
  if (d) closedir(d);
  if (own && other_command(dir, err)) return PX_EINPUT;
  if (foreign && !own)
    return px_errorf(err, PX_EINPUT,
                     "--out: '%s' holds files that no pitchx sweep wrote; accepted: a new or "
                     "empty folder, or the folder of an earlier sweep (choose another --out, "
                     "or move the folder away yourself)",
                     dir);
  if (foreign || dry_run) return PX_OK;
  char path[4200];
  px_out o;
  /* nothing has run yet: a folder that cannot be made is the user's to fix (exit 2) */
  int rc = px_mkdir_parents(dir, err);
  if (!rc && mkdir(dir, 0777) != 0 && errno != EEXIST)
    rc = px_errorf(err, PX_EINPUT, "--out: cannot create '%s': %s", dir, strerror(errno));
  if (!rc) rc = px_path_join(path, sizeof path, dir, PX_MANIFEST, err);
  if (!rc) rc = px_out_open(&o, path, err);
  if (rc) {
    static char why[sizeof err->msg];
    snprintf(why, sizeof why, "%s", err->msg);
    return px_errorf(err, PX_EINPUT,
                     "%s; accepted: an --out folder this user may write (nothing was run)", why);
  }
  fprintf(o.f,
          "command: pitchx sweep\nversion: %s\nentry: %s\nentry: cases/\nentry: runs/\n"
          "entry: slurm/\n"
          "entry: sweep.csv\nentry: sweep.json\nentry: junit.xml\nentry: sweep.html\n",
          px_version(), SWEEP_LOCK_FILE);
  return px_out_finish(&o, PX_OK, err);
}

static void default_dir(const char *file, char *dir, size_t n) {
  const char *b = strrchr(file, '/');
  b = b ? b + 1 : file;
  size_t l = strlen(b);
  if (l > 4 && strcmp(b + l - 4, ".ini") == 0) l -= 4;
  snprintf(dir, n, "out/sweep/%.*s", (int)l, b);
}

/* --axes KEY,KEY: two different factors of the sweep */
static int check_axes(const sweep_spec *s, const char *want, px_err *err) {
  if (!want) return PX_OK;
  char keys[SWEEP_MAX_FACTORS * 64 + 64] = "";
  int f0 = -1, f1 = -1;
  const char *c = strchr(want, ',');
  for (int k = 0; k < s->nfactors; k++) {
    size_t l = strlen(s->factors[k].key), used = strlen(keys);
    snprintf(keys + used, sizeof keys - used, "%s%s", k ? ", " : "", s->factors[k].key);
    if (c && (size_t)(c - want) == l && !strncmp(want, s->factors[k].key, l)) f0 = k;
    if (c && !strcmp(c + 1, s->factors[k].key)) f1 = k;
  }
  if (s->nfactors < 2)
    return px_errorf(err, PX_EINPUT,
                     "--axes: read '%.200s'; accepted: none, a sweep of one factor (%s) has no "
                     "heat map",
                     want, keys);
  if (f0 < 0 || f1 < 0 || f0 == f1)
    return px_errorf(err, PX_EINPUT,
                     "--axes: read '%.200s'; accepted: KEY,KEY, two different factors of %s: "
                     "%.2000s",
                     want, s->name, keys);
  return PX_OK;
}

/* ---------------------------------------------------------------- the lock */

/* The folder's writer lock, DIR/.pitchx-lock (docs/hardening.md): exclusive for a sweep that
 * runs or gathers the cases itself; shared for --shard and for a --slurm submission, with the
 * sweep's key (FNV-1a 64 of the sweep file's bytes and the --set lines), so that the array
 * tasks of one sweep write together while another sweep is refused. Under --mpi, rank 0 holds
 * it exclusively (sweep/mpi). Held until the process ends; the kernel drops it then. */
static px_lock lock;

static int take_lock(const cli_args *a, const char *dir, px_err *err) {
  if (a->values[O_DRY] || a->values[O_MPI]) return PX_OK;
  char path[4200], key[40];
  if (px_path_join(path, sizeof path, dir, SWEEP_LOCK_FILE, err)) return PX_EINPUT;
  int shared = a->values[O_SHARD] || a->values[O_SLURM];
  if (shared) {
    char *buf = NULL;
    size_t len = 0;
    if (cfg_ini_read_file(a->operands[0], &buf, &len, err)) return err->code;
    uint64_t h = px_fnv1a64(PX_FNV1A64_OFFSET, buf, len);
    free(buf);
    for (int k = 0; k < a->nsets; k++) /* each line with its terminating NUL */
      h = px_fnv1a64(h, a->sets[k], strlen(a->sets[k]) + 1);
    snprintf(key, sizeof key, "%016llx", (unsigned long long)h);
  }
  return px_lock_take(&lock, dir, path, shared ? key : NULL, 0, err);
}

/* ---------------------------------------------------------------- --slurm */

static int slurm(const cli_args *a, const sweep_spec *s, const sweep_plan *p,
                 const sweep_exec_opts *o, px_err *err) {
  static char self[PATH_MAX], file[PATH_MAX], dir[PATH_MAX], cpus[16];
  ssize_t l = readlink("/proc/self/exe", self, sizeof self - 1);
  if (l <= 0) return px_errorf(err, PX_ERUN, "--slurm: cannot find this pitchx executable");
  self[l] = '\0';
  if (!realpath(a->operands[0], file)) snprintf(file, sizeof file, "%s", a->operands[0]);
  if (a->values[O_DRY] && !realpath(o->dir, dir)) {
    /* the script names the folder as it will be, absolute, without making it */
    char cwd[PATH_MAX];
    if (o->dir[0] == '/')
      snprintf(dir, sizeof dir, "%s", o->dir);
    else if (getcwd(cwd, sizeof cwd) && px_path_join(dir, sizeof dir, cwd, o->dir, err))
      return err->code;
  } else if (!a->values[O_DRY]) {
    if (px_mkdir_parents(o->dir, err)) return err->code;
    mkdir(o->dir, 0777);
    if (!realpath(o->dir, dir)) return px_errorf(err, PX_ERUN, "--out: cannot make '%s'", o->dir);
  }
  snprintf(cpus, sizeof cpus, "%d", s->slurm.cpus_per_task > 0 ? s->slurm.cpus_per_task : 1);
  const char *argv[16 + 2 * CLI_MAX_SETS];
  int n = 0;
  argv[n++] = self, argv[n++] = "sweep", argv[n++] = file, argv[n++] = "--out";
  argv[n++] = dir, argv[n++] = "--resume", argv[n++] = "--jobs", argv[n++] = cpus;
  if (o->deterministic) argv[n++] = "--deterministic";
  if (o->keep_runs) argv[n++] = "--keep-runs";
  if (a->allow_long) argv[n++] = "--allow-long";
  for (int i = 0; i < a->nsets; i++)
    argv[n++] = "--set", argv[n++] = a->sets[i];
  long shards = a->values[O_JOBS]           ? o->jobs
                : s->slurm.max_parallel > 0 ? s->slurm.max_parallel
                                            : o->jobs;
  if (shards > p->ncases) shards = p->ncases;
  if (!a->values[O_DRY] && !o->resume) sweep_clear_cases(dir);
  return sweep_slurm_submit(s, (int)shards, argv, n, dir, a->values[O_WAIT] != NULL,
                            a->values[O_DRY] != NULL, err);
}

/* ---------------------------------------------------------------- command */

static int read_opts(const cli_args *a, sweep_exec_opts *o, long *maxc, px_err *err) {
  long jobs = sysconf(_SC_NPROCESSORS_ONLN);
  if (jobs < 1) jobs = 1;
  if (a->values[O_JOBS] && parse_count("--jobs", a->values[O_JOBS], 1, 4096, &jobs, err))
    return PX_EINPUT;
  *maxc = 0;
  if (a->values[O_MAXC] && parse_count("--max-cases", a->values[O_MAXC], 1, 1000000000, maxc, err))
    return PX_EINPUT;
  o->jobs = (int)jobs;
  o->deterministic = a->values[O_DET] != NULL;
  o->resume = a->values[O_RESUME] != NULL;
  o->keep_runs = a->values[O_KEEP] != NULL;
  o->sets = a->sets, o->nsets = a->nsets;
  o->progress = isatty(STDERR_FILENO) ? 2 : 1;
  if (a->values[O_SHARD] && sweep_shard_parse(a->values[O_SHARD], &o->shard_i, &o->shard_n, err))
    return PX_EINPUT;
  int modes =
      !!a->values[O_SLURM] + !!a->values[O_MPI] + !!a->values[O_SHARD] + !!a->values[O_GATHER];
  if (modes > 1)
    return px_errorf(err, PX_EINPUT, "--slurm, --mpi, --shard and --gather: at most one of them");
  if ((a->values[O_WAIT] || a->values[O_DRY]) && !a->values[O_SLURM])
    return px_errorf(err, PX_EINPUT, "--wait and --dry-run go with --slurm");
  if (a->values[O_MPI] && !sweep_mpi_available())
    return px_errorf(err, PX_EINPUT,
                     "--mpi: this pitchx was built without MPI (install "
                     "libopenmpi-dev and rebuild); accepted: --jobs N or --slurm");
  char which[4096];
  if (a->values[O_SLURM] && !a->values[O_DRY] && !sweep_which("sbatch", which, sizeof which))
    return px_errorf(err, PX_EINPUT,
                     "--slurm: no sbatch on PATH; accepted: a machine with "
                     "Slurm's client (slurm-wlm), or --jobs N here");
  if (a->values[O_SLURM] && !a->values[O_DRY] && sweep_slurm_ping(err)) return PX_EINPUT;
  return PX_OK;
}

/* Under mpirun every rank reads the sweep and would print the same refusal: a rank other than
 * 0 (as its launcher's environment says, before MPI_Init) names itself, so that the lines are
 * told apart, and a refusal only one rank meets (a file another node cannot see) is still
 * printed with its rank. */
static void name_rank(const cli_args *a, px_err *err) {
  static const char *const vars[] = {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"};
  const char *r = NULL;
  for (int i = 0; i < 3 && !r; i++)
    r = getenv(vars[i]);
  if (!a->values[O_MPI] || !r || !strcmp(r, "0") || strlen(r) > 9) return;
  static char cause[sizeof err->msg];
  snprintf(cause, sizeof cause, "%s", err->msg);
  px_errorf(err, err->code, "MPI rank %s: %s", r, cause);
}

static int report(int rc, const px_err *err, const sweep_exec_opts *o) {
  char shown[4 * 4096 + 1];
  if (rc == PX_OK || rc == PX_FAIL)
    px_eprintf("pitchx sweep: %s; results in %s/ (sweep.csv, sweep.json, junit.xml, "
               "sweep.html)\n",
               rc == PX_OK ? "PASS: every case passed" : "FAIL: a case failed its tolerances",
               px_escape(o->dir, shown, sizeof shown));
  else
    cli_fail(err);
  return rc;
}

int cmd_sweep(int argc, char **argv) {
  cli_args a;
  px_err err = {0};
  /* past a file size limit (ulimit -f) a write fails with EFBIG, is named and ends the sweep
     with exit 3, instead of SIGXFSZ killing it without a word and leaving its temporaries */
  signal(SIGXFSZ, SIG_IGN);
  int started = cli_start(&spec, argc, argv, &a);
  if (started >= 0) return started;
  sweep_exec_opts o = {0};
  long maxc;
  if (read_opts(&a, &o, &maxc, &err)) {
    name_rank(&a, &err);
    return cli_usage_fail(&spec, &err);
  }
  static sweep_spec s;
  sweep_plan p = {0};
  static char dir[4096];
  int rc = sweep_load(a.operands[0], maxc, &s, &err);
  if (rc) goto cleanup;
  if (a.out)
    snprintf(dir, sizeof dir, "%s", a.out);
  else
    default_dir(a.operands[0], dir, sizeof dir);
  o.dir = dir;
  /* every refusal before anything is written: the user's --set lines, --axes, the sweep's
     bound from its count, then every case through the run's guard */
  sweep_estimate est;
  /* the cases at once on one machine: a Slurm task runs cpus_per_task, an MPI rank one */
  int here = a.values[O_SLURM] ? (s.slurm.cpus_per_task > 0 ? s.slurm.cpus_per_task : 1)
             : a.values[O_MPI] ? 1
                               : o.jobs;
  if ((rc = sweep_guard_spec(&s, a.sets, a.nsets, here, a.allow_long, &est, &err))) goto cleanup;
  if ((rc = check_axes(&s, a.values[O_AXES], &err))) goto cleanup;
  if ((rc = sweep_dir_check(dir, &err))) goto cleanup;
  if ((rc = sweep_plan_build(&s, &p, &err))) goto cleanup;
  sweep_plan_user_sets(&p, a.sets, a.nsets);
  if (!a.values[O_GATHER] &&
      (rc = sweep_guard_cases(&s, &p, here, o.keep_runs, a.allow_long, &est, &err)))
    goto cleanup;
  if ((rc = check_out(dir, a.operands[0], a.values[O_DRY] != NULL, &err))) goto cleanup;
  if ((rc = take_lock(&a, dir, &err))) goto cleanup;
  if (a.values[O_SLURM]) {
    rc = slurm(&a, &s, &p, &o, &err);
    if (rc || !a.values[O_WAIT]) goto cleanup;
  } else if (a.values[O_MPI]) {
    rc = sweep_mpi_main(&argc, &argv, &s, &p, &o, a.values[O_PARTIAL] != NULL, a.values[O_AXES],
                        &err);
    if (rc >= 0) goto summary;
    rc = PX_OK; /* a worker rank: rank 0 reports */
    goto cleanup;
  } else if (!a.values[O_GATHER]) {
    char probe[4200];
    snprintf(probe, sizeof probe, "%s/cases/0.json", dir);
    if ((rc = px_mkdir_parents(probe, &err))) goto cleanup;
    if (!o.resume && !o.shard_n) sweep_clear_cases(dir);
    if ((rc = sweep_exec(&s, &p, &o, &err)) || o.shard_n) goto cleanup;
  }
  rc = sweep_gather(&s, &p, &o, a.values[O_PARTIAL] != NULL, a.values[O_AXES], NULL, &err);
summary:
  rc = report(rc, &err, &o);
  sweep_plan_free(&p);
  sweep_spec_free(&s);
  return rc;
cleanup:
  sweep_plan_free(&p);
  sweep_spec_free(&s);
  if (rc && rc != PX_FAIL) {
    name_rank(&a, &err);
    return cli_fail(&err);
  }
  return rc;
}
