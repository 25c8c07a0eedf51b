/* pitchx CLI: the steps several commands share (terrain, settlement, both model runs, the
 * comparison) and the report assembly of `pitchx run` and `pitchx paper`. Private to cli/. */
#ifndef PITCHX_CLI_APP_H
#define PITCHX_CLI_APP_H

#include "analytic.h"
#include "compare.h"
#include "config.h"
#include "mbd.h"
#include "terrain.h"

#include <stdio.h>

/* Builds the terrain and settles the analytic station on Y(0). */
int app_settle(const cfg_config *c, terrain *tr, analytic_equilibrium *eq, px_err *err);

/* Prints the lift-off summary and solver statistics of one model run on stderr. */
void app_print_stats(FILE *f, const char *model, const cfg_config *c, const run_stats *st);

/* Everything one `pitchx run` produces for one config. */
typedef struct app_run {
  cfg_config cfg;
  terrain tr;
  analytic_equilibrium eq;
  analytic_modes modes;
  mbd_equilibrium meq;
  trace analytic, ode;
  run_stats st_analytic, st_ode;
  cmp_result cmp;
  int verdict;       /* PX_OK or PX_FAIL (cmp.status) */
  double t_settle_s; /* wall time per stage, s */
  double t_analytic_s;
  double t_ode_s;
  double t_compare_s;
  double t_report_s;
  /* the ODE engine process while it runs (app_run_begin .. app_run_end) */
  int ode_pid;
  void *ode_shared;
  size_t ode_bytes;
  int ode_reaped; /* 1 when app_run_ode_done has reaped the process; ode_status holds */
  int ode_status; /* its wait status */
  double t_begin;
  double t_ode_end; /* px_now() when the ODE process was seen to have ended */
} app_run;

/* Settles, runs both models on the same terrain samples and compares them (reference: the
 * analytic model). Returns PX_OK/PX_FAIL (the verdict) or PX_EINPUT/PX_ERUN. r must be
 * released with app_run_free in every case. */
int app_run_both(const cfg_config *c, app_run *r, px_err *err);

/* The same in two halves, so that several configs' engine processes run at once:
 * begin settles and starts the ODE model in its own process; end runs the analytic model,
 * collects the ODE trace and compares. Call app_run_end (or app_run_free) after a begin. */
int app_run_begin(const cfg_config *c, app_run *r, px_err *err);
int app_run_end(app_run *r, px_err *err);

/* app_run_end in two halves, so that a caller with several runs can compare (and write) the
 * first whose engine process has ended while another still runs: app_run_analytic runs the
 * analytic model (on failure it stops the ODE process); app_run_finish collects the ODE trace
 * (waiting for the process) and compares. app_run_end is the two in a row. */
int app_run_analytic(app_run *r, px_err *err);
int app_run_finish(app_run *r, px_err *err);

/* 1 when r's ODE process has ended (reaped without blocking; app_run_finish then does not
 * wait), 0 while it runs. */
int app_run_ode_done(app_run *r);
void app_run_free(app_run *r);

/* Writes analytic.csv, ode.csv, terrain.csv, report.json, junit.xml, report.md and
 * report.html for r into the folder dir (which exists). */
int app_write_run(const app_run *r, const char *dir, int deterministic, px_err *err);

/* The combined report of `pitchx paper` (both readings side by side) into dir. */
int app_write_paper(const app_run *printed, const app_run *knm, const char *dir, int deterministic,
                    px_err *err);

/* report.json (status "error"), junit.xml (one failing case "run_completed") and report.md
 * for a run that could not complete, into dir. */
int app_write_failure(const char *dir, const char *command, const char *name, const char *source,
                      const px_err *why, int det, px_err *err);

/* Ends a report file written through px_out after a writer returned rc (cli/app_fs.c). */
int app_out_finish(px_out *o, int rc, px_err *err);

/* Creates the parent folders of an output directory (cli/app_fs.c). */
int app_mkdir_parents(const char *path, px_err *err);

/* Joins dir and name into buf (PX_EINPUT when it does not fit). */
int app_path(char *buf, size_t n, const char *dir, const char *name, px_err *err);

#endif
