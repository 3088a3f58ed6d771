/*
 * rates.c - sample times: which rate each block runs at.
 *
 * Every block is continuous (computed at every stage of the solver),
 * constant (fed by constants only), or discrete: computed at the hits
 * of its rate, offset + k*period, and held between them.  A block's rate
 * is its `sample` attribute (or its subsystem's); without one it
 * inherits from its inputs, in execution order: continuous if any input
 * is, constant if all are, else the fastest discrete rate among them
 * (single-tasking, as Simulink Coder's: a faster block reads a slower
 * one's held value, a slower one samples a faster one at its own hits).
 * Sources without inputs are continuous, Constant and Ground constant.  Blocks
 * with continuous states are continuous; the discrete blocks
 * (BlockOps.discrete) must end up at a discrete rate.
 *
 * A discrete rate must be a whole number of base steps (the solver
 * step), its offset too: the generated code counts steps, so rates are
 * exact and their hits never drift.  The rates found are Model.rates,
 * fastest first.  The blocks of a triggered subsystem have no rate of
 * their own: they run at the trigger's edges (RATE_TRIGGERED), and what
 * reads them sees a piecewise-constant signal.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "../blockc.h"
#include "../emit/emit.h"

enum { UNKNOWN = -3 };

/* The rate index for (period, offset), added if new; -1 after an error. */
static int
rateof(Model *m, const Block *b, double period, double offset)
{
	double q = period / m->step, r = offset / m->step;
	int i;

	for (i = 0; i < m->nrates; i++)
		if (m->rates[i].period == period && m->rates[i].offset == offset)
			return i;
	if (fabs(q - floor(q + 0.5)) > 1e-9 * q || floor(q + 0.5) < 1 ||
	    fabs(r - floor(r + 0.5)) > 1e-9 * (q > 1 ? q : 1) || q > 1e15) {
		Buf s = {0};
		buf_num(&s, period);
		if (offset != 0) {
			buf_puts(&s, " s with offset ");
			buf_num(&s, offset);
		}
		buf_puts(&s, " s is not a whole number of base steps of ");
		buf_num(&s, m->step);
		diag_error(b->loc, "cannot schedule the sample time of %s '%s': "
		           "%s s", block_type(b->kind), b->path, s.s);
		diag_note(b->loc, "discrete rates are counted in solver steps; "
		          "make the period and offset multiples of the step, or "
		          "the step a divisor of them");
		free(s.s);
		return -1;
	}
	m->rates = xrealloc_arr(m->rates, (size_t)m->nrates,
	                        (size_t)m->nrates + 1, sizeof *m->rates);
	m->rates[m->nrates].period = period;
	m->rates[m->nrates].offset = offset;
	m->rates[m->nrates].ticks = (long)floor(q + 0.5);
	m->rates[m->nrates].phase = (long)floor(r + 0.5);
	m->rates[m->nrates].first = b->index;
	return m->nrates++;
}

/* The rate b inherits from its inputs, or UNKNOWN while one is. */
static int
inherit(const Model *m, const Block *b, const int *rate)
{
	int j, r = RATE_CONST, unknown = 0;

	if (b->nin == 0)
		return b->kind == BK_CONSTANT || b->kind == BK_GROUND ? RATE_CONST
		                                                      : RATE_CONT;
	for (j = 0; j < b->nin; j++) {
		int q = rate[b->in[j].block];
		unknown |= q == UNKNOWN;
		if (q == UNKNOWN)
			continue;
		if (q == RATE_CONT)
			return RATE_CONT;   /* whatever the others turn out to be */
		if (q == RATE_CONST || q == RATE_TRIGGERED)
			continue;   /* piecewise constant, held between events */
		if (r == RATE_CONST ||
		    m->rates[q].period < m->rates[r].period ||
		    (m->rates[q].period == m->rates[r].period &&
		     m->rates[q].offset < m->rates[r].offset))
			r = q;
	}
	return unknown ? UNKNOWN : r;
}

/* Sorts the rates fastest first and renumbers the blocks' rates. */
static void
order_rates(Model *m, int *rate)
{
	int *newof = xalloc((size_t)m->nrates * sizeof *newof + 1);
	int *idx = xalloc((size_t)m->nrates * sizeof *idx + 1);
	Rate *sorted = xalloc((size_t)m->nrates * sizeof *sorted + 1);
	int i, j;

	for (i = 0; i < m->nrates; i++)
		idx[i] = i;
	for (i = 1; i < m->nrates; i++)
		for (j = i; j > 0; j--) {
			const Rate *a = &m->rates[idx[j - 1]], *b = &m->rates[idx[j]];
			int t;
			if (a->ticks < b->ticks ||
			    (a->ticks == b->ticks && a->phase <= b->phase))
				break;
			t = idx[j];
			idx[j] = idx[j - 1];
			idx[j - 1] = t;
		}
	for (i = 0; i < m->nrates; i++) {
		sorted[i] = m->rates[idx[i]];
		newof[idx[i]] = i;
	}
	m->rates = sorted;
	for (i = 0; i < m->nblocks; i++)
		if (rate[i] >= 0)
			rate[i] = newof[rate[i]];
}

int
rates_model(Model *m)
{
	int *rate = xalloc((size_t)m->nblocks * sizeof *rate + 1);
	int nerr = diag_nerr, i, changed, left;

	for (i = 0; i < m->nblocks; i++) {
		Block *b = &m->blocks[i];
		rate[i] = UNKNOWN;
		if (b->kind == BK_NKINDS || b->virt || b->sample[0] == 0)
			rate[i] = RATE_CONT;   /* broken, wired through, or continuous */
		else if (isinf(b->sample[0]))
			rate[i] = RATE_CONST;
		else if (b->sample[0] > 0)
			rate[i] = rateof(m, b, b->sample[0], b->sample[1]);
		if (b->nx > 0 && rate[i] != UNKNOWN && rate[i] != RATE_CONT) {
			diag_error(b->loc, "%s '%s' has continuous states; it cannot "
			           "run at a discrete or constant sample time",
			           block_type(b->kind), b->path);
			diag_note(b->loc, "use its discrete counterpart (for example "
			          "DiscreteIntegrator, DiscreteTransferFcn)");
		}
		if (b->nx > 0)
			rate[i] = RATE_CONT;
		if (rate[i] == -1)
			rate[i] = RATE_CONT;   /* reported */
		if (BK_ENABLING(b->kind) || b->kind == BK_TRIGGERPORT)
			rate[i] = RATE_CONT;   /* decides at every major step */
		else if (b->kind != BK_NKINDS && !b->virt && emit_triggered(m, b)) {
			/* a triggered subsystem runs at its trigger, nothing else */
			if (b->nx > 0 || b->sample[0] != -1 ||
			    b->kind == BK_DISCRETEINTEGRATOR)
				diag_error(b->loc, "%s '%s' cannot be in a triggered "
				           "subsystem: %s", block_type(b->kind), b->path,
				           b->nx > 0 ? "it has continuous states"
				           : b->sample[0] != -1 ? "its blocks run at the "
				           "trigger, not at a sample time"
				           : "it integrates over a sample period");
			rate[i] = RATE_TRIGGERED;
		}
	}
	if (diag_nerr != nerr)
		return 0;
	/* inherited rates, in execution order until nothing changes (a
	 * loop is closed by a block without feedthrough, which may itself
	 * inherit from a block later in the order) */
	do {
		changed = 0;
		for (i = 0; i < m->norder; i++) {
			const Block *b = &m->blocks[m->order[i]];
			int r;
			if (rate[b->index] != UNKNOWN)
				continue;
			r = inherit(m, b, rate);
			if (r != UNKNOWN) {
				rate[b->index] = r;
				changed = 1;
			}
		}
	} while (changed);
	for (i = left = 0; i < m->nblocks; i++)
		if (rate[i] == UNKNOWN && left++ < 8)
			diag_error(m->blocks[i].loc, "cannot infer the sample time of "
			           "%s '%s': it inherits from a loop of blocks that all "
			           "inherit theirs", block_type(m->blocks[i].kind),
			           m->blocks[i].path);
	if (left) {
		for (i = 0; rate[i] != UNKNOWN; i++)
			;
		diag_note(m->blocks[i].loc, "give one block of each such loop a "
		          "sample attribute");
		return 0;
	}
	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		if (b->kind == BK_NKINDS || !block_ops[b->kind]->discrete ||
		    rate[i] >= 0 || rate[i] == RATE_TRIGGERED)
			continue;
		diag_error(b->loc, "%s '%s' needs a discrete sample time, but %s",
		           block_type(b->kind), b->path,
		           b->sample[0] != -1 ? "its sample attribute is not a period"
		           : b->nin ? "its inputs are continuous or constant"
		           : "it has no input to inherit one from");
		diag_note(b->loc, "give it (or its subsystem) a sample attribute, "
		          "for example sample=\"0.02\"");
	}
	if (diag_nerr != nerr)
		return 0;
	order_rates(m, rate);
	for (i = 0; i < m->nblocks; i++) {
		m->blocks[i].rate = rate[i];
		m->memory |= m->blocks[i].nd > 0 || rate[i] >= 0 ||
		             m->blocks[i].gate >= 0;
	}
	return 1;
}
