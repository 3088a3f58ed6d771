/*
 * body.c - the statement list a function body is written as (emit.h):
 * each statement's extent in the body's text, the local it declares and
 * the names it reads, as the accessors of emit.c and blocklib.c record
 * them; and the pruning that writes the body out less the declarations
 * no kept statement reads.
 *
 * Pruning goes backwards over the list with the set of names that the
 * statements kept so far read: a declaration is kept if its name is in
 * the set, any other statement always; a kept statement adds its reads.
 * A vector declaration whose elements are read one by one keeps only
 * those; the others become 0.0 and their reads go with them.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "emit.h"

/* Grows *p (of *cap elements of size elem) to hold one more than n. */
static void
grow(void **p, int n, int *cap, size_t elem)
{
	void *q;

	if (n < *cap)
		return;
	*cap = *cap ? 2 * *cap : 64;
	q = realloc(*p, (size_t)*cap * elem);
	if (!q) {
		fputs("blockc: out of memory\n", stderr);
		exit(EXIT_INTERNAL);
	}
	*p = q;
}

void
body_start(Body *y, Buf *b, Emit *e)
{
	memset(y, 0, sizeof *y);
	y->b = b;
	y->mark = b->len;
	if (e) {
		e->b = b;
		e->body = y;
	}
}

void
emit_read(const Emit *e, const char *name, int el)
{
	Body *y = e->body;
	Ref *r;

	if (!y)
		return;
	grow((void **)&y->rd, y->nrd, &y->caprd, sizeof *y->rd);
	r = &y->rd[y->nrd++];
	r->name = name;
	r->el = el;
	r->pos = y->b->len;
}

/* The variable an access prefix or macro call of the backend's starts
 * with ("x" of "x->", "m_X" of "m_X(tick_)"), or NULL. */
static const char *
root_of(const char *text)
{
	size_t n = 0;

	while (text && (text[n] == '_' || (text[n] >= 'a' && text[n] <= 'z') ||
	                (text[n] >= 'A' && text[n] <= 'Z') ||
	                (n && text[n] >= '0' && text[n] <= '9')))
		n++;
	return n ? xstrndup(text, n) : NULL;
}

void
emit_read_root(const Emit *e, const char *text)
{
	const char *r;

	if (e->body && (r = root_of(text)) != NULL)
		emit_read(e, r, -1);
}

int
body_reads(const Body *y)
{
	return y ? y->nrd : 0;
}

int
body_read_since(const Body *y, int since, const char *name)
{
	int i;
	for (i = since; y && i < y->nrd; i++)
		if (strcmp(y->rd[i].name, name) == 0)
			return 1;
	return 0;
}

/* Ends the statement from y->mark to the text's end, of kind with def:
 * text takes the pending reads made before the text's end (those made
 * at its end are the next statement's), a declaration all of them, a
 * comment or blank line none.  Empty text makes no statement. */
static void
close_stmt(Body *y, int kind, const char *def, int e0)
{
	size_t end = y->b->len;
	int r = y->pend;
	Stmt *s;

	if (kind == ST_TEXT && y->mark == end)
		return;
	if (kind == ST_TEXT)
		while (r < y->nrd && y->rd[r].pos < end)
			r++;
	else if (kind == ST_DECL)
		r = y->nrd;
	grow((void **)&y->st, y->n, &y->cap, sizeof *y->st);
	s = &y->st[y->n++];
	s->from = y->mark;
	s->to = end;
	s->def = def;
	s->kind = kind;
	s->r0 = y->pend;
	s->nr = r - y->pend;
	s->e0 = e0;
	s->ne = kind == ST_DECL ? y->nel - e0 : 0;
	y->pend = r;
	y->mark = end;
}

/* 1 if e writes its body's text (not a buffer of its own). */
static Body *
mine(const Emit *e)
{
	return e->body && e->b == e->body->b ? e->body : NULL;
}

void
emit_decl(Emit *e)
{
	Body *y = mine(e);
	if (!y)
		return;
	close_stmt(y, ST_TEXT, NULL, 0);
	y->open = (size_t)y->nel + 1;   /* its first element, plus one */
}

void
emit_decl_end(Emit *e, const char *name)
{
	Body *y = mine(e);
	if (!y || !y->open)
		return;
	close_stmt(y, ST_DECL, name, (int)y->open - 1);
	y->open = 0;
}

void
emit_elem(Emit *e)
{
	Body *y = mine(e);
	Elem *el;
	if (!y || !y->open)
		return;
	grow((void **)&y->el, y->nel, &y->capel, sizeof *y->el);
	el = &y->el[y->nel++];
	el->from = y->b->len;
	el->r0 = y->nrd;
	y->inel = 1;
}

void
emit_elem_end(Emit *e)
{
	Body *y = mine(e);
	Elem *el;
	if (!y || !y->inel)
		return;
	el = &y->el[y->nel - 1];
	el->to = y->b->len;
	el->nr = y->nrd - el->r0;
	y->inel = 0;
}

void
emit_sep(Emit *e)
{
	Body *y = mine(e);
	if (!y) {
		buf_putc(e->b, '\n');
		return;
	}
	close_stmt(y, ST_TEXT, NULL, 0);
	buf_putc(y->b, '\n');
	close_stmt(y, ST_SEP, NULL, 0);
}

void
emit_note(Emit *e, const char *text)
{
	Body *y = mine(e);
	if (y)
		close_stmt(y, ST_TEXT, NULL, 0);
	buf_puts(e->b, text);
	if (y)
		close_stmt(y, ST_COMMENT, NULL, 0);
}

void
emit_comment_stmt(Emit *e, const Model *m, const Block *k)
{
	Buf c = {0};
	emit_comment_at(&c, m, k);
	emit_note(e, c.s);
	free(c.s);
}

void
body_take(Body *y, int since, Ref **out, int *n)
{
	if (y->pend > since)
		ICE("reads taken from a closed statement");
	*n = y->nrd - since;
	*out = xalloc((size_t)*n * sizeof **out + 1);
	memcpy(*out, y->rd + since, (size_t)*n * sizeof **out);
	y->nrd = since;
}

/* The names the kept statements read: any read, a read of the whole
 * (not element by element), and the elements read, as "name[k]". */
typedef struct {
	Map any, whole, el;
} Used;

static void
use(Used *u, const Ref *r)
{
	if (map_get(&u->any, r->name, strlen(r->name)) < 0)
		map_put(&u->any, r->name, 1);
	if (r->el < 0) {
		if (map_get(&u->whole, r->name, strlen(r->name)) < 0)
			map_put(&u->whole, r->name, 1);
	} else {
		const char *k = xprintf("%s[%d]", r->name, r->el);
		if (map_get(&u->el, k, strlen(k)) < 0)
			map_put(&u->el, k, 1);
	}
}

static int
has(const Map *m, const char *name)
{
	return map_get(m, name, strlen(name)) >= 0;
}

void
body_write(Buf *o, Body *y, const Model *m, const char *tick, Body *into)
{
	unsigned char *keep, *elkeep;
	Used u = {{0}, {0}, {0}};
	int i, j, r, wrote = 0, sep = 0;
	const char *t = y->b->s;

	close_stmt(y, ST_TEXT, NULL, 0);
	if (y->pend < y->nrd) {
		/* reads after the last text: a statement of no text */
		grow((void **)&y->st, y->n, &y->cap, sizeof *y->st);
		memset(&y->st[y->n], 0, sizeof y->st[y->n]);
		y->st[y->n].from = y->st[y->n].to = y->b->len;
		y->st[y->n].r0 = y->pend;
		y->st[y->n++].nr = y->nrd - y->pend;
	}
	keep = xalloc((size_t)y->n + 1);
	elkeep = xalloc((size_t)y->nel + 1);
	for (i = y->n - 1; i >= 0; i--) {
		const Stmt *s = &y->st[i];
		int whole;
		switch (s->kind) {
		case ST_COMMENT:
			keep[i] = i + 1 < y->n && keep[i + 1];
			continue;
		case ST_SEP:
			keep[i] = 1;
			continue;
		case ST_DECL:
			keep[i] = has(&u.any, s->def);
			break;
		default:
			keep[i] = 1;
		}
		if (!keep[i])
			continue;
		whole = s->kind != ST_DECL || has(&u.whole, s->def);
		for (j = 0; j < s->ne; j++)
			elkeep[s->e0 + j] = whole ||
			    has(&u.el, xprintf("%s[%d]", s->def, j));
		/* its reads, less those of the elements it drops */
		for (r = s->r0, j = 0; r < s->r0 + s->nr; r++) {
			const Elem *el;
			while (j < s->ne && r >= y->el[s->e0 + j].r0 + y->el[s->e0 + j].nr)
				j++;
			el = j < s->ne ? &y->el[s->e0 + j] : NULL;
			if (el && r >= el->r0 && !elkeep[s->e0 + j])
				continue;
			use(&u, &y->rd[r]);
		}
	}
	/* the hit flags the kept statements read, from the step counter */
	for (i = 0; tick && i < m->nrates; i++) {
		const char *h = emit_hitname(m, i);
		if (!h || !has(&u.any, h))
			continue;
		if (!wrote) {
			/* the flags read the variable the counter is in */
			Ref c = {0};
			Emit in = {0};
			c.name = root_of(tick);
			c.el = -1;
			if (c.name) {
				use(&u, &c);
				in.body = into;
				emit_read(&in, c.name, -1);
			}
		}
		buf_printf(o, "\tconst int %s = brt_hit(%s, %ld, %ld); /* ", h, tick,
		           m->rates[i].ticks, m->rates[i].phase);
		buf_num(o, m->rates[i].period);
		buf_puts(o, " s */\n");
		wrote = sep = 1;
	}
	for (i = 0; i < y->n; i++) {
		const Stmt *s = &y->st[i];
		size_t at = s->from;
		if (!keep[i] || s->from == s->to)
			continue;
		if (s->kind == ST_SEP) {
			sep = wrote;
			continue;
		}
		if (sep)
			buf_putc(o, '\n');
		sep = 0;
		wrote = 1;
		for (j = 0; j < s->ne; j++) {
			const Elem *el = &y->el[s->e0 + j];
			buf_printf(o, "%.*s", (int)(el->from - at), t + at);
			if (elkeep[s->e0 + j])
				buf_printf(o, "%.*s", (int)(el->to - el->from), t + el->from);
			else
				buf_printf(o, "\t\t0.0 /* not read */%s\n",
				           j + 1 < s->ne ? "," : "");
			at = el->to;
		}
		buf_printf(o, "%.*s", (int)(s->to - at), t + at);
	}
	y->used = u.any;
	/* what the text pasted into another body reads */
	for (i = 0; into && i < y->n; i++) {
		const Stmt *s = &y->st[i];
		if (!keep[i])
			continue;
		for (r = s->r0; r < s->r0 + s->nr; r++) {
			Emit e = {0};
			e.body = into;
			emit_read(&e, y->rd[r].name, y->rd[r].el);
		}
	}
	body_free(y);
}

void
body_free(Body *y)
{
	free(y->st);
	free(y->rd);
	free(y->el);
	y->st = NULL;
	y->rd = NULL;
	y->el = NULL;
	y->n = y->nrd = y->nel = y->cap = y->caprd = y->capel = y->pend = 0;
}
