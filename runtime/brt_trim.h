/*
 * brt_trim.h - trim and linearisation of a generated model, the runtime
 * half of `blockc trim` and `blockc linearize` (blockc/tools/cmd_trim.c,
 * cmd_linearize.c), which build a small driver around a model and run
 * it: brt_trim_main or brt_linearize_main.  They see the model only
 * through its descriptor (brt_model.h), so they serve every model.
 *
 * An operating point is the model's parameters (the diagram's, then
 * --params files and --param options in order, derived), the states that
 * <m>_init sets from them, the root inputs' values (0 unless --input
 * NAME=VALUE) and a time (0 unless --time T).  The unknowns of a trim are
 * tunable parameters: a state's initial value is whatever <m>_init makes
 * of the parameters, so trimming the parameter that holds it (an
 * Integrator's ic, a StateSpace's x0, a SixDof block's position,
 * velocity, euler, rates) is what makes a run start in trim
 * (docs/trim-linearize.md).
 *
 * The linear algebra is LAPACK's (dgelsd, dgeev; Debian liblapack-dev),
 * through the Fortran interface, declared in brt_linalg.c.  The trim
 * solver itself (Levenberg-Marquardt) is written here: no optimisation
 * library is available to the project, though one should have done it.
 */
#ifndef BRT_TRIM_H
#define BRT_TRIM_H

#include "brt.h"

/* One scalar of a model struct: its byte offset, and its name as a
 * report shows it ("x", "plant[2]"; a lane group's state is named
 * after its own block). */
typedef struct {
	size_t off;
	char *name;
	char *block;   /* the block path (states), field name otherwise */
	int elem;      /* 0-based element within that block's states */
} brt_Scalar;

typedef struct {
	const brt_Model *m;
	void *p, *pdef, *x, *dx, *u, *y;
	double t;
	int nx, nu, ny;
	brt_Scalar *xs, *us, *ys;
} brt_Op;

/* Allocates op's structs and scalar tables for m, the parameters at
 * their defaults, inputs 0, t 0.  Returns BRT_OK or BRT_EFAIL after
 * reporting. */
int brt_op_init(brt_Op *op, const brt_Model *m);
void brt_op_free(brt_Op *op);
/* Derives op->p, checks it (brt_check_params) and sets op->x from it by
 * m->init.  Returns BRT_OK, or BRT_EUSAGE after reporting why the values
 * do not fit the model. */
int brt_op_start(brt_Op *op);
/* dx and y at op's x, u, p, t. */
void brt_op_eval(brt_Op *op);

/* The options that place an operating point, common to both drivers:
 * --params FILE, --param NAME=VALUE, --input NAME=VALUE (an input's
 * value, or NAME[i]), --time T.  If argv[*i] is one, applies it, moves
 * *i past its value and returns 1 (or -1 after reporting a bad one);
 * returns 0 for any other argument. */
int brt_op_option(brt_Op *op, int argc, char **argv, int *i);

/* ---- brt_linalg.c: LAPACK ---------------------------------------------- */

/* Minimum-norm least squares: x (n) minimising |A x - b| (A m x n,
 * column-major, overwritten; b holds max(m, n) doubles, overwritten),
 * singular values below rcond * the largest treated as zero (dgelsd).
 * Returns the rank, or -1 if LAPACK failed (or out of memory). */
int brt_lstsq(int m, int n, double *a, double *b, double rcond, double *x);
/* The eigenvalues (re, im) of the n x n column-major a (overwritten),
 * by dgeev.  Returns 0, or -1 if LAPACK failed. */
int brt_eig(int n, double *a, double *re, double *im);

/* ---- the drivers --------------------------------------------------------- */

int brt_trim_main(const brt_Model *m, int argc, char **argv);
int brt_linearize_main(const brt_Model *m, int argc, char **argv);

#endif
