/*
 * tracecmp.c - compares two CSV traces column by column, for the golden
 * trace tests.
 *
 *   tracecmp [--rtol R] [--atol A] [--quiet] TRACE REFERENCE
 *
 * Columns are matched by header name; both files must have the same time
 * column.  A value passes when |a - r| <= atol + rtol * scale, where scale
 * is the largest |r| of that column in the reference: a relative tolerance
 * on the signal's size, so that zero crossings do not blow it up.  Prints
 * the maximum error of each column and the first failing row; exits 0 if
 * everything passes, 1 if not, 2 on unreadable input.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	char **names;
	int ncols;
	double *v;      /* rows x ncols */
	int nrows;
} Csv;

static int
split(char *line, char ***out)
{
	int n = 0, cap = 16;
	char **f = malloc((size_t)cap * sizeof *f), *s = line, *comma;
	line[strcspn(line, "\r\n")] = 0;
	for (;;) {
		if (n == cap)
			f = realloc(f, (size_t)(cap *= 2) * sizeof *f);
		f[n++] = s;
		comma = strchr(s, ',');
		if (!comma)
			break;
		*comma = 0;
		s = comma + 1;
	}
	*out = f;
	return n;
}

static int
readcsv(const char *path, Csv *c)
{
	FILE *f = fopen(path, "r");
	char *line = NULL;
	size_t cap = 0;
	int lineno = 1, cap_rows = 1024;

	if (!f) {
		fprintf(stderr, "tracecmp: cannot open %s\n", path);
		return 0;
	}
	if (getline(&line, &cap, f) < 0) {
		fprintf(stderr, "%s: empty file\n", path);
		return 0;
	}
	c->ncols = split(strdup(line), &c->names);
	c->v = malloc((size_t)cap_rows * (size_t)c->ncols * sizeof *c->v);
	c->nrows = 0;
	while (getline(&line, &cap, f) >= 0) {
		char **fs;
		int n, i;
		lineno++;
		if (line[0] == '#' || line[0] == '\n')
			continue;
		n = split(line, &fs);
		if (n != c->ncols) {
			fprintf(stderr, "%s:%d: %d fields, header has %d\n", path, lineno,
			        n, c->ncols);
			return 0;
		}
		if (c->nrows == cap_rows)
			c->v = realloc(c->v, (size_t)(cap_rows *= 2) * (size_t)c->ncols *
			                         sizeof *c->v);
		for (i = 0; i < n; i++) {
			char *end;
			c->v[c->nrows * c->ncols + i] = strtod(fs[i], &end);
			if (end == fs[i]) {
				fprintf(stderr, "%s:%d: bad number '%s'\n", path, lineno,
				        fs[i]);
				return 0;
			}
		}
		free(fs);
		c->nrows++;
	}
	free(line);
	fclose(f);
	return 1;
}

int
main(int argc, char **argv)
{
	double rtol = 1e-6, atol = 0;
	int quiet = 0, i, j, k, bad = 0;
	const char *pa = NULL, *pr = NULL;
	Csv a, r;

	for (i = 1; i < argc; i++) {
		if (strcmp(argv[i], "--rtol") == 0 && i + 1 < argc)
			rtol = atof(argv[++i]);
		else if (strcmp(argv[i], "--atol") == 0 && i + 1 < argc)
			atol = atof(argv[++i]);
		else if (strcmp(argv[i], "--quiet") == 0)
			quiet = 1;
		else if (!pa)
			pa = argv[i];
		else
			pr = argv[i];
	}
	if (!pa || !pr) {
		fputs("usage: tracecmp [--rtol R] [--atol A] [--quiet] TRACE REF\n",
		      stderr);
		return 2;
	}
	if (!readcsv(pa, &a) || !readcsv(pr, &r))
		return 2;
	if (a.nrows != r.nrows || a.nrows == 0) {
		fprintf(stderr, "tracecmp: %s has %d rows, %s has %d\n", pa, a.nrows,
		        pr, r.nrows);
		return 1;
	}
	for (j = 0; j < r.ncols; j++) {
		double scale = 0, maxerr = 0;
		int col = -1, first = -1;
		for (k = 0; k < a.ncols; k++)
			if (strcmp(a.names[k], r.names[j]) == 0)
				col = k;
		if (col < 0) {
			fprintf(stderr, "tracecmp: column '%s' missing from %s\n",
			        r.names[j], pa);
			bad = 1;
			continue;
		}
		for (i = 0; i < r.nrows; i++)
			scale = fmax(scale, fabs(r.v[i * r.ncols + j]));
		for (i = 0; i < r.nrows; i++) {
			double e = fabs(a.v[i * a.ncols + col] - r.v[i * r.ncols + j]);
			if (!(e <= atol + rtol * scale) && first < 0)
				first = i;
			if (!(e <= maxerr))
				maxerr = e;
		}
		if (!quiet || first >= 0)
			printf("%-24s max error %.3e (%.3e of scale %.6g)%s\n",
			       r.names[j], maxerr, scale > 0 ? maxerr / scale : maxerr,
			       scale, first >= 0 ? "  FAIL" : "");
		if (first >= 0) {
			printf("  first failure at time %.17g: %.17g vs %.17g\n",
			       r.v[first * r.ncols], a.v[first * a.ncols + col],
			       r.v[first * r.ncols + j]);
			bad = 1;
		}
	}
	free(a.v);
	free(r.v);
	free(a.names[0]);
	free(r.names[0]);
	free(a.names);
	free(r.names);
	return bad;
}
