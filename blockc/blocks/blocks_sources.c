/*
 * blocks_sources.c - more sources: Counter and DigitalClock (at a
 * discrete rate), Chirp, RepeatingSequence and SignalGenerator (of the
 * time, continuous), RandomNumber, UniformRandomNumber and
 * BandLimitedWhiteNoise (seeded draws at a discrete rate).
 *
 * None has an input.  The continuous ones are expressions of the time t
 * at every stage, as the Sine is; the discrete ones are evaluated at
 * their sample hits and held between (emit_held), so that a counter or a
 * random draw is one value per hit whatever the solver.  Their memory is
 * a count: the Counter's value, the random blocks' number of draws.
 *
 * The random blocks call runtime/brt_random.h, where the generator is:
 * draw n of seed s is a pure function of (s, n) (SplitMix64 and
 * Box-Muller), so the state is a count that every backend keeps alike,
 * and the draws are the same bits in the single process, over MPI ranks
 * and in a batch.  Semantics are those of the Simulink blocks of the same
 * names where Simulink states them; docs/blocks.md says where ours differ
 * (the random stream, SignalGenerator's square and sawtooth phase).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

static void
mem_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	bk_put(e, emit_mem(e, b, 0));
}

/* The value of scalar parameter `name` in the diagram. */
static double
pval(const Block *b, const char *name)
{
	return bk_pval(b, name)->e[0]->val;
}

/* ---- Counter ---------------------------------------------------------- */

/* Counts its sample hits: 0 at the first, up by one at each, back to 0
 * after `limit`.  Memory: the count. */
enum { CNT_LIMIT };

static int
counter_realize(Block *b)
{
	static const char *const n[] = {"limit", NULL};
	double lim;

	if (!bk_scalars_realize(b, n))
		return 0;
	lim = pval(b, "limit");
	if (!(lim >= 0 && lim == floor(lim) && lim <= 9007199254740992.0)) {
		diag_error(b->loc, "parameter 'limit' of Counter '%s' must be a "
		           "whole number from 0 to 2^53", b->path);
		return 0;
	}
	b->nd = 1;
	return 1;
}

static void
counter_update(Emit *e, const Block *b)
{
	const char *c = emit_mem(e, b, 0);
	buf_printf(e->b, "\t%s = %s >= %s ? 0.0 : %s + 1.0;\n", c, c,
	           emit_coef(e, b, CNT_LIMIT, 0), c);
}

/* ---- DigitalClock ----------------------------------------------------- */

/* y = t at its sample hits, held between (the emitters hold it). */
static void
dclock_output(Emit *e, const Block *b, int port, int i)
{
	(void)b, (void)port, (void)i;
	bk_put(e, emit_time(e));
}

/* ---- Chirp ------------------------------------------------------------ */

/* A linear sweep: the frequency f0 + (f1 - f0) t/t1 Hz, the phase its
 * integral from 0, 2 pi (f0 t + (f1 - f0)/(2 t1) t^2).  It sweeps on
 * past t1. */
enum { CH_F0, CH_T1, CH_F1 };

static int
chirp_realize(Block *b)
{
	static const char *const n[] = {"f0", "t1", "f1", NULL};
	if (!bk_scalars_realize(b, n))
		return 0;
	if (!(pval(b, "t1") > 0)) {
		diag_error(b->loc, "parameter 't1' of Chirp '%s', the time at "
		           "which the frequency is f1, must be > 0", b->path);
		return 0;
	}
	bk_runtime_check(b, term_const(0.0), bk_pval(b, "t1")->e[0], 1,
	                 xprintf("parameter 't1' of Chirp '%s' must be > 0",
	                         b->path));
	return 1;
}

static void
chirp_output(Emit *e, const Block *b, int port, int i)
{
	const char *t = emit_time(e), *f0 = emit_coef(e, b, CH_F0, 0);
	(void)port, (void)i;
	buf_printf(e->b, "sin(6.283185307179586 * (%s * %s + (%s - %s) / "
	           "(2.0 * %s) * %s * %s))", f0, t, emit_coef(e, b, CH_F1, 0),
	           f0, emit_coef(e, b, CH_T1, 0), t, t);
}

/* ---- RepeatingSequence ------------------------------------------------ */

/* Linear through the points (time(k), values(k)), repeated with the
 * period T = time(n): tau = fmod(t, T), then the piece k with time(k) <=
 * tau < time(k+1).  Times start at 0 and do not decrease; a repeated
 * time is a jump (the piece between is never taken). */
enum { RS_TIME, RS_VALUES };

static int
repseq_realize(Block *b)
{
	const Value *tv = bk_pval(b, "time"), *vv = bk_pval(b, "values");
	int n = value_len(tv), k;

	if (!value_is_vector(tv) || !value_is_vector(vv) || n < 2 ||
	    value_len(vv) != n) {
		diag_error(b->loc, "RepeatingSequence '%s' needs vectors 'time' "
		           "and 'values' of the same length, at least 2, not %dx%d "
		           "and %dx%d", b->path, tv->rows, tv->cols, vv->rows,
		           vv->cols);
		return 0;
	}
	if (!bk_finite(b, "time") || !bk_finite(b, "values"))
		return 0;
	if (tv->e[0]->val != 0) {
		diag_error(b->loc, "the first of the times of RepeatingSequence "
		           "'%s' must be 0", b->path);
		return 0;
	}
	for (k = 1; k < n; k++)
		if (!(tv->e[k]->val >= tv->e[k - 1]->val)) {
			diag_error(b->loc, "the times of RepeatingSequence '%s' "
			           "decrease at element %d", b->path, k + 1);
			return 0;
		}
	if (!(tv->e[n - 1]->val > 0)) {
		diag_error(b->loc, "the period of RepeatingSequence '%s', its last "
		           "time, must be > 0", b->path);
		return 0;
	}
	bk_valcoef(b, "time");
	bk_valcoef(b, "values");
	return 1;
}

static void
repseq_pre(Emit *e, const Block *b, int deriv)
{
	int n = b->coef[RS_TIME].n;
	if (deriv)
		return;
	bk_decl(e, b, "double", "tau", "fmod(%s, %s)", emit_time(e),
	        emit_coef(e, b, RS_TIME, n - 1));
}

/* 1 if piece k (time(k) .. time(k+1)) is a jump that is never taken:
 * both times constant and equal.  Left out, it would divide by zero in
 * code that never runs (nvcc warns of it). */
static int
jump(const Block *b, int k)
{
	const Term *t0 = b->coef[RS_TIME].t[k], *t1 = b->coef[RS_TIME].t[k + 1];
	return term_is_const(t0) && term_is_const(t1) && t0->val == t1->val;
}

/* "(tau < t1 ? piece 0 : tau < t2 ? piece 1 : ... piece n-2)", piece k
 * "v_k + (v_k+1 - v_k) * (tau - t_k) / (t_k+1 - t_k)"; the jumps left
 * out (the test of the piece after one fails where the jump's would),
 * the last piece kept its test's else. */
static void
repseq_output(Emit *e, const Block *b, int port, int i)
{
	int n = b->coef[RS_TIME].n, k, last = n - 2;
	const char *tau = bk_local(e, b, "tau");

	(void)port, (void)i;
	while (jump(b, last))
		last--;
	buf_putc(e->b, '(');
	for (k = 0; k <= last; k++) {
		const char *t0, *t1, *v0, *v1;
		if (jump(b, k))
			continue;
		t0 = emit_coef(e, b, RS_TIME, k);
		t1 = emit_coef(e, b, RS_TIME, k + 1);
		v0 = emit_coef(e, b, RS_VALUES, k);
		v1 = emit_coef(e, b, RS_VALUES, k + 1);
		if (k < last)
			buf_printf(e->b, "%s < %s ? ", tau, t1);
		buf_printf(e->b, "%s + (%s - %s) * (%s - %s) / (%s - %s)", v0, v1,
		           v0, tau, t0, t1, t0);
		if (k < last)
			buf_puts(e->b, " : ");
	}
	buf_putc(e->b, ')');
}

/* ---- SignalGenerator -------------------------------------------------- */

/* p = f t (Hz) or f t/(2 pi) (rad/s) periods since t = 0; sine
 * A sin(2 pi p), square A (+1 in the first half of each period, -1 in
 * the second), sawtooth A (2 frac(p) - 1). */
enum { SG_AMPLITUDE, SG_FREQUENCY };
static const char *const wave_words[] = {"sine", "square", "sawtooth", NULL};
static const char *const unit_words[] = {"rad/s", "Hz", NULL};

static int
siggen_ports(Block *b)
{
	int w = bk_word(b, "waveform", wave_words);
	int u = bk_word(b, "units", unit_words);
	return w >= 0 && u >= 0 && bk_ports_src(b);
}

static int
siggen_realize(Block *b)
{
	static const char *const n[] = {"amplitude", "frequency", NULL};
	return bk_scalars_realize(b, n);
}

static void
siggen_output(Emit *e, const Block *b, int port, int i)
{
	const char *a = emit_coef(e, b, SG_AMPLITUDE, 0);
	const char *f = emit_coef(e, b, SG_FREQUENCY, 0), *t = emit_time(e);
	int hz = bk_theword(b, "units", unit_words);
	int w = bk_theword(b, "waveform", wave_words);
	const char *p;

	(void)port, (void)i;
	if (w == 0) {
		if (hz)
			buf_printf(e->b, "%s * sin(6.283185307179586 * (%s * %s))", a,
			           f, t);
		else
			buf_printf(e->b, "%s * sin(%s * %s)", a, f, t);
		return;
	}
	p = hz ? xprintf("%s * %s", f, t)
	       : xprintf("%s * %s / 6.283185307179586", f, t);
	if (w == 1)
		buf_printf(e->b, "(%s - floor(%s) < 0.5 ? %s : -%s)", p, p, a, a);
	else
		buf_printf(e->b, "%s * (2.0 * (%s - floor(%s)) - 1.0)", a, p, p);
}

/* ---- RandomNumber and BandLimitedWhiteNoise --------------------------- */

/* Draw n at hit n (memory: n): y = mean + sqrt(variance) g_n, or
 * sqrt(power/T) g_n with T the sample period; g_n brt_randn's. */
enum { RN_MEAN, RN_VARIANCE, RN_SEED };
enum { BW_POWER, BW_SEED };

/* The seed: a constant whole number from 0 to 2^32 - 1. */
static int
seed_ok(const Block *b)
{
	const Value *v = bk_pval(b, "seed");
	double s;

	if (!bk_needscalar(b, "seed"))
		return 0;
	s = v->e[0]->val;
	if (!term_is_const(v->e[0])) {
		diag_error(b->loc, "parameter 'seed' of %s '%s' cannot depend on a "
		           "tunable parameter: the stream is fixed when the code is "
		           "generated", bk_typename(b), b->path);
		return 0;
	}
	if (!(s >= 0 && s == floor(s) && s <= 4294967295.0)) {
		diag_error(b->loc, "parameter 'seed' of %s '%s' must be a whole "
		           "number from 0 to 4294967295", bk_typename(b), b->path);
		return 0;
	}
	return 1;
}

/* Parameter `name` >= 0 in the diagram, and in the run when tunable. */
static int
nonneg(Block *b, const char *name)
{
	const char *msg = xprintf("parameter '%s' of %s '%s' must be >= 0",
	                          name, bk_typename(b), b->path);
	if (!(pval(b, name) >= 0)) {
		diag_error(b->loc, "%s", msg);
		return 0;
	}
	bk_runtime_check(b, term_const(0.0), bk_pval(b, name)->e[0], 0, msg);
	return 1;
}

static int
randn_realize(Block *b)
{
	static const char *const n[] = {"mean", "variance", NULL};
	if (!bk_scalars_realize(b, n) || !nonneg(b, "variance") || !seed_ok(b))
		return 0;
	bk_valcoef(b, "seed");
	b->nd = 1;
	return 1;
}

static void
randn_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	buf_printf(e->b, "%s + sqrt(%s) * brt_randn(%s, %s)",
	           emit_coef(e, b, RN_MEAN, 0), emit_coef(e, b, RN_VARIANCE, 0),
	           emit_coef(e, b, RN_SEED, 0), emit_mem(e, b, 0));
}

static int
bwnoise_realize(Block *b)
{
	static const char *const n[] = {"power", NULL};
	if (!bk_scalars_realize(b, n) || !nonneg(b, "power") || !seed_ok(b))
		return 0;
	bk_valcoef(b, "seed");
	b->nd = 1;
	return 1;
}

static void
bwnoise_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	buf_printf(e->b, "sqrt(%s / %s) * brt_randn(%s, %s)",
	           emit_coef(e, b, BW_POWER, 0), bk_period(e, b),
	           emit_coef(e, b, BW_SEED, 0), emit_mem(e, b, 0));
}

/* y = minimum + (maximum - minimum) u_{n+1}, brt_randu's draw n. */
enum { RU_MIN, RU_MAX, RU_SEED };

static int
randu_realize(Block *b)
{
	static const char *const n[] = {"minimum", "maximum", NULL};
	const Value *lo = bk_pval(b, "minimum"), *hi = bk_pval(b, "maximum");
	const char *msg = xprintf("UniformRandomNumber '%s' has its minimum "
	                          "above its maximum", b->path);

	if (!bk_scalars_realize(b, n) || !seed_ok(b))
		return 0;
	if (!(lo->e[0]->val <= hi->e[0]->val)) {
		diag_error(b->loc, "%s", msg);
		return 0;
	}
	bk_runtime_check(b, lo->e[0], hi->e[0], 0, msg);
	bk_valcoef(b, "seed");
	b->nd = 1;
	return 1;
}

static void
randu_output(Emit *e, const Block *b, int port, int i)
{
	const char *lo = emit_coef(e, b, RU_MIN, 0);
	(void)port, (void)i;
	buf_printf(e->b, "%s + (%s - %s) * brt_randu(%s, %s)", lo,
	           emit_coef(e, b, RU_MAX, 0), lo, emit_coef(e, b, RU_SEED, 0),
	           emit_mem(e, b, 0));
}

static void
count_update(Emit *e, const Block *b)
{
	const char *n = emit_mem(e, b, 0);
	buf_printf(e->b, "\t%s = %s + 1.0;\n", n, n);
}

/* ---- FunctionCallGenerator ----------------------------------------------- */

/* 1 at the major times that call, the first from each offset + n period
 * on, else 0: what a TriggerPort with edge="function-call" runs on.  A
 * continuous-rate source with memory of its own, the next call's index
 * n, so that it calls at any step; at the stages it gives 0 (a trigger
 * reads its input at major steps only). */
enum { FC_PERIOD, FC_OFFSET };

static int
fcall_realize(Block *b)
{
	static const char *const n[] = {"period", "offset", NULL};
	const Term *T;

	if (!bk_scalars_realize(b, n))
		return 0;
	T = bk_pval(b, "period")->e[0];
	if (!(T->val > 0)) {
		diag_error(b->loc, "FunctionCallGenerator '%s' needs period > 0",
		           b->path);
		return 0;
	}
	bk_runtime_check(b, term_const(0.0), T, 1, xprintf("FunctionCallGenerator "
	                 "'%s' needs period > 0", b->path));
	b->nd = 1;
	return 1;
}

/* Whether the major time t calls: t >= offset + n period, less a
 * billionth of a period for rounding. */
static const char *
fcall_hit(Emit *e, const Block *b)
{
	const char *T = emit_coef(e, b, FC_PERIOD, 0);
	return xprintf("(%s >= %s + %s * %s - 1e-9 * %s)", emit_time(e),
	               emit_coef(e, b, FC_OFFSET, 0), emit_mem(e, b, 0), T, T);
}

static void
fcall_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	if (e->major)
		buf_printf(e->b, "(%s ? 1.0 : 0.0)", fcall_hit(e, b));
	else
		bk_put(e, "0.0");
}

static void
fcall_update(Emit *e, const Block *b)
{
	const char *T = emit_coef(e, b, FC_PERIOD, 0);
	/* the next call's index: the first period after t */
	buf_printf(e->b, "\tif (%s)\n\t\t%s = floor((%s - %s) / %s + 1e-9) + "
	           "1.0;\n", fcall_hit(e, b), emit_mem(e, b, 0), emit_time(e),
	           emit_coef(e, b, FC_OFFSET, 0), T);
}

/* ---- the table -------------------------------------------------------- */

const BlockOps bk_ops_COUNTER = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = counter_realize,
	.emit_output = mem_output,
	.emit_minit = bk_zero_init,
	.emit_update = counter_update,
	.discrete = 1,
};

const BlockOps bk_ops_DIGITALCLOCK = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = bk_clock_realize,
	.emit_output = dclock_output,
	.discrete = 1,
};

const BlockOps bk_ops_CHIRP = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = chirp_realize,
	.emit_output = chirp_output,
};

const BlockOps bk_ops_REPEATINGSEQUENCE = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = repseq_realize,
	.emit_output = repseq_output,
	.emit_pre = repseq_pre,
};

const BlockOps bk_ops_SIGNALGENERATOR = {
	.ports = siggen_ports,
	.widths = bk_width_one,
	.realize = siggen_realize,
	.emit_output = siggen_output,
};

const BlockOps bk_ops_RANDOMNUMBER = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = randn_realize,
	.emit_output = randn_output,
	.emit_minit = bk_zero_init,
	.emit_update = count_update,
	.discrete = 1,
	.header = "brt_random.h",
};

const BlockOps bk_ops_UNIFORMRANDOMNUMBER = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = randu_realize,
	.emit_output = randu_output,
	.emit_minit = bk_zero_init,
	.emit_update = count_update,
	.discrete = 1,
	.header = "brt_random.h",
};

const BlockOps bk_ops_BANDLIMITEDWHITENOISE = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = bwnoise_realize,
	.emit_output = bwnoise_output,
	.emit_minit = bk_zero_init,
	.emit_update = count_update,
	.discrete = 1,
	.header = "brt_random.h",
};

const BlockOps bk_ops_FUNCTIONCALLGENERATOR = {
	.ports = bk_ports_src,
	.widths = bk_width_one,
	.realize = fcall_realize,
	.emit_output = fcall_output,
	.emit_minit = bk_zero_init,
	.emit_update = fcall_update,
	.live = 1,
};
