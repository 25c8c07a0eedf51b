/* Private to compare/: the pieces cmp_compare assembles. */
#ifndef PITCHX_COMPARE_INTERNAL_H
#define PITCHX_COMPARE_INTERNAL_H

#include "compare.h"

/* time-domain metrics of one channel on the common grid (fills the time-domain fields) */
int cmp_time_metrics(const double *t, const double *ref, const double *test, size_t n, double dt,
                     size_t maxlag, cmp_channel *c);

/* Welch PSDs, coherence, peaks and bands of one channel; res holds the spectral grid */
int cmp_spectral_metrics(const double *ref, const double *test, const cmp_result *res,
                         cmp_channel *c);

/* builds the shared spectral grid of res (welch_len, freq_Hz, bands) */
int cmp_spectral_grid(cmp_result *res, double welch_segment_s);

/* tube test of the test column (jt of test, times scale) against column jr of ref */
int cmp_tube(const cmp_table *ref, int jr, const cmp_table *test, int jt, double scale, double t0,
             double t1, const cfg_compare *cfg, cmp_channel *c);

/* parabolic vertex offset in (-0.5, 0.5)-ish of three equally spaced samples */
double cmp_parabolic(double ym, double y0, double yp);

#endif
