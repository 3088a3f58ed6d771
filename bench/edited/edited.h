/*
 * edited.h - hand-edited copies of blockc's RK4 step for the Kvasnica
 * model (the .c files beside this one), timed by rk4_kvasnica as evidence for
 * changes to the emitter.  They take the generated structs and the same
 * arguments as kvasnica_longitudinal_step, and support BRT_RK4 only.
 */
#ifndef BENCH_EDITED_H
#define BENCH_EDITED_H

#include "kvasnica_longitudinal.h"

void unrolled_step(brt_Method method, double t, double h, kvasnica_longitudinal_States *x,
    const kvasnica_longitudinal_Inputs *u, const kvasnica_longitudinal_Params *p);
void batched_step(brt_Method method, double t, double h, kvasnica_longitudinal_States *x,
    const kvasnica_longitudinal_Inputs *u, const kvasnica_longitudinal_Params *p);

#endif
