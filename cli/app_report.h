/* Pieces of the run report that `pitchx paper` reuses. Private to cli/. */
#ifndef PITCHX_CLI_APP_REPORT_H
#define PITCHX_CLI_APP_REPORT_H

#include "app.h"
#include "report.h"

#define APP_NFIG 5
typedef struct app_figs {
  char *svg[APP_NFIG]; /* Fig. 5, 6a, 6b, 6c/d, difference; NULL when not drawn */
  double *diff;
} app_figs;
extern const char *const app_fig_captions[APP_NFIG];

const char *app_sundials_version(void);
const char *app_ode_version(void);
const cmp_channel *app_channel(const app_run *r, const char *name);
int app_figures(const app_run *r, app_figs *f, px_err *err);
void app_figs_free(app_figs *f);
/* the equilibrium object and the modes array (cli/cmd_static.c) */
void app_json_equilibrium(report_json *j, const analytic_equilibrium *eq);
void app_json_modes(report_json *j, const analytic_modes *md);
void app_json_header(report_json *j, const char *command, int det);
void app_json_run_members(report_json *j, const app_run *r, int det);
void app_json_comparison(report_json *j, const cmp_result *c);
size_t app_junit_cases(const app_run *r, report_case *cases, size_t max, char (*store)[256],
                       int det);
void app_html_reading(report_html *h, const app_run *r, const app_figs *figs, int level);
size_t app_summary_rows(const app_run *r, char (*cell)[64], size_t maxrows);
/* terrain.csv of r (t_s, x_m, terrain_m) at path, atomically. */
int app_write_terrain_csv(const app_run *r, const char *path, px_err *err);

#endif
