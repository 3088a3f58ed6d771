/*
 * blocks_logic.c - edge and crossing detectors and friction-like
 * nonlinearities: DetectRisePositive, DetectFallNegative, DetectChange
 * and HitCrossing, which compare the input with its value at the last
 * major step (or hit); Backlash and MinMaxRunningResettable, which
 * remember their last output; and
 * the stateless CoulombViscousFriction, SaturationDynamic,
 * DeadZoneDynamic and IntervalTestDynamic (the last three with their
 * limits from inputs).
 *
 * The ones with memory follow blocks_discrete.c's Memory and Relay: the
 * output is an expression of the input and the memory, the update writes
 * the memory from the input (or the block's own output) once every
 * output of the major step (or hit) is computed, and the emitters hold
 * the output over the stages of a step.  So each decides once per major
 * step, at the continuous rate or at a discrete one alike, and never
 * between.  Semantics are those of the Simulink blocks of the same names,
 * stated in docs/blocks.md with their edges; a NaN input gives 0 in the
 * detectors (every comparison with NaN is false but ~=), passes through
 * CoulombViscousFriction and DeadZoneDynamic, and leaves Backlash where
 * it was.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

/* The block's own output element i of port 0, as computed at this step. */
static const char *
own(Emit *e, const Block *b, int i)
{
	const char *y = emit_signame(e, b->index, 0);
	return b->out_width[0] == 1 ? y : xprintf("%s[%d]", y, i);
}

/* ---- DetectRisePositive, DetectFallNegative, DetectChange --------------- */

/* Memory: the input at the last major step, ic before the first. */
enum { DT_IC };

static int
detect_realize(Block *b)
{
	if (!bk_ic_fits(b))
		return 0;
	b->ft[0] = 1;
	b->nd = b->out_width[0];
	bk_valcoef(b, "ic");
	return 1;
}

static void
ic_minit(Emit *e, const Block *b, int i)
{
	bk_put(e, emit_coef(e, b, DT_IC, i));
}

static void
input_update(Emit *e, const Block *b)
{
	int i;
	for (i = 0; i < b->nd; i++)
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, i),
		           emit_in(e, b, 0, i));
}

static void
rise_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "(%s > 0.0 && !(%s > 0.0) ? 1.0 : 0.0)",
	           emit_in(e, b, 0, i), emit_mem(e, b, i));
}

static void
fall_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "(%s < 0.0 && !(%s < 0.0) ? 1.0 : 0.0)",
	           emit_in(e, b, 0, i), emit_mem(e, b, i));
}

static void
change_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "(%s != %s ? 1.0 : 0.0)", emit_in(e, b, 0, i),
	           emit_mem(e, b, i));
}

/* ---- HitCrossing ---------------------------------------------------------- */

/* 1 at the major step where u reaches or passes offset from the side the
 * direction names: rising p < offset <= u, falling p > offset >= u, with p
 * the input at the last major step.  Memory: p per element, then 1 once
 * there was a step (no crossing at the first), then with locate=yes the
 * time of the last major step.  locate=yes adds output 2, the crossing's
 * time located within the step by the line through (tp, p) and (t, u):
 * a fixed-step run's bounded location (the variable-step solver locates
 * the crossing itself). */
enum { HC_OFFSET };
static const char *const dir_words[] = {"rising", "falling", "either", NULL};
static const char *const locate_words[] = {"no", "yes", NULL};

static int
hit_ports(Block *b)
{
	int loc = bk_word(b, "locate", locate_words);
	if (bk_word(b, "direction", dir_words) < 0 || loc < 0 || !bk_ports_siso(b))
		return 0;
	b->nout = 1 + loc;
	return 1;
}

static int
hit_widths(Block *b, int force)
{
	int r = bk_elementwise_widths(b, force);
	if (r > 0 && b->nout > 1)
		b->out_width[1] = b->out_width[0];
	return r;
}

static int
hit_realize(Block *b)
{
	static const char *const n[] = {"offset", NULL};
	if (!bk_scalars_realize(b, n))
		return 0;
	b->ft[0] = 1;
	b->nd = b->out_width[0] + 1 + (b->nout > 1);
	return 1;
}

static void
hit_output(Emit *e, const Block *b, int port, int i)
{
	int w = b->out_width[0];
	const char *u = emit_in(e, b, 0, i), *p = emit_mem(e, b, i);
	const char *o = emit_coef(e, b, HC_OFFSET, 0);
	const char *dir = block_text(b, "direction");
	const char *up = xprintf("(%s < %s && %s >= %s)", p, o, u, o);
	const char *down = xprintf("(%s > %s && %s <= %s)", p, o, u, o);
	const char *hit = xprintf("%s != 0.0 && %s", emit_mem(e, b, w),
	                          strcmp(dir, "rising") == 0 ? up
	                          : strcmp(dir, "falling") == 0 ? down
	                          : xprintf("(%s || %s)", up, down));

	if (port == 0) {
		buf_printf(e->b, "(%s ? 1.0 : 0.0)", hit);
		return;
	}
	/* where the line through (tp, p) and (t, u) meets offset; the last
	 * such time between crossings */
	buf_printf(e->b, "(%s ? %s + (%s - %s) / (%s - %s) * (%s - %s) : %s)", hit,
	           emit_mem(e, b, w + 1), o, p, u, p, emit_time(e),
	           emit_mem(e, b, w + 1), emit_heldref(e, b, 1, i));
}

static void
hit_update(Emit *e, const Block *b)
{
	int w = b->out_width[0], i;
	for (i = 0; i < w; i++)
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, i),
		           emit_in(e, b, 0, i));
	buf_printf(e->b, "\t%s = 1.0;\n", emit_mem(e, b, w));
	if (b->nout > 1)
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, w + 1),
		           emit_time(e));
}

static void
hit_zc(Emit *e, const Block *b, int j)
{
	buf_printf(e->b, "%s - %s", emit_in(e, b, 0, j),
	           emit_coef(e, b, HC_OFFSET, 0));
}

/* ---- Backlash -------------------------------------------------------------- */

/* A play of `width`: the output y0 of the last major step moves only when
 * the input leaves [y0 - width/2, y0 + width/2], and then follows it at
 * that edge.  Memory: y0 per element, `ic` at the first. */
enum { BL_WIDTH, BL_IC };

static int
backlash_realize(Block *b)
{
	static const char *const n[] = {"width", NULL};
	if (!bk_scalars_realize(b, n) || !bk_ic_fits(b))
		return 0;
	if (!(bk_pval(b, "width")->e[0]->val >= 0)) {
		diag_error(b->loc, "parameter 'width' of Backlash '%s', the "
		           "deadband, must be >= 0", b->path);
		return 0;
	}
	bk_runtime_check(b, term_const(0.0), bk_pval(b, "width")->e[0], 0,
	                 xprintf("parameter 'width' of Backlash '%s' must be "
	                         ">= 0", b->path));
	bk_valcoef(b, "ic");
	b->ft[0] = 1;
	b->nd = b->out_width[0];
	return 1;
}

static void
backlash_output(Emit *e, const Block *b, int port, int i)
{
	const char *u = emit_in(e, b, 0, i), *y = emit_mem(e, b, i);
	const char *h = xprintf("0.5 * %s", emit_coef(e, b, BL_WIDTH, 0));
	(void)port;
	buf_printf(e->b, "(%s > %s + %s ? %s - %s : %s < %s - %s ? %s + %s : %s)",
	           u, y, h, u, h, u, y, h, u, h, y);
}

static void
backlash_minit(Emit *e, const Block *b, int i)
{
	bk_put(e, emit_coef(e, b, BL_IC, i));
}

static void
own_update(Emit *e, const Block *b)
{
	int i;
	for (i = 0; i < b->nd; i++)
		buf_printf(e->b, "\t%s = %s;\n", emit_mem(e, b, i), own(e, b, i));
}

/* ---- CoulombViscousFriction ------------------------------------------------ */

/* y = sign(u) (gain |u| + offset): gain u + offset for u > 0, gain u -
 * offset for u < 0 (the same value, negation being exact), u itself at 0
 * and for NaN. */
enum { CV_OFFSET, CV_GAIN };

static int
cvf_widths(Block *b, int force)
{
	int w = b->in[0].width, n;
	(void)force;
	if (!w)
		return 0;
	n = value_len(bk_pval(b, "offset"));
	if (n > w)
		w = n;
	n = value_len(bk_pval(b, "gain"));
	if (n > w)
		w = n;
	b->out_width[0] = w;
	return 1;
}

static int
cvf_realize(Block *b)
{
	int w = b->out_width[0];
	b->ft[0] = 1;
	if (!bk_needwidth(b, "offset", w) || !bk_needwidth(b, "gain", w) ||
	    !bk_finite(b, "offset") || !bk_finite(b, "gain") ||
	    !bk_inputs_fit(b, w))
		return 0;
	bk_valcoef(b, "offset");
	bk_valcoef(b, "gain");
	return 1;
}

static void
cvf_output(Emit *e, const Block *b, int port, int i)
{
	const char *u = emit_in(e, b, 0, i), *o = emit_coef(e, b, CV_OFFSET, i);
	const char *k = emit_coef(e, b, CV_GAIN, i);
	(void)port;
	buf_printf(e->b, "(%s > 0.0 ? %s * %s + %s : %s < 0.0 ? %s * %s - %s : %s)",
	           u, k, u, o, u, k, u, o, u);
}

/* ---- MinMaxRunningResettable ---------------------------------------------- */

/* y = function(u, p), p the output of the last major step, or ic at the
 * first and while the reset input (port 2) is nonzero: a reset restarts
 * the running minimum or maximum from ic, as the masked subsystem of
 * Simulink's block does (its switch on R feeds the memory path).
 * Memory: p per element. */
enum { MMR_IC };
static const char *const mmr_words[] = {"min", "max", NULL};

static int
mmr_ports(Block *b)
{
	if (bk_word(b, "function", mmr_words) < 0)
		return 0;
	b->nin = 2;
	b->nout = 1;
	return 1;
}

static int
mmr_realize(Block *b)
{
	int w = b->out_width[0];
	if (!bk_ic_fits(b))
		return 0;
	if (b->in[1].width != 1 && b->in[1].width != w) {
		diag_error(b->in[1].loc, "wrong vector size: the reset input of "
		           "MinMaxRunningResettable '%s' has width %d, expected 1 "
		           "or %d", b->path, b->in[1].width, w);
		return 0;
	}
	bk_allft(b);
	b->nd = w;
	bk_valcoef(b, "ic");
	return 1;
}

static void
mmr_output(Emit *e, const Block *b, int port, int i)
{
	const char *fn = strcmp(block_text(b, "function"), "min") == 0 ? "fmin"
	                 : "fmax";
	(void)port;
	buf_printf(e->b, "%s(%s, %s != 0.0 ? %s : %s)", fn, emit_in(e, b, 0, i),
	           emit_in(e, b, 1, b->in[1].width == 1 ? 0 : i),
	           emit_coef(e, b, MMR_IC, i), emit_mem(e, b, i));
}

static void
mmr_minit(Emit *e, const Block *b, int i)
{
	bk_put(e, emit_coef(e, b, MMR_IC, i));
}

/* ---- SaturationDynamic and DeadZoneDynamic -------------------------------- */

/* Saturation and DeadZone with their limits from inputs: input 1 the
 * upper limit, 2 the signal, 3 the lower limit (Simulink's order),
 * elementwise, each input 1 or w wide, written as the fixed-limit blocks
 * are (a NaN signal gives the lower limit, a NaN in the dead zone
 * passes). */
enum { DYN_UP, DYN_U, DYN_LO };

static int
ports_three(Block *b)
{
	b->nin = 3;
	b->nout = 1;
	return 1;
}

static void
satdyn_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "fmin(fmax(%s, %s), %s)", emit_in(e, b, DYN_U, i),
	           emit_in(e, b, DYN_LO, i), emit_in(e, b, DYN_UP, i));
}

static void
dzdyn_output(Emit *e, const Block *b, int port, int i)
{
	const char *u = emit_in(e, b, DYN_U, i), *up = emit_in(e, b, DYN_UP, i);
	const char *lo = emit_in(e, b, DYN_LO, i);
	(void)port;
	buf_printf(e->b, "(%s > %s ? %s - %s : %s >= %s ? 0.0 : %s - %s)", u, up,
	           u, up, u, lo, u, lo);
}

/* IntervalTestDynamic: 1 while lo <= u <= up (an open end compares with
 * <), the IntervalTest with its bounds from inputs 1 (up) and 3 (lo). */
static const char *const itd_words[] = {"closed", "open", NULL};

static int
itd_ports(Block *b)
{
	int lo = bk_word(b, "lowerend", itd_words);
	int hi = bk_word(b, "upperend", itd_words);
	return lo >= 0 && hi >= 0 && ports_three(b);
}

static void
itd_output(Emit *e, const Block *b, int port, int i)
{
	const char *u = emit_in(e, b, DYN_U, i);
	int lo_open = strcmp(block_text(b, "lowerend"), "open") == 0;
	int hi_open = strcmp(block_text(b, "upperend"), "open") == 0;
	(void)port;
	buf_printf(e->b, "(%s %s %s && %s %s %s ? 1.0 : 0.0)", u,
	           lo_open ? ">" : ">=", emit_in(e, b, DYN_LO, i), u,
	           hi_open ? "<" : "<=", emit_in(e, b, DYN_UP, i));
}

/* ---- the table ------------------------------------------------------------- */

const BlockOps bk_ops_DETECTRISEPOSITIVE = {
	.ports = bk_ports_siso,
	.widths = bk_ic_widths,
	.realize = detect_realize,
	.emit_output = rise_output,
	.emit_minit = ic_minit,
	.emit_update = input_update,
};

const BlockOps bk_ops_DETECTFALLNEGATIVE = {
	.ports = bk_ports_siso,
	.widths = bk_ic_widths,
	.realize = detect_realize,
	.emit_output = fall_output,
	.emit_minit = ic_minit,
	.emit_update = input_update,
};

const BlockOps bk_ops_DETECTCHANGE = {
	.ports = bk_ports_siso,
	.widths = bk_ic_widths,
	.realize = detect_realize,
	.emit_output = change_output,
	.emit_minit = ic_minit,
	.emit_update = input_update,
};

const BlockOps bk_ops_HITCROSSING = {
	.ports = hit_ports,
	.widths = hit_widths,
	.realize = hit_realize,
	.emit_output = hit_output,
	.emit_minit = bk_zero_init,
	.emit_update = hit_update,
	.zcs = bk_zc_width,
	.emit_zc = hit_zc,
};

const BlockOps bk_ops_BACKLASH = {
	.ports = bk_ports_siso,
	.widths = bk_ic_widths,
	.realize = backlash_realize,
	.emit_output = backlash_output,
	.emit_minit = backlash_minit,
	.emit_update = own_update,
};

const BlockOps bk_ops_COULOMBVISCOUSFRICTION = {
	.ports = bk_ports_siso,
	.widths = cvf_widths,
	.realize = cvf_realize,
	.emit_output = cvf_output,
};

const BlockOps bk_ops_SATURATIONDYNAMIC = {
	.ports = ports_three,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = satdyn_output,
};

const BlockOps bk_ops_DEADZONEDYNAMIC = {
	.ports = ports_three,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = dzdyn_output,
};

const BlockOps bk_ops_MINMAXRUNNINGRESETTABLE = {
	.ports = mmr_ports,
	.widths = bk_ic_widths,
	.realize = mmr_realize,
	.emit_output = mmr_output,
	.emit_minit = mmr_minit,
	.emit_update = own_update,
};

const BlockOps bk_ops_INTERVALTESTDYNAMIC = {
	.ports = itd_ports,
	.widths = bk_elementwise_widths,
	.realize = bk_elementwise_realize,
	.emit_output = itd_output,
};
