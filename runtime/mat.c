/*
 * mat.c - the trace as a MAT-file, level 5 (`--format mat`), through
 * libmatio: the format MATLAB wrote by default up to R2006b and that
 * MATLAB, Octave and SciPy's scipy.io.loadmat all read.  One variable per
 * signal, named as the signal and of one column per element (rows x
 * width, doubles), and `time` (rows x 1), uncompressed.
 *
 * A level-5 variable is written whole, its size first, so trace.c keeps
 * the rows in memory (time-major, as the run hands them on) and this
 * file writes them out at the end of the run, one signal at a time.  The
 * file itself is created when the trace is opened, so that a path that
 * cannot be written is reported before the run, as for a CSV trace.
 * Built only where libmatio is (BRT_HAVE_MATIO, runtime/CMakeLists.txt).
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include <matio.h>

#include "brt.h"

void *
brt_mat_create(const brt_Model *m, const char *path)
{
	mat_t *mat;

	errno = 0;
	if (!(mat = Mat_CreateVer(path, NULL, MAT_FT_MAT5)))
		brt_error(m, "cannot create trace '%s': %s", path,
		          errno ? strerror(errno) : "libmatio failed");
	return mat;
}

/* Writes the n x w matrix at col (column-major) as variable `name`.
 * Returns 0, or -1 when libmatio fails. */
static int
put_var(mat_t *mat, const char *name, double *col, size_t n, size_t w)
{
	size_t dims[2];
	matvar_t *v;
	int rc;

	dims[0] = n;
	dims[1] = w;
	v = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, col,
	                  MAT_F_DONT_COPY_DATA);
	if (!v)
		return -1;
	rc = Mat_VarWrite(mat, v, MAT_COMPRESSION_NONE);
	Mat_VarFree(v);
	return rc == 0 ? 0 : -1;
}

int
brt_mat_finish(void *matp, const brt_Model *m, const char *path,
               const int *sel, int nsel, const double *rows, long long nrows,
               int ncols)
{
	mat_t *mat = matp;
	const size_t n = (size_t)nrows;
	double *col;
	int i, e, c = 1, w = 1, bad = 0;
	size_t r;

	for (i = 0; i < nsel; i++)
		if (m->output_fields[sel[i]].width > w)
			w = m->output_fields[sel[i]].width;
	if (!(col = malloc((n ? n : 1) * (size_t)w * sizeof *col))) {
		brt_error(m, "cannot write trace '%s': out of memory", path);
		Mat_Close(mat);
		return BRT_EFAIL;
	}
	for (r = 0; r < n; r++)
		col[r] = rows[r * (size_t)ncols];
	bad = put_var(mat, "time", col, n, 1);
	for (i = 0; !bad && i < nsel; i++) {
		const brt_Field *f = &m->output_fields[sel[i]];
		for (e = 0; e < f->width; e++, c++)
			for (r = 0; r < n; r++)
				col[(size_t)e * n + r] = rows[r * (size_t)ncols + (size_t)c];
		bad = put_var(mat, f->name, col, n, (size_t)f->width);
	}
	free(col);
	if (Mat_Close(mat) != 0)
		bad = 1;
	if (bad) {
		brt_error(m, "cannot write trace '%s': libmatio failed (a full "
		          "disk?)", path);
		return BRT_EFAIL;
	}
	return BRT_OK;
}
