/*
 * blocks_vector.c - small vector and quaternion operations: CrossProduct
 * of two 3-vectors, and QuatMultiply, QuatConjugate, QuatInverse,
 * QuatNormalize and QuatModulus on quaternions q = [q0 q1 q2 q3], q0 the scalar part (the
 * convention of blocks_env.c's QuatToDcm and the 6DoF blocks).
 *
 * Each output element is one C expression of the input elements, written
 * out term by term in a fixed order, so that every backend rounds it
 * alike; all are stateless and feed through.  The formulas are those of
 * the Aerospace Blockset's blocks of the same purpose (quatmultiply's
 * Hamilton product, quatconj, quatinv, quatnormalize, quatmod).
 */
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

/* The width every input of b takes: 3 for CrossProduct, else 4. */
static int
inwidth(const Block *b)
{
	return b->kind == BK_CROSSPRODUCT ? 3 : 4;
}

static int
vec_ports(Block *b)
{
	b->nin = b->kind == BK_CROSSPRODUCT || b->kind == BK_QUATMULTIPLY ? 2 : 1;
	b->nout = 1;
	return 1;
}

static int
vec_widths(Block *b, int force)
{
	(void)force;
	b->out_width[0] = b->kind == BK_QUATMODULUS ? 1 : inwidth(b);
	return 1;
}

static int
vec_realize(Block *b)
{
	int i, ok = 1;
	bk_allft(b);
	for (i = 0; i < b->nin; i++)
		if (b->in[i].width != inwidth(b)) {
			diag_error(b->in[i].loc, "input %d of %s '%s' has width %d; it "
			           "takes %s of %d", i + 1, bk_typename(b), b->path,
			           b->in[i].width, inwidth(b) == 3 ? "a vector"
			           : "a quaternion", inwidth(b));
			ok = 0;
		}
	return ok;
}

/* y = a x b: [a2 b3 - a3 b2, a3 b1 - a1 b3, a1 b2 - a2 b1] (1-based). */
static void
cross_output(Emit *e, const Block *b, int port, int i)
{
	int j = (i + 1) % 3, k = (i + 2) % 3;
	(void)port;
	buf_printf(e->b, "%s * %s - %s * %s", emit_in(e, b, 0, j),
	           emit_in(e, b, 1, k), emit_in(e, b, 0, k), emit_in(e, b, 1, j));
}

/* n = q r (Hamilton): n0 = q0 r0 - q1 r1 - q2 r2 - q3 r3,
 * n1 = q0 r1 + q1 r0 + q2 r3 - q3 r2, n2 = q0 r2 - q1 r3 + q2 r0 + q3 r1,
 * n3 = q0 r3 + q1 r2 - q2 r1 + q3 r0. */
static void
qmul_output(Emit *e, const Block *b, int port, int i)
{
	/* per output element: the index of r paired with q0..q3, its sign */
	static const int ri[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1},
	                             {3, 2, 1, 0}};
	static const char sg[4][4] = {{'+', '-', '-', '-'}, {'+', '+', '+', '-'},
	                              {'+', '-', '+', '+'}, {'+', '+', '-', '+'}};
	int k;
	(void)port;
	for (k = 0; k < 4; k++)
		buf_printf(e->b, "%s%s * %s", k ? (sg[i][k] == '+' ? " + " : " - ")
		           : "", emit_in(e, b, 0, k), emit_in(e, b, 1, ri[i][k]));
}

static void
qconj_output(Emit *e, const Block *b, int port, int i)
{
	const char *q = emit_in(e, b, 0, i);
	(void)port;
	if (i == 0)
		bk_put(e, q);
	else
		buf_printf(e->b, q[0] == '-' ? "-(%s)" : "-%s", q);
}

/* "sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)", left to right. */
static void
modulus(Emit *e, const Block *b)
{
	int k;
	bk_put(e, "sqrt(");
	for (k = 0; k < 4; k++) {
		const char *q = emit_in(e, b, 0, k);
		buf_printf(e->b, "%s%s * %s", k ? " + " : "", q, q);
	}
	bk_put(e, ")");
}

static void
qnorm_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	buf_printf(e->b, "%s / ", emit_in(e, b, 0, i));
	modulus(e, b);
}

/* The conjugate over the squared modulus: "(-)q_i / (q0 * q0 + q1 * q1
 * + q2 * q2 + q3 * q3)". */
static void
qinv_output(Emit *e, const Block *b, int port, int i)
{
	const char *q = emit_in(e, b, 0, i);
	int k;
	(void)port;
	if (i == 0)
		buf_printf(e->b, "%s / (", q);
	else
		buf_printf(e->b, q[0] == '-' ? "-(%s) / (" : "-%s / (", q);
	for (k = 0; k < 4; k++) {
		const char *c = emit_in(e, b, 0, k);
		buf_printf(e->b, "%s%s * %s", k ? " + " : "", c, c);
	}
	bk_put(e, ")");
}

static void
qmod_output(Emit *e, const Block *b, int port, int i)
{
	(void)port, (void)i;
	modulus(e, b);
}

const BlockOps bk_ops_CROSSPRODUCT = {
	.ports = vec_ports,
	.widths = vec_widths,
	.realize = vec_realize,
	.emit_output = cross_output,
};

const BlockOps bk_ops_QUATMULTIPLY = {
	.ports = vec_ports,
	.widths = vec_widths,
	.realize = vec_realize,
	.emit_output = qmul_output,
};

const BlockOps bk_ops_QUATCONJUGATE = {
	.ports = vec_ports,
	.widths = vec_widths,
	.realize = vec_realize,
	.emit_output = qconj_output,
};

const BlockOps bk_ops_QUATNORMALIZE = {
	.ports = vec_ports,
	.widths = vec_widths,
	.realize = vec_realize,
	.emit_output = qnorm_output,
};

const BlockOps bk_ops_QUATINVERSE = {
	.ports = vec_ports,
	.widths = vec_widths,
	.realize = vec_realize,
	.emit_output = qinv_output,
};

const BlockOps bk_ops_QUATMODULUS = {
	.ports = vec_ports,
	.widths = vec_widths,
	.realize = vec_realize,
	.emit_output = qmod_output,
};
