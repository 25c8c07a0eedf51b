/* Shared helpers of the mbd tests: the analytic model as the reference (tests only; mbd/
 * itself never uses it), the built-in measured course, peak and RMS. */
#ifndef PITCHX_TESTS_MBD_REF_H
#define PITCHX_TESTS_MBD_REF_H

#include "analytic.h"
#include "mbd.h"

#include <stddef.h>

/* analytic_simulate of c from x0 into tr (cvode-bdf at the config's tolerances). */
int ref_analytic(const cfg_config *c, const terrain *ter, const double x0[4], trace *tr);

/* Peak |x| and RMS of x over rows [i0, n). */
void ref_peak_rms(const double *x, size_t i0, size_t n, double *peak, double *rms);

/* RMS of a - b over rows [i0, n). */
double ref_rms_diff(const double *a, const double *b, size_t i0, size_t n);

/* Flat terrain at height y, long enough for any test. */
int ref_flat(double y, terrain *tr);

/* Largest-magnitude DFT peak of x (n samples at fs Hz, mean removed, Hann window) between
 * f_lo and f_hi, located on a fine grid and refined by a parabola, Hz. */
double ref_peak_freq(const double *x, size_t n, double fs, double f_lo, double f_hi);

/* The built-in measured 1.5-inch course (profile apg) as c->terrain has it. */
int ref_course(const cfg_config *c, double duration_s, terrain *tr);

#endif
