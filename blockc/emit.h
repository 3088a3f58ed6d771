/*
 * emit.h - what block code generation needs from a backend.
 *
 * A block's code is written once, in blocks.c, as C expressions over its
 * inputs, states and coefficients.  The backend decides through Emit where
 * those live (a struct behind a pointer, a stage copy, a structure of
 * arrays indexed by instance) by setting the access prefixes; blocks never
 * spell a storage location themselves.
 */
#ifndef BLOCKC_EMIT_H
#define BLOCKC_EMIT_H

#include "blockc.h"

struct Emit {
	Buf *b;
	const Model *m;
	const char *t;    /* current time, e.g. "t" */
	const char *x;    /* state access prefix, e.g. "x->" */
	const char *xm;   /* the same for the states at the step's start */
	const char *u;    /* input access prefix, e.g. "u->" */
	const char *p;    /* parameter access prefix, e.g. "p->" */
	const char *sfx;  /* appended to signal names (stage copies), or "" */
	/* Inside a lane loop (see emit_c.c): the lane variable, and the
	 * prefix of the scalar locals that hold the current stage's states;
	 * NULL elsewhere. */
	const char *lane;
	const char *xloc;
	const char *const *lanein;   /* per input port: its value in lane k */
};

/* Text of element i of input `port` of b (the only element if the input
 * has width 1: scalar expansion). */
const char *emit_in(Emit *e, const Block *b, int port, int i);
/* Text of state i of b. */
const char *emit_x(Emit *e, const Block *b, int i);
/* Text of state i of b at the start of the solver step: blocks whose
 * mode (at a limit or not) is decided at step times read it. */
const char *emit_xmajor(Emit *e, const Block *b, int i);
/* Text of element i of coefficient c of b (its only element when the
 * coefficient has one): a literal, or a field of the Params struct. */
const char *emit_coef(Emit *e, const Block *b, int c, int i);
/* Text of the root Inport b's value at the current time, element i. */
const char *emit_input(Emit *e, const Block *b, int i);

/* Tests on constant coefficient elements. */
int coef_is(const Block *b, int c, int i, double v);

/* Appends " + k*operand" (or " - |k|*operand", or the operand alone when
 * k is 1) for coefficient element (c, i); appends nothing when k is a
 * constant 0.  *first tracks whether anything was written yet. */
void emit_lin(Emit *e, int *first, const Block *b, int c, int i,
              const char *operand);

#endif
