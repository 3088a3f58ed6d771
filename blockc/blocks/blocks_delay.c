/*
 * blocks_delay.c - continuous-time delays: TransportDelay, y(t) =
 * u(t - delay), and VariableTransportDelay, the same with the delay
 * from its second input.
 *
 * Both keep the input's past in a ring buffer of (t, u) samples in the
 * block's memory (runtime/brt_delay.h says the layout), stored at every
 * major step (emit_update), and read it at every stage (BlockOps.live):
 * the output interpolates linearly between the samples around t - delay,
 * holds the newest where t - delay is later than it, and gives ic before
 * the first sample's time.  A sample stored at the current time is not
 * read, so the output at a major step is what it was before the step
 * stored its input: no direct feedthrough from the delayed signal, which
 * breaks algebraic loops as Simulink's Transport Delay does.  The
 * buffer's size is fixed by the diagram (no allocation); one too short
 * for delay/step holds its oldest sample.  The memory is strided in the
 * batch backends, so the code passes the distance between two memory
 * elements to the runtime, which indexes with it.
 */
#include <math.h>
#include <stdlib.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

enum { DL_DELAY, DL_IC };   /* DL_DELAY: delay, or maxdelay */
enum { M_COUNT, M_HEAD, M_T0, M_TIMES };

/* The buffer's sample count n (memory: 3 + n (w + 1)). */
static int
nsamples(const Block *b)
{
	return (b->nd - M_TIMES) / (b->out_width[0] + 1);
}

static int
vtd_ports(Block *b)
{
	b->nin = 2;
	b->nout = 1;
	return 1;
}

/* The checks both kinds share: ic, the delay parameter `dname` (finite,
 * > 0, checked again at run time when tunable) and the buffer. */
static int
delay_common(Block *b, const char *dname)
{
	int w = b->out_width[0], n = 0;
	const Value *d = bk_pval(b, dname);

	if (!bk_ic_fits(b) || !bk_needscalar(b, dname) || !bk_finite(b, dname))
		return 0;
	if (!(d->e[0]->val > 0)) {
		diag_error(b->loc, "parameter '%s' of %s '%s' must be > 0", dname,
		           bk_typename(b), b->path);
		return 0;
	}
	if (!bk_intparam(b, "buffer", 2, &n))
		return 0;
	if ((double)n * (w + 1) > 1e6) {
		diag_error(b->loc, "the buffer of %s '%s' is too large: %d samples "
		           "of width %d take more than 1e6 doubles of memory",
		           bk_typename(b), b->path, n, w);
		return 0;
	}
	bk_runtime_check(b, term_const(0.0), d->e[0], 1,
	                 xprintf("parameter '%s' of %s '%s' must be > 0", dname,
	                         bk_typename(b), b->path));
	b->nd = M_TIMES + n * (w + 1);
	bk_valcoef(b, dname);
	bk_valcoef(b, "ic");
	b->ft[0] = 0;
	return 1;
}

static int
td_realize(Block *b)
{
	return delay_common(b, "delay");
}

static int
vtd_realize(Block *b)
{
	int w = b->out_width[0];

	if (b->in[1].width != 1 && b->in[1].width != w) {
		diag_error(b->in[1].loc, "wrong vector size: the delay input of "
		           "VariableTransportDelay '%s' has width %d, expected 1 "
		           "or %d", b->path, b->in[1].width, w);
		return 0;
	}
	if (!delay_common(b, "maxdelay"))
		return 0;
	b->ft[1] = 1;
	return 1;
}

/* "&<memory element i>", as an address: read without an enabled
 * subsystem's reset substitution (the count, read with it, says that a
 * reset buffer holds nothing). */
static const char *
memaddr(const Emit *e, const Block *b, int i)
{
	Emit plain = *e;
	plain.subst = 0;
	return xprintf("&%s", emit_mem(&plain, b, i));
}

/* The distance between two memory elements, for brt_delay.h. */
static const char *
stride(const Emit *e, const Block *b)
{
	return xprintf("(%s - %s)", memaddr(e, b, M_TIMES + 1),
	               memaddr(e, b, M_TIMES));
}

/* y_i = brt_delay_read(...) at td = t - delay (TransportDelay) or
 * t - min(max(u2, 0), maxdelay) (VariableTransportDelay). */
static void
delay_output(Emit *e, const Block *b, int port, int i)
{
	int n = nsamples(b);
	const char *t = emit_time(e), *td;
	(void)port;

	if (b->kind == BK_TRANSPORTDELAY)
		td = xprintf("%s - %s", t, emit_coef(e, b, DL_DELAY, 0));
	else
		td = xprintf("%s - fmin(fmax(%s, 0.0), %s)", t,
		             emit_in(e, b, 1, b->in[1].width == 1 ? 0 : i),
		             emit_coef(e, b, DL_DELAY, 0));
	buf_printf(e->b, "brt_delay_read(%s, %s, %s, %d, %s, %s, %s, %s, %s, "
	           "%s)", memaddr(e, b, M_TIMES),
	           memaddr(e, b, M_TIMES + n + i * n), stride(e, b), n,
	           emit_mem(e, b, M_COUNT), emit_mem(e, b, M_HEAD),
	           emit_mem(e, b, M_T0), t, td, emit_coef(e, b, DL_IC, i));
}

/* At each major step: t0 at the first, then (t, u) into slot head. */
static void
delay_update(Emit *e, const Block *b)
{
	int n = nsamples(b), w = b->out_width[0], i;
	const char *count = emit_mem(e, b, M_COUNT), *head = emit_mem(e, b, M_HEAD);
	const char *s = stride(e, b), *t = emit_time(e);

	buf_printf(e->b, "\tif (%s == 0.0)\n\t\t%s = %s;\n", count,
	           emit_mem(e, b, M_T0), t);
	buf_printf(e->b, "\tbrt_delay_put(%s, %s, %s, %s);\n",
	           memaddr(e, b, M_TIMES), s, head, t);
	for (i = 0; i < w; i++)
		buf_printf(e->b, "\tbrt_delay_put(%s, %s, %s, %s);\n",
		           memaddr(e, b, M_TIMES + n + i * n), s, head,
		           emit_in(e, b, 0, i));
	buf_printf(e->b, "\t%s = %s < %d.0 ? %s + 1.0 : 0.0;\n", head, head,
	           n - 1, head);
	buf_printf(e->b, "\t%s = %s < %d.0 ? %s + 1.0 : %d.0;\n", count, count,
	           n, count, n);
}

/* ---- the table --------------------------------------------------------- */

const BlockOps bk_ops_TRANSPORTDELAY = {
	.ports = bk_ports_siso,
	.widths = bk_ic_widths,
	.realize = td_realize,
	.emit_output = delay_output,
	.emit_minit = bk_zero_init,
	.emit_update = delay_update,
	.live = 1,
	.header = "brt_delay.h",
};

const BlockOps bk_ops_VARIABLETRANSPORTDELAY = {
	.ports = vtd_ports,
	.widths = bk_ic_widths,
	.realize = vtd_realize,
	.emit_output = delay_output,
	.emit_minit = bk_zero_init,
	.emit_update = delay_update,
	.live = 1,
	.header = "brt_delay.h",
};
