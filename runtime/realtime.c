/*
 * realtime.c - pacing a run to the wall clock (--realtime).
 *
 * Step k may start no earlier than start + t_k on CLOCK_MONOTONIC.  Each
 * wait sleeps with clock_nanosleep(TIMER_ABSTIME) until that absolute
 * deadline, so sleep overshoot never adds up the way relative sleeps of h
 * would.  A step that ends after the next deadline is an overrun: the
 * next step starts at once and no step is skipped, so the simulated time
 * stays tied to the schedule and a late run catches up by running steps
 * back to back, never by dropping them (a skipped step would change the
 * result, which must match a run without --realtime bit for bit).  With
 * --stop-on-overrun the caller ends the run at the first overrun instead.
 *
 * The lateness of every step's start (wake-up or overrun time minus its
 * deadline) goes into min, max and Welford's running mean and variance,
 * which stay accurate where a plain sum of squares would cancel.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <string.h>
#include <time.h>

#include "brt.h"

static long long
now_ns(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (long long)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

void
brt_pacer_start(brt_Pacer *pc)
{
	memset(pc, 0, sizeof *pc);
	pc->min = INFINITY;
	pc->max = -INFINITY;
	pc->start_ns = now_ns();
}

int
brt_pacer_wait(brt_Pacer *pc, double t)
{
	long long deadline = pc->start_ns + llround(t * 1e9), now;
	struct timespec ts;
	double late, d;
	int over = 0;

	now = now_ns();
	if (now > deadline) {
		pc->overruns++;
		over = 1;
	} else {
		ts.tv_sec = (time_t)(deadline / 1000000000LL);
		ts.tv_nsec = (long)(deadline % 1000000000LL);
		/* a caught SIGINT or SIGTERM ends the run at once */
		while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL)
		       == EINTR && !brt_signal_caught())
			;
		now = now_ns();
	}
	late = (double)(now - deadline) * 1e-9;
	pc->last = late;
	pc->steps++;
	if (late < pc->min)
		pc->min = late;
	if (late > pc->max)
		pc->max = late;
	d = late - pc->mean;
	pc->mean += d / (double)pc->steps;
	pc->m2 += d * (late - pc->mean);
	return over;
}

void
brt_pacer_report(FILE *f, const brt_Model *m, const brt_Pacer *pc)
{
	double sd = pc->steps > 1 ? sqrt(pc->m2 / (double)(pc->steps - 1)) : 0;

	if (pc->steps == 0) {
		fprintf(f, "%s: realtime: 0 steps\n", m->name);
		return;
	}
	fprintf(f, "%s: realtime: %lld steps, %lld overruns; lateness "
	        "min %.1f mean %.1f max %.1f stddev %.1f us\n", m->name,
	        pc->steps, pc->overruns, pc->min * 1e6, pc->mean * 1e6,
	        pc->max * 1e6, sd * 1e6);
}
