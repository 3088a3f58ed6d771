/*
 * cmd_difftrace.c - blockc diff-trace: compares a trace with a golden
 * trace and says whether it passes.  This file is the command line only;
 * the comparison, its report and its plot are tracediff.c's, shared
 * with blockc test.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"

#define ATOL 1e-9
#define RTOL 1e-9

static void
usage(FILE *f)
{
	fputs("usage: blockc diff-trace [options] TRACE.csv GOLDEN.csv\n"
	      "\n"
	      "Compares a trace (CSV: a header whose first column is 'time', then\n"
	      "rows of numbers, as a model's --out writes it) with a golden\n"
	      "trace.  Columns are matched by name; lines starting with '#' are\n"
	      "comments and skipped.  The golden trace is interpolated linearly\n"
	      "at the trace's times, and a value passes when\n"
	      "\n"
	      "    |trace - golden| <= atol + rtol * |golden|\n"
	      "\n"
	      "(rtol relative to the golden value at that point).  NaN equals\n"
	      "only NaN, an infinity only the same infinity.  A golden column\n"
	      "missing from the trace fails; a trace column missing from the\n"
	      "golden is noted and not compared.  Trace times outside the golden\n"
	      "trace's time range fail, and so does a trace that starts later\n"
	      "or ends earlier (times within 1e-9 relative, or the shift, are\n"
	      "the same time).\n"
	      "\n"
	      "  --atol A          absolute tolerance (default 1e-9)\n"
	      "  --rtol R          relative tolerance (default 1e-9)\n"
	      "  --col NAME=A[,R]  tolerance of column NAME: atol A and rtol R\n"
	      "                    (R omitted: --rtol's); NAME may be a vector\n"
	      "                    output's name, x for x[1], x[2]...; repeatable,\n"
	      "                    an exact name beats a vector's, a later --col\n"
	      "                    an earlier one\n"
	      "  --shift S         time-shift tolerance, s (lead and lag): a value\n"
	      "                    passes when a golden value within [t-S, t+S]\n"
	      "                    (interpolated) is within tolerance of it; the\n"
	      "                    nearest such value is the one compared\n"
	      "  --tube            the tube comparison: the golden trace's minimum\n"
	      "                    and maximum over [t-S, t+S], widened by the\n"
	      "                    tolerance; the trace is checked at its own\n"
	      "                    times and, interpolated, at the golden's, so\n"
	      "                    its curve must stay inside the tube\n"
	      "  --plot FILE.svg   draw the failing columns: trace and golden\n"
	      "                    against time, below them the difference in\n"
	      "                    its tolerance band (no file if none fails;\n"
	      "                    never one of the two traces)\n"
	      "  -q                print only failures, the first divergence and\n"
	      "                    the verdict\n"
	      "  -h, --help        print this help\n"
	      "\n"
	      "The report gives per column the largest |error|, its time and the\n"
	      "tolerance there, then the first divergence (the earliest failing\n"
	      "point over all columns: its time, column, both values), then the\n"
	      "verdict.  Errors in the files are reported as FILE:LINE: error.\n"
	      "\n"
	      "Exit status: 0 every column passes, 1 some fail, 2 bad command line,\n"
	      "unreadable input or a plot that could not be written.\n", f);
}

/* Parses a tolerance or a shift: a number >= 0 (inf allowed).  Returns
 * 1, or 0 after reporting an error. */
static int
nonneg(const char *opt, const char *s, double *v)
{
	char *end;

	*v = strtod(s, &end);
	if (end == s || *end || !(*v >= 0)) {
		fprintf(stderr, "blockc diff-trace: error: %s takes a number >= 0, "
		        "not '%s'\n", opt, s);
		return 0;
	}
	return 1;
}

/* Parses NAME=ATOL[,RTOL] into t (rtol NAN when not given). */
static int
coltol(const char *s, ColumnTol *t)
{
	const char *eq = strrchr(s, '='), *comma;
	char *a;

	if (!eq || eq == s) {
		fprintf(stderr, "blockc diff-trace: error: --col takes NAME=ATOL"
		        "[,RTOL], not '%s'\n", s);
		return 0;
	}
	t->name = xstrndup(s, (size_t)(eq - s));
	comma = strchr(eq + 1, ',');
	a = xstrndup(eq + 1, comma ? (size_t)(comma - eq - 1) : strlen(eq + 1));
	t->rtol = NAN;
	return nonneg("--col's ATOL", a, &t->atol) &&
	       (!comma || nonneg("--col's RTOL", comma + 1, &t->rtol));
}

int
cmd_diff_trace(int argc, char **argv)
{
	TraceDiffOptions o;
	const char *files[2];
	double atol = ATOL, rtol = RTOL;
	int nfiles = 0, opts = 1, i;

	memset(&o, 0, sizeof o);
	o.cols = xalloc((size_t)argc * sizeof *o.cols);
	o.ncols = 1;
	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
		/* NOLINTNEXTLINE(clang-analyzer-core.NonNullParamChecker): argv[i] */
		if (opts && (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0)) {
			usage(stdout);
			return 0;
		} else if (opts && strcmp(a, "--atol") == 0 && v) {
			if (!nonneg(a, argv[++i], &atol))
				return EXIT_USAGE;
		} else if (opts && strcmp(a, "--rtol") == 0 && v) {
			if (!nonneg(a, argv[++i], &rtol))
				return EXIT_USAGE;
		} else if (opts && strcmp(a, "--col") == 0 && v) {
			if (!coltol(argv[++i], &o.cols[o.ncols++]))
				return EXIT_USAGE;
		} else if (opts && strcmp(a, "--shift") == 0 && v) {
			if (!nonneg(a, argv[++i], &o.shift))
				return EXIT_USAGE;
			if (isinf(o.shift)) {
				fprintf(stderr, "blockc diff-trace: error: --shift takes a "
				        "finite number\n");
				return EXIT_USAGE;
			}
		} else if (opts && strcmp(a, "--tube") == 0)
			o.tube = 1;
		else if (opts && strcmp(a, "--plot") == 0 && v)
			o.plot = argv[++i];
		else if (opts && strcmp(a, "-q") == 0)
			o.quiet = 1;
		else if (opts && strcmp(a, "--") == 0)
			opts = 0;
		else if (opts && a[0] == '-' && a[1]) {
			fprintf(stderr, "blockc diff-trace: error: unknown or incomplete "
			        "option '%s'\n", a);
			usage(stderr);
			return EXIT_USAGE;
		} else if (nfiles == 2) {
			fprintf(stderr, "blockc diff-trace: error: more than two files "
			        "given\n");
			return EXIT_USAGE;
		} else
			files[nfiles++] = a;
	}
	if (nfiles != 2) {
		usage(stderr);
		return EXIT_USAGE;
	}
	protect_input(files[0], "trace");
	protect_input(files[1], "golden trace");
	if (o.plot && (same_file(o.plot, files[0]) || same_file(o.plot, files[1]))) {
		fprintf(stderr, "blockc diff-trace: error: --plot '%s' is the %s\n",
		        o.plot, same_file(o.plot, files[0]) ? "trace" : "golden trace");
		return EXIT_USAGE;
	}
	o.cols[0].name = NULL;
	o.cols[0].atol = atol;
	o.cols[0].rtol = rtol;
	for (i = 1; i < o.ncols; i++)
		if (isnan(o.cols[i].rtol))
			o.cols[i].rtol = rtol;
	return tracediff_files(files[0], files[1], &o, stdout);
}
