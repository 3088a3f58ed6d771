/*
 * lanes.c - the lane groups: which state blocks every backend steps
 * together, their states side by side in one field.
 *
 * Runs after sort.c and rates.c, on the sorted model, and stores its
 * result in Model.lanes, which the emitters read: where a lane block's
 * states and coefficients live (emit_x, emit_coef) and which blocks the
 * step functions run in lane loops.  A big model (emit_big) has none.
 *
 * A lane group: state blocks of one kind and shape, each driven by
 * state-independent signals alone (sources and what they feed) and read
 * by no derivative.  Within a step no such block depends on another
 * state, so each takes its whole step alone, all its stage values in
 * registers; a group of them shares one loop over lanes, with their
 * states side by side in one field, x->G[state][lane], so the C compiler
 * can vectorise across the blocks.  This is where the data lives, the
 * backend's decision: the blocks' own code is unchanged.
 *
 * Where the coefficients live is decided here too: a derived coefficient
 * (one that depends on tunable parameters) whose terms are those of an
 * earlier one, block for block in document order, is not computed and
 * stored again; it reads the earlier one's field (Coef.shared).  Lane
 * members keep their own, which the lane fields gather.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "../blocks/blocklib.h"
#include "../emit/emit.h"

/* The class of a coefficient element, as far as block code looks at it:
 * 0, 1, -1, +inf and -inf are written specially, anything else is read. */
static char
termclass(const Coef *c, int i)
{
	const Term *t = c->t[i];
	if (c->derived || !term_is_const(t))
		return 'o';
	if (t->val == 0)
		return '0';
	if (t->val == 1)
		return '1';
	if (t->val == -1)
		return 'm';
	if (isinf(t->val))
		return t->val > 0 ? 'I' : 'J';
	return 'o';
}

/* "kind nx coefficient shapes", or NULL if b cannot be in a lane;
 * read[i] tells whether a derivative reads an output of block i. */
static const char *
lanekey(const Block *b, const unsigned char *stdep, const unsigned char *read)
{
	Buf k = {0};
	const char *r;
	unsigned dc = block_ops[b->kind]->dcoefs;
	int c, i;

	if (!dc || !b->nx || b->virt || b->nd || b->gate >= 0)
		return NULL;   /* a reset or a gate acts outside the lanes */
	for (i = 0; i < b->nin; i++)
		if (b->in[i].width != 1 || stdep[b->in[i].block])
			return NULL;
	if (read[b->index])
		return NULL;
	buf_printf(&k, "%d %d %d", b->kind, b->nx, b->nin);
	for (c = 0; c < b->ncoef; c++) {
		if (!(dc & 1u << c))
			continue;
		buf_printf(&k, " %d:", b->coef[c].n);
		for (i = 0; i < b->coef[c].n; i++)
			buf_putc(&k, termclass(&b->coef[c], i));
	}
	r = xstrdup(k.s);
	free(k.s);
	return r;
}

/* The key of derived coefficient k's terms. */
static void
coef_key(Buf *key, const Coef *k)
{
	int j;
	buf_printf(key, "%d", k->n);
	for (j = 0; j < k->n; j++) {
		buf_putc(key, ';');
		term_print_c(key, k->t[j], "");
	}
}

/* Calls mark(k, f) for every derived coefficient k whose terms are
 * those of an earlier one f, the first such in document order; lane
 * members' coefficients take part only with lanes. */
static void
alike_coefs(Model *m, int lanes, void (*mark)(Coef *k, const Coef *f))
{
	Map seen = {0};
	int i, c, j, nfirst = 0, cap = 64;
	const Coef **first = xalloc((size_t)cap * sizeof *first); /* seen's */

	for (i = 0; i < m->nblocks; i++) {
		Block *b = &m->blocks[i];
		if (b->kind == BK_NKINDS || (!lanes && emit_inlane(m, b)))
			continue;
		for (c = 0; c < b->ncoef; c++) {
			Coef *k = &b->coef[c];
			Buf key = {0};
			int at;
			if (!k->derived)
				continue;
			coef_key(&key, k);
			at = map_get(&seen, key.s, key.len);
			if (at >= 0) {
				const Coef *f = first[at];
				for (j = 0; j < k->n && term_equal(k->t[j], f->t[j]); j++)
					;
				if (j == k->n)
					mark(k, f);
			} else {
				if (nfirst == cap) {
					first = xrealloc_arr(first, (size_t)cap, (size_t)cap * 2,
					                     sizeof *first);
					cap *= 2;
				}
				first[nfirst] = k;
				map_put(&seen, xstrdup(key.s), nfirst++);
			}
			free(key.s);
		}
	}
}

/* Coef.same: the field of the first coefficient, lane members'
 * included, with the very same terms (the batch kernels read it). */
static void
mark_same(Coef *k, const Coef *f)
{
	k->same = f->name;
}

/* A coefficient stored once: it reads the first one's field. */
static void
mark_shared(Coef *k, const Coef *f)
{
	k->name = f->name;
	k->shared = 1;
}

/* Sets Coef.same of every derived coefficient, then marks those that
 * repeat an earlier one's terms, lane members aside, as shared, naming
 * them after it. */
static void
share_coefs(Model *m)
{
	alike_coefs(m, 1, mark_same);
	alike_coefs(m, 0, mark_shared);
}

void
lanes_model(Model *m)
{
	Lanes *L = xalloc(sizeof *L);
	unsigned char *stdep = xalloc((size_t)m->nblocks + 1);
	unsigned char *read = xalloc((size_t)m->nblocks + 1);
	const char **key = xalloc((size_t)m->nblocks * sizeof *key + 1);
	Map groups = {0}, names = {0};
	Need dn;
	int i, j;

	L->g = xalloc((size_t)m->nblocks * sizeof *L->g + 1);
	L->ng = 0;
	L->of = xalloc((size_t)m->nblocks * sizeof *L->of + 1);
	L->k = xalloc((size_t)m->nblocks * sizeof *L->k + 1);
	for (i = 0; i < m->nblocks; i++)
		L->of[i] = -1;
	m->lanes = L;
	if (emit_big(m)) {
		share_coefs(m);
		return;   /* a big model's functions come in parts, without lanes */
	}
	dn = need_of(m, 1, NULL, ALLSTATES);
	for (i = 0; i < m->nblocks; i++)
		for (j = 0; j < m->blocks[i].nout; j++)
			read[i] |= dn.port[i][j];
	/* state dependence, in execution order */
	for (i = 0; i < m->norder; i++) {
		const Block *b = &m->blocks[m->order[i]];
		int d = b->nx > 0;
		for (j = 0; j < b->nin; j++)
			d |= b->ft[j] && stdep[b->in[j].block];
		stdep[b->index] = (unsigned char)d;
	}
	for (i = 0; i < m->nblocks; i++)
		map_put(&names, m->blocks[i].cname, i);
	/* two passes: count each key's blocks, then place them */
	for (i = 0; i < m->nblocks; i++) {
		const Block *b = &m->blocks[i];
		int g;
		if (b->kind == BK_NKINDS || !(key[i] = lanekey(b, stdep, read)))
			continue;
		g = map_get(&groups, key[i], strlen(key[i]));
		if (g < 0) {
			g = L->ng++;
			map_put(&groups, key[i], g);
			L->g[g].nx = b->nx;
		}
		L->g[g].n++;
	}
	for (i = 0; i < L->ng; i++) {
		L->g[i].member = xalloc((size_t)L->g[i].n * sizeof(int));
		L->g[i].n = 0;
	}
	for (i = 0; i < m->nblocks; i++) {
		Lane *g;
		if (!key[i])
			continue;
		g = &L->g[map_get(&groups, key[i], strlen(key[i]))];
		g->member[g->n++] = i;
	}
	/* a group of one is just a block */
	for (i = j = 0; i < L->ng; i++) {
		Lane *g = &L->g[i];
		int k;
		if (g->n < 2)
			continue;
		g->name = xprintf("lanes_%s", m->blocks[g->member[0]].cname);
		while (map_get(&names, g->name, strlen(g->name)) >= 0)
			g->name = xprintf("%s_", g->name);
		for (k = 0; k < g->n; k++) {
			L->of[g->member[k]] = j;
			L->k[g->member[k]] = k;
		}
		L->g[j++] = *g;
	}
	L->ng = j;
	share_coefs(m);
}
