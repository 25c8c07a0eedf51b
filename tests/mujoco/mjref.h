/* Shared helpers of the mujoco tests: the analytic model as the reference (tests only; mujoco/
 * never uses it), a MuJoCo run into memory, and the compare module's default verdict. */
#ifndef PITCHX_TESTS_MUJOCO_MJREF_H
#define PITCHX_TESTS_MUJOCO_MJREF_H

#include "analytic.h"
#include "compare.h"
#include "mujoco.h"

/* The analytic model's settled run of c on ter (its own KINSOL equilibrium at Y(0)). */
int mjref_analytic(const cfg_config *c, const terrain *ter, trace *tr, px_err *err);

/* mujoco_create, mujoco_settle, mujoco_run into tr; eq and st may be NULL. */
int mjref_mujoco(const cfg_config *c, const terrain *ter, trace *tr, mujoco_equilibrium *eq,
                 run_stats *st, px_err *err);

/* cmp_compare(ref, test) with c's [compare] defaults (the default gates); res must be freed.
 * Returns cmp_compare's status. */
int mjref_compare(const cfg_config *c, const trace *ref, const trace *test, cmp_result *res);

/* The smallest margin over res's criteria, and the criterion's name in *which. */
double mjref_min_margin(const cmp_result *res, const char **which);

/* The NRMSE of channel name in res (NaN when absent). */
double mjref_nrmse(const cmp_result *res, const char *name);

/* Flat terrain at height y. */
int mjref_flat(double y, terrain *tr);

#endif
