/*
 * linearize.c - brt_linearize_main(), the program `blockc linearize`
 * builds around a model: the matrices of
 *
 *   dx' = A dx + B du,   dy = C dx + D du
 *
 * about an operating point (brt_Op: the parameters, the states <m>_init
 * makes of them, the inputs' values, a time), the eigenvalues of A, and
 * each mode's damping ratio and natural frequency.
 *
 *   driver --dir DIR [--params F] [--param N=V] [--input N=V] [--time T]
 *          [--rel-step H]
 *
 * prints the matrices and modes on stdout and writes DIR/A.csv, B.csv,
 * C.csv, D.csv and modes.csv (blockc moves them to where the user asked,
 * all or none).
 *
 * Every column is a central difference of <m>_derivatives and
 * <m>_outputs: column j of [A; C] is (f(x + h e_j) - f(x - h e_j)) / 2h
 * with h = H max(|x_j|, 1), H = cbrt(eps) = 6.1e-6 by default, the step
 * that balances the truncation error (h^2 f''' / 6) against rounding
 * (eps |f| / h).  For a linear model the difference has no truncation
 * error, so the matrices come out within a few units of eps |f| / h of
 * the exact ones (1e-10 for coefficients of order 1).  Complex steps
 * would be exact to rounding for analytic models, but C99 has no complex
 * type the generated code computes in.  The eigenvalues are LAPACK's
 * dgeev (brt_linalg.c).
 */
#include <math.h>
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "brt_trim.h"

typedef struct {
	double re, im, zeta, wn;
} Mode;

static int
cmp_mode(const void *a, const void *b)
{
	const Mode *x = a, *y = b;
	if (x->wn != y->wn)
		return x->wn < y->wn ? -1 : 1;
	if (x->re != y->re)
		return x->re < y->re ? -1 : 1;
	return x->im > y->im ? -1 : x->im < y->im;
}

/* Central differences of dx and y over the n scalars at offsets off in
 * struct s (the states or the inputs): the columns of the (nx + ny) x n
 * column-major matrix M.  Returns -1, or the scalar whose column is not
 * finite. */
static int
columns(brt_Op *op, void *s, const brt_Scalar *sc, int n, double rel,
        double *M)
{
	int j, i, rows = op->nx + op->ny;
	double *plus = malloc(((size_t)rows + 1) * sizeof *plus);

	if (!plus)
		return 0;
	for (j = 0; j < n; j++) {
		double *v = BRT_AT(s, sc[j].off), v0 = *v;
		double h = rel * (fabs(v0) > 1 ? fabs(v0) : 1);
		double a = v0 + h, b = v0 - h;
		*v = a;
		brt_op_eval(op);
		for (i = 0; i < op->nx; i++)
			plus[i] = *BRT_AT(op->dx, op->xs[i].off);
		for (i = 0; i < op->ny; i++)
			plus[op->nx + i] = *BRT_AT(op->y, op->ys[i].off);
		*v = b;
		brt_op_eval(op);
		for (i = 0; i < op->nx; i++)
			M[(size_t)j * rows + i] =
				(plus[i] - *BRT_AT(op->dx, op->xs[i].off)) / (a - b);
		for (i = 0; i < op->ny; i++)
			M[(size_t)j * rows + op->nx + i] =
				(plus[op->nx + i] - *BRT_AT(op->y, op->ys[i].off)) / (a - b);
		*v = v0;
		for (i = 0; i < rows; i++)
			if (!isfinite(M[(size_t)j * rows + i])) {
				free(plus);
				return j;
			}
	}
	free(plus);
	return -1;
}

/* Prints matrix `name`, rows r0..r0+nr-1 of the column-major M (ld
 * rows), its rows named rn, its columns cn. */
static void
print_matrix(FILE *f, const char *name, const double *M, int ld, int r0,
             int nr, const brt_Scalar *rn, const brt_Scalar *cn, int nc)
{
	int i, j;

	fprintf(f, "\n%s (%d x %d)%s\n", name, nr, nc, nr && nc ? ":" : "");
	if (!nr || !nc)
		return;
	fprintf(f, "  %-16s", "");
	for (j = 0; j < nc; j++)
		fprintf(f, " %14.14s", cn[j].name);
	fputc('\n', f);
	for (i = 0; i < nr; i++) {
		fprintf(f, "  %-16.16s", rn[i].name);
		for (j = 0; j < nc; j++)
			fprintf(f, " %14.6g", M[(size_t)j * ld + r0 + i]);
		fputc('\n', f);
	}
}

/* Writes the CSV of a matrix: a header "<name>,<column names>", then a
 * row per row, its name first, every number %.17g.  Returns 1, or 0 on
 * a write error. */
static int
write_matrix(const brt_Model *m, const char *dir, const char *name,
             const double *M, int ld, int r0, int nr, const brt_Scalar *rn,
             const brt_Scalar *cn, int nc)
{
	char path[4096];
	FILE *f;
	int i, j, ok;

	snprintf(path, sizeof path, "%s/%s.csv", dir, name);
	if (!(f = fopen(path, "w"))) {
		brt_error(m, "cannot write '%s'", path);
		return 0;
	}
	fputs(name, f);
	for (j = 0; j < nc; j++)
		fprintf(f, ",%s", cn[j].name);
	fputc('\n', f);
	for (i = 0; i < nr; i++) {
		fputs(rn[i].name, f);
		for (j = 0; j < nc; j++)
			fprintf(f, ",%.17g", M[(size_t)j * ld + r0 + i]);
		fputc('\n', f);
	}
	ok = !ferror(f);
	if (fclose(f) != 0 || !ok) {
		brt_error(m, "cannot write '%s'", path);
		return 0;
	}
	return 1;
}

int
brt_linearize_main(const brt_Model *m, int argc, char **argv)
{
	brt_Op op;
	const char *dir = NULL;
	double rel = cbrt(DBL_EPSILON), *X = NULL, *U = NULL, *A = NULL;
	double *re = NULL, *im = NULL, worst = 0;
	Mode *mode = NULL;
	int i, j, k, rc, nerr = 0, rows, bad;
	char path[4096];
	FILE *f;

	if ((rc = brt_check_model(m)) != BRT_OK)
		return rc;
	if ((rc = brt_op_init(&op, m)) != BRT_OK)
		return rc;
	for (i = 1; i < argc; i++) {
		int o = brt_op_option(&op, argc, argv, &i);
		if (o < 0)
			nerr++;
		else if (o == 0 && strcmp(argv[i], "--dir") == 0 && i + 1 < argc)
			dir = argv[++i];
		else if (o == 0 && strcmp(argv[i], "--rel-step") == 0 &&
		         i + 1 < argc) {
			if (!brt_number(argv[++i], &rel) || !(rel > 0) || !(rel < 1)) {
				brt_error(m, "--rel-step takes a number in (0, 1), not "
				          "'%s'", argv[i]);
				nerr++;
			}
		} else if (o == 0) {
			brt_error(m, "unknown or incomplete option '%s'", argv[i]);
			nerr++;
		}
	}
	if (!dir) {
		fputs("usage: DRIVER --dir DIR [--params FILE] [--param N=V] "
		      "[--input N=V] [--time T] [--rel-step H]\n(run by blockc "
		      "linearize)\n", stderr);
		nerr++;
	}
	if (!nerr && m->update && !m->memory_hints) {
		brt_error(m, "model %s has discrete states or other memory; "
		          "linearize takes continuous models", m->name);
		nerr++;
	}
	if (nerr || (rc = brt_op_start(&op)) != BRT_OK) {
		brt_op_free(&op);
		return nerr ? BRT_EUSAGE : rc;
	}
	rows = op.nx + op.ny;
	X = calloc((size_t)rows * op.nx + 1, sizeof *X);
	U = calloc((size_t)rows * op.nu + 1, sizeof *U);
	A = calloc((size_t)op.nx * op.nx + 1, sizeof *A);
	re = calloc((size_t)op.nx + 1, sizeof *re);
	im = calloc((size_t)op.nx + 1, sizeof *im);
	mode = calloc((size_t)op.nx + 1, sizeof *mode);
	rc = BRT_EFAIL;
	if (!X || !U || !A || !re || !im || !mode) {
		brt_error(m, "out of memory");
		goto out;
	}
	brt_op_eval(&op);
	for (i = 0; i < op.nx; i++)
		if (fabs(*BRT_AT(op.dx, op.xs[i].off)) > worst)
			worst = fabs(*BRT_AT(op.dx, op.xs[i].off));
	if ((bad = columns(&op, op.x, op.xs, op.nx, rel, X)) >= 0) {
		brt_error(m, "the derivatives or outputs are not finite about "
		          "state %s", op.xs[bad].name);
		goto out;
	}
	if ((bad = columns(&op, op.u, op.us, op.nu, rel, U)) >= 0) {
		brt_error(m, "the derivatives or outputs are not finite about "
		          "input %s", op.us[bad].name);
		goto out;
	}
	for (j = 0; j < op.nx; j++)
		for (i = 0; i < op.nx; i++)
			A[(size_t)j * op.nx + i] = X[(size_t)j * rows + i];
	if (brt_eig(op.nx, A, re, im) != 0) {
		brt_error(m, "LAPACK's dgeev failed on A");
		goto out;
	}
	for (i = 0; i < op.nx; i++) {
		double r = hypot(re[i], im[i]);
		mode[i].re = re[i];
		mode[i].im = im[i];
		mode[i].wn = r;
		mode[i].zeta = r > 0 ? -re[i] / r + 0.0 : NAN;   /* no -0 */
	}
	qsort(mode, (size_t)op.nx, sizeof *mode, cmp_mode);

	printf("linearization of %s at t = %.17g: %d states, %d inputs, %d "
	       "outputs\n", m->name, op.t, op.nx, op.nu, op.ny);
	printf("  largest |dx/dt| at the point: %.3g%s\n", worst, worst <= 1e-9 ?
	       " (an equilibrium, to 1e-9)" : " (not an equilibrium: the "
	       "matrices describe the motion about this point)");
	print_matrix(stdout, "A", X, rows, 0, op.nx, op.xs, op.xs, op.nx);
	print_matrix(stdout, "B", U, rows, 0, op.nx, op.xs, op.us, op.nu);
	print_matrix(stdout, "C", X, rows, op.nx, op.ny, op.ys, op.xs, op.nx);
	print_matrix(stdout, "D", U, rows, op.nx, op.ny, op.ys, op.us, op.nu);
	printf("\nmodes (%d eigenvalues of A):\n  %-36s %10s %14s %12s\n", op.nx,
	       "eigenvalue", "damping", "nat. freq.", "period");
	for (k = 0; k < op.nx; k++) {
		char ev[64], per[32] = "";
		const Mode *e = &mode[k];
		if (e->im > 0 && k + 1 < op.nx && mode[k + 1].im == -e->im &&
		    mode[k + 1].re == e->re) {
			snprintf(ev, sizeof ev, "%.10g +- %.10gi", e->re, e->im);
			snprintf(per, sizeof per, "%.6g s", 2 * 3.14159265358979323846 / e->im);
			k++;
		} else if (e->im != 0)
			snprintf(ev, sizeof ev, "%.10g %c %.10gi", e->re,
			         e->im < 0 ? '-' : '+', fabs(e->im));
		else
			snprintf(ev, sizeof ev, "%.10g", e->re);
		if (isnan(e->zeta))
			printf("  %-36s %10s %14.6g %12s\n", ev, "-", e->wn, per);
		else
			printf("  %-36s %10.6g %14.6g %12s\n", ev, e->zeta, e->wn, per);
	}
	printf("  (natural frequency |lambda| in rad/s, damping -Re(lambda)/"
	       "|lambda|)\n");
	fflush(stdout);

	if (!write_matrix(m, dir, "A", X, rows, 0, op.nx, op.xs, op.xs, op.nx)
	 || !write_matrix(m, dir, "B", U, rows, 0, op.nx, op.xs, op.us, op.nu)
	 || !write_matrix(m, dir, "C", X, rows, op.nx, op.ny, op.ys, op.xs, op.nx)
	 || !write_matrix(m, dir, "D", U, rows, op.nx, op.ny, op.ys, op.us,
	                  op.nu))
		goto out;
	snprintf(path, sizeof path, "%s/modes.csv", dir);
	if (!(f = fopen(path, "w"))) {
		brt_error(m, "cannot write '%s'", path);
		goto out;
	}
	fputs("real,imag,damping,natural_frequency\n", f);
	for (k = 0; k < op.nx; k++) {
		fprintf(f, "%.17g,%.17g,", mode[k].re, mode[k].im);
		if (isnan(mode[k].zeta))
			fputs("nan", f);
		else
			fprintf(f, "%.17g", mode[k].zeta);
		fprintf(f, ",%.17g\n", mode[k].wn);
	}
	k = ferror(f);
	if (fclose(f) != 0 || k) {
		brt_error(m, "cannot write '%s'", path);
		goto out;
	}
	rc = BRT_OK;
out:
	free(X);
	free(U);
	free(A);
	free(re);
	free(im);
	free(mode);
	brt_op_free(&op);
	return rc;
}
