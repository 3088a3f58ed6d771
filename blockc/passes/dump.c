/*
 * dump.c - the program after each pass as stable text (-d read, -d elab,
 * -d sort).  The formats change only with the compiler, never with the
 * machine, so tests compare dumps against expected files.
 */
#include <stdlib.h>

#include "../blockc.h"

static const char *const methods[] = {"euler", "heun", "bs3", "rk4", "dp5"};

static void
system_(Buf *b, const System *s, int depth)
{
	int i, j;

	for (i = 0; i < s->nblocks; i++) {
		const RawBlock *k = &s->blocks[i];
		buf_indent(b, depth);
		if (k->sub) {
			buf_printf(b, "subsystem %s @%d\n", k->name, k->loc.line);
			system_(b, k->sub, depth + 1);
			continue;
		}
		buf_printf(b, "block %s %s @%d", k->type, k->name, k->loc.line);
		for (j = 0; j < k->nattrs; j++)
			buf_printf(b, " %s=\"%s\"", k->attrs[j].name, k->attrs[j].value);
		buf_putc(b, '\n');
	}
	for (i = 0; i < s->nlines; i++) {
		buf_indent(b, depth);
		buf_printf(b, "line %s -> %s @%d\n", s->lines[i].from, s->lines[i].to,
		           s->lines[i].loc.line);
	}
}

void
dump_diagram(Buf *b, const Diagram *d)
{
	int i;

	buf_printf(b, "diagram %s\n", d->name);
	if (d->method || d->step || d->stop)
		buf_printf(b, "solver method=%s step=%s stop=%s @%d\n",
		           d->method ? d->method : "-", d->step ? d->step : "-",
		           d->stop ? d->stop : "-", d->solver_loc.line);
	for (i = 0; i < d->nparams; i++)
		buf_printf(b, "param %s = %s%s @%d\n", d->params[i].name,
		           d->params[i].value, d->params[i].tunable ? "" : " fixed",
		           d->params[i].loc.line);
	system_(b, &d->root, 0);
}

static void
value(Buf *b, const Value *v)
{
	int i, j;
	buf_putc(b, '[');
	for (i = 0; i < v->rows; i++) {
		if (i)
			buf_puts(b, "; ");
		for (j = 0; j < v->cols; j++) {
			if (j)
				buf_putc(b, ' ');
			buf_num(b, v->e[i * v->cols + j]->val);
		}
	}
	buf_putc(b, ']');
}

void
dump_model(Buf *b, const Model *m)
{
	int i, j;

	buf_printf(b, "model %s method %s step ", m->name, methods[m->method]);
	buf_num(b, m->step);
	buf_puts(b, " stop ");
	buf_num(b, m->stop);
	buf_printf(b, " hash %s\n", m->hash);
	for (i = 0; i < m->nparams; i++) {
		const Param *p = &m->params[i];
		buf_printf(b, "param %s %dx%d%s = ", p->name, p->value.rows,
		           p->value.cols, p->tunable ? " tunable" : "");
		value(b, &p->value);
		buf_putc(b, '\n');
	}
	for (i = 0; i < m->nblocks; i++) {
		const Block *k = &m->blocks[i];
		if (k->kind == BK_NKINDS)
			continue;
		buf_printf(b, "block %d %s %s%s", i, k->path, block_type(k->kind),
		           k->virt ? " virtual" : "");
		if (k->port)
			buf_printf(b, " port=%d", k->port);
		if (k->nx)
			buf_printf(b, " nx=%d", k->nx);
		for (j = 0; j < k->nout; j++)
			buf_printf(b, " out%d:w=%d", j + 1, k->out_width[j]);
		buf_putc(b, '\n');
		for (j = 0; j < k->nin; j++) {
			const Input *in = &k->in[j];
			if (in->block < 0)
				continue;
			buf_printf(b, "  in%d <- %s:%d w=%d%s\n", j + 1,
			           m->blocks[in->block].path, in->port + 1, in->width,
			           k->ft[j] ? " ft" : "");
		}
		for (j = 0; j < k->ncoef; j++) {
			const Coef *c = &k->coef[j];
			Value v;
			v.rows = 1;
			v.cols = c->n;
			v.e = c->t;
			buf_printf(b, "  coef %s%s = ", c->name, c->derived ? " derived" : "");
			value(b, &v);
			buf_putc(b, '\n');
		}
	}
}

void
dump_order(Buf *b, const Model *m)
{
	int i;
	buf_printf(b, "order %s\n", m->name);
	for (i = 0; i < m->norder; i++)
		buf_printf(b, "  %s\n", m->blocks[m->order[i]].path);
}
