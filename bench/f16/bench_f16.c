/*
 * bench_f16.c - one RK4 step of NASA's F-16 (diagrams/f16/f16.xml), the
 * generated f16_step alone: no runner, no trace.
 *
 *   bench_f16 [--steps N] [--rounds R] [NAME=VALUE ...]
 *
 * NAME=VALUE sets a scalar tunable parameter before f16_derive_params
 * (run.sh passes the trim's and the case's values).  Flies N steps
 * (default 180 000: 1 800 s at NASA's 0.01 s) R times (default 5) from the
 * same start and prints the best time per step, the real-time factor at
 * the diagram's step, and the final altitude (so that the work cannot be
 * optimised away, and a run can be compared).
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "f16.h"

static double
now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int
set(f16_Params *p, const char *arg)
{
	const char *eq = strchr(arg, '=');
	int i;
	if (!eq)
		return 0;
	for (i = 0; i < f16_model.ntunable; i++) {
		const brt_Field *f = &f16_model.tunable_fields[i];
		if (f->width == 1 && strlen(f->name) == (size_t)(eq - arg) &&
		    strncmp(f->name, arg, (size_t)(eq - arg)) == 0) {
			*(double *)(void *)((char *)p + f->offset) = strtod(eq + 1, NULL);
			return 1;
		}
	}
	return 0;
}

int
main(int argc, char **argv)
{
	static f16_Params p;
	static f16_States x;
	static f16_Inputs u;
	static f16_Outputs y;
	long steps = 180000, k;
	int rounds = 5, r, i;
	double h = f16_model.step_size, best = 1e30;

	f16_default_params(&p);
	for (i = 1; i < argc; i++) {
		if (strcmp(argv[i], "--steps") == 0 && i + 1 < argc)
			steps = atol(argv[++i]);
		else if (strcmp(argv[i], "--rounds") == 0 && i + 1 < argc)
			rounds = atoi(argv[++i]);
		else if (!set(&p, argv[i])) {
			fprintf(stderr, "bench_f16: not a scalar parameter: %s\n", argv[i]);
			return 2;
		}
	}
	f16_derive_params(&p);
	for (r = 0; r < rounds; r++) {
		double t0;
		f16_init(&x, &p);
		t0 = now();
		for (k = 0; k < steps; k++) {
			u.t0 = (double)k * h;
			f16_step(BRT_RK4, u.t0, h, &x, &u, &p);
		}
		t0 = now() - t0;
		best = t0 < best ? t0 : best;
	}
	u.t0 = (double)steps * h;
	f16_outputs(u.t0, &x, &u, &p, &y);
	printf("%ld RK4 steps of %g s, best of %d: %.0f ns per step, real-time "
	       "factor %.0f; altitude at %g s: %.6f ft\n", steps, h, rounds,
	       1e9 * best / (double)steps, h * (double)steps / best, u.t0,
	       y.altitudeMsl_ft);
	return 0;
}
