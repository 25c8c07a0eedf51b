/* A program outside pitchx that links the installed library: the static equilibrium and the
 * linearized modes of the paper's station (preset paper-knm) over a range of torsion-bar
 * stiffness k, as a table on stdout.
 *
 * For each k the station settles under gravity on flat ground (Y = 0), where eq. (1) and (4)
 * with every rate zero give the residual R(theta, phi) = 0 (KINSOL); the modes are the
 * eigenvalues of the 4x4 state matrix A = d(q, q')'/d(q, q') about that pose (LAPACKE):
 * fn = |lambda| / 2 pi, zeta = -Re(lambda) / |lambda|.
 *
 * usage: stiffness_sweep [K_MIN_Nm_per_rad K_MAX_Nm_per_rad N]   (default 5000 20000 7)
 * exit status: 0, 2 bad arguments, 3 a solve failed. */
#include <pitchx/pitchx.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int parse(const char *s, double *v) {
  char *end;
  *v = strtod(s, &end);
  return end != s && *end == '\0' && isfinite(*v) && *v > 0;
}

int main(int argc, char **argv) {
  double kmin = 5000, kmax = 20000, n = 7;
  if (argc != 1 && argc != 4) {
    fprintf(stderr, "usage: %s [K_MIN_Nm_per_rad K_MAX_Nm_per_rad N]\n", argv[0]);
    return PX_EINPUT;
  }
  if (argc == 4 && !(parse(argv[1], &kmin) && parse(argv[2], &kmax) && parse(argv[3], &n) &&
                     kmax >= kmin && n >= 1 && n <= 1000)) {
    fprintf(stderr, "%s: read '%s %s %s'; accepted: 0 < K_MIN <= K_MAX, 1 <= N <= 1000\n", argv[0],
            argv[1], argv[2], argv[3]);
    return PX_EINPUT;
  }
  cfg_config c;
  px_err err = {0};
  if (cfg_preset("paper-knm", &c, &err)) {
    fprintf(stderr, "%s\n", err.msg);
    return err.code;
  }
  printf("k_Nm_per_rad,theta_eq_deg,phi_eq_deg,stable,mode1_fn_hz,mode1_zeta,mode2_fn_hz,"
         "mode2_zeta\n");
  int steps = (int)n;
  for (int i = 0; i < steps; i++) {
    c.vehicle.station[0].k = steps == 1 ? kmin : kmin + (kmax - kmin) * i / (steps - 1);
    analytic_equilibrium eq;
    analytic_modes md;
    if (analytic_equilibrium_solve(&c.vehicle, 0.0, &eq, &err) ||
        analytic_modes_compute(&c.vehicle, &eq, &md, &err)) {
      fprintf(stderr, "k = %g N m/rad: %s (%s)\n", c.vehicle.station[0].k, err.msg,
              px_strerror(err.code));
      return PX_ERUN;
    }
    printf("%.6g,%.6f,%.6f,%d", c.vehicle.station[0].k, eq.theta * 180 / M_PI, eq.phi * 180 / M_PI,
           md.stable);
    for (int m = 0; m < 2; m++)
      if (m < md.n)
        printf(",%.6g,%.6g", md.mode[m].fn_hz, md.mode[m].zeta);
      else
        printf(",,");
    printf("\n");
  }
  return PX_OK;
}
