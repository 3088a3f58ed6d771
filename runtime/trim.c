/*
 * trim.c - brt_trim_main(), the program `blockc trim` builds around a
 * model: it reads a trim specification, solves for the free tunable
 * parameters that make the chosen derivatives and outputs take their
 * values, reports every condition's residual, and on success writes the
 * parameter file (paramfile.c's format) that starts a run in trim.
 *
 *   driver --spec FILE --out FILE [--params F] [--param N=V] [--input N=V]
 *          [--time T]
 *
 * The specification (docs/trim-linearize.md has the whole format):
 *
 *   free x0 = 0.1 in [0, 1]      a tunable parameter (or NAME[i]) is free
 *   free state x                 the parameter that sets state x's start
 *   set m = 2                    a tunable parameter's value, fixed
 *   input F = 1                  a root input's value during the trim
 *   derivative v = 0 tol 1e-12   d/dt of state v (each element) is 0
 *   output position = 0.25       an output (each element) has this value
 *   time 0 | iterations 100 | tolerance 1e-9
 *
 * The unknowns are parameters, never states directly: <m>_init makes the
 * states from the parameters, so the states a solution implies are the
 * ones a run with the written file starts from.  `free state NAME` finds
 * the parameter element that init copies into that state by probing
 * init (the state must move by exactly what the element moves by).
 *
 * The solver is Levenberg-Marquardt (Moré's form, "The Levenberg-
 * Marquardt algorithm: implementation and theory", 1978: column scaling
 * by the largest Jacobian column norms seen) on the residuals divided by
 * their tolerances, with a central-difference Jacobian (one-sided at a
 * bound), each step the minimum-norm least-squares solution of the
 * damped system by LAPACK's SVD (dgelsd).  So a singular Jacobian, more
 * conditions than unknowns (least squares: it converges only if the
 * conditions are consistent) and fewer (minimum-norm steps from the
 * initial guesses) all take the same path.  Bounds are kept by clamping
 * each trial point.  A trial whose residuals are not finite is rejected
 * like one that does not descend.  This is textbook numerics that a
 * library (MINPACK's lmder, Ceres) should have done; none is available
 * to the project, so it is written here, in a hundred lines.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "brt_trim.h"

enum { MAXERR = 20, DEFAULT_ITERATIONS = 100 };

typedef struct {
	size_t off;          /* in Params */
	char *name;
	double guess, lo, hi, value;
	long line;
} Unknown;

typedef struct {
	int deriv;           /* 1: a derivative (off in States), 0: an output */
	size_t off;
	char *name;
	double target, tol, value;
	long line;
} Cond;

typedef struct {
	brt_Op *op;
	const char *path;
	Unknown *q;
	int nq, capq;
	Cond *c;
	int nc, capc;
	int iterations;
	double tolerance;
	int tol_line_set;    /* a condition gave its own tol */
	int nerr;
	void *pwork;         /* a Params struct for probing */
} Spec;

static char *
sdup(const char *s)
{
	char *r = malloc(strlen(s) + 1);
	if (r)
		strcpy(r, s);
	return r;
}

static const char *
skip(const char *s)
{
	while (*s == ' ' || *s == '\t')
		s++;
	return s;
}

/* A word (up to a blank, '=' or the end) at *sp into w (cap n); moves *sp
 * past it.  Returns its length. */
static size_t
word(const char **sp, char *w, size_t n)
{
	const char *s = skip(*sp);
	size_t k = 0;
	while (*s && *s != ' ' && *s != '\t' && *s != '=') {
		if (k + 1 < n)
			w[k++] = *s;
		s++;
	}
	w[k] = 0;
	*sp = s;
	return k;
}

/* A number at *sp (up to a blank, ',' or ']'); moves past it.  Returns 1,
 * or 0 if there is none. */
static int
number(const char **sp, double *v)
{
	char buf[128];
	const char *s = skip(*sp);
	size_t k = 0;
	while (*s && *s != ' ' && *s != '\t' && *s != ',' && *s != ']' &&
	       k + 1 < sizeof buf)
		buf[k++] = *s++;
	buf[k] = 0;
	if (!brt_number(buf, v) || isnan(*v))
		return 0;
	*sp = s;
	return 1;
}

static void
err(Spec *sp, long line, const char *fmt, const char *a, const char *b)
{
	char msg[512];
	snprintf(msg, sizeof msg, fmt, a, b);
	brt_error_at(sp->path, line, "%s", msg);
	sp->nerr++;
}

/* Splits "name[i]" into name and i (0-based; -1 without an index).
 * Returns 1, or 0 if the index is malformed. */
static int
indexed(char *name, int *el)
{
	char *br = strchr(name, '['), *end;
	long k;
	*el = -1;
	if (!br)
		return 1;
	k = strtol(br + 1, &end, 10);
	if (end == br + 1 || strcmp(end, "]") != 0 || k < 1 || k > 1000000000L)
		return 0;
	*br = 0;
	*el = (int)k - 1;
	return 1;
}

static const brt_Field *
tunable(const brt_Model *m, const char *name)
{
	int i;
	for (i = 0; i < m->ntunable; i++)
		if (strcmp(m->tunable_fields[i].name, name) == 0)
			return &m->tunable_fields[i];
	return NULL;
}

static int
add_unknown(Spec *sp, size_t off, const char *name, long line)
{
	int i;
	for (i = 0; i < sp->nq; i++)
		if (sp->q[i].off == off) {
			char l[32];
			snprintf(l, sizeof l, "%ld", sp->q[i].line);
			err(sp, line, "'%s' is free already, on line %s", name, l);
			return -1;
		}
	if (sp->nq == sp->capq) {
		int nc = sp->capq ? 2 * sp->capq : 16;
		Unknown *n = realloc(sp->q, (size_t)nc * sizeof *n);
		if (!n)
			return -1;
		sp->q = n;
		sp->capq = nc;
	}
	memset(&sp->q[sp->nq], 0, sizeof *sp->q);
	sp->q[sp->nq].off = off;
	sp->q[sp->nq].name = sdup(name);
	sp->q[sp->nq].lo = -INFINITY;
	sp->q[sp->nq].hi = INFINITY;
	sp->q[sp->nq].guess = NAN;
	sp->q[sp->nq].line = line;
	return sp->nq++;
}

static int
add_cond(Spec *sp, int deriv, size_t off, const char *name, long line)
{
	if (sp->nc == sp->capc) {
		int nc = sp->capc ? 2 * sp->capc : 16;
		Cond *n = realloc(sp->c, (size_t)nc * sizeof *n);
		if (!n)
			return -1;
		sp->c = n;
		sp->capc = nc;
	}
	memset(&sp->c[sp->nc], 0, sizeof *sp->c);
	sp->c[sp->nc].deriv = deriv;
	sp->c[sp->nc].off = off;
	sp->c[sp->nc].name = sdup(name);
	sp->c[sp->nc].tol = NAN;   /* the spec's tolerance, once read */
	sp->c[sp->nc].line = line;
	return sp->nc++;
}

/* The state scalars that `name` ("x", "plant[2]", a field's C name)
 * names, as indices into op->xs: their first in *first, how many
 * returned (0: none). */
static int
states_named(const brt_Op *op, const char *name, int el, int *first)
{
	int i, n = 0;
	for (i = 0; i < op->nx; i++)
		if (strcmp(op->xs[i].block, name) == 0 &&
		    (el < 0 || op->xs[i].elem == el)) {
			if (!n)
				*first = i;
			n++;
		}
	if (n)
		return n;
	for (i = 0; i < op->m->nstates; i++)   /* the field's C name */
		if (strcmp(op->m->state_fields[i].name, name) == 0) {
			int k, base = 0, w = op->m->state_fields[i].width;
			for (k = 0; k < i; k++)
				base += op->m->state_fields[k].width;
			if (el >= w)
				return 0;
			*first = base + (el < 0 ? 0 : el);
			return el < 0 ? w : 1;
		}
	return 0;
}

static int
outputs_named(const brt_Op *op, const char *name, int el, int *first)
{
	int i, k = 0;
	for (i = 0; i < op->m->noutputs; i++) {
		const brt_Field *f = &op->m->output_fields[i];
		if (strcmp(f->name, name) == 0) {
			if (el >= f->width)
				return 0;
			*first = k + (el < 0 ? 0 : el);
			return el < 0 ? f->width : 1;
		}
		k += f->width;
	}
	return 0;
}

/* The tunable element that m->init copies into state scalar s: the one
 * whose change moves x[s] by the same amount.  If there is exactly one,
 * sets *found and returns its offset in Params; otherwise reports why
 * not, clears *found and returns 0. */
static size_t
state_param(Spec *sp, int s, long line, int *found)
{
	brt_Op *op = sp->op;
	const brt_Model *m = op->m;
	double *x1 = NULL, x0v;
	int i, j, nmatch = 0;
	size_t hit = 0;
	char names[512] = "";

	*found = 0;
	if (!(x1 = malloc(m->sizeof_states)))
		return 0;
	memcpy(sp->pwork, op->p, m->sizeof_params);
	m->derive_params(sp->pwork);
	m->init(x1, sp->pwork);
	x0v = *BRT_AT(x1, op->xs[s].off);
	for (i = 0; i < m->ntunable; i++)
		for (j = 0; j < m->tunable_fields[i].width; j++) {
			size_t off = m->tunable_fields[i].offset + (size_t)j * sizeof(double);
			double v = *BRT_AT(op->p, off), d = 1e-3 * (fabs(v) > 1 ? fabs(v) : 1);
			double moved;
			memcpy(sp->pwork, op->p, m->sizeof_params);
			*BRT_AT(sp->pwork, off) = v + d;
			m->derive_params(sp->pwork);
			m->init(x1, sp->pwork);
			moved = *BRT_AT(x1, op->xs[s].off) - x0v;
			if (fabs(moved - d) <= 1e-9 * d) {
				char one[96];
				if (m->tunable_fields[i].width > 1)
					snprintf(one, sizeof one, "%s%s[%d]", nmatch ? ", " : "",
					         m->tunable_fields[i].name, j + 1);
				else
					snprintf(one, sizeof one, "%s%s", nmatch ? ", " : "",
					         m->tunable_fields[i].name);
				if (strlen(names) + strlen(one) < sizeof names)
					strcat(names, one);
				hit = off;
				nmatch++;
			}
		}
	free(x1);
	if (nmatch == 1) {
		*found = 1;
		return hit;
	}
	if (nmatch == 0)
		err(sp, line, "no tunable parameter sets the initial value of state "
		    "'%s'%s", op->xs[s].name, ": give its block's initial value "
		    "(Integrator ic, StateSpace x0, SixDof position, velocity, "
		    "euler, rates) as a <param>, or free that parameter itself; a "
		    "TransferFcn's states start at 0");
	else
		err(sp, line, "the initial value of state '%s' moves with each of "
		    "%s; free one of them by name", op->xs[s].name, names);
	return 0;
}

/* What may follow a name: "= VALUE", "in [LO, HI]", "tol T". */
typedef struct {
	int has_value, has_bounds, has_tol;
	double value, lo, hi, tol;
	const char *vector;   /* a bracketed value, for set NAME = [...] */
} Tail;

/* Parses the rest s of a line into t.  Returns 1, or 0 after reporting. */
static int
tail(Spec *sp, long line, const char *s, Tail *t)
{
	memset(t, 0, sizeof *t);
	s = skip(s);
	if (*s == '=') {
		s = skip(s + 1);
		if (*s == '[') {
			t->vector = s;
			s = strchr(s, ']');
			if (!s) {
				err(sp, line, "a vector value ends with ']'%s%s", "", "");
				return 0;
			}
			s++;
		} else if (!number(&s, &t->value)) {
			err(sp, line, "expected a number after '='%s%s", "", "");
			return 0;
		}
		t->has_value = 1;
		s = skip(s);
	}
	while (*s) {
		if (strncmp(s, "in", 2) == 0 && (s[2] == ' ' || s[2] == '[')) {
			s = skip(s + 2);
			if (*s != '[') {
				err(sp, line, "bounds are 'in [LO, HI]'%s%s", "", "");
				return 0;
			}
			s++;
			if (!number(&s, &t->lo)) {
				err(sp, line, "the lower bound is not a number%s%s", "", "");
				return 0;
			}
			s = skip(s);
			if (*s == ',')
				s++;
			if (!number(&s, &t->hi)) {
				err(sp, line, "the upper bound is not a number%s%s", "", "");
				return 0;
			}
			s = skip(s);
			if (*s != ']') {
				err(sp, line, "bounds are 'in [LO, HI]'%s%s", "", "");
				return 0;
			}
			s = skip(s + 1);
			if (!(t->lo <= t->hi)) {
				err(sp, line, "the lower bound is above the upper%s%s", "", "");
				return 0;
			}
			t->has_bounds = 1;
		} else if (strncmp(s, "tol", 3) == 0 && (s[3] == ' ' || s[3] == '\t')) {
			s += 3;
			if (!number(&s, &t->tol) || !(t->tol > 0) || isinf(t->tol)) {
				err(sp, line, "tol takes a positive number%s%s", "", "");
				return 0;
			}
			t->has_tol = 1;
			s = skip(s);
		} else {
			err(sp, line, "unexpected '%s'%s", s, "");
			return 0;
		}
	}
	return 1;
}

/* One line of the specification (comment stripped, not blank). */
static void
spec_line(Spec *sp, long line, char *s)
{
	brt_Op *op = sp->op;
	const brt_Model *m = op->m;
	char kw[32], name[256];
	const char *rest = s;
	int el, state = 0, i, n, first = 0;
	Tail t;
	const brt_Field *f;

	word(&rest, kw, sizeof kw);
	if (strcmp(kw, "free") == 0) {
		const char *save = rest;
		word(&rest, name, sizeof name);
		if (strcmp(name, "state") == 0)
			state = 1;
		else
			rest = save;
	}
	if (strcmp(kw, "time") == 0 || strcmp(kw, "iterations") == 0 ||
	    strcmp(kw, "tolerance") == 0) {
		double v;
		rest = skip(rest);
		if (!number(&rest, &v) || *skip(rest)) {
			err(sp, line, "%s takes one number", kw, "");
			return;
		}
		if (kw[0] == 't' && kw[1] == 'i') {
			if (!isfinite(v)) {
				err(sp, line, "time takes a finite number%s%s", "", "");
				return;
			}
			op->t = v;
		} else if (kw[0] == 'i') {
			if (!(v >= 1 && v <= 100000 && v == floor(v))) {
				err(sp, line, "iterations takes a whole number, 1 to "
				    "100000%s%s", "", "");
				return;
			}
			sp->iterations = (int)v;
		} else {
			if (!(v > 0) || isinf(v)) {
				err(sp, line, "tolerance takes a positive number%s%s", "", "");
				return;
			}
			sp->tolerance = v;
		}
		return;
	}
	if (strcmp(kw, "free") != 0 && strcmp(kw, "set") != 0 &&
	    strcmp(kw, "input") != 0 && strcmp(kw, "derivative") != 0 &&
	    strcmp(kw, "output") != 0) {
		err(sp, line, "unknown statement '%s'; expected free, set, input, "
		    "derivative, output, time, iterations or tolerance%s", kw, "");
		return;
	}
	if (!word(&rest, name, sizeof name)) {
		err(sp, line, "%s: a name is missing", kw, "");
		return;
	}
	if (!indexed(name, &el)) {
		err(sp, line, "'%s': an element is NAME[i], i from 1%s", name, "");
		return;
	}
	if (!tail(sp, line, rest, &t))
		return;
	if (t.vector && !(strcmp(kw, "set") == 0 && el < 0)) {
		err(sp, line, "a vector value is for 'set NAME = [...]' only%s%s",
		    "", "");
		return;
	}
	if (t.has_bounds && strcmp(kw, "free") != 0) {
		err(sp, line, "bounds are for free parameters only%s%s", "", "");
		return;
	}
	if (t.has_tol && strcmp(kw, "derivative") != 0 &&
	    strcmp(kw, "output") != 0) {
		err(sp, line, "tol is for derivative and output conditions%s%s",
		    "", "");
		return;
	}

	if (strcmp(kw, "set") == 0 || (strcmp(kw, "free") == 0 && !state)) {
		if (!(f = tunable(m, name))) {
			err(sp, line, "no tunable parameter '%s'%s", name,
			    m->ntunable ? "" : " (the model has none)");
			return;
		}
		if (el >= f->width) {
			char w[32];
			snprintf(w, sizeof w, "%d", f->width);
			err(sp, line, "'%s' has %s elements", name, w);
			return;
		}
		if (kw[0] == 's') {
			if (!t.has_value) {
				err(sp, line, "set %s: '= VALUE' is missing%s", name, "");
				return;
			}
			if (t.vector) {
				char *v = sdup(t.vector);
				n = v ? brt_parse_value(v, NULL, 0) : -1;
				if (n != f->width) {
					char w[32];
					snprintf(w, sizeof w, "%d", f->width);
					err(sp, line, n < 0 ? "set %s: a malformed vector" :
					    "set %s: expected %s values", name, w);
				} else
					brt_parse_value(v, BRT_AT(op->p, f->offset), n);
				free(v);
				return;
			}
			for (i = el < 0 ? 0 : el; i < (el < 0 ? f->width : el + 1); i++)
				BRT_AT(op->p, f->offset)[i] = t.value;
			return;
		}
		for (i = el < 0 ? 0 : el; i < (el < 0 ? f->width : el + 1); i++) {
			char full[300];
			int k;
			if (f->width > 1)
				snprintf(full, sizeof full, "%s[%d]", name, i + 1);
			else
				snprintf(full, sizeof full, "%s", name);
			k = add_unknown(sp, f->offset + (size_t)i * sizeof(double), full,
			                line);
			if (k < 0)
				return;
			if (t.has_value)
				sp->q[k].guess = t.value;
			if (t.has_bounds) {
				sp->q[k].lo = t.lo;
				sp->q[k].hi = t.hi;
			}
		}
		return;
	}
	if (strcmp(kw, "free") == 0) {   /* free state */
		int found;
		size_t off;
		n = states_named(op, name, el, &first);
		if (!n) {
			err(sp, line, "no state '%s'%s", name, el >= 0 ?
			    " with that element" : "");
			return;
		}
		for (i = first; i < first + n; i++) {
			int k;
			off = state_param(sp, i, line, &found);
			if (!found)
				return;
			{
				/* report it under the parameter's name */
				int fi, j;
				char full[300] = "";
				for (fi = 0; fi < m->ntunable; fi++)
					for (j = 0; j < m->tunable_fields[fi].width; j++)
						if (m->tunable_fields[fi].offset +
						    (size_t)j * sizeof(double) == off)
							snprintf(full, sizeof full,
							         m->tunable_fields[fi].width > 1 ?
							         "%s[%d]" : "%s",
							         m->tunable_fields[fi].name, j + 1);
				k = add_unknown(sp, off, full, line);
			}
			if (k < 0)
				return;
			if (t.has_value)
				sp->q[k].guess = t.value;
			if (t.has_bounds) {
				sp->q[k].lo = t.lo;
				sp->q[k].hi = t.hi;
			}
		}
		return;
	}
	if (strcmp(kw, "input") == 0) {
		int k = 0;
		if (!t.has_value) {
			err(sp, line, "input %s: '= VALUE' is missing%s", name, "");
			return;
		}
		for (i = 0, n = 0; i < m->ninputs; i++) {
			const brt_Field *in = &m->input_fields[i];
			if (strcmp(in->name, name) == 0) {
				int j;
				if (el >= in->width)
					break;
				for (j = el < 0 ? 0 : el; j < (el < 0 ? in->width : el + 1);
				     j++, n++)
					*BRT_AT(op->u, in->offset + (size_t)j * sizeof(double)) =
						t.value;
			}
			k += in->width;
		}
		if (!n)
			err(sp, line, "no input '%s'%s", name, el >= 0 ?
			    " with that element" : "");
		return;
	}
	/* a condition */
	if (!t.has_value) {
		err(sp, line, "%s %s: '= VALUE' is missing", kw, name);
		return;
	}
	n = kw[0] == 'd' ? states_named(op, name, el, &first)
	                 : outputs_named(op, name, el, &first);
	if (!n) {
		err(sp, line, kw[0] == 'd' ? "no state '%s'%s" : "no output '%s'%s",
		    name, el >= 0 ? " with that element" : "");
		return;
	}
	for (i = first; i < first + n; i++) {
		const brt_Scalar *sc = kw[0] == 'd' ? &op->xs[i] : &op->ys[i];
		char full[300];
		int k;
		snprintf(full, sizeof full, "%s %s", kw, sc->name);
		k = add_cond(sp, kw[0] == 'd', sc->off, full, line);
		if (k < 0)
			return;
		sp->c[k].target = t.value;
		if (t.has_tol)
			sp->c[k].tol = t.tol;
	}
}

/* Reads the specification file into sp.  Returns BRT_OK, or the status
 * after reporting. */
static int
spec_read(Spec *sp)
{
	brt_CsvFile f;
	char *line, *hash;
	int rc, i;

	if ((rc = brt_csv_open(&f, sp->op->m, "trim specification", sp->path))
	    != BRT_OK)
		return rc;
	while (sp->nerr < MAXERR && brt_csv_next(&f, &line)) {
		if ((hash = strchr(line, '#')) != NULL)
			*hash = 0;
		if (*(line = brt_csv_trim(line)) == '\0')
			continue;
		spec_line(sp, f.lineno, line);
	}
	rc = f.rc;
	brt_csv_close(&f);
	if (rc != BRT_OK)
		return rc;
	if (!sp->nerr && sp->nq == 0) {
		brt_error_at(sp->path, 0, "no free parameter: name at least one "
		             "with 'free NAME' or 'free state NAME'");
		sp->nerr++;
	}
	if (!sp->nerr && sp->nc == 0) {
		brt_error_at(sp->path, 0, "no condition: name at least one with "
		             "'derivative NAME = VALUE' or 'output NAME = VALUE'");
		sp->nerr++;
	}
	for (i = 0; i < sp->nc; i++)
		if (isnan(sp->c[i].tol))
			sp->c[i].tol = sp->tolerance;
	return sp->nerr ? BRT_EUSAGE : BRT_OK;
}

/* ---- the solver ---------------------------------------------------------- */

/* The scaled residuals r (nc) at unknowns q: (value - target) / tol.
 * Returns 1 if every one is finite (and the parameters fit the model),
 * else 0. */
static int
residuals(Spec *sp, const double *q, double *r)
{
	brt_Op *op = sp->op;
	const brt_Model *m = op->m;
	int i, ok = 1;

	for (i = 0; i < sp->nq; i++)
		*BRT_AT(op->p, sp->q[i].off) = q[i];
	m->derive_params(op->p);
	if (brt_check_params(m, op->p, op->pdef, NULL, 0))
		ok = 0;
	m->init(op->x, op->p);
	brt_op_eval(op);
	for (i = 0; i < sp->nc; i++) {
		const Cond *c = &sp->c[i];
		double v = *BRT_AT(c->deriv ? op->dx : op->y, c->off);
		sp->c[i].value = v;
		r[i] = (v - c->target) / c->tol;
		if (!isfinite(r[i]))
			ok = 0;
	}
	return ok;
}

static double
half_sq(const double *r, int n)
{
	double s = 0;
	int i;
	for (i = 0; i < n; i++)
		s += r[i] * r[i];
	return 0.5 * s;
}

static double
maxabs(const double *r, int n)
{
	double s = 0;
	int i;
	for (i = 0; i < n; i++)
		if (fabs(r[i]) > s)
			s = fabs(r[i]);
	return s;
}

static double
clamp(double v, const Unknown *u)
{
	return v < u->lo ? u->lo : v > u->hi ? u->hi : v;
}

/* The Jacobian (column-major nc x nq) at q by central differences, step
 * cbrt(eps) max(|q|, 1), shortened at a bound, one-sided where one side
 * is out of the bounds or gives residuals that are not finite (a column
 * of 0 for an unknown whose bounds are equal).  Returns -1, or the
 * unknown whose column could not be made finite. */
static int
jacobian(Spec *sp, double *q, const double *r0, double *J, double *r1,
         double *r2, long *nev)
{
	int j, i, m = sp->nc;
	for (j = 0; j < sp->nq; j++) {
		const Unknown *u = &sp->q[j];
		double h = cbrt(DBL_EPSILON) * (fabs(q[j]) > 1 ? fabs(q[j]) : 1);
		double qj = q[j], a = qj + h, b = qj - h;
		int oka = 0, okb = 0;
		if (a > u->hi)
			a = u->hi;
		if (b < u->lo)
			b = u->lo;
		if (!(a > b)) {   /* bounds that fix it: no column */
			for (i = 0; i < m; i++)
				J[(size_t)j * m + i] = 0;
			continue;
		}
		if (a > qj) {
			q[j] = a;
			oka = residuals(sp, q, r1);
			++*nev;
		}
		if (b < qj) {
			q[j] = b;
			okb = residuals(sp, q, r2);
			++*nev;
		}
		q[j] = qj;
		if (oka && okb)
			for (i = 0; i < m; i++)
				J[(size_t)j * m + i] = (r1[i] - r2[i]) / (a - b);
		else if (oka)
			for (i = 0; i < m; i++)
				J[(size_t)j * m + i] = (r1[i] - r0[i]) / (a - qj);
		else if (okb)
			for (i = 0; i < m; i++)
				J[(size_t)j * m + i] = (r0[i] - r2[i]) / (qj - b);
		else
			return j;
	}
	return -1;
}

typedef struct {
	int converged, iterations, rank, why;   /* why: see solve() */
	long evaluations;
	double seconds;
} Result;

enum { W_OK, W_ITERATIONS, W_STALL, W_START, W_JACOBIAN, W_LAPACK, W_MEMORY };

/* Solves sp's problem from the unknowns' guesses; leaves the best point
 * in q[].value and the parameters, and the conditions' values. */
static void
solve(Spec *sp, Result *res)
{
	int n = sp->nq, m = sp->nc, rows = m + n, it, i, j;
	double *q = calloc((size_t)n + 1, sizeof *q);
	double *qt = calloc((size_t)n + 1, sizeof *qt);
	double *r = calloc((size_t)m + 1, sizeof *r);
	double *rt = calloc((size_t)m + 1, sizeof *rt);
	double *r2 = calloc((size_t)m + 1, sizeof *r2);
	double *J = calloc((size_t)m * n + 1, sizeof *J);
	double *A = calloc((size_t)rows * n + 1, sizeof *A);
	double *b = calloc((size_t)(rows > n ? rows : n) + 1, sizeof *b);
	double *D = calloc((size_t)n + 1, sizeof *D);
	double *dq = calloc((size_t)n + 1, sizeof *dq);
	double cost, before = 0, mu = 0;
	int polish = 0;
	struct timespec t0, t1;

	memset(res, 0, sizeof *res);
	res->rank = -1;
	clock_gettime(CLOCK_MONOTONIC, &t0);
	if (!q || !qt || !r || !rt || !r2 || !J || !A || !b || !D || !dq) {
		res->why = W_MEMORY;
		goto out;
	}
	for (j = 0; j < n; j++)
		q[j] = clamp(sp->q[j].guess, &sp->q[j]);
	res->evaluations = 1;
	if (!residuals(sp, q, r)) {
		res->why = W_START;
		goto out;
	}
	cost = half_sq(r, m);
	for (it = 0;; it++) {
		int accepted = 0, bad, met = maxabs(r, m) <= 1;
		res->iterations = it;
		/* once every condition holds, up to two more steps while they
		 * still shrink the residuals a hundredfold (the Jacobian's own
		 * error makes the first met point only near the solution) */
		if (met && (polish == 2 || cost == 0 ||
		            (polish > 0 && cost > 1e-4 * before))) {
			res->converged = 1;
			res->why = W_OK;
			break;
		}
		polish += met;
		before = cost;
		if (it == sp->iterations) {
			res->converged = met;
			res->why = met ? W_OK : W_ITERATIONS;
			break;
		}
		if ((bad = jacobian(sp, q, r, J, rt, r2, &res->evaluations)) >= 0) {
			res->why = W_JACOBIAN;
			res->rank = bad;
			break;
		}
		for (j = 0; j < n; j++) {
			double s = 0;
			for (i = 0; i < m; i++)
				s += J[(size_t)j * m + i] * J[(size_t)j * m + i];
			if (sqrt(s) > D[j])
				D[j] = sqrt(s);
		}
		while (!accepted) {
			int k = mu > 0 ? rows : m;
			for (j = 0; j < n; j++) {
				for (i = 0; i < m; i++)
					A[(size_t)j * k + i] = J[(size_t)j * m + i];
				for (i = m; i < k; i++)
					A[(size_t)j * k + i] = i - m == j ? sqrt(mu) * D[j] : 0;
			}
			for (i = 0; i < k; i++)
				b[i] = i < m ? -r[i] : 0;
			if ((res->rank = brt_lstsq(k, n, A, b, 1e-12, dq)) < 0) {
				res->why = W_LAPACK;
				goto out;
			}
			for (j = 0; j < n; j++)
				qt[j] = clamp(q[j] + dq[j], &sp->q[j]);
			res->evaluations++;
			if (residuals(sp, qt, rt) && half_sq(rt, m) < cost) {
				memcpy(q, qt, (size_t)n * sizeof *q);
				memcpy(r, rt, (size_t)m * sizeof *r);
				cost = half_sq(r, m);
				mu = mu / 10 < 1e-10 ? 0 : mu / 10;
				accepted = 1;
			} else if (mu > 1e12) {
				break;
			} else
				mu = mu > 0 ? mu * 10 : 1e-4;
		}
		if (!accepted) {
			res->converged = met;
			res->why = met ? W_OK : W_STALL;
			break;
		}
	}
	/* the rank at the solution, for the report */
	if (res->why == W_OK || res->why == W_ITERATIONS || res->why == W_STALL) {
		if (jacobian(sp, q, r, J, rt, r2, &res->evaluations) < 0) {
			memcpy(A, J, (size_t)m * n * sizeof *A);
			for (i = 0; i < m; i++)
				b[i] = 0;
			res->rank = brt_lstsq(m, n, A, b, 1e-12, dq);
		}
	}
out:
	if (q) {
		residuals(sp, q, r);   /* leave the parameters and values at q */
		for (j = 0; j < n; j++)
			sp->q[j].value = q[j];
	}
	clock_gettime(CLOCK_MONOTONIC, &t1);
	res->seconds = (double)(t1.tv_sec - t0.tv_sec) +
	               1e-9 * (double)(t1.tv_nsec - t0.tv_nsec);
	free(q);
	free(qt);
	free(r);
	free(rt);
	free(r2);
	free(J);
	free(A);
	free(b);
	free(D);
	free(dq);
}

/* ---- report and parameter file ----------------------------------------- */

static void
report(Spec *sp, const Result *res, FILE *f)
{
	const brt_Model *m = sp->op->m;
	char a[32], b[32], c[32], d[32], e[32];
	int i;

	fprintf(f, "trim of %s (%s): %s after %d iteration%s, %ld evaluations, "
	        "%.3f ms\n", m->name, sp->path, res->converged ? "trimmed"
	        : "NOT trimmed", res->iterations, res->iterations == 1 ? "" : "s",
	        res->evaluations, 1e3 * res->seconds);
	fprintf(f, "  %d unknown%s, %d condition%s", sp->nq, sp->nq == 1 ? "" :
	        "s", sp->nc, sp->nc == 1 ? "" : "s");
	if (res->rank >= 0 && res->why != W_JACOBIAN)
		fprintf(f, ", Jacobian rank %d", res->rank);
	fputs("\n\n  unknown                      value                  guess"
	      "                  bounds\n", f);
	for (i = 0; i < sp->nq; i++) {
		const Unknown *u = &sp->q[i];
		fprintf(f, "  %-28s %-22.17g %-22s [%s, %s]%s\n", u->name, u->value,
		        brt_fmtnum(a, sizeof a, u->guess), brt_fmtnum(b, sizeof b,
		        u->lo), brt_fmtnum(c, sizeof c, u->hi),
		        (u->value == u->lo || u->value == u->hi) &&
		        isfinite(u->value) ? "  at a bound" : "");
	}
	fputs("\n  line  condition                    value                  "
	      "target     residual   tolerance\n", f);
	for (i = 0; i < sp->nc; i++) {
		const Cond *cd = &sp->c[i];
		double r = cd->value - cd->target;
		char v[32];
		if (isnan(cd->value))
			snprintf(v, sizeof v, "NaN");
		else
			snprintf(v, sizeof v, "%.17g", cd->value);
		fprintf(f, "  %-5ld %-28s %-22s %-10s %-10s %-10s %s\n", cd->line,
		        cd->name, v, brt_fmtnum(d, sizeof d, cd->target),
		        isfinite(r) ? (snprintf(e, sizeof e, "%.3g", r), e) : "NaN",
		        (snprintf(a, sizeof a, "%.3g", cd->tol), a),
		        fabs(r) <= cd->tol ? "ok" : "NOT MET");
	}
}

/* Writes the parameter file: every tunable parameter that differs from
 * the diagram's value or holds a free element, whole, in %.17g. */
static int
write_params(Spec *sp, const Result *res, const char *path)
{
	const brt_Model *m = sp->op->m;
	FILE *f = fopen(path, "w");
	void *def = brt_alloc(m, m->sizeof_params);
	int i, j, k, ok;
	double worst = 0;
	const char *base;

	if (!f || !def) {
		if (f)
			fclose(f);
		free(def);
		brt_error(m, "cannot write '%s': %s", path, strerror(errno));
		return BRT_EFAIL;
	}
	m->default_params(def);
	for (i = 0; i < sp->nc; i++)
		if (fabs(sp->c[i].value - sp->c[i].target) / sp->c[i].tol > worst)
			worst = fabs(sp->c[i].value - sp->c[i].target) / sp->c[i].tol;
	base = strrchr(sp->path, '/');
	fprintf(f, "# blockc trim of model %s (hash %s), specification %s:\n"
	        "# %d iteration%s, the worst condition at %.3g of its "
	        "tolerance.\n# Run the model with --params FILE to start in "
	        "trim.\n", m->name, m->hash ? m->hash : "?",
	        base ? base + 1 : sp->path, res->iterations,
	        res->iterations == 1 ? "" : "s", worst);
	if (m->ninputs) {
		int any = 0;
		for (i = 0; i < sp->op->nu; i++)
			if (*BRT_AT(sp->op->u, sp->op->us[i].off) != 0) {
				fprintf(f, "%s%s = %.17g", any ? ", " : "# inputs during the "
				        "trim (not parameters; give them to the run): ",
				        sp->op->us[i].name,
				        *BRT_AT(sp->op->u, sp->op->us[i].off));
				any = 1;
			}
		if (any)
			fputc('\n', f);
	}
	for (i = 0; i < m->ntunable; i++) {
		const brt_Field *t = &m->tunable_fields[i];
		const double *v = BRT_CAT(sp->op->p, t->offset);
		const double *d = BRT_CAT(def, t->offset);
		int show = memcmp(v, d, (size_t)t->width * sizeof *v) != 0;
		for (j = 0; j < t->width && !show; j++)
			for (k = 0; k < sp->nq; k++)
				show |= sp->q[k].off == t->offset + (size_t)j * sizeof(double);
		if (!show)
			continue;
		fprintf(f, "%s = %s", t->name, t->width > 1 ? "[" : "");
		for (j = 0; j < t->width; j++)
			fprintf(f, "%s%.17g", j ? " " : "", v[j]);
		fprintf(f, "%s\n", t->width > 1 ? "]" : "");
	}
	free(def);
	ok = !ferror(f);
	if (fclose(f) != 0 || !ok) {
		brt_error(m, "cannot write '%s': %s", path, strerror(errno));
		return BRT_EFAIL;
	}
	return BRT_OK;
}

static void
usage(FILE *f)
{
	fputs("usage: DRIVER --spec FILE --out FILE [--params FILE] "
	      "[--param NAME=VALUE]\n              [--input NAME=VALUE] "
	      "[--time T]\n(run by blockc trim)\n", f);
}

int
brt_trim_main(const brt_Model *m, int argc, char **argv)
{
	brt_Op op;
	Spec sp;
	Result res;
	const char *out = NULL;
	int i, rc, nerr = 0;

	if ((rc = brt_check_model(m)) != BRT_OK)
		return rc;
	if ((rc = brt_op_init(&op, m)) != BRT_OK)
		return rc;
	memset(&sp, 0, sizeof sp);
	sp.op = &op;
	sp.iterations = DEFAULT_ITERATIONS;
	sp.tolerance = 1e-9;
	/* the operating point's options (--params, --param, --input, --time)
	 * apply first, the specification's statements after them: a `set` is
	 * a condition of the trim, and a case file gives the rest; here only
	 * the other options */
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if ((strcmp(a, "--params") == 0 || strcmp(a, "--param") == 0 ||
		     strcmp(a, "--input") == 0 || strcmp(a, "--time") == 0) &&
		    i + 1 < argc)
			i++;
		else if (strcmp(a, "--spec") == 0 && i + 1 < argc)
			sp.path = argv[++i];
		else if (strcmp(a, "--out") == 0 && i + 1 < argc)
			out = argv[++i];
		else {
			brt_error(m, "unknown or incomplete option '%s'", a);
			nerr++;
		}
	}
	if (!sp.path || !out) {
		usage(stderr);
		nerr++;
	}
	if (nerr) {
		brt_op_free(&op);
		return BRT_EUSAGE;
	}
	if (m->update && !m->memory_hints) {
		brt_error(m, "model %s has discrete states or other memory; trim "
		          "takes continuous models", m->name);
		brt_op_free(&op);
		return BRT_EUSAGE;
	}
	sp.pwork = brt_alloc(m, m->sizeof_params);
	rc = sp.pwork ? BRT_OK : BRT_EFAIL;
	for (i = 1; rc == BRT_OK && i < argc; i++)
		if (brt_op_option(&op, argc, argv, &i) < 0)
			rc = BRT_EUSAGE;
	if (rc == BRT_OK)
		rc = spec_read(&sp);
	if (rc == BRT_OK)
		rc = brt_op_start(&op);
	if (rc == BRT_OK) {
		for (i = 0; i < sp.nq; i++)
			if (isnan(sp.q[i].guess))
				sp.q[i].guess = *BRT_AT(op.p, sp.q[i].off);
		if (sp.nc < sp.nq)
			brt_note(m, "%d condition%s for %d unknowns: each step is the "
			         "smallest change that meets them, so the unknowns "
			         "stay as near their guesses as they can", sp.nc,
			         sp.nc == 1 ? "" : "s", sp.nq);
		solve(&sp, &res);
		report(&sp, &res, stdout);
		fflush(stdout);
		if (res.why == W_MEMORY) {
			brt_error(m, "out of memory");
			rc = BRT_EFAIL;
		} else if (res.why == W_LAPACK) {
			brt_error(m, "LAPACK's dgelsd failed");
			rc = BRT_EFAIL;
		} else if (res.why == W_START) {
			char why[512];
			if (brt_check_params(m, op.p, op.pdef, why, sizeof why))
				brt_error(m, "the initial guesses do not fit the model: %s",
				          why);
			for (i = 0; i < sp.nc; i++)
				if (!isfinite(sp.c[i].value))
					brt_error_at(sp.path, sp.c[i].line, "%s is %s at the "
					             "initial guesses", sp.c[i].name,
					             isnan(sp.c[i].value) ? "NaN" : "infinite");
			brt_error(m, "no trim: the conditions are not finite (or the "
			          "parameters do not fit the model) at the guesses");
			rc = BRT_EFAIL;
		} else if (res.why == W_JACOBIAN) {
			brt_error_at(sp.path, sp.q[res.rank].line, "the conditions are "
			             "not finite on either side of %s = %.17g",
			             sp.q[res.rank].name, sp.q[res.rank].value);
			rc = BRT_EFAIL;
		} else if (!res.converged) {
			for (i = 0; i < sp.nc; i++)
				if (!(fabs(sp.c[i].value - sp.c[i].target) <= sp.c[i].tol))
					brt_error_at(sp.path, sp.c[i].line, "%s is %.17g, not "
					             "%.17g within %g", sp.c[i].name,
					             sp.c[i].value, sp.c[i].target, sp.c[i].tol);
			if (res.why == W_ITERATIONS)
				brt_error(m, "no trim within %d iterations (the spec's "
				          "'iterations' bounds them)", sp.iterations);
			else
				brt_error(m, "no trim: the solver stalled after %d "
				          "iteration%s at a point where no step reduces the "
				          "residuals%s", res.iterations,
				          res.iterations == 1 ? "" : "s", sp.nc > sp.nq ?
				          " (more conditions than unknowns: they may not "
				          "all hold at once)" : " (a local minimum, or "
				          "conditions the unknowns cannot meet)");
			rc = BRT_EFAIL;
		} else
			rc = write_params(&sp, &res, out);
	}
	for (i = 0; i < sp.nq; i++)
		free(sp.q[i].name);
	for (i = 0; i < sp.nc; i++)
		free(sp.c[i].name);
	free(sp.q);
	free(sp.c);
	free(sp.pwork);
	brt_op_free(&op);
	return rc;
}
