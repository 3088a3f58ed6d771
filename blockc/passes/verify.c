/*
 * verify.c - invariant checks between passes (as QBE checks its SSA):
 * what each pass promises the next.  A violation is a compiler bug and
 * stops with an internal error naming it.  The checks are linear in the
 * size of the model, so they always run.
 *
 * After elaboration: every input of every live block is driven by an
 * output that exists, of a live (not virtual) block, with a known width.
 * After sorting: the order is a permutation of the live blocks and puts
 * every block after the drivers of its direct-feedthrough inputs.
 */
#include "../blockc.h"

static int
live(const Block *b)
{
	return !b->virt && b->kind != BK_NKINDS;
}

void
verify_model(const Model *m, int sorted)
{
	int i, j;
	int *pos = xalloc((size_t)m->nblocks * sizeof *pos + sizeof *pos);

	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		if (!live(b))
			continue;
		for (j = 0; j < b->nout; j++)
			if (b->out_width[j] <= 0)
				ICE("output %d of '%s' has no width", j + 1, b->path);
		for (j = 0; j < b->nin; j++) {
			const Input *in = &b->in[j];
			if (in->block < 0 || in->block >= m->nblocks)
				ICE("input %d of '%s' is not driven", j + 1, b->path);
			if (!live(&m->blocks[in->block]))
				ICE("input %d of '%s' is driven by virtual block '%s'",
				    j + 1, b->path, m->blocks[in->block].path);
			if (in->port < 0 || in->port >= m->blocks[in->block].nout)
				ICE("input %d of '%s' names a missing port", j + 1, b->path);
			if (in->width != m->blocks[in->block].out_width[in->port])
				ICE("input %d of '%s' has the wrong width", j + 1, b->path);
		}
	}
	if (!sorted)
		return;
	for (i = 0; i < m->nblocks; i++)
		pos[i] = -1;
	for (i = 0; i < m->norder; i++) {
		int k = m->order[i];
		if (k < 0 || k >= m->nblocks || !live(&m->blocks[k]) || pos[k] >= 0)
			ICE("execution order is not a permutation of the blocks");
		pos[k] = i;
	}
	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		if (!live(b))
			continue;
		if (pos[i] < 0)
			ICE("block '%s' is missing from the execution order", b->path);
		for (j = 0; j < b->nin; j++)
			if (b->ft[j] && pos[b->in[j].block] > pos[i])
				ICE("'%s' runs before '%s', which feeds it directly", b->path,
				    m->blocks[b->in[j].block].path);
	}
}
