/* The criteria as a person reads them (report.md and report.html of run, paper and compare):
 * each criterion's name in words with its unit, measured and allowed values in the unit the
 * sentence uses (%, dB), the margin report.json gives, the reason of a failing row, and the
 * failing criteria as a list. report.json and junit.xml keep the identifiers. */
#include "pages.h"
#include "pages_internal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *const run_criteria_header[RUN_CRIT_COLS] = {
    "criterion", "measured", "allowed", "margin (≥ 1 passes)", "verdict", "why it fails"};

/* a channel's symbol for people: "θ̈" for theta_ddot_rad_s2; NULL when it has none */
static const char *symbol_of(const char *channel) {
  static const char *const map[][2] = {{"theta_ddot_rad_s2", "θ̈"},
                                       {"theta_dot_rad_s", "θ̇"},
                                       {"theta_rad", "θ"},
                                       {"phi_ddot_rad_s2", "φ̈"},
                                       {"phi_dot_rad_s", "φ̇"},
                                       {"phi_rad", "φ"},
                                       {"az_m_s2", "a_z"},
                                       {"tire_force_N", "tyre force"},
                                       {"terrain_m", "terrain Y"},
                                       {"torsion_torque_Nm", "torsion torque"},
                                       {"strut_torque_Nm", "strut torque"}};
  for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
    if (!strcmp(channel, map[i][0])) return map[i][1];
  return NULL;
}

/* "θ̈" and " (rad/s²)" (the channel name, and "" for a unit its name does not carry) */
static void channel_words(const char *channel, char *sym, char *unit, size_t n) {
  const char *s = symbol_of(channel), *u = run_unit_of(channel);
  snprintf(sym, n, "%s", s ? s : channel);
  if (*u)
    snprintf(unit, n, " (%s)", u);
  else
    unit[0] = '\0';
}

/* the ride metric a criterion "ride_METRIC_rel" holds to account (NULL: none) */
static const char *ride_metric(const char *name) {
  for (int m = 0; m < RUN_RIDE_N; m++) {
    size_t k = strlen(run_ride_metrics[m].json);
    if (!strncmp(name, run_ride_metrics[m].json, k) && !strcmp(name + k, "_rel"))
      return run_ride_metrics[m].label;
  }
  return NULL;
}

static int is_same_verdict(const cmp_criterion *k) {
  return !strcmp(k->name, "ride_same_verdict");
}

/* a relative or fractional criterion: its values are printed in % */
static int in_percent(const cmp_criterion *k) {
  return (k->kind != CMP_K_CORR && k->kind != CMP_K_BAND) && !is_same_verdict(k);
}

void run_criterion_label(const cmp_criterion *k, char *buf, size_t n) {
  char ch[64], u[64];
  channel_words(k->channel, ch, u, sizeof ch);
  const char *ride = ride_metric(k->name);
  if (ride) {
    snprintf(buf, n, "ride: %s, relative deviation", ride);
    return;
  }
  if (is_same_verdict(k)) {
    snprintf(buf, n, "ride: the same verdicts against the absorbed-power and shock limits");
    return;
  }
  switch (k->kind) {
  case CMP_K_PEAK:
    snprintf(buf, n, "peak |%s|%s, relative deviation", ch, u);
    break;
  case CMP_K_RMS:
    snprintf(buf, n, "RMS of %s%s, relative deviation", ch, u);
    break;
  case CMP_K_NRMSE:
    snprintf(buf, n, "NRMSE of %s: error RMS / reference SD", ch);
    break;
  case CMP_K_CORR:
    snprintf(buf, n, "correlation of %s with the reference", ch);
    break;
  case CMP_K_TUBE:
    snprintf(buf, n, "points of %s outside its tube", ch);
    break;
  case CMP_K_BAND:
    snprintf(buf, n, "⅓-octave band levels of %s, largest difference", ch);
    break;
  default:
    snprintf(buf, n, "%s %s", ch, k->name);
  }
}

/* a correlation with the digits that tell it from its tolerance (0.9999982 against 0.9999,
 * never "1"), at least 4 and at most 12 decimals */
void run_corr_digits(double v, double tol, char *mv, char *mt, size_t n) {
  for (int d = 4; d <= 12; d++) {
    snprintf(mv, n, "%.*f", d, v);
    snprintf(mt, n, "≥ %.*f", d, tol);
    int tells = strcmp(mv, mt + strlen("≥ ")) != 0 || v == tol;
    int looks_one = v < 1 && !strncmp(mv, "1.", 2);
    if (tells && !looks_one) break;
  }
}

void run_criterion_values(const cmp_criterion *k, char *mv, char *mt, size_t n) {
  double v = k->value, tol = k->tolerance;
  if (!isfinite(v)) {
    snprintf(mv, n, "not finite");
  } else if (is_same_verdict(k)) {
    snprintf(mv, n, "%s", v == 0 ? "the same" : "different");
  } else if (k->kind == CMP_K_CORR) {
    run_corr_digits(v, tol, mv, mt, n);
    return;
  } else if (k->kind == CMP_K_BAND) {
    snprintf(mv, n, "%.3g dB", v);
  } else if (k->kind == CMP_K_PEAK || k->kind == CMP_K_RMS) {
    snprintf(mv, n, "%+.3g %%", 100 * v);
  } else {
    snprintf(mv, n, "%.3g %%", 100 * v);
  }
  if (is_same_verdict(k))
    snprintf(mt, n, "the same");
  else if (k->kind == CMP_K_BAND)
    snprintf(mt, n, "±%.3g dB", tol);
  else if (k->abs_floor > 0)
    snprintf(mt, n, "±%.3g %% or ±%.3g %s", 100 * tol, k->abs_floor, k->abs_floor_unit);
  else if (k->kind == CMP_K_PEAK || k->kind == CMP_K_RMS || ride_metric(k->name))
    snprintf(mt, n, "±%.3g %%", 100 * tol);
  else if (in_percent(k))
    snprintf(mt, n, "≤ %.3g %%", 100 * tol);
  else
    snprintf(mt, n, "%.6g", tol);
}

/* why criterion k fails: "-0.0413 % is outside ±0.0001 %, 413 times the allowance" (the
 * ride's verdict criterion: its own sentence, which names the verdicts that differ) */
static void failing_reason(const cmp_result *c, const cmp_criterion *k, char *buf, size_t n) {
  if (is_same_verdict(k)) {
    run_criterion_sentence(c, k, buf, n);
    return;
  }
  char mv[96], mt[96];
  run_criterion_values(k, mv, mt, sizeof mv);
  const char *how = k->kind == CMP_K_CORR                             ? "below"
                    : k->kind == CMP_K_NRMSE || k->kind == CMP_K_TUBE ? "above"
                                                                      : "outside";
  snprintf(buf, n, "%s is %s %s", mv, how, mt);
  size_t len = strlen(buf);
  if (isfinite(k->margin) && k->margin > 0)
    snprintf(buf + len, n - len, ", %.3g times the allowance", 1 / k->margin);
}

int run_criteria_cells(const cmp_result *c, run_criteria_table *t) {
  size_t n = c->ncrit ? RUN_CRIT_COLS * c->ncrit : 1;
  t->text = calloc(n, sizeof *t->text);
  t->cells = calloc(n, sizeof *t->cells);
  if (!t->text || !t->cells) {
    run_criteria_free(t);
    return 0;
  }
  for (size_t i = 0; i < c->ncrit; i++) {
    const cmp_criterion *k = &c->crit[i];
    char(*row)[RUN_CRIT_CELL] = t->text + RUN_CRIT_COLS * i;
    run_criterion_label(k, row[0], RUN_CRIT_CELL);
    run_criterion_values(k, row[1], row[2], RUN_CRIT_CELL);
    if (isinf(k->margin))
      snprintf(row[3], RUN_CRIT_CELL, "no limit (measured 0)");
    else if (isfinite(k->margin))
      snprintf(row[3], RUN_CRIT_CELL, "%.3g", k->margin);
    else
      snprintf(row[3], RUN_CRIT_CELL, "-");
    snprintf(row[4], RUN_CRIT_CELL, "%s", k->pass ? "pass" : "fail");
    if (!k->pass) failing_reason(c, k, row[5], RUN_CRIT_CELL);
    for (int j = 0; j < RUN_CRIT_COLS; j++)
      t->cells[RUN_CRIT_COLS * i + j] = row[j];
  }
  return 1;
}

void run_criteria_free(run_criteria_table *t) {
  free(t->text);
  free(t->cells);
  t->text = NULL;
  t->cells = NULL;
}

size_t run_failing_words(const cmp_result *c, char *buf, size_t n) {
  size_t fail = 0;
  for (size_t i = 0; i < c->ncrit; i++)
    fail += !c->crit[i].pass;
  if (!fail)
    snprintf(buf, n, "all %zu criteria pass", c->ncrit);
  else
    snprintf(buf, n, "%zu of %zu criteria fail: ", fail, c->ncrit);
  const char *sep = "";
  for (size_t i = 0; i < c->ncrit && fail; i++) {
    if (c->crit[i].pass) continue;
    char lab[200];
    run_criterion_label(&c->crit[i], lab, sizeof lab);
    size_t len = strlen(buf);
    if (len + 1 < n) snprintf(buf + len, n - len, "%s%s", sep, lab);
    sep = "; ";
  }
  return strlen(buf);
}

/* one failing criterion as a list item: its name, then why it fails */
static void failing_item(const cmp_result *c, const cmp_criterion *k, char *buf, size_t n) {
  char lab[200], why[512];
  run_criterion_label(k, lab, sizeof lab);
  failing_reason(c, k, why, sizeof why);
  snprintf(buf, n, "%s: %s", lab, why);
}

void run_md_verdict(FILE *f, const cmp_result *c, const char *suffix) {
  char words[2048];
  run_failing_words(c, words, sizeof words);
  size_t fail = 0;
  for (size_t i = 0; i < c->ncrit; i++)
    fail += !c->crit[i].pass;
  if (!fail) {
    fprintf(f, "\n**PASS**: %s%s.\n", words, suffix);
    return;
  }
  fprintf(f, "\n**FAIL**: %zu of %zu criteria fail%s:\n\n", fail, c->ncrit, suffix);
  for (size_t i = 0; i < c->ncrit; i++) {
    if (c->crit[i].pass) continue;
    failing_item(c, &c->crit[i], words, sizeof words);
    fprintf(f, "- %s\n", words);
  }
}

void run_html_verdict_list(report_html *h, const cmp_result *c, const char *suffix) {
  size_t fail = 0;
  for (size_t i = 0; i < c->ncrit; i++)
    fail += !c->crit[i].pass;
  char words[2048];
  if (!fail) {
    snprintf(words, sizeof words, "all %zu criteria pass%s.", c->ncrit, suffix);
    report_html_outcome(h, 1, words);
    return;
  }
  snprintf(words, sizeof words, "%zu of %zu criteria fail%s:", fail, c->ncrit, suffix);
  report_html_outcome(h, 0, words);
  char(*item)[700] = calloc(fail, sizeof *item);
  const char **items = calloc(fail, sizeof *items);
  size_t m = 0;
  for (size_t i = 0; i < c->ncrit && item && items; i++) {
    if (c->crit[i].pass) continue;
    failing_item(c, &c->crit[i], item[m], sizeof item[m]);
    items[m] = item[m];
    m++;
  }
  report_html_list(h, items, m);
  free(item);
  free(items);
}
