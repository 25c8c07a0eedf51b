/* The umbrella header compiles on its own, as a consumer includes it, and declares a function
 * of each module (a missing include fails the build). */
#include <pitchx/pitchx.h>

#include <stdio.h>

typedef void (*any_fn)(void);

int main(void) {
  const any_fn fns[] = {
      (any_fn)px_strerror,        (any_fn)cfg_defaults,       (any_fn)terrain_build,
      (any_fn)vehicle_tire_force, (any_fn)analytic_row,       (any_fn)mbd_point_x,
      (any_fn)cmp_table_free,     (any_fn)ride_rms,           (any_fn)report_fmt_shortest,
      (any_fn)run_both,           (any_fn)study_plan_default, (any_fn)sweep_exec};
  int n = 0;
  for (size_t i = 0; i < sizeof fns / sizeof fns[0]; i++)
    n += fns[i] != NULL;
  printf("umbrella: %d modules' functions declared\n", n);
  return n == (int)(sizeof fns / sizeof fns[0]) ? 0 : 1;
}
