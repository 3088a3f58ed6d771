/*
 * rk.c - the explicit Runge-Kutta methods a generated model carries:
 * their Butcher tableaux, the C text of a stage's state combination and
 * the choice among the methods generated (the diagram's, and those that
 * its solvers attribute or blockc --solvers ask for), shared by every
 * backend so that each writes the same arithmetic for a state, wherever
 * the state lives.
 */
#include <stdio.h>
#include <string.h>

#include "../blockc.h"
#include "emit.h"
#include "../../runtime/brt_model.h"

#define Z {0, 1}
/* Butcher tableaux of the explicit methods (Hairer, Norsett and Wanner,
 * Solving ODEs I, sec. II.1 and II.5; Bogacki and Shampine, Appl. Math.
 * Lett. 2(4), 1989; Dormand and Prince, J. Comput. Appl. Math. 6, 1980,
 * whose 5th-order weights are used, as Simulink's ode5 does). */
const Tableau rk_tableaux[BRT_NMETHODS] = {
	[BRT_EULER] = {"euler", "BRT_EULER", 1, {Z}, {{Z}}, {{1, 1}}},
	[BRT_HEUN] = {"heun", "BRT_HEUN", 2, {Z, {1, 1}}, {{Z}, {{1, 1}}},
	              {{1, 2}, {1, 2}}},
	[BRT_BS3] = {"bs3", "BRT_BS3", 3, {Z, {1, 2}, {3, 4}},
	             {{Z}, {{1, 2}}, {Z, {3, 4}}},
	             {{2, 9}, {1, 3}, {4, 9}}},
	[BRT_RK4] = {"rk4", "BRT_RK4", 4, {Z, {1, 2}, {1, 2}, {1, 1}},
	             {{Z}, {{1, 2}}, {Z, {1, 2}}, {Z, Z, {1, 1}}},
	             {{1, 6}, {1, 3}, {1, 3}, {1, 6}}},
	[BRT_DP5] = {"dp5", "BRT_DP5", 6, {Z, {1, 5}, {3, 10}, {4, 5}, {8, 9}, {1, 1}},
	             {{Z},
	              {{1, 5}},
	              {{3, 40}, {9, 40}},
	              {{44, 45}, {-56, 15}, {32, 9}},
	              {{19372, 6561}, {-25360, 2187}, {64448, 6561}, {-212, 729}},
	              {{9017, 3168}, {-355, 33}, {46732, 5247}, {49, 176},
	               {-5103, 18656}}},
	             {{35, 384}, Z, {500, 1113}, {125, 192}, {-2187, 6784},
	              {11, 84}}},
};
#undef Z

/* |q| as C: a short decimal when exact (0.5, 0.075), else (n.0 / d.0). */
void
rk_qmag(Buf *b, Q q)
{
	long n = q.num < 0 ? -q.num : q.num, d = q.den;
	while (d % 2 == 0)
		d /= 2;
	while (d % 5 == 0)
		d /= 5;
	if (d == 1)
		buf_double(b, (double)n / (double)q.den);
	else
		buf_printf(b, "(%ld.0 / %ld.0)", n, q.den);
}

static int
sameq(Q a, Q b)
{
	return a.num * b.den == b.num * a.den;
}

/* Appends the increment h * (w_1 k1 + w_2 k2 + ...) of a Runge-Kutta
 * combination, as " + h * w * (kI<after> + kJ<after>) ..." with the stage
 * derivatives of equal weight summed first: (h * w) is the same for
 * every state, so the C compiler computes it once per step, and each
 * state pays one multiplication per distinct weight (for rk4: 1/6 and
 * 1/3, two instead of four). */
void
rk_wsum(Buf *b, const Q *w, int nw, const char *after)
{
	int j, l, groups = 0, first = 1;

	for (j = 0; j < nw; j++) {
		int seen = 0;
		for (l = 0; l < j; l++)
			seen |= sameq(w[l], w[j]);
		groups += w[j].num && !seen;
	}
	buf_puts(b, groups > 1 ? " + (" : " + ");
	for (j = 0; j < nw; j++) {
		int terms = 0, seen = 0;
		if (!w[j].num)
			continue;
		for (l = 0; l < j; l++)
			seen |= sameq(w[l], w[j]);
		if (seen)
			continue;
		for (l = j; l < nw; l++)
			terms += sameq(w[l], w[j]);
		if (w[j].num < 0)
			buf_puts(b, first ? "-" : " - ");
		else if (!first)
			buf_puts(b, " + ");
		first = 0;
		buf_puts(b, "h * ");
		if (w[j].num != w[j].den && -w[j].num != w[j].den) {
			rk_qmag(b, w[j]);
			buf_puts(b, " * ");
		}
		if (terms > 1)
			buf_putc(b, '(');
		for (l = j, terms = 0; l < nw; l++)
			if (sameq(w[l], w[j]))
				buf_printf(b, "%sk%d%s", terms++ ? " + " : "", l + 1, after);
		if (terms > 1)
			buf_putc(b, ')');
	}
	if (groups > 1)
		buf_putc(b, ')');
}

void
rk_combine(Buf *b, const Field *f, int nf, const char *dst,
           const char *src, const Q *w, int nw)
{
	int i, e;

	for (i = 0; i < nf; i++) {
		int loop = f[i].n > UNROLL_MAX;
		int ne = loop || f[i].n == 1 ? 1 : f[i].n;
		for (e = 0; e < ne; e++) {
			char ix[24];
			if (f[i].n == 1)
				ix[0] = 0;
			else if (loop)
				strcpy(ix, "[i]");
			else
				sprintf(ix, "[%d]", e);
			if (loop)
				buf_printf(b, "\tfor (i = 0; i < %d; i++)\n\t", f[i].n);
			buf_printf(b, "\t%s%s%s = %s%s%s", dst, f[i].cname, ix, src,
			           f[i].cname, ix);
			rk_wsum(b, w, nw, xprintf(".%s%s", f[i].cname, ix));
			buf_puts(b, ";\n");
		}
	}
}

void
rk_stagetime(Buf *b, Q c)
{
	if (c.num == 0)
		buf_puts(b, "t");
	else if (c.num == c.den)
		buf_puts(b, "t + h");
	else {
		buf_puts(b, "t + ");
		rk_qmag(b, c);
		buf_puts(b, " * h");
	}
}

/* Appends, for the doubles of the state structs that fl names, the
 * loops dst[i] = src[i] + h * (sum w_j kj[i]) over the views xv, sv,
 * k1v... */
static void
combine_flat(Buf *b, const Flat *fl, const char *dst, const char *src,
             const Q *w, int nw)
{
	if (fl->runs)
		buf_printf(b, "\tfor (r = 0; r < %d; r++)\n\t\tfor (i = %s[r][0]; "
		           "i < %s[r][1]; i++)\n\t\t\t%s[i] = %s[i]", fl->nruns,
		           fl->runs, fl->runs, dst, src);
	else
		buf_printf(b, "\tfor (i = 0; i < %d; i++)\n\t\t%s[i] = %s[i]", fl->n,
		           dst, src);
	rk_wsum(b, w, nw, "v[i]");
	buf_puts(b, ";\n");
}

void
rk_stages(Buf *b, const Tableau *tb, const Field *f, int nf,
          const char *type, const char *fn, int stagearg, const char *tail,
          const Flat *flat)
{
	int s, j, loop = 0;

	if (flat && !flat->n && !flat->nruns)
		flat = NULL, nf = 0;   /* no states to combine */
	for (j = 0; j < nf; j++)
		loop |= f[j].n > UNROLL_MAX;
	buf_printf(b, "\t%s ", type);
	for (s = 0; s < tb->stages; s++)
		buf_printf(b, s ? ", k%d" : "k%d", s + 1);
	buf_puts(b, tb->stages > 1 ? ", xs;\n" : ";\n");
	if (flat) {
		/* the continuous states lead each struct, all doubles: one array */
		buf_puts(b, "\tdouble *const xv = (double *)x;\n");
		if (tb->stages > 1)
			buf_puts(b, "\tdouble *const sv = (double *)&xs;\n");
		for (s = 0; s < tb->stages; s++)
			buf_printf(b, "\tconst double *const k%dv = (const double *)&k%d;\n",
			           s + 1, s + 1);
	}
	if (flat && flat->runs)
		buf_puts(b, "\tint r, i;\n");
	else if (loop || flat)
		buf_puts(b, "\tint i;\n");
	buf_putc(b, '\n');
	for (s = 0; s < tb->stages; s++) {
		if (s > 0 && flat)
			combine_flat(b, flat, "sv", "xv", tb->a[s], s);
		else if (s > 0)
			rk_combine(b, f, nf, "xs.", "x->", tb->a[s], s);
		buf_printf(b, "\t%s(", fn);
		if (stagearg)
			buf_printf(b, "%d, ", s);
		rk_stagetime(b, tb->c[s]);
		buf_printf(b, ", x, %s, u, p, &k%d%s);\n", s ? "&xs" : "x", s + 1,
		           tail);
	}
	if (flat)
		combine_flat(b, flat, "xv", "xv", tb->b, tb->stages);
	else
		rk_combine(b, f, nf, "x->", "x->", tb->b, tb->stages);
}

void
rk_mask(Buf *b, unsigned methods)
{
	int i, n = 0;
	for (i = 0; i < BRT_NMETHODS; i++)
		if (methods & 1u << i)
			buf_printf(b, "%s1u << %s", n++ ? " | " : "",
			           rk_tableaux[i].enumname);
}

void
rk_switch(Buf *b, const Model *m, const char *ind, const char *var,
          const char *call)
{
	int i, n = 0;

	for (i = 0; i < BRT_NMETHODS; i++)
		n += (m->methods & 1u << i) != 0;
	if (n == 1) {
		buf_printf(b, "%s(void)%s;   /* only %s is generated */\n%s", ind, var,
		           rk_tableaux[m->method].name, ind);
		emit_subst(b, call, rk_tableaux[m->method].name);
		buf_putc(b, '\n');
		return;
	}
	buf_printf(b, "%sswitch (%s) {\n", ind, var);
	for (i = 0; i < BRT_NMETHODS; i++) {
		if (i == m->method || !(m->methods & 1u << i))
			continue;
		buf_printf(b, "%scase %s:\n%s\t", ind, rk_tableaux[i].enumname, ind);
		emit_subst(b, call, rk_tableaux[i].name);
		buf_printf(b, "\n%s\tbreak;\n", ind);
	}
	buf_printf(b, "%sdefault:   /* %s, the diagram's */\n%s\t", ind,
	           rk_tableaux[m->method].name, ind);
	emit_subst(b, call, rk_tableaux[m->method].name);
	buf_printf(b, "\n%s\tbreak;\n%s}\n", ind, ind);
}
