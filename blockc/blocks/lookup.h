/*
 * lookup.h - what the lookup-table blocks (blocks_lookup.c) take from
 * lookup_pp.c, the piecewise-polynomial form of cubic interpolants, and
 * lookup_csv.c, the table files.
 */
#ifndef BLOCKC_LOOKUP_H
#define BLOCKC_LOOKUP_H

/* ---- lookup_pp.c ------------------------------------------------------------ */

typedef enum {
	PP_SPLINE,     /* cubic spline, not-a-knot ends (MATLAB spline) */
	PP_NATURAL,    /* cubic spline, zero second derivative at both ends */
	PP_AKIMA,      /* Akima's local cubic (SciPy Akima1DInterpolator) */
	PP_PCHIP,      /* Fritsch-Carlson monotone cubic (PchipInterpolator) */
	PP_MAKIMA,     /* modified Akima (Akima1DInterpolator(method='makima')) */
	PP_CLAMPED,    /* cubic spline, zero first derivative at both ends */
	PP_PERIODIC    /* cubic spline, periodic (y[0] == y[n-1]) */
} PpMethod;

/* The least number of breakpoints each method takes. */
enum { PP_MINPOINTS = 3 };

/* The ppform of the cubic interpolant of the n >= PP_MINPOINTS points
 * (x[i], y[i*ys]), x strictly increasing: fills c[(4*i + a)*cs], for
 * piece 0 <= i < n-1 and 0 <= a < 4, with the coefficient of
 * (x - x[i])^(3-a). */
void pp_cubic1(PpMethod m, const double *x, int n, const double *y, int ys,
               double *c, int cs);

/* The tensor-product ppform over D inputs: v holds the values at the
 * grid points, row-major over n[0] x ... x n[D-1]; returns the
 * prod (n[k]-1) * 4^D coefficients in brt_lookup.h's layout (per piece,
 * row-major, the 4^D coefficients row-major), from the arena. */
double *pp_tensor(PpMethod m, int D, const int *n, const double *const *bp,
                  const double *v);

/* ---- lookup_csv.c ------------------------------------------------------------ */

typedef struct {
	int line;          /* in the file, from 1 */
	int ncells;
	char **cell;       /* trimmed text */
} CsvRow;

typedef struct {
	const char *path;
	CsvRow *row;       /* blank lines and '#' comments left out */
	int nrows;
} Csv;

/* Reads the CSV file at path into *out and returns 1; if it cannot be
 * read, returns 0 with errno set. */
int csv_read(const char *path, Csv *out);
/* If s is a whole number in C syntax ("-1.5e3", "inf"), sets *v and
 * returns 1; otherwise returns 0. */
int csv_number(const char *s, double *v);

#endif
