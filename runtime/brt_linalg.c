/*
 * brt_linalg.c - the two pieces of dense linear algebra that trim and
 * linearize need, from LAPACK (reference LAPACK 3.x, Debian
 * liblapack-dev): dgelsd, least squares of minimum norm by the SVD
 * (rank-revealing, so a singular Jacobian and more or fewer conditions
 * than unknowns are all one case), and dgeev, the eigenvalues of a
 * general matrix (Hessenberg reduction and shifted QR).  The Fortran
 * interface is declared here (Debian's LAPACKE is a separate package
 * the project does not need for two calls); every argument is passed by
 * reference, matrices column-major, workspace sizes by a query first.
 */
#include <stdlib.h>

#include "brt_trim.h"

void dgelsd_(const int *m, const int *n, const int *nrhs, double *a,
             const int *lda, double *b, const int *ldb, double *s,
             const double *rcond, int *rank, double *work, const int *lwork,
             int *iwork, int *info);
void dgeev_(const char *jobvl, const char *jobvr, const int *n, double *a,
            const int *lda, double *wr, double *wi, double *vl,
            const int *ldvl, double *vr, const int *ldvr, double *work,
            const int *lwork, int *info);

int
brt_lstsq(int m, int n, double *a, double *b, double rcond, double *x)
{
	int nrhs = 1, lda = m > 0 ? m : 1, ldb = m > n ? m : n, rank = 0;
	int lwork = -1, info = 0, liwork, i, k = m < n ? m : n;
	double q, *s, *work;
	int *iwork;

	if (ldb < 1)
		ldb = 1;
	if (n == 0)
		return 0;
	if (m == 0) {
		for (i = 0; i < n; i++)
			x[i] = 0;
		return 0;
	}
	/* dgelsd's integer workspace: 3 k nlvl + 11 k, nlvl <= 64 */
	liwork = 3 * (k > 0 ? k : 1) * 64 + 11 * (k > 0 ? k : 1);
	s = malloc((size_t)(k > 0 ? k : 1) * sizeof *s);
	iwork = malloc((size_t)liwork * sizeof *iwork);
	dgelsd_(&m, &n, &nrhs, a, &lda, b, &ldb, s, &rcond, &rank, &q, &lwork,
	        iwork, &info);
	lwork = info == 0 ? (int)q + 1 : 1;
	work = malloc((size_t)lwork * sizeof *work);
	if (!s || !iwork || !work || info != 0) {
		free(s);
		free(iwork);
		free(work);
		return -1;
	}
	dgelsd_(&m, &n, &nrhs, a, &lda, b, &ldb, s, &rcond, &rank, work, &lwork,
	        iwork, &info);
	for (i = 0; i < n; i++)
		x[i] = b[i];
	free(s);
	free(iwork);
	free(work);
	return info == 0 ? rank : -1;
}

int
brt_eig(int n, double *a, double *re, double *im)
{
	int lda = n > 0 ? n : 1, one = 1, lwork = -1, info = 0;
	double q, dummy, *work;

	if (n == 0)
		return 0;
	dgeev_("N", "N", &n, a, &lda, re, im, &dummy, &one, &dummy, &one, &q,
	       &lwork, &info);
	if (info != 0)
		return -1;
	lwork = (int)q + 1;
	if (!(work = malloc((size_t)lwork * sizeof *work)))
		return -1;
	dgeev_("N", "N", &n, a, &lda, re, im, &dummy, &one, &dummy, &one, work,
	       &lwork, &info);
	free(work);
	return info == 0 ? 0 : -1;
}
