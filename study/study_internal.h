/* Shared by the study's writers (study/report.c, study/report_html.c). Private to study/. */
#ifndef PITCHX_STUDY_INTERNAL_H
#define PITCHX_STUDY_INTERNAL_H

#include "report.h"
#include "study.h"

/* "reference", "tolerance-ladder", "step-ladder", ... for an enum study_role */
const char *study_role_name(int role);
/* "rtol 1e-08" or "step 0.001 s" */
void study_fmt_setting(char *buf, size_t n, const study_row *w);
/* "%.3f" of the fitted order, or "not in the asymptotic range" */
void study_fmt_order(char *buf, size_t n, const study_asym *a);
/* %.3g, or "-" for a number that is not finite */
void study_fmt_g(char *buf, size_t n, double v);

int study_write_html(const study_result *r, const cfg_config *c, const char *path, px_err *err);

#endif
