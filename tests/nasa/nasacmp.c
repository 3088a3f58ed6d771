/*
 * nasacmp.c - compares a blockc trace with a NASA 6DoF check case, column
 * by column, each with its own tolerance.
 *
 *   nasacmp [--md] TRACE REFERENCE SPREAD TOLERANCES
 *
 * REFERENCE is data/<case>_sim05.csv, SPREAD data/<case>_spread.csv (the
 * differences between NASA's own tools, make_refs.py), TOLERANCES lines
 * of "nasa_column trace_column tolerance" ('#' starts a comment): a row
 * passes when |trace - reference| <= tolerance, the difference of Euler
 * angles taken across +-180 degrees.  Rows are matched by time (within
 * 1e-6 s); every reference row must have one.  Prints, per column, the
 * tolerance, the largest difference and when, and NASA's spread (--md: as
 * a Markdown table for docs/), then the first failure; exits 0 when every
 * column passes, 1 when one does not, 2 on bad input.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	char **names;
	int ncols, nrows;
	double *v;      /* nrows x ncols */
} Csv;

static void *
xmalloc(size_t n)
{
	void *p = malloc(n ? n : 1);
	if (!p) {
		fputs("nasacmp: out of memory\n", stderr);
		exit(2);
	}
	return p;
}

static int
split(char *line, char **f, int max)
{
	int n = 0;
	char *s = line;
	line[strcspn(line, "\r\n")] = 0;
	for (;;) {
		char *c = strchr(s, ',');
		if (n == max)
			return -1;
		f[n++] = s;
		if (!c)
			return n;
		*c = 0;
		s = c + 1;
	}
}

enum { MAXCOLS = 256 };

static void
csv_free(Csv *c, int nnames)
{
	int i;
	for (i = 0; i < nnames; i++)
		free(c->names[i]);
	free(c->names);
	free(c->v);
}

static int
readcsv(const char *path, Csv *c)
{
	FILE *fp = fopen(path, "r");
	char *line = NULL, *f[MAXCOLS];
	size_t cap = 0;
	int n, i, lineno = 1, rcap = 256;

	if (!fp) {
		fprintf(stderr, "nasacmp: cannot open %s\n", path);
		return 0;
	}
	if (getline(&line, &cap, fp) < 0 || (n = split(line, f, MAXCOLS)) < 2) {
		fprintf(stderr, "%s:1: error: no header\n", path);
		free(line);
		fclose(fp);
		return 0;
	}
	c->ncols = n;
	c->names = xmalloc((size_t)n * sizeof *c->names);
	for (i = 0; i < n; i++)
		c->names[i] = strdup(f[i]);
	c->nrows = 0;
	c->v = xmalloc((size_t)rcap * (size_t)n * sizeof *c->v);
	while (getline(&line, &cap, fp) >= 0) {
		lineno++;
		if (split(line, f, MAXCOLS) != n) {
			fprintf(stderr, "%s:%d: error: expected %d fields\n", path,
			        lineno, n);
			goto bad;
		}
		if (c->nrows == rcap) {
			double *v = realloc(c->v, (size_t)(rcap *= 2) * (size_t)n *
			                    sizeof *v);
			if (!v) {
				fputs("nasacmp: out of memory\n", stderr);
				exit(2);
			}
			c->v = v;
		}
		for (i = 0; i < n; i++) {
			char *end;
			c->v[(size_t)c->nrows * (size_t)n + (size_t)i] = strtod(f[i], &end);
			if (end == f[i] || *end) {
				fprintf(stderr, "%s:%d: error: '%s' is not a number\n",
				        path, lineno, f[i]);
				goto bad;
			}
		}
		c->nrows++;
	}
	free(line);
	fclose(fp);
	return 1;
bad:
	csv_free(c, c->ncols);
	memset(c, 0, sizeof *c);
	free(line);
	fclose(fp);
	return 0;
}

static int
col(const Csv *c, const char *name)
{
	int i;
	for (i = 0; i < c->ncols; i++)
		if (strcmp(c->names[i], name) == 0)
			return i;
	return -1;
}

static double
at(const Csv *c, int row, int column)
{
	return c->v[(size_t)row * (size_t)c->ncols + (size_t)column];
}

int
main(int argc, char **argv)
{
	Csv tr = {0}, ref = {0}, sp = {0};
	FILE *tf = NULL;
	char line[512];
	int md = 0, *match = NULL, i, fail = 0, ok = 0, lineno = 0, nspread = 0;
	double ffirst_t = INFINITY;
	char ffirst[512] = "";

	if (argc > 1 && strcmp(argv[1], "--md") == 0) {
		md = 1;
		argv++, argc--;
	}
	if (argc != 5) {
		fputs("usage: nasacmp [--md] TRACE REFERENCE SPREAD TOLERANCES\n",
		      stderr);
		return 2;
	}
	if (!readcsv(argv[1], &tr) || !readcsv(argv[2], &ref))
		goto out;
	/* the spread file has a word column: read it by hand */
	{
		FILE *fp = fopen(argv[3], "r");
		char *f[8];
		int cap = 64;
		if (!fp) {
			fprintf(stderr, "nasacmp: cannot open %s\n", argv[3]);
			goto out;
		}
		sp.names = xmalloc((size_t)cap * sizeof *sp.names);
		sp.v = xmalloc((size_t)cap * 2 * sizeof *sp.v);
		nspread = 0;
		if (!fgets(line, sizeof line, fp)) {
			fclose(fp);
			goto out;
		}
		while (fgets(line, sizeof line, fp)) {
			if (split(line, f, 8) != 4)
				continue;
			if (nspread == cap) {
				fclose(fp);
				fputs("nasacmp: spread file too long\n", stderr);
				goto out;
			}
			sp.names[nspread] = strdup(f[0]);
			sp.v[2 * nspread] = strtod(f[1], NULL);
			sp.v[2 * nspread + 1] = strtod(f[2], NULL);
			nspread++;
		}
		fclose(fp);
	}
	match = xmalloc((size_t)ref.nrows * sizeof *match);
	for (i = 0; i < ref.nrows; i++) {
		int j;
		match[i] = -1;
		for (j = 0; j < tr.nrows; j++)
			if (fabs(at(&tr, j, 0) - at(&ref, i, 0)) < 1e-6) {
				match[i] = j;
				break;
			}
		if (match[i] < 0) {
			fprintf(stderr, "%s: no row at t = %g of %s\n", argv[1],
			        at(&ref, i, 0), argv[2]);
			goto out;
		}
	}
	if (!(tf = fopen(argv[4], "r"))) {
		fprintf(stderr, "nasacmp: cannot open %s\n", argv[4]);
		goto out;
	}
	if (md)
		puts("| column | tolerance | blockc − SIM 05, max | at t (s) | "
		     "SIM 04 − SIM 05 | all tools − SIM 05 |\n"
		     "|---|---|---|---|---|---|");
	else
		printf("%-34s %11s %11s %7s %11s %11s\n", "column", "tolerance",
		       "max error", "at t", "sim04", "all tools");
	while (fgets(line, sizeof line, tf)) {
		char nasa[128], ours[128];
		double tol, worst = 0, tworst = 0, s04 = NAN, sall = NAN;
		int rc, oc, k, euler;
		lineno++;
		line[strcspn(line, "#")] = 0;
		k = sscanf(line, "%127s %127s %lf", nasa, ours, &tol);
		if (k <= 0)
			continue;
		if (k != 3) {
			fprintf(stderr, "%s:%d: error: expected 'nasa_column "
			        "trace_column tolerance'\n", argv[4], lineno);
			goto out;
		}
		rc = col(&ref, nasa);
		oc = col(&tr, ours);
		if (rc < 0 || oc < 0) {
			fprintf(stderr, "%s:%d: error: no column '%s' in %s\n", argv[4],
			        lineno, rc < 0 ? nasa : ours, rc < 0 ? argv[2] : argv[1]);
			goto out;
		}
		euler = strncmp(nasa, "eulerAngle", 10) == 0;
		for (i = 0; i < ref.nrows; i++) {
			double d = at(&tr, match[i], oc) - at(&ref, i, rc);
			if (euler)
				d = fmod(fmod(d + 180.0, 360.0) + 360.0, 360.0) - 180.0;
			d = fabs(d);
			if (!(d <= worst)) {
				worst = d;
				tworst = at(&ref, i, 0);
			}
			if (!(d <= tol) && at(&ref, i, 0) < ffirst_t) {
				ffirst_t = at(&ref, i, 0);
				snprintf(ffirst, sizeof ffirst, "first failure: %s at t = "
				         "%g: blockc %.10g, SIM 05 %.10g, |difference| %.3g > "
				         "%.3g", nasa, at(&ref, i, 0), at(&tr, match[i], oc),
				         at(&ref, i, rc), d, tol);
			}
		}
		for (k = 0; k < nspread; k++)
			if (strcmp(sp.names[k], nasa) == 0) {
				s04 = sp.v[2 * k];
				sall = sp.v[2 * k + 1];
			}
		if (!(worst <= tol))
			fail = 1;
		if (md) {
			char s4[32] = "–";   /* SIM 04 does not write the column */
			if (s04 == s04)
				snprintf(s4, sizeof s4, "%.2g", s04);
			printf("| %s | %.2g | %.2g%s | %g | %s | %.2g |\n", nasa, tol,
			       worst, worst <= tol ? "" : " **fails**", tworst, s4, sall);
		}
		else
			printf("%-34s %11.3g %11.3g %7g %11.3g %11.3g%s\n", nasa, tol,
			       worst, tworst, s04, sall, worst <= tol ? "" : "  FAIL");
	}
	if (fail)
		printf("%s\n", ffirst);
	ok = 1;
out:
	if (tf)
		fclose(tf);
	free(match);
	csv_free(&tr, tr.ncols);
	csv_free(&ref, ref.ncols);
	csv_free(&sp, nspread);
	return ok ? fail : 2;
}
