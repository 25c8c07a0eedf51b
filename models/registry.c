/* The registry: the built-in engines, one line each, then what model_register adds. */
#include "models.h"

#include <string.h>

static const model_ops *const builtin[] = {
    &model_analytic_ops, /* the reference: the paper's equations (analytic/) */
    &model_ode_ops,      /* the station as rigid bodies in ODE (mbd/) */
    &model_mujoco_ops,   /* the station in generalized coordinates in MuJoCo (mujoco/) */
};
#define NBUILTIN (sizeof builtin / sizeof builtin[0])

static const model_ops *added[MODEL_MAX];
static size_t nadded;

size_t model_count(void) {
  return NBUILTIN + nadded;
}

const model_ops *model_at(size_t i) {
  if (i < NBUILTIN) return builtin[i];
  i -= NBUILTIN;
  return i < nadded ? added[i] : NULL;
}

const model_ops *model_find(const char *name) {
  if (!name) return NULL;
  for (size_t i = 0; i < model_count(); i++)
    if (strcmp(model_at(i)->name, name) == 0) return model_at(i);
  return NULL;
}

static int name_ok(const char *s) {
  if (!s || !*s) return 0;
  for (; *s; s++)
    if (!((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '-')) return 0;
  return 1;
}

int model_register(const model_ops *ops, px_err *err) {
  if (!ops) return px_errorf(err, PX_EINPUT, "model_register: the table is NULL");
  if (ops->version < 1 || ops->version > MODEL_OPS_VERSION)
    return px_errorf(err, PX_EINPUT,
                     "model_register: '%s': version: read %d; accepted: 1 to %d (this build's "
                     "MODEL_OPS_VERSION)",
                     ops->name ? ops->name : "?", ops->version, MODEL_OPS_VERSION);
  if (!name_ok(ops->name))
    return px_errorf(err, PX_EINPUT,
                     "model_register: name: read '%s'; accepted: lower-case letters, digits and "
                     "'-', not empty",
                     ops->name ? ops->name : "(null)");
  if (model_find(ops->name))
    return px_errorf(err, PX_EINPUT,
                     "model_register: name: read '%s'; accepted: a name not yet "
                     "registered",
                     ops->name);
  if (!ops->summary || !ops->engine_version || !ops->create || !ops->settle || !ops->simulate ||
      !ops->free)
    return px_errorf(err, PX_EINPUT,
                     "model_register: '%s': summary, engine_version, create, settle, simulate "
                     "and free are all required",
                     ops->name);
  if (nadded >= MODEL_MAX)
    return px_errorf(err, PX_ERUN, "model_register: '%s': the registry is full (%d added)",
                     ops->name, MODEL_MAX);
  added[nadded++] = ops;
  return PX_OK;
}

int model_check_all(const cfg_config *c, px_err *err) {
  for (size_t i = 0; i < model_count(); i++) {
    int (*check)(const cfg_config *, px_err *) = MODEL_OP4(model_at(i), check);
    int rc = check ? check(c, err) : PX_OK;
    if (rc != PX_OK) return rc;
  }
  return PX_OK;
}

char *model_names(char *buf, size_t n, const char *sep) {
  size_t used = 0;
  if (!n) return buf;
  buf[0] = '\0';
  for (size_t i = 0; i < model_count() && used + 1 < n; i++) {
    const char *parts[2] = {i ? sep : "", model_at(i)->name};
    for (int k = 0; k < 2; k++)
      for (const char *p = parts[k]; *p && used + 1 < n; p++)
        buf[used++] = *p;
  }
  buf[used] = '\0';
  return buf;
}
