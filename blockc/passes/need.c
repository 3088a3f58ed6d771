/*
 * need.c - which blocks, and which of their output ports, a generated
 * function must evaluate: backwards from what it computes (root Outports,
 * or the derivatives of some state blocks) along the inputs that the
 * blocks read, direct feedthrough only for an output, every input for a
 * derivative.  At the stages of a step a held block (a discrete one, or
 * one with memory) is a leaf: it reads the value its last sample hit
 * stored.  The update at a major step needs every held block and the
 * inputs of every block with memory.  The C backend asks for its functions, the partitioner for
 * the signals each MPI evaluation moves.
 */
#include "../blockc.h"
#include "../emit/emit.h"

static void
needport(Need *n, int *work, int *nw, int block, int port)
{
	if (n->port[block][port])
		return;
	n->port[block][port] = 1;
	if (!n->block[block]) {
		n->block[block] = 1;
		work[(*nw)++] = block;
	}
}

static void
needblock(Need *n, int *work, int *nw, int block)
{
	if (!n->block[block]) {
		n->block[block] = 1;
		work[(*nw)++] = block;
	}
}

static void
needinputs(Need *n, int *work, int *nw, const Block *b, int all)
{
	int j;
	for (j = 0; j < b->nin; j++)
		if (all || b->ft[j])
			needport(n, work, nw, b->in[j].block, b->in[j].port);
	if (b->gate >= 0)   /* whether b runs */
		needblock(n, work, nw, b->gate);
}

int
emit_triggered(const Model *m, const Block *b)
{
	int g;
	for (g = b->gate; g >= 0; g = m->blocks[g].gate)
		if (m->blocks[g].kind == BK_TRIGGERPORT)
			return 1;
	return 0;
}

int
emit_sink(const Block *b)
{
	return (b->kind == BK_OUTPORT && b->root) || b->kind == BK_STOPSIMULATION
	       || b->kind == BK_DISPLAY || b->kind == BK_TOFILE;
}

int
emit_held(const Block *b)
{
	return b->kind != BK_NKINDS && b->nout > 0 && !b->virt &&
	       (b->rate >= 0 || (b->nd > 0 && !block_ops[b->kind]->live) ||
	        b->rate == RATE_TRIGGERED);
}

int
emit_stored(const Block *b)
{
	return emit_held(b) || (b->gate >= 0 && b->nout > 0 && !b->virt &&
	                        b->kind != BK_NKINDS);
}

Need
need_of(const Model *m, int forderivs, const int *groupof, int group)
{
	Need n;
	int *work = xalloc((size_t)m->nblocks * sizeof *work + sizeof *work);
	int nw = 0, i;

	n.block = xalloc((size_t)m->nblocks + 1);
	n.port = xalloc((size_t)m->nblocks * sizeof *n.port + sizeof *n.port);
	for (i = 0; i < m->nblocks; i++)
		n.port[i] = xalloc((size_t)m->blocks[i].nout + 1);
	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		if (b->virt || b->kind == BK_NKINDS)
			continue;
		if (forderivs == NEED_DERIVS && b->nx > 0 &&
		    (group == ALLSTATES ||
		     (groupof ? groupof[i] : -1) == group))
			needinputs(&n, work, &nw, b, 1);
		if (forderivs == NEED_UPDATE && emit_stored(b)) {
			int p;
			for (p = 0; p < b->nout; p++)
				needport(&n, work, &nw, i, p);
		}
		if (forderivs == NEED_UPDATE && b->nd > 0)
			needinputs(&n, work, &nw, b, 1);
		if (forderivs == NEED_ZC && block_ops[b->kind]->zcs &&
		    block_ops[b->kind]->zcs(b) > 0)
			needinputs(&n, work, &nw, b, 1);
		if (!forderivs && emit_sink(b)) {
			n.block[i] = 1;
			needinputs(&n, work, &nw, b, 1);
		}
	}
	while (nw > 0) {
		const Block *b = &m->blocks[work[--nw]];
		/* at the stages a held block reads its memory, not its inputs,
		 * and an EnablePort what the last major step decided */
		if ((forderivs == NEED_DERIVS || forderivs == NEED_ZC) &&
		    (emit_held(b) || BK_ENABLING(b->kind)))
			continue;
		needinputs(&n, work, &nw, b, 0);
	}
	return n;
}
