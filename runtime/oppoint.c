/*
 * oppoint.c - the operating point of a model for trim and linearize
 * (brt_trim.h): its structs, the names of its scalar states, inputs and
 * outputs, and the options that place it.
 *
 * A state field of one block names its scalars after the block's path
 * ("x", "plant[2]"); a lane group's field ([state][lane], brt_Field.block
 * lists the lanes' blocks) names scalar j after lane j % lanes, element
 * j / lanes, so a report never shows the lanes_ field.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "brt_trim.h"

static char *
dupf(const char *fmt, const char *s, int i)
{
	size_t n = strlen(s) + 24;
	char *r = malloc(n);
	if (r)
		snprintf(r, n, fmt, s, i);
	return r;
}

/* Fills n scalars of fields fl (nf of them) into *out; states (lanes)
 * when `states`.  Returns the count, or -1 when out of memory. */
static int
scalars(const brt_Field *fl, int nf, int states, brt_Scalar **out)
{
	int i, j, n = 0, k;
	brt_Scalar *s;

	for (i = 0; i < nf; i++)
		n += fl[i].width;
	if (!(s = calloc((size_t)n + 1, sizeof *s)))
		return -1;
	*out = s;
	for (i = 0, k = 0; i < nf; i++) {
		const char *blk = states && *fl[i].block ? fl[i].block : fl[i].name;
		int lanes = 1, w = fl[i].width;
		char **lane = NULL, *copy = NULL, *tok, *save = NULL;
		if (states && strchr(blk, ' ')) {
			copy = malloc(strlen(blk) + 1);
			lane = malloc((strlen(blk) + 1) * sizeof *lane);
			if (!copy || !lane) {
				free(copy);
				free(lane);
				return -1;
			}
			strcpy(copy, blk);
			lanes = 0;
			for (tok = strtok_r(copy, " ", &save); tok;
			     tok = strtok_r(NULL, " ", &save))
				lane[lanes++] = tok;
			if (lanes == 0 || w % lanes != 0)
				lanes = 1;
		}
		for (j = 0; j < w; j++, k++) {
			const char *b = lanes > 1 ? lane[j % lanes] : blk;
			int e = lanes > 1 ? j / lanes : j, per = w / lanes;
			s[k].off = fl[i].offset + (size_t)j * sizeof(double);
			s[k].block = dupf("%s", b, 0);
			s[k].elem = e;
			s[k].name = per > 1 ? dupf("%s[%d]", b, e + 1) : dupf("%s", b, 0);
			if (!s[k].block || !s[k].name) {
				free(copy);
				free(lane);
				return -1;
			}
		}
		free(copy);
		free(lane);
	}
	return n;
}

static void
free_scalars(brt_Scalar *s, int n)
{
	int i;
	for (i = 0; s && i < n; i++) {
		free(s[i].name);
		free(s[i].block);
	}
	free(s);
}

int
brt_op_init(brt_Op *op, const brt_Model *m)
{
	memset(op, 0, sizeof *op);
	op->m = m;
	op->p = brt_alloc(m, m->sizeof_params);
	op->x = brt_alloc(m, m->sizeof_states);
	op->dx = brt_alloc(m, m->sizeof_states);
	op->u = brt_alloc(m, m->sizeof_inputs);
	op->y = brt_alloc(m, m->sizeof_outputs);
	op->pdef = brt_default_params(m);
	if (!op->p || !op->x || !op->dx || !op->u || !op->y || !op->pdef)
		return BRT_EFAIL;
	m->default_params(op->p);
	op->nx = scalars(m->state_fields, m->nstates, 1, &op->xs);
	op->nu = scalars(m->input_fields, m->ninputs, 0, &op->us);
	op->ny = scalars(m->output_fields, m->noutputs, 0, &op->ys);
	if (op->nx < 0 || op->nu < 0 || op->ny < 0) {
		brt_error(m, "out of memory");
		return BRT_EFAIL;
	}
	return BRT_OK;
}

void
brt_op_free(brt_Op *op)
{
	free(op->p);
	free(op->pdef);
	free(op->x);
	free(op->dx);
	free(op->u);
	free(op->y);
	free_scalars(op->xs, op->nx);
	free_scalars(op->us, op->nu);
	free_scalars(op->ys, op->ny);
	memset(op, 0, sizeof *op);
}

int
brt_op_start(brt_Op *op)
{
	char buf[512];
	const char *why;

	op->m->derive_params(op->p);
	why = brt_check_params(op->m, op->p, op->pdef, buf, sizeof buf);
	if (why) {
		brt_error(op->m, "the parameter values do not fit the model: %s",
		          why);
		return BRT_EUSAGE;
	}
	op->m->init(op->x, op->p);
	*BRT_AT(op->u, 0) = op->t;   /* t0, the first field */
	return BRT_OK;
}

void
brt_op_eval(brt_Op *op)
{
	memset(op->dx, 0, op->m->sizeof_states);
	op->m->derivatives(op->t, op->x, op->u, op->p, op->dx);
	op->m->outputs(op->t, op->x, op->u, op->p, op->y);
}

/* The input scalar named by the len characters at s ("u", "u[2]"), or
 * -1. */
static int
input_named(const brt_Op *op, const char *s, size_t len)
{
	int i;
	for (i = 0; i < op->nu; i++)
		if (strlen(op->us[i].name) == len
		 && strncmp(op->us[i].name, s, len) == 0)
			return i;
	return -1;
}

int
brt_op_option(brt_Op *op, int argc, char **argv, int *i)
{
	const brt_Model *m = op->m;
	const char *a = argv[*i], *v;
	double d;

	if (strcmp(a, "--params") != 0 && strcmp(a, "--param") != 0 &&
	    strcmp(a, "--input") != 0 && strcmp(a, "--time") != 0)
		return 0;
	if (*i + 1 >= argc) {
		brt_error(m, "%s: missing its value", a);
		return -1;
	}
	v = argv[++*i];
	if (strcmp(a, "--params") == 0)
		return brt_params_file(m, op->p, v) == BRT_OK ? 1 : -1;
	if (strcmp(a, "--param") == 0)
		return brt_set_param(m, op->p, v) == BRT_OK ? 1 : -1;
	if (strcmp(a, "--time") == 0) {
		if (!brt_number(v, &d) || !isfinite(d)) {
			brt_error(m, "--time: '%s' is not a finite number", v);
			return -1;
		}
		op->t = d;
		return 1;
	}
	{
		const char *eq = strchr(v, '=');
		int k = eq ? input_named(op, v, (size_t)(eq - v)) : -1;
		if (!eq) {
			brt_error(m, "--input: expected NAME=VALUE, not '%s'", v);
			return -1;
		}
		if (k < 0) {
			brt_error(m, "--input: no input '%.*s'", (int)(eq - v), v);
			return -1;
		}
		if (!brt_number(eq + 1, &d) || !isfinite(d)) {
			brt_error(m, "--input %s: '%s' is not a finite number",
			          op->us[k].name, eq + 1);
			return -1;
		}
		*BRT_AT(op->u, op->us[k].off) = d;
	}
	return 1;
}
