/* libpitchx: every public header at once. #include <pitchx/pitchx.h>, link pitchx::pitchx
 * (CMake) or `pkg-config --cflags --libs pitchx`. */
#ifndef PITCHX_PITCHX_H
#define PITCHX_PITCHX_H

#include "analytic.h"
#include "compare.h"
#include "config.h"
#include "core.h"
#include "mbd.h"
#include "models.h"
#include "mujoco.h"
#include "pages.h"
#include "report.h"
#include "ride.h"
#include "run.h"
#include "speed.h"
#include "study.h"
#include "sweep.h"
#include "terrain.h"
#include "trace.h"
#include "vehicle.h"

#endif
