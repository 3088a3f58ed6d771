/*
 * batch_kvasnica.c - the CPU batch benchmark: the generated batch kernel
 * of diagrams/kvasnica_longitudinal.xml (kvasnica_longitudinal_batch.c,
 * included here with the model it includes) against hand_soa.c, the same
 * model written by hand in SoA form, side by side in one run, on one
 * thread.
 *
 *   batch_kvasnica [--instances N] [--reps R] [--stop T]
 *
 * N instances (default 4096, a multiple of BRT_BATCH_BLOCK) of the 30 s run at h = 0.01 (3000 rk4
 * steps); instance k has den(2) = 1.1338 * (1 + 0.01 k / N), so no two
 * are alike.  Each repetition times both kernels on fresh states; prints
 * the median instance-steps per second of each and of their ratio, and
 * checks that both agree on every instance's final dV to 1e-9.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "kvasnica_longitudinal_batch.c"
#include "hand_soa.h"

typedef kvasnica_longitudinal_Params P;
typedef kvasnica_longitudinal_States S;

static double
now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int
cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return x < y ? -1 : x > y;
}

static double
median(double *v, int n)
{
	qsort(v, (size_t)n, sizeof *v, cmp);
	return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int
main(int argc, char **argv)
{
	size_t n = 4096, k, j;
	int reps = 7, r, i;
	double stop = 30, h = 0.01;
	P *p;
	double *psoa, *x0, *gx, *gy, *rate_g, *rate_h, *ratio, worst = 0;
	HandSoa hs;
	brt_BatchRun run;
	long long steps;

	for (i = 1; i + 1 < argc; i += 2) {
		if (strcmp(argv[i], "--instances") == 0)
			n = (size_t)atol(argv[i + 1]);
		else if (strcmp(argv[i], "--reps") == 0)
			reps = atoi(argv[i + 1]);
		else if (strcmp(argv[i], "--stop") == 0)
			stop = atof(argv[i + 1]);
	}
	steps = (long long)floor(stop / h + 1e-9);
	p = malloc(n * sizeof *p);
	psoa = malloc(n * sizeof *p);
	x0 = malloc(16 * n * sizeof *x0);
	gx = malloc(16 * n * sizeof *gx);
	gy = malloc(6 * n * sizeof *gy);
	hs.n = n;
	hs.x = malloc(16 * n * sizeof *hs.x);
	hs.q = malloc(4 * n * sizeof *hs.q);
	hs.c = malloc(16 * n * sizeof *hs.c);
	rate_g = malloc((size_t)reps * sizeof *rate_g);
	rate_h = malloc((size_t)reps * sizeof *rate_h);
	ratio = malloc((size_t)reps * sizeof *ratio);
	if (!p || !psoa || !x0 || !gx || !gy || !hs.x || !hs.q || !hs.c ||
	    !rate_g || !rate_h || !ratio) {
		fputs("batch_kvasnica: out of memory\n", stderr);
		return 1;
	}
	for (k = 0; k < n; k++) {
		S s;
		kvasnica_longitudinal_default_params(&p[k]);
		p[k].den[1] = 1.1338 * (1 + 0.01 * (double)k / (double)n);
		kvasnica_longitudinal_derive_params(&p[k]);
		kvasnica_longitudinal_init(&s, &p[k]);
		for (j = 0; j < kvasnica_longitudinal_NP; j++)
			psoa[brt_batch_at(k, j, kvasnica_longitudinal_NP)] =
			    ((const double *)&p[k])[j];
		for (j = 0; j < 16; j++)
			x0[brt_batch_at(k, j, 16)] = ((double *)&s)[j];
		for (j = 0; j < 4; j++)
			hs.q[j * n + k] = p[k].den[4 - j] / p[k].den[0];
		for (j = 0; j < 4; j++) {
			hs.c[(0 * 4 + j) * n + k] = p[k].V_throttle_c[j];
			hs.c[(1 * 4 + j) * n + k] = p[k].V_elevator_c[j];
			hs.c[(2 * 4 + j) * n + k] = p[k].alpha_throttle_c[j];
			hs.c[(3 * 4 + j) * n + k] = p[k].alpha_elevator_c[j];
		}
	}
	memset(&run, 0, sizeof run);
	run.method = BRT_RK4;
	run.h = h;
	run.stop = (double)steps * h;
	run.nsteps = steps;
	run.decimate = 1;
	run.n = n;
	run.x = gx;
	run.p = psoa;
	run.y = gy;
	run.nrows = 1;
	for (r = 0; r < reps; r++) {
		double t0, t1, t2;
		memcpy(gx, x0, 16 * n * sizeof *gx);
		for (k = 0; k < n; k++)     /* the hand layout: x[(f*4+j)*n + k] */
			for (j = 0; j < 16; j++)
				hs.x[(j % 4 * 4 + j / 4) * n + k] = x0[brt_batch_at(k, j, 16)];
		t0 = now();
		kvasnica_longitudinal_batch.run(&run, 0, n);
		t1 = now();
		hand_soa_run(&hs, steps, h);
		t2 = now();
		rate_g[r] = (double)n * (double)steps / (t1 - t0);
		rate_h[r] = (double)n * (double)steps / (t2 - t1);
		ratio[r] = rate_g[r] / rate_h[r];
	}
	/* dV = V_throttle + V_elevator: output 4 of the generated model */
	for (k = 0; k < n; k++) {
		double g = gy[brt_batch_at(k, 4, 6)];
		double hd = hand_soa_output(&hs, 0, k) + hand_soa_output(&hs, 1, k);
		double e = fabs(g - hd) / (fabs(hd) > 1 ? fabs(hd) : 1);
		if (e > worst)
			worst = e;
	}
	printf("instances %zu, %lld rk4 steps each, %d repetitions, one thread\n",
	       n, steps, reps);
	printf("  generated batch  %.3e instance-steps/s\n", median(rate_g, reps));
	printf("  hand-written SoA %.3e instance-steps/s\n", median(rate_h, reps));
	printf("  ratio generated/hand %.3f (median of the per-repetition ratios)\n",
	       median(ratio, reps));
	printf("  largest relative difference in final dV: %.2e\n", worst);
	free(p);
	free(psoa);
	free(x0);
	free(gx);
	free(gy);
	free(hs.x);
	free(hs.q);
	free(hs.c);
	free(rate_g);
	free(rate_h);
	free(ratio);
	return worst > 1e-9;
}
