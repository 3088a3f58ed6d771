/*
 * batch.c - brt_batch_main(), the program every batch (CPU) or CUDA
 * executable runs: N instances of one model, each with its own
 * parameters, over the single process's time grid.
 *
 *   check the descriptors -> parse the command line -> the instances'
 *   parameters (--params, --sweep, --random) -> each instance's Params
 *   struct and initial states -> open the files -> run (timed) ->
 *   [--check] -> final outputs, traces, statistics -> summary
 *
 * The command line is the single process's (brt_parse_kind reads the
 * options they share: --stop, --step, --solver, --decimate, --param,
 * --out, --quiet, --help) less what a batch refuses (--input, --interp,
 * --rtol, --atol, --realtime, the cvode solver: a batch has no inputs,
 * every root Inport reads 0, and runs a fixed-step method), plus the
 * batch's own options: one table, bopts[].
 *
 * Instance k (from 0) starts from the model's default parameters with
 * every --param applied, then its own values (a --params row, a point of
 * the --sweep grid, --random draws) written into the tunable fields,
 * then m->derive_params: the very Params struct `./model --param ...`
 * builds with the same values, so its final outputs and its trace are
 * the single process's bit for bit on the CPU.
 *
 * Parameter columns name a scalar tunable parameter by its name ("k")
 * and element i of a vector or matrix one as name[i] (1-based over the
 * flattened, row-major value: "den[2]"), the way trace.c names output
 * columns.  Every number written is brt_dtoa's, as in a trace, so that
 * it reads back to the very double (pass it to --param to rerun one
 * instance alone); the --stats table alone is %.17g, in columns.
 *
 * --random draws from xoshiro256** (Blackman and Vigna), its state the
 * first four outputs of splitmix64 started at the --seed: the draws go
 * instance by instance, and within an instance one per --random in
 * command-line order; a draw z (64 bits) is u = (z >> 11) * 2^-53 in
 * [0, 1) and the value LO + (HI - LO) * u.  Integer arithmetic only, so
 * the same seed gives the same values on every machine, and the first n
 * instances of a larger run are those of a run of n.
 *
 * Exit statuses as brt_main's: 0 done, 1 a failure at run time (a file,
 * the GPU, --check), 2 a bad command line or --params file, 3 a
 * descriptor that blockc got wrong.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "brt.h"
#include "brt_batch.h"

enum {
	/* instances per b->run call on the CPU: whole blocks, as many as the
	 * generated kernel steps together (its group of 32 blocks), so that
	 * a call's per-step work is shared by 256 instances */
	CHUNK = 32 * BRT_BATCH_BLOCK,
	MAXTRACE = 64,        /* --trace instances */
	MAXERR = 20           /* reported bad lines of a --params file */
};

/* ---- the command line --------------------------------------------------- */

/* The batch's options in the order of its --help: its own, the common
 * ones it describes in its own words, and (without help) those it
 * refuses; the other common options mean what they mean to brt_main. */
enum {
	B_INSTANCES = BRT_NOPT, B_PARAMS, B_SWEEP, B_RANDOM, B_SEED, B_TRACE,
	B_TRACE_OUT, B_STATS, B_STATS_OUT, B_THREADS, B_CPU, B_CHECK,
	B_CHECK_TOL
};

#define NO_INPUTS ": a batch has no inputs (every root Inport reads 0); " \
	"run the single-process program for input files"
#define NO_CVODE ": the cvode solver does not run in a batch"

static const brt_Opt bopts[] = {
	{ "instances", "N", B_INSTANCES, "run N instances, N >= 1", NULL },
	{ "params", "FILE", B_PARAMS,
		"CSV, one row per instance: the header names\n"
		"parameter columns (k, den[2]); a first column\n"
		"'instance' is ignored", NULL },
	{ "sweep", "NAME=LO:HI:N", B_SWEEP,
		"N points LO + i*(HI-LO)/(N-1), the last HI\n"
		"(repeatable: the product, the first slowest)", NULL },
	{ "random", "NAME=LO:HI", B_RANDOM,
		"uniform in [LO,HI) from xoshiro256** (repeatable;\n"
		"with --instances, --params or --sweep)", NULL },
	{ "seed", "S", B_SEED, "seed of --random, 0 <= S < 2^64", NULL },
	{ "param", "NAME=VALUE", BRT_O_PARAM,
		"every instance's default of a tunable parameter\n"
		"(repeatable); VALUE a number or a vector [1 2 3]", NULL },
	{ "out", "FILE", BRT_O_OUT,
		"the final outputs, a CSV row per instance; '-' is\n"
		"standard output", NULL },
	{ "trace", "LIST", B_TRACE,
		"trace instances LIST (a,b,...: up to 64) too", NULL },
	{ "trace-out", "FILE", B_TRACE_OUT,
		"where --trace goes ('-': standard output)", NULL },
	{ "stats", NULL, B_STATS,
		"min, mean and max of each output over the instances", NULL },
	{ "stats-out", "FILE", B_STATS_OUT,
		"--stats to FILE instead of standard error", NULL },
	{ "stop", "T", BRT_O_STOP, "stop time in seconds, T >= 0", NULL },
	{ "step", "H", BRT_O_STEP, "fixed step in seconds, H > 0", NULL },
	{ "solver", "NAME", BRT_O_SOLVER,
		"euler|heun|bs3|rk4|dp5 (also ode1..ode5)", NULL },
	{ "decimate", "N", BRT_O_DECIMATE,
		"trace every N-th step (the first and the last always)", NULL },
	{ "threads", "T", B_THREADS, "CPU threads (OpenMP), T >= 1", NULL },
	{ "cpu", NULL, B_CPU, "a CUDA build: run on the CPU, not on the GPU",
		NULL },
	{ "check", "K", B_CHECK,
		"a CUDA build: run the first K instances on the CPU\n"
		"too and compare every output and trace value", NULL },
	{ "check-tol", "R", B_CHECK_TOL,
		"largest relative difference --check allows, relative\n"
		"to each output column's largest magnitude", NULL },
	{ "quiet", NULL, BRT_O_QUIET,
		"no summary on stderr (errors are still reported)", NULL },
	{ "help", NULL, BRT_O_HELP, "show this help and exit", NULL },
	{ "input", "FILE", BRT_O_INPUT, NULL, NO_INPUTS },
	{ "interp", "MODE", BRT_O_INTERP, NULL, NO_INPUTS },
	{ "rtol", "R", BRT_O_RTOL, NULL, NO_CVODE },
	{ "atol", "A", BRT_O_ATOL, NULL, NO_CVODE },
	{ "realtime", NULL, BRT_O_REALTIME, NULL,
		" does not run in a batch; run the single-process program" },
	{ "format", "NAME", BRT_O_FORMAT, NULL,
		": a batch writes CSV only (--out, --trace-out); run the "
		"single-process program with --param for a MAT-file" },
	{ "signals", "LIST", BRT_O_SIGNALS, NULL,
		": a batch writes every output; run the single-process "
		"program with --param for a subset" },
};

/* One varied parameter column: element e of tunable field f, and where
 * its values come from. */
enum { SRC_FILE, SRC_SWEEP, SRC_RANDOM };

typedef struct {
	const brt_Field *f;
	int e;                /* 0-based */
	int src;
	double lo, hi;        /* --sweep, --random */
	size_t npts;          /* --sweep */
} Col;

typedef struct {
	size_t instances;     /* --instances, 0: not given */
	const char *params;
	Col *sweep, *random;  /* in command-line order */
	int nsweep, nrandom;
	uint64_t seed;
	const char *trace_list, *trace_out;
	int stats;
	const char *stats_out;
	int threads;          /* 0: OpenMP's default */
	int cpu;
	size_t check;         /* 0: no --check */
	int check_given;
	double check_tol;
} BatchOptions;

/* "name" or "name[e+1]" into buf. */
static const char *
colname(char *buf, size_t n, const brt_Field *f, int e)
{
	if (f->width == 1)
		snprintf(buf, n, "%s", f->name);
	else
		snprintf(buf, n, "%s[%d]", f->name, e + 1);
	return buf;
}

/* Finds the parameter column s[0..len) names: a scalar tunable field by
 * its name, element i of a wider one as name[i].  Returns NULL with *f
 * and *e set, or why not (for a message) in why. */
static const char *
find_column(const brt_Model *m, const char *s, size_t len,
            const brt_Field **f, int *e, char *why, size_t nwhy)
{
	const char *br = memchr(s, '[', len);
	size_t nlen = br ? (size_t)(br - s) : len;
	long idx = 0;
	int i;

	if (br) {
		const char *d = br + 1, *end = s + len;
		if (d == end || *d < '1' || *d > '9' || end[-1] != ']') {
			snprintf(why, nwhy, "'%.*s' is no column name: expected "
			         "NAME or NAME[i], i from 1", (int)len, s);
			return why;
		}
		for (; d < end - 1; d++) {
			if (*d < '0' || *d > '9' || idx > 100000000) {
				snprintf(why, nwhy, "'%.*s' is no column name: "
				         "expected NAME or NAME[i], i from 1",
				         (int)len, s);
				return why;
			}
			idx = 10 * idx + (*d - '0');
		}
	}
	for (i = 0; i < m->ntunable; i++) {
		const brt_Field *t = &m->tunable_fields[i];
		if (strncmp(t->name, s, nlen) != 0 || t->name[nlen] != '\0')
			continue;
		if (!br && t->width == 1) {
			*f = t;
			*e = 0;
			return NULL;
		}
		if (!br)
			snprintf(why, nwhy, "'%s' has %d elements: name one, "
			         "%s[1] to %s[%d]", t->name, t->width, t->name,
			         t->name, t->width);
		else if (t->width == 1)
			snprintf(why, nwhy, "'%s' is a scalar: name it '%s', "
			         "not '%.*s'", t->name, t->name, (int)len, s);
		else if (idx > t->width)
			snprintf(why, nwhy, "'%.*s': '%s' has %d elements",
			         (int)len, s, t->name, t->width);
		else {
			*f = t;
			*e = (int)idx - 1;
			return NULL;
		}
		return why;
	}
	snprintf(why, nwhy, "no tunable parameter '%.*s'", (int)nlen, s);
	return why;
}

/* The note after a bad column name: the columns there are. */
static void
list_columns(const brt_Model *m)
{
	int i;

	if (m->ntunable == 0) {
		brt_note(m, "model '%s' has no tunable parameters", m->name);
		return;
	}
	fprintf(stderr, "%s: note: the parameter columns are:", m->name);
	for (i = 0; i < m->ntunable; i++) {
		const brt_Field *t = &m->tunable_fields[i];
		if (t->width == 1)
			fprintf(stderr, "%s %s", i ? "," : "", t->name);
		else if (t->width == 2)
			fprintf(stderr, "%s %s[1], %s[2]", i ? "," : "", t->name,
			        t->name);
		else
			fprintf(stderr, "%s %s[1]..%s[%d]", i ? "," : "", t->name,
			        t->name, t->width);
	}
	fputc('\n', stderr);
}

/* A whole number of digits only, <= max.  Returns 1 and sets *v, or 0. */
static int
whole(const char *s, unsigned long long max, unsigned long long *v)
{
	char *end;

	if (*s < '0' || *s > '9')
		return 0;
	errno = 0;
	*v = strtoull(s, &end, 10);
	return *end == '\0' && errno == 0 && *v <= max;
}

/* Parses the --sweep (npart 3) or --random (npart 2) value
 * "NAME=LO:HI[:N]" into c.  Returns 1, or 0 after reporting. */
static int
parse_spec(const brt_Model *m, const brt_Opt *opt, const char *val, Col *c)
{
	const char *eq = strchr(val, '='), *form = opt->arg;
	char why[256], *copy, *part[3], *s;
	unsigned long long npts = 0;
	int n = 0, ok = 1, npart = opt->id == B_SWEEP ? 3 : 2;

	memset(c, 0, sizeof *c);
	c->src = opt->id == B_SWEEP ? SRC_SWEEP : SRC_RANDOM;
	if (!eq || eq == val) {
		brt_error(m, "--%s: expected %s, not '%s'", opt->name, form,
		          val);
		return 0;
	}
	if (find_column(m, val, (size_t)(eq - val), &c->f, &c->e, why,
	                sizeof why)) {
		brt_error(m, "--%s: %s", opt->name, why);
		list_columns(m);
		return 0;
	}
	if (!(copy = malloc(strlen(eq + 1) + 1))) {
		brt_error(m, "out of memory");
		return 0;
	}
	strcpy(copy, eq + 1);
	for (s = copy;;) {
		char *colon = strchr(s, ':');
		if (n < 3)
			part[n] = s;
		n++;
		if (!colon)
			break;
		*colon = '\0';
		s = colon + 1;
	}
	if (n != npart
	 || !brt_number(part[0], &c->lo) || !isfinite(c->lo)
	 || !brt_number(part[1], &c->hi) || !isfinite(c->hi)
	 || (npart == 3 && !whole(part[2], (unsigned long long)SIZE_MAX,
	                          &npts))) {
		brt_error(m, "--%s: expected %s with finite numbers LO and HI%s, "
		          "not '%s'", opt->name, form, npart == 3 ?
		          " and a whole number N" : "", val);
		ok = 0;
	} else if (npart == 3 && npts < 1) {
		brt_error(m, "--sweep %s: N must be >= 1", val);
		ok = 0;
	} else if (npart == 2 && !(c->lo <= c->hi)) {
		brt_error(m, "--random %s: LO must not exceed HI", val);
		ok = 0;
	}
	c->npts = (size_t)npts;
	free(copy);
	return ok;
}

/* Applies batch option opt with value val (NULL for flags) to the
 * BatchOptions at ctx.  Returns 1, or 0 after reporting. */
static int
apply(void *ctx, const brt_Model *m, const brt_Opt *opt, const char *val)
{
	BatchOptions *bo = ctx;
	unsigned long long v;
	double d;

	switch (opt->id) {
	case B_INSTANCES:
		if (!whole(val, (unsigned long long)SIZE_MAX, &v) || v < 1) {
			brt_error(m, "--instances: expected a whole number >= 1, "
			          "not '%s'", val);
			return 0;
		}
		bo->instances = (size_t)v;
		return 1;
	case B_PARAMS:
		bo->params = val;
		return 1;
	case B_SWEEP:
		return parse_spec(m, opt, val, &bo->sweep[bo->nsweep++]);
	case B_RANDOM:
		return parse_spec(m, opt, val, &bo->random[bo->nrandom++]);
	case B_SEED:
		if (!whole(val, UINT64_MAX, &v)) {
			brt_error(m, "--seed: expected a whole number from 0 to "
			          "2^64 - 1, not '%s'", val);
			return 0;
		}
		bo->seed = (uint64_t)v;
		return 1;
	case B_TRACE:
		bo->trace_list = val;
		return 1;
	case B_TRACE_OUT:
		bo->trace_out = val;
		return 1;
	case B_STATS:
		bo->stats = 1;
		return 1;
	case B_STATS_OUT:
		bo->stats = 1;
		bo->stats_out = val;
		return 1;
	case B_THREADS:
		if (!whole(val, 1u << 20, &v) || v < 1) {
			brt_error(m, "--threads: expected a whole number >= 1, not "
			          "'%s'", val);
			return 0;
		}
		bo->threads = (int)v;
		return 1;
	case B_CPU:
		bo->cpu = 1;
		return 1;
	case B_CHECK:
		if (!whole(val, (unsigned long long)SIZE_MAX, &v) || v < 1) {
			brt_error(m, "--check: expected a whole number >= 1, not "
			          "'%s'", val);
			return 0;
		}
		bo->check = (size_t)v;
		bo->check_given = 1;
		return 1;
	case B_CHECK_TOL:
		if (!brt_number(val, &d) || !isfinite(d) || !(d >= 0)) {
			brt_error(m, "--check-tol: expected a number >= 0, not '%s'",
			          val);
			return 0;
		}
		bo->check_tol = d;
		return 1;
	}
	return 0;
}

static int
default_threads(void)
{
#ifdef _OPENMP
	return omp_get_max_threads();
#else
	return 1;
#endif
}

/* The default of batch option id as help shows it (the BatchOptions at
 * ctx), or NULL for the common one's. */
static const char *
default_of(void *ctx, int id, char *buf, size_t n)
{
	const BatchOptions *bo = ctx;

	switch (id) {
	case B_INSTANCES:
		return "1";
	case B_SEED:
		snprintf(buf, n, "%llu", (unsigned long long)bo->seed);
		return buf;
	case BRT_O_OUT:
		return "standard output";
	case B_STATS_OUT:
		return "standard error";
	case B_THREADS:
#ifdef _OPENMP
		snprintf(buf, n, "%d, OpenMP's", default_threads());
		return buf;
#else
		return "1, built without OpenMP";
#endif
	case B_CHECK_TOL:
		return brt_fmtnum(buf, n, bo->check_tol);
	}
	return NULL;
}

static void
usage(FILE *f, const brt_Batch *b, const brt_Options *o,
      const brt_Kind *kind, const void *p)
{
	const brt_Model *m = b->model;
	char buf[64];
	int i, j;

	fprintf(f, "usage: %s [options]\n\n", m->name);
	fprintf(f, "Runs N instances of model %s (hash %s), %s, each\n"
	        "with its own parameters, from t = 0 to the stop time on the\n"
	        "single process's grid, and writes their final outputs: CSV with"
	        " a\nheader 'instance,<varied parameter columns>,<output "
	        "columns>' and\none row per instance (from 0), each number the "
	        "shortest that reads\nback to its double.  Each instance is "
	        "'%s --param ...' with its\nvalues; "
	        "every root Inport reads 0.\n\n", m->name,
	        m->hash ? m->hash : "?", b->run_gpu ? "on the GPU (a CUDA "
	        "build)" : "on CPU cores", m->name);
	fputs("options:\n", f);
	brt_usage_options(f, o, kind);
	fputs("\nOptions take their value as the next argument or after '='"
	      " (--stop=2).\nThe number of instances comes from exactly one of"
	      " --params (its rows),\n--sweep (the product of their N) and "
	      "--instances; --random fills\nfurther parameters.  Parameter "
	      "columns name a scalar by its name and\nelement i of a vector or"
	      " matrix (row-major) as name[i], from 1.\n--random draws "
	      "instance by instance, one per --random in order, from\n"
	      "xoshiro256** seeded by splitmix64(S): LO + (HI-LO)*(z >> 11)"
	      "*2^-53.\n--trace writes 'time,<instance>:<output column>,...', "
	      "one row per output\ntime.  Not in a batch: --input, --interp, "
	      "--rtol, --atol, --realtime,\n--solver cvode.  The summary on "
	      "stderr gives the run's instance-steps\nper second (the run "
	      "alone, not the set-up or the files).\n\n", f);
	fputs("tunable parameters (defaults of every instance):\n", f);
	if (m->ntunable == 0)
		fputs("  none\n", f);
	for (i = 0; i < m->ntunable; i++) {
		const brt_Field *t = &m->tunable_fields[i];
		const double *v = BRT_CAT(p, t->offset);
		fprintf(f, "  %s = %s", t->name, t->width > 1 ? "[" : "");
		for (j = 0; j < t->width; j++)
			fprintf(f, "%s%s", j ? " " : "",
			        brt_fmtnum(buf, sizeof buf, v[j]));
		fprintf(f, "%s\n", t->width > 1 ? "]" : "");
	}
	fprintf(f, "%-26s", "outputs (columns):");
	if (m->noutputs == 0)
		fputs(" none", f);
	for (i = 0; i < m->noutputs; i++) {
		const brt_Field *t = &m->output_fields[i];
		fprintf(f, "%s %s", i ? "," : "", t->name);
		if (t->width > 1)
			fprintf(f, "[1]..%s[%d]", t->name, t->width);
	}
	fputs("\n\nexit status: 0 done, 1 runtime failure (a file, the GPU, "
	      "--check),\n2 bad command line or --params file, 3 internal "
	      "error (the model's descriptor).\n", f);
}

/* ---- the instances' parameters ------------------------------------------ */

/* What a --params file holds: ncol columns (the ignored "instance" one
 * not counted) and nrows rows of their values, row-major. */
typedef struct {
	Col *col;
	int ncol;
	size_t nrows;
	double *v;
} Table;

/* Reads the --params file at path into t.  Returns BRT_OK; BRT_EFAIL if
 * it cannot be read; BRT_EUSAGE after reporting every bad line (up to a
 * limit) as "path:line: error: ...". */
static int
read_params(const brt_Model *m, const char *path, Table *t)
{
	char why[256], *line = NULL, *s, *hdr = NULL, **hname = NULL;
	char **fld = NULL;
	size_t cap = 0;
	long lineno = 0;
	int *map = NULL, ncols, nerr = 0, c, d, i, n, bad, skip, rc = BRT_OK;
	double v, *row;
	brt_CsvFile f;

	memset(t, 0, sizeof *t);
	if ((rc = brt_csv_open(&f, m, "--params", path)) != BRT_OK)
		return rc;
	s = NULL;
	while (brt_csv_next(&f, &line)) {
		lineno = f.lineno;
		if (*(s = brt_csv_trim(line)) != '\0')
			break;
		s = NULL;
	}
	if (!s) {
		if (f.rc != BRT_OK)
			rc = f.rc;
		else {
			brt_error_at(path, 0, "no header; expected parameter "
			             "columns like 'k,den[2]'");
			rc = BRT_EUSAGE;
		}
		goto out;
	}
	for (ncols = 1, i = 0; s[i]; i++)
		ncols += s[i] == ',';
	hdr = malloc(strlen(s) + 1);
	hname = malloc((size_t)ncols * sizeof *hname);
	fld = malloc((size_t)ncols * sizeof *fld);
	map = malloc((size_t)ncols * sizeof *map);
	t->col = malloc((size_t)ncols * sizeof *t->col);
	if (!hdr || !hname || !fld || !map || !t->col) {
		brt_error(m, "out of memory reading '%s'", path);
		rc = BRT_EFAIL;
		goto out;
	}
	strcpy(hdr, s);
	brt_csv_split(hdr, hname, ncols);
	skip = strcmp(hname[0], "instance") == 0;
	for (c = 0; c < ncols; c++) {
		Col *tc = &t->col[t->ncol];
		map[c] = -1;
		if (c == 0 && skip)
			continue;
		memset(tc, 0, sizeof *tc);
		tc->src = SRC_FILE;
		if (*hname[c] == '\0') {
			brt_error_at(path, lineno, "column %d has no name", c + 1);
			nerr++;
			continue;
		}
		if (find_column(m, hname[c], strlen(hname[c]), &tc->f, &tc->e,
		                why, sizeof why)) {
			brt_error_at(path, lineno, "column '%s': %s", hname[c], why);
			if (!nerr)
				list_columns(m);
			nerr++;
			continue;
		}
		for (d = 0; d < c; d++)
			if (map[d] >= 0 && t->col[map[d]].f == tc->f
			 && t->col[map[d]].e == tc->e) {
				brt_error_at(path, lineno, "column '%s' appears twice "
				             "(columns %d and %d)", hname[c], d + 1,
				             c + 1);
				nerr++;
				break;
			}
		if (d == c)
			map[c] = t->ncol++;
	}
	if (nerr)
		goto out;

	while (nerr < MAXERR && brt_csv_next(&f, &line)) {
		lineno = f.lineno;
		if (*brt_csv_trim(line) == '\0')
			continue;
		n = brt_csv_split(line, fld, ncols);
		if (n != ncols) {
			brt_error_at(path, lineno, "%d fields, expected %d as in "
			             "the header", n, ncols);
			nerr++;
			continue;
		}
		if (t->nrows >= (size_t)BRT_CSV_MAXROWS) {
			brt_error_at(path, lineno, "more than the limit of %ld rows",
			             BRT_CSV_MAXROWS);
			nerr++;
			break;
		}
		if (t->nrows == cap) {
			size_t w = t->ncol ? (size_t)t->ncol : 1;
			size_t nc = cap ? 2 * cap : 256;
			double *nv = NULL;
			if (nc <= SIZE_MAX / sizeof(double) / w)
				nv = realloc(t->v, nc * w * sizeof *nv);
			if (!nv) {
				brt_error(m, "out of memory reading '%s'", path);
				rc = BRT_EFAIL;
				goto out;
			}
			t->v = nv;
			cap = nc;
		}
		row = t->v + t->nrows * (size_t)t->ncol;
		bad = 0;
		for (c = 0; c < ncols; c++) {
			if (map[c] < 0)
				continue;
			/* as --param reads a number: strtod, no NaN */
			if (!brt_number(fld[c], &v) || isnan(v)) {
				brt_error_at(path, lineno, "column %d ('%s') is not a "
				             "number", c + 1, hname[c]);
				bad = 1;
			} else
				row[map[c]] = v;
		}
		if (bad)
			nerr++;
		else
			t->nrows++;
	}
	if (nerr >= MAXERR)
		brt_note(m, "too many errors in '%s'; stopped reading", path);
	else if (f.rc != BRT_OK)
		rc = f.rc;
	else if (!nerr && t->nrows == 0) {
		brt_error_at(path, 0, "no data rows after the header");
		nerr++;
	}
out:
	brt_csv_close(&f);
	free(hdr);
	free(hname);
	free(fld);
	free(map);
	if (rc == BRT_OK && nerr)
		rc = BRT_EUSAGE;
	if (rc != BRT_OK) {
		free(t->col);
		free(t->v);
		memset(t, 0, sizeof *t);
	}
	return rc;
}

/* xoshiro256** 1.0 and splitmix64, as published by Blackman and Vigna
 * (prng.di.unimi.it): the state is seeded with four splitmix64 outputs. */
typedef struct {
	uint64_t s[4];
} Rng;

static uint64_t
splitmix64(uint64_t *x)
{
	uint64_t z = (*x += UINT64_C(0x9e3779b97f4a7c15));

	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

static uint64_t
rotl(uint64_t x, int k)
{
	return (x << k) | (x >> (64 - k));
}

static void
rng_seed(Rng *g, uint64_t seed)
{
	int i;

	for (i = 0; i < 4; i++)
		g->s[i] = splitmix64(&seed);
}

static uint64_t
rng_next(Rng *g)
{
	uint64_t *s = g->s, r = rotl(s[1] * 5, 7) * 9, t = s[1] << 17;

	s[2] ^= s[0];
	s[3] ^= s[1];
	s[1] ^= s[2];
	s[0] ^= s[3];
	s[2] ^= t;
	s[3] = rotl(s[3], 45);
	return r;
}

/* Uniform in [0, 1): the top 53 bits. */
static double
rng_unit(Rng *g)
{
	return (double)(rng_next(g) >> 11) * (1.0 / 9007199254740992.0);
}

/* Point i of the n of a sweep from lo to hi: the last one hi itself. */
static double
sweep_value(const Col *c, size_t i)
{
	if (c->npts == 1)
		return c->lo;
	if (i == c->npts - 1)
		return c->hi;
	return c->lo + (double)i * (c->hi - c->lo) / (double)(c->npts - 1);
}

/* a*b into *r; 0 on overflow. */
static int
mul(size_t *r, size_t a, size_t b)
{
	if (a != 0 && b > SIZE_MAX / a)
		return 0;
	*r = a * b;
	return 1;
}

/* ---- output files ------------------------------------------------------- */

/* Every output file is a brt_Out (trace.c): whole rows only, whatever
 * stops the writing. */
typedef brt_Out Out;

/* One output column: element e of output field f, double j of the
 * Outputs struct. */
typedef struct {
	const brt_Field *f;
	int e;
	size_t j;
} OutCol;

/* ",<prefix>name" or ",<prefix>name[e]" */
static int
put_name(Out *o, const char *prefix, const brt_Field *fl, int e)
{
	if (fl->width == 1)
		return brt_out_printf(o, ",%s%s", prefix, fl->name);
	return brt_out_printf(o, ",%s%s[%d]", prefix, fl->name, e + 1);
}

/* ---- the driver --------------------------------------------------------- */

typedef struct {
	const brt_Batch *b;
	const brt_Model *m;
	BatchOptions bo;
	brt_Options o;
	brt_Grid g;
	void *p0;             /* every instance's default Params */
	Table file;           /* --params */
	Col *col;             /* the varied columns */
	int ncol;
	double *vals;         /* [n*ncol]: instance k's at vals[k*ncol + c] */
	OutCol *ocol;
	size_t nocol;
	size_t trace[MAXTRACE];
	int ntrace;
	int nthreads;         /* the team to ask OpenMP for */
	brt_BatchRun r;
	double *P;            /* r.p */
	double *ws;           /* [nthreads * (np + nx)]: a Params and a States
	                       * struct per thread, for the set-up */
	size_t *bad;          /* the first instance whose parameters fail
	                       * brt_check_params, or n */
	void *pdef;           /* the model's default Params, derived */
} Batch;

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Checks b against itself and its model.  Returns BRT_OK, or
 * BRT_EINTERNAL after reporting. */
static int
check_batch(const brt_Batch *b)
{
	static const brt_Model anon = { .name = "batch" };
	const brt_Model *m = b ? b->model : NULL;
	size_t ny = 0;
	int i, rc, ok = 1;

	if (!m) {
		brt_error(&anon, "internal error: batch descriptor has no model");
		return BRT_EINTERNAL;
	}
	if ((rc = brt_check_model(m)) != BRT_OK)
		return rc;
	for (i = 0; i < m->noutputs; i++) {
		ny += (size_t)m->output_fields[i].width;
		if (m->output_fields[i].offset % sizeof(double) != 0)
			ok = 0;
	}
	/* States: the continuous ones, then any memory */
	if (!b->run || b->nx < (size_t)m->nx
	 || b->nx * sizeof(double) != m->sizeof_states
	 || b->ny * sizeof(double) != m->sizeof_outputs || ny > b->ny
	 || b->np * sizeof(double) != m->sizeof_params || !ok) {
		brt_error(m, "internal error: batch descriptor: run %s, nx %zu "
		          "(model %d, States %zu bytes), ny %zu (Outputs %zu "
		          "bytes, output fields %zu doubles), np %zu (Params %zu "
		          "bytes)", b->run ? "set" : "NULL", b->nx, m->nx,
		          m->sizeof_states, b->ny, m->sizeof_outputs, ny, b->np,
		          m->sizeof_params);
		brt_note(m, "the generated batch and its model disagree; please "
		         "report this as a bug in blockc");
		return BRT_EINTERNAL;
	}
	return BRT_OK;
}

/* Parses the command line into bt (its options and p0) and prints the
 * help.  Returns BRT_OK (with bt->o.help set after the help), or the
 * status to exit with. */
static int
parse(Batch *bt, int argc, char **argv)
{
	const brt_Model *m = bt->m;
	BatchOptions *bo = &bt->bo;
	brt_Kind kind = { bopts, sizeof bopts / sizeof bopts[0], apply,
	                  default_of, bo };

	bo->sweep = malloc((size_t)(argc + 1) * sizeof *bo->sweep);
	bo->random = malloc((size_t)(argc + 1) * sizeof *bo->random);
	if (!bo->sweep || !bo->random) {
		brt_error(m, "out of memory");
		return BRT_EFAIL;
	}
	if (brt_parse_kind(&bt->o, m, bt->p0, &kind, argc, argv) != BRT_OK)
		return BRT_EUSAGE;
	if (bt->o.help) {
		usage(stdout, bt->b, &bt->o, &kind, bt->p0);
		if (fflush(stdout) == EOF || ferror(stdout)) {
			brt_error(m, "cannot write the help: %s", strerror(errno));
			return BRT_EFAIL;
		}
	}
	return BRT_OK;
}

/* The checks that need the whole command line.  Returns the number of
 * errors, after reporting each. */
static int
check_options(Batch *bt)
{
	const brt_Model *m = bt->m;
	const BatchOptions *bo = &bt->bo;
	const char *dest[3], *names[3] = { "--out", "--trace-out",
	                                   "--stats-out" };
	int nerr = 0, nsrc, i, j, nstdout = 0;

	if (bt->o.method == BRT_CVODE) {
		brt_error(m, "the cvode solver does not run in a batch; choose a "
		          "fixed-step one (--solver euler|heun|bs3|rk4|dp5)");
		nerr++;
	}
	nsrc = (bo->params != NULL) + (bo->nsweep > 0) + (bo->instances > 0);
	if (nsrc > 1) {
		brt_error(m, "the number of instances comes from one of --params "
		          "(its rows), --sweep (their product) and --instances; "
		          "got %s%s%s", bo->params ? "--params" : "--sweep",
		          nsrc == 3 ? ", --sweep and " : " and ",
		          bo->instances ? "--instances" : "--sweep");
		nerr++;
	}
	if (bo->nrandom > 0 && nsrc == 0) {
		brt_error(m, "--random needs the number of instances: give "
		          "--instances N (or --params or --sweep)");
		nerr++;
	}
	if (bo->trace_list && !bo->trace_out) {
		brt_error(m, "--trace needs --trace-out FILE");
		nerr++;
	}
	if (bo->trace_out && !bo->trace_list) {
		brt_error(m, "--trace-out needs --trace LIST");
		nerr++;
	}
	dest[0] = bt->o.out ? bt->o.out : "-";
	dest[1] = bo->trace_out;
	dest[2] = bo->stats_out;
	for (i = 0; i < 3; i++)
		nstdout += dest[i] && strcmp(dest[i], "-") == 0;
	if (nstdout > 1) {
		brt_error(m, "only one of --out (by default), --trace-out and "
		          "--stats-out can go to standard output");
		nerr++;
	}
	for (i = 0; i < 3; i++)
		for (j = i + 1; j < 3; j++)
			if (dest[i] && dest[j] && strcmp(dest[i], "-") != 0
			 && strcmp(dest[i], dest[j]) == 0) {
				brt_error(m, "%s and %s both name '%s'", names[i],
				          names[j], dest[i]);
				nerr++;
			}
	if (bo->check_given && !bt->b->run_gpu) {
		brt_error(m, "--check compares the GPU with the CPU; this is a "
		          "CPU build");
		nerr++;
	} else if (bo->check_given && bo->cpu) {
		brt_error(m, "--check compares the GPU with the CPU; not with "
		          "--cpu");
		nerr++;
	}
	return nerr;
}

/* Parses --trace LIST now that n is known.  Returns the number of
 * errors, after reporting. */
static int
parse_trace(Batch *bt, size_t n)
{
	const brt_Model *m = bt->m;
	const char *s = bt->bo.trace_list;
	unsigned long long v;
	char num[32];
	size_t len;
	int i;

	if (!s)
		return 0;
	for (;;) {
		len = strcspn(s, ",");
		if (len == 0 || len >= sizeof num) {
			brt_error(m, "--trace: expected instance numbers separated "
			          "by commas, not '%s'", bt->bo.trace_list);
			return 1;
		}
		memcpy(num, s, len);
		num[len] = '\0';
		if (!whole(num, (unsigned long long)SIZE_MAX, &v)) {
			brt_error(m, "--trace: '%s' is not an instance number", num);
			return 1;
		}
		if (v >= n) {
			brt_error(m, "--trace: there is no instance %s; there are "
			          "%zu, from 0 to %zu", num, n, n - 1);
			return 1;
		}
		for (i = 0; i < bt->ntrace; i++)
			if (bt->trace[i] == (size_t)v) {
				brt_error(m, "--trace: instance %s is listed twice", num);
				return 1;
			}
		if (bt->ntrace == MAXTRACE) {
			brt_error(m, "--trace: more than %d instances", MAXTRACE);
			return 1;
		}
		bt->trace[bt->ntrace++] = (size_t)v;
		if (s[len] == '\0')
			return 0;
		s += len + 1;
	}
}

/* If n instances can fit in this machine's memory, returns 1; otherwise
 * reports and returns 0.  Checked before anything loops over them: each
 * instance holds at least its parameter values, Params, States and
 * Outputs structs, one double each at the least (so even a model with
 * none of them cannot claim 2^63 instances). */
static int
fits(const Batch *bt, size_t n)
{
	const brt_Model *m = bt->m;
	size_t per = ((size_t)bt->ncol + bt->b->np + bt->b->nx + bt->b->ny)
	             * sizeof(double);
	double need, have;
	long pages = sysconf(_SC_PHYS_PAGES), psize = sysconf(_SC_PAGESIZE);

	if (per < sizeof(double))
		per = sizeof(double);
	need = (double)n * (double)per;
	have = pages > 0 && psize > 0 ? (double)pages * (double)psize
	                              : (double)SIZE_MAX;
	if (need <= have && need <= (double)SIZE_MAX)
		return 1;
	brt_error(m, "%zu instances need at least %.3g bytes (%zu each), more "
	          "than this machine's memory (%.3g bytes)", n, need, per, have);
	return 0;
}

/* The varied columns (the file's, the sweeps', the randoms') and each
 * instance's values of them, in bt->col and bt->vals, and the instance
 * count in *n.  Returns BRT_OK, or a status after reporting. */
static int
make_values(Batch *bt, size_t *n)
{
	const brt_Model *m = bt->m;
	const BatchOptions *bo = &bt->bo;
	char a[128];
	size_t k, nv, i, q;
	int c, d, s;
	Rng g;

	bt->ncol = bt->file.ncol + bo->nsweep + bo->nrandom;
	if (!(bt->col = brt_alloc(m, (size_t)bt->ncol * sizeof *bt->col)))
		return BRT_EFAIL;
	for (c = 0; c < bt->file.ncol; c++)
		bt->col[c] = bt->file.col[c];
	for (s = 0; s < bo->nsweep; s++)
		bt->col[c++] = bo->sweep[s];
	for (s = 0; s < bo->nrandom; s++)
		bt->col[c++] = bo->random[s];
	for (c = 0; c < bt->ncol; c++)
		for (d = 0; d < c; d++)
			if (bt->col[c].f == bt->col[d].f
			 && bt->col[c].e == bt->col[d].e) {
				static const char *const src[] = { "--params",
				                                   "--sweep", "--random" };
				brt_error(m, "parameter column '%s' is set twice (%s and "
				          "%s)", colname(a, sizeof a, bt->col[c].f,
				          bt->col[c].e), src[bt->col[d].src],
				          src[bt->col[c].src]);
				return BRT_EUSAGE;
			}

	if (bo->params)
		*n = bt->file.nrows;
	else if (bo->nsweep) {
		*n = 1;
		for (s = 0; s < bo->nsweep; s++)
			if (!mul(n, *n, bo->sweep[s].npts)) {
				brt_error(m, "--sweep: the product of the point counts "
				          "is too large");
				return BRT_EUSAGE;
			}
	} else
		*n = bo->instances ? bo->instances : 1;

	if (!mul(&nv, *n, (size_t)bt->ncol) || !mul(&nv, nv, sizeof(double))) {
		brt_error(m, "%zu instances with %d parameter columns do not fit "
		          "in memory", *n, bt->ncol);
		return BRT_EFAIL;
	}
	if (!fits(bt, *n))
		return BRT_EFAIL;
	if (!(bt->vals = brt_alloc(m, nv)))
		return BRT_EFAIL;
	for (k = 0; k < *n; k++) {
		double *row = bt->vals + k * (size_t)bt->ncol;
		for (c = 0; c < bt->file.ncol; c++)
			row[c] = bt->file.v[k * (size_t)bt->file.ncol + (size_t)c];
		/* the last sweep varies fastest */
		for (q = k, s = bo->nsweep - 1; s >= 0; s--) {
			i = q % bo->sweep[s].npts;
			q /= bo->sweep[s].npts;
			row[bt->file.ncol + s] = sweep_value(&bo->sweep[s], i);
		}
	}
	rng_seed(&g, bo->seed);
	for (k = 0; k < *n; k++) {
		double *row = bt->vals + k * (size_t)bt->ncol
		              + bt->file.ncol + bo->nsweep;
		for (s = 0; s < bo->nrandom; s++) {
			const Col *r = &bo->random[s];
			row[s] = r->lo + (r->hi - r->lo) * rng_unit(&g);
		}
	}
	return BRT_OK;
}

/* The output columns in descriptor order, as trace.c writes them. */
static int
make_outcols(Batch *bt)
{
	const brt_Model *m = bt->m;
	size_t n = 0;
	int i, e;

	for (i = 0; i < m->noutputs; i++)
		n += (size_t)m->output_fields[i].width;
	if (!(bt->ocol = brt_alloc(m, n * sizeof *bt->ocol)))
		return BRT_EFAIL;
	for (i = 0; i < m->noutputs; i++)
		for (e = 0; e < m->output_fields[i].width; e++) {
			OutCol *oc = &bt->ocol[bt->nocol++];
			oc->f = &m->output_fields[i];
			oc->e = e;
			oc->j = m->output_fields[i].offset / sizeof(double)
			        + (size_t)e;
		}
	return BRT_OK;
}

/* n instances rounded up to whole blocks (brt_batch.h), or 0 if that
 * overflows. */
static size_t
whole_blocks(size_t n)
{
	size_t nb = n / BRT_BATCH_BLOCK + (n % BRT_BATCH_BLOCK != 0);

	return nb > SIZE_MAX / BRT_BATCH_BLOCK ? 0 : nb * BRT_BATCH_BLOCK;
}

/* The stop steps of npad instances of a model with StopSimulation
 * blocks, each -1 (not stopped): BRT_OK, or BRT_EFAIL after reporting. */
static int
stops_new(const brt_Model *m, long long **stopped, size_t npad)
{
	size_t k;

	if (!(*stopped = brt_alloc(m, npad * sizeof **stopped)))
		return BRT_EFAIL;
	for (k = 0; k < npad; k++)
		(*stopped)[k] = -1;
	return BRT_OK;
}

/* Allocates the arrays of the run of n instances (whole blocks) and
 * fills in bt->r.  Returns BRT_OK, or BRT_EFAIL after reporting. */
static int
allocate(Batch *bt, size_t n)
{
	const brt_Model *m = bt->m;
	brt_BatchRun *r = &bt->r;
	size_t bp, bx, by, bty, bws, nrows, npad = whole_blocks(n);

	nrows = (size_t)r->nrows;
	if (npad == 0
	 || !mul(&bp, npad, bt->b->np) || !mul(&bp, bp, sizeof(double))
	 || !mul(&bx, npad, bt->b->nx)
	 || !mul(&bx, bx, sizeof(double)) || !mul(&by, npad, bt->b->ny)
	 || !mul(&by, by, sizeof(double))
	 || !mul(&bty, nrows, (size_t)bt->ntrace)
	 || !mul(&bty, bty, bt->b->ny) || !mul(&bty, bty, sizeof(double))
	 || !mul(&bws, (size_t)bt->nthreads, (bt->b->np + bt->b->nx)
	         * sizeof(double))) {
		brt_error(m, "%zu instances%s do not fit in memory", n,
		          bt->ntrace ? " and their traces" : "");
		if (bt->ntrace)
			brt_note(m, "each traced instance has %lld rows; --decimate "
			         "makes fewer", r->nrows);
		return BRT_EFAIL;
	}
	if (!(bt->P = brt_alloc(m, bp)) || !(r->x = brt_alloc(m, bx))
	 || !(r->y = brt_alloc(m, by)) || !(r->trace_y = brt_alloc(m, bty))
	 || !(bt->ws = brt_alloc(m, bws)))
		return BRT_EFAIL;
	r->p = bt->P;
	r->trace = bt->trace;
	r->ntrace = bt->ntrace;
	return m->nstops ? stops_new(m, &r->stopped, npad) : BRT_OK;
}

/* Instances [k0, k1): their Params structs and initial states,
 * scattered into the structures of arrays; ws is the calling thread's
 * Params struct, then its States struct. */
static void
setup_range(const Batch *bt, size_t k0, size_t k1, double *ws)
{
	const brt_Model *m = bt->m;
	const size_t np = bt->b->np, nx = bt->b->nx;
	double *pk = ws, *xk = ws + np;
	size_t k, j;
	int c;

	for (k = k0; k < k1; k++) {
		const double *v = bt->vals + k * (size_t)bt->ncol;
		memcpy(pk, bt->p0, m->sizeof_params);
		for (c = 0; c < bt->ncol; c++)
			BRT_AT(pk, bt->col[c].f->offset)[bt->col[c].e] = v[c];
		m->derive_params(pk);
		if (brt_check_params(m, pk, bt->pdef, NULL, 0) && k < *bt->bad) {
#ifdef _OPENMP
#pragma omp critical(brt_batch_bad)
#endif
			if (k < *bt->bad)
				*bt->bad = k;
		}
		memset(xk, 0, m->sizeof_states);
		m->init(xk, pk);
		for (j = 0; j < np; j++)
			bt->P[brt_batch_at(k, j, np)] = pk[j];
		for (j = 0; j < nx; j++)
			bt->r.x[brt_batch_at(k, j, nx)] = xk[j];
	}
}

/* Reports that instance k's parameters fail brt_check_params. */
static int
bad_params(const Batch *bt, size_t k)
{
	const brt_Model *m = bt->m;
	const double *v = bt->vals + k * (size_t)bt->ncol;
	double *pk = bt->ws;
	char buf[512];
	int c;

	memcpy(pk, bt->p0, m->sizeof_params);
	for (c = 0; c < bt->ncol; c++)
		BRT_AT(pk, bt->col[c].f->offset)[bt->col[c].e] = v[c];
	m->derive_params(pk);
	brt_error(m, "instance %zu: its parameter values do not fit the model: "
	          "%s", k, brt_check_params(m, pk, bt->pdef, buf, sizeof buf));
	return BRT_EUSAGE;
}

/* Fills the lanes of the last block past the last instance with copies
 * of it: the kernel steps whole blocks, and the copies' results are
 * ignored. */
static void
pad_block(const Batch *bt)
{
	const size_t n = bt->r.n, np = bt->b->np, nx = bt->b->nx;
	size_t k, j;

	for (k = n; k % BRT_BATCH_BLOCK != 0; k++) {
		for (j = 0; j < np; j++)
			bt->P[brt_batch_at(k, j, np)] = bt->P[brt_batch_at(n - 1, j,
			                                                   np)];
		for (j = 0; j < nx; j++)
			bt->r.x[brt_batch_at(k, j, nx)] =
				bt->r.x[brt_batch_at(n - 1, j, nx)];
	}
}

/* The team for n instances: --threads (or OpenMP's default), at most one
 * per chunk. */
static int
team(int threads, size_t n)
{
	size_t nchunk = (n + CHUNK - 1) / CHUNK;
	int t = threads > 0 ? threads : default_threads();

	if (t < 1)
		t = 1;
	if ((size_t)t > nchunk)
		t = (int)nchunk;
	return t < 1 ? 1 : t;
}

static void
setup(const Batch *bt)
{
	const size_t n = bt->r.n;
	const long long nchunk = (long long)((n + CHUNK - 1) / CHUNK);
	long long c;

#ifdef _OPENMP
#pragma omp parallel for num_threads(bt->nthreads) schedule(dynamic)
#endif
	for (c = 0; c < nchunk; c++) {
		size_t k0 = (size_t)c * CHUNK;
		size_t k1 = n - k0 < CHUNK ? n : k0 + CHUNK;
		int me = 0;
#ifdef _OPENMP
		me = omp_get_thread_num();
#endif
		setup_range(bt, k0, k1, bt->ws + (size_t)me * (bt->b->np
		                                             + bt->b->nx));
	}
}

/* Runs r on the CPU in chunks over the threads; returns how many threads
 * ran.  A caught signal stops it between chunks: the chunks begun finish
 * (the generated kernel runs a chunk through the whole grid), the others
 * do not start; done[c] (if done is not NULL) marks chunk c finished. */
static int
run_cpu(const brt_Batch *b, const brt_BatchRun *r, int nthreads, char *done)
{
	const long long nchunk = (long long)((r->n + CHUNK - 1) / CHUNK);
	long long c;
	int used = 1;

#ifdef _OPENMP
#pragma omp parallel num_threads(nthreads)
	{
#pragma omp single
		used = omp_get_num_threads();
#pragma omp for schedule(dynamic)
		for (c = 0; c < nchunk; c++) {
			size_t k0 = (size_t)c * CHUNK;
			size_t k1 = r->n - k0 < CHUNK ? r->n : k0 + CHUNK;
			if (brt_signal_caught())
				continue;
			b->run(r, k0, k1);
			if (done)
				done[c] = 1;
		}
	}
#else
	(void)nthreads;
	for (c = 0; c < nchunk && !brt_signal_caught(); c++) {
		size_t k0 = (size_t)c * CHUNK;
		size_t k1 = r->n - k0 < CHUNK ? r->n : k0 + CHUNK;
		b->run(r, k0, k1);
		if (done)
			done[c] = 1;
	}
#endif
	return used;
}

/* After a signal stopped the run: how many instances finished, and
 * whether every traced one did. */
static size_t
finished(const Batch *bt, const char *done, int *traced)
{
	size_t k, n = 0;
	int i;

	for (k = 0; k < bt->r.n; k++)
		n += done[k / CHUNK] != 0;
	*traced = 1;
	for (i = 0; i < bt->r.ntrace; i++)
		*traced &= done[bt->r.trace[i] / CHUNK] != 0;
	return n;
}

/* --check: the run of the first kc instances on the CPU. */
typedef struct {
	brt_BatchRun r;
	size_t trace[MAXTRACE];
	int gpu[MAXTRACE];    /* each traced one's place in the GPU's list */
} Check;

/* Sets up ck for the first kc instances of bt->r, whose states must be
 * the initial ones still: copies of their states and parameters.
 * Returns BRT_OK, or BRT_EFAIL after reporting. */
static int
check_prepare(const Batch *bt, Check *ck, size_t kc)
{
	const brt_Model *m = bt->m;
	const brt_BatchRun *r = &bt->r;
	const size_t nx = bt->b->nx, ny = bt->b->ny, np = bt->b->np;
	const size_t npad = whole_blocks(kc);
	size_t bty;
	double *p;
	int i;

	memset(ck, 0, sizeof *ck);
	ck->r = *r;
	ck->r.n = kc;
	ck->r.ntrace = 0;
	for (i = 0; i < r->ntrace; i++)
		if (r->trace[i] < kc) {
			ck->gpu[ck->r.ntrace] = i;
			ck->trace[ck->r.ntrace++] = r->trace[i];
		}
	ck->r.trace = ck->trace;
	/* the sizes are no larger than those allocate() checked */
	bty = (size_t)r->nrows * (size_t)ck->r.ntrace * ny * sizeof(double);
	ck->r.x = brt_alloc(m, npad * nx * sizeof(double));
	ck->r.p = p = brt_alloc(m, npad * np * sizeof(double));
	ck->r.y = brt_alloc(m, npad * ny * sizeof(double));
	ck->r.trace_y = brt_alloc(m, bty);
	ck->r.stopped = NULL;
	if (!ck->r.x || !p || !ck->r.y || !ck->r.trace_y
	 || (r->stopped && stops_new(m, &ck->r.stopped, npad) != BRT_OK))
		return BRT_EFAIL;
	/* where an instance lies depends on its number only, so the first
	 * whole blocks of the arrays are the run of the first kc */
	memcpy(ck->r.x, r->x, npad * nx * sizeof(double));
	memcpy(p, r->p, npad * np * sizeof(double));
	return BRT_OK;
}

static void
check_free(Check *ck)
{
	free(ck->r.x);
	free((void *)ck->r.p);
	free(ck->r.y);
	free(ck->r.trace_y);
	free(ck->r.stopped);
}

/* |a - b|, 0 when both are the same infinity or both NaN, and infinity
 * when only one is NaN or infinite. */
static double
difference(double a, double b)
{
	if (isnan(a) || isnan(b))
		return isnan(a) && isnan(b) ? 0 : INFINITY;
	if (a == b)
		return 0;
	return fabs(a - b);
}

/* The largest difference --check has seen, and where. */
typedef struct {
	double abs, rel;
	size_t col, k;        /* output column, instance */
	long long row;        /* trace row, or -1: the final outputs */
} Worst;

static void
compare(Worst *w, double cpu, double gpu, double scale, size_t col,
        size_t k, long long row)
{
	double d = difference(cpu, gpu);
	double rel = d == 0 ? 0 : scale > 0 && isfinite(scale) ? d / scale
	           : INFINITY;

	if (d > w->abs)
		w->abs = d;
	if (rel > w->rel) {
		w->rel = rel;
		w->col = col;
		w->k = k;
		w->row = row;
	}
}

/* Compares the GPU's run (bt->r) with the CPU's (ck->r): every final
 * output and traced value of the first kc instances, each difference
 * relative to the largest magnitude of its output column in either run.
 * Returns BRT_OK, or BRT_EFAIL after reporting a difference over the
 * tolerance. */
static int
check_compare(const Batch *bt, const Check *ck)
{
	const brt_Model *m = bt->m;
	const brt_BatchRun *g = &bt->r, *c = &ck->r;
	const size_t ny = bt->b->ny, kc = c->n;
	Worst w = { 0, 0, 0, 0, -1 };
	size_t oc, k;
	long long row;
	char a[128], b1[32], b2[32], b3[32];
	int i, pass;

	for (oc = 0; oc < bt->nocol; oc++) {
		const size_t j = bt->ocol[oc].j;
		double s = 0;
		/* pass 0 finds the column's scale, pass 1 compares */
		for (pass = 0; pass < 2; pass++) {
			for (k = 0; k < kc; k++) {
				double cv = c->y[brt_batch_at(k, j, ny)];
				double gv = g->y[brt_batch_at(k, j, ny)];
				if (pass == 0) {
					s = fabs(cv) > s ? fabs(cv) : s;
					s = fabs(gv) > s ? fabs(gv) : s;
				} else
					compare(&w, cv, gv, s, oc, k, -1);
			}
			for (row = 0; row < c->nrows; row++)
				for (i = 0; i < c->ntrace; i++) {
					double cv = c->trace_y[((size_t)row
					            * (size_t)c->ntrace + (size_t)i) * ny + j];
					double gv = g->trace_y[((size_t)row
					            * (size_t)g->ntrace + (size_t)ck->gpu[i])
					            * ny + j];
					if (pass == 0) {
						s = fabs(cv) > s ? fabs(cv) : s;
						s = fabs(gv) > s ? fabs(gv) : s;
					} else
						compare(&w, cv, gv, s, oc, c->trace[i], row);
				}
		}
	}
	if (bt->nocol)
		colname(a, sizeof a, bt->ocol[w.col].f, bt->ocol[w.col].e);
	else
		a[0] = '\0';
	brt_fmtnum(b1, sizeof b1, w.abs);
	brt_fmtnum(b2, sizeof b2, w.rel);
	brt_fmtnum(b3, sizeof b3, bt->bo.check_tol);
	if (!bt->o.quiet && w.rel > 0)
		fprintf(stderr, "%s: check: the first %zu instances (%d traced) on "
		        "the CPU against the GPU: largest difference %s, relative "
		        "%s (column %s, instance %zu%s)\n", m->name, kc, c->ntrace,
		        b1, b2, a, w.k, w.row >= 0 ? ", traced" : "");
	else if (!bt->o.quiet)
		fprintf(stderr, "%s: check: the first %zu instances (%d traced) on "
		        "the CPU against the GPU: largest difference %s, relative "
		        "%s\n", m->name, kc, c->ntrace, b1, b2);
	if (w.rel <= bt->bo.check_tol)
		return BRT_OK;
	if (w.row < 0)
		brt_error(m, "--check: the final '%s' of instance %zu differs "
		          "between the GPU and the CPU by %s relative, more than "
		          "--check-tol %s", a, w.k, b2, b3);
	else
		brt_error(m, "--check: '%s' of instance %zu in trace row %lld "
		          "differs between the GPU and the CPU by %s relative, "
		          "more than --check-tol %s", a, w.k, w.row + 1, b2, b3);
	return BRT_EFAIL;
}

/* The final outputs CSV: the instances whose run finished (done[c] for
 * chunk c), or all of them (done NULL), when a signal while writing
 * stops it after a whole row; after one stopped the run, the writing
 * goes on (a second signal kills: the file still ends at a whole row). */
static int
write_outputs(const Batch *bt, Out *o, const char *done)
{
	const brt_BatchRun *r = &bt->r;
	size_t k, oc;
	int c, rc;

	rc = brt_out_printf(o, "instance");
	for (c = 0; rc == BRT_OK && c < bt->ncol; c++)
		rc = put_name(o, "", bt->col[c].f, bt->col[c].e);
	for (oc = 0; rc == BRT_OK && oc < bt->nocol; oc++)
		rc = put_name(o, "", bt->ocol[oc].f, bt->ocol[oc].e);
	if (rc == BRT_OK && r->stopped)
		rc = brt_out_printf(o, ",stop_time");
	if (rc == BRT_OK)
		rc = brt_out_endrow(o);
	for (k = 0; rc == BRT_OK && k < r->n; k++) {
		const double *v = bt->vals + k * (size_t)bt->ncol;
		if (done && !done[k / CHUNK])
			continue;
		if (!done && brt_signal_caught())
			return BRT_ESIGNAL + brt_signal_caught();
		rc = brt_out_printf(o, "%zu", k);
		if (rc == BRT_OK)
			rc = brt_out_nums(o, v, bt->ncol, 1);
		for (oc = 0; rc == BRT_OK && oc < bt->nocol; oc++)
			rc = brt_out_nums(o, &r->y[brt_batch_at(k, bt->ocol[oc].j,
			                  bt->b->ny)], 1, 1);
		if (rc == BRT_OK && r->stopped) {
			/* the last major time: its stop, or the run's end */
			const double ts = r->stopped[k] >= 0
			                  ? brt_batch_time(r, r->stopped[k]) : r->stop;
			rc = brt_out_nums(o, &ts, 1, 1);
		}
		if (rc == BRT_OK)
			rc = brt_out_endrow(o);
	}
	return rc;
}

/* The --trace CSV: time-major, the traced instances side by side. */
static int
write_trace(const Batch *bt, Out *o, int stoppable)
{
	const brt_BatchRun *r = &bt->r;
	const size_t ny = bt->b->ny;
	char prefix[32];
	long long row;
	size_t oc;
	int i, rc;

	rc = brt_out_printf(o, "time");
	for (i = 0; rc == BRT_OK && i < r->ntrace; i++) {
		snprintf(prefix, sizeof prefix, "%zu:", r->trace[i]);
		for (oc = 0; rc == BRT_OK && oc < bt->nocol; oc++)
			rc = put_name(o, prefix, bt->ocol[oc].f, bt->ocol[oc].e);
	}
	if (rc == BRT_OK)
		rc = brt_out_endrow(o);
	for (row = 0; rc == BRT_OK && row < r->nrows; row++) {
		long long s = row == r->nrows - 1 ? r->nsteps : row * r->decimate;
		const double *v = r->trace_y + (size_t)row * (size_t)r->ntrace * ny;
		const double t = brt_batch_time(r, s);
		if (stoppable && brt_signal_caught())
			return BRT_ESIGNAL + brt_signal_caught();
		rc = brt_out_nums(o, &t, 1, 0);
		for (i = 0; rc == BRT_OK && i < r->ntrace; i++)
			for (oc = 0; rc == BRT_OK && oc < bt->nocol; oc++)
				rc = brt_out_nums(o, &v[(size_t)i * ny + bt->ocol[oc].j],
				                  1, 1);
		if (rc == BRT_OK)
			rc = brt_out_endrow(o);
	}
	return rc;
}

/* --stats: min, mean and max of each output column over the instances
 * (NaN in all three if any instance's value is NaN). */
static int
write_stats(const Batch *bt, Out *o)
{
	const brt_BatchRun *r = &bt->r;
	char a[128];
	size_t k, oc, w = 6;
	int nan, rc;

	for (oc = 0; oc < bt->nocol; oc++) {
		size_t l = strlen(colname(a, sizeof a, bt->ocol[oc].f,
		                          bt->ocol[oc].e));
		w = l > w ? l : w;
	}
	rc = brt_out_printf(o, "%-*s  %-24s  %-24s  %s", (int)w, "column",
	                    "min", "mean", "max");
	if (rc == BRT_OK)
		rc = brt_out_endrow(o);
	for (oc = 0; rc == BRT_OK && oc < bt->nocol; oc++) {
		const size_t j = bt->ocol[oc].j, ny = bt->b->ny;
		double mn = r->y[brt_batch_at(0, j, ny)], mx = mn, sum = 0;
		double comp = 0, mean;
		nan = 0;
		for (k = 0; k < r->n; k++) {
			const double v = r->y[brt_batch_at(k, j, ny)];
			/* Neumaier's compensated sum */
			const double t = sum + v;
			comp += fabs(sum) >= fabs(v) ? (sum - t) + v : (v - t) + sum;
			sum = t;
			mn = v < mn ? v : mn;
			mx = v > mx ? v : mx;
			nan |= isnan(v);
		}
		mean = (sum + comp) / (double)r->n;
		if (nan)
			mn = mx = mean = NAN;
		rc = brt_out_printf(o, "%-*s  %-24.17g  %-24.17g  %.17g", (int)w,
		                    colname(a, sizeof a, bt->ocol[oc].f,
		                            bt->ocol[oc].e), mn, mean, mx);
		if (rc == BRT_OK)
			rc = brt_out_endrow(o);
	}
	return rc;
}

static void
free_batch(Batch *bt)
{
	free(bt->p0);
	free(bt->pdef);
	free(bt->bo.sweep);
	free(bt->bo.random);
	free(bt->file.col);
	free(bt->file.v);
	free(bt->col);
	free(bt->vals);
	free(bt->ocol);
	free(bt->P);
	free(bt->ws);
	free(bt->r.x);
	free(bt->r.y);
	free(bt->r.trace_y);
	free(bt->r.stopped);
}

int
brt_batch_main(const brt_Batch *b, int argc, char **argv)
{
	const brt_Model *m;
	Batch bt;
	Check ck;
	Out out, tro, sto;
	size_t n = 0;
	double t0, secs = 0;
	char hb[32], err[512] = "", where[64], *done = NULL;
	int rc, rc2, gpu, used = 1, checking = 0, sig, traced = 0;
	size_t bad;

	if ((rc = check_batch(b)) != BRT_OK)
		return rc;
	brt_signals_install();
	m = b->model;
	memset(&bt, 0, sizeof bt);
	memset(&ck, 0, sizeof ck);
	memset(&out, 0, sizeof out);
	memset(&tro, 0, sizeof tro);
	memset(&sto, 0, sizeof sto);
	out.fd = tro.fd = sto.fd = -1;
	bt.b = b;
	bt.m = m;
	bt.bo.seed = 1;
	bt.bo.check_tol = 1e-9;
	if (!(bt.p0 = brt_alloc(m, m->sizeof_params))) {
		rc = BRT_EFAIL;
		goto out;
	}
	m->default_params(bt.p0);
	brt_options_default(&bt.o, m);
	if ((rc = parse(&bt, argc, argv)) != BRT_OK || bt.o.help)
		goto out;
	if (check_options(&bt)) {
		rc = BRT_EUSAGE;
		goto out;
	}
	if (m->ntofiles > 0) {
		/* N instances, N files each: not what a batch is for */
		brt_error(m, "ToFile '%s' writes a file of its own, which a batch "
		          "does not do", m->tofiles[0].field.block);
		brt_note(m, "run the single-process or MPI program for it, or "
		         "trace instances with --trace and --trace-out");
		rc = BRT_EUSAGE;
		goto out;
	}
	if (bt.bo.params
	 && (rc = read_params(m, bt.bo.params, &bt.file)) != BRT_OK)
		goto out;
	if ((rc = make_values(&bt, &n)) != BRT_OK
	 || (rc = make_outcols(&bt)) != BRT_OK)
		goto out;
	if (parse_trace(&bt, n)) {
		rc = BRT_EUSAGE;
		goto out;
	}

	/* the grid, as brt_simulate walks it (brt_parse_kind checked it) */
	brt_grid_init(&bt.g, bt.o.step, bt.o.stop);
	bt.r.method = bt.o.method;
	bt.r.h = bt.g.h;
	bt.r.stop = bt.g.stop;
	bt.r.nsteps = bt.g.n;
	bt.r.decimate = bt.o.decimate;
	bt.r.n = n;
	/* the rows brt_grid_row picks: every decimate-th step, and the last */
	bt.r.nrows = bt.g.n == 0 ? 1 : (bt.g.n - 1) / bt.o.decimate + 2;
	gpu = b->run_gpu && !bt.bo.cpu;
#ifndef _OPENMP
	if (bt.bo.threads > 1 && !gpu)
		brt_warning(m, "built without OpenMP: --threads %d runs on one "
		            "thread", bt.bo.threads);
#endif
	bt.nthreads = team(bt.bo.threads, n);
	if ((rc = allocate(&bt, n)) != BRT_OK)
		goto out;
	bad = n;
	bt.bad = &bad;
	if (!(bt.pdef = brt_default_params(m))) {
		rc = BRT_EFAIL;
		goto out;
	}
	setup(&bt);
	if (bad < n && (rc = bad_params(&bt, bad)) != BRT_OK)
		goto out;
	pad_block(&bt);
	if (gpu && bt.bo.check_given) {
		checking = 1;
		if ((rc = check_prepare(&bt, &ck, bt.bo.check < n ? bt.bo.check
		                                                 : n)) != BRT_OK)
			goto out;
	}

	/* open the files before the run, so that a bad path fails at once */
	if ((rc = brt_out_open(&out, m, "outputs", bt.o.out)) != BRT_OK)
		goto out;
	if (bt.bo.trace_out && (rc = brt_out_open(&tro, m, "trace",
	                                      bt.bo.trace_out)) != BRT_OK)
		goto close;
	if (bt.bo.stats_out && (rc = brt_out_open(&sto, m, "stats",
	                                      bt.bo.stats_out)) != BRT_OK)
		goto close;
	if (bt.bo.stats && !bt.bo.stats_out) {
		sto.m = m;
		sto.what = "stats";
		sto.path = "<stderr>";
		sto.fd = STDERR_FILENO;
	}
	if (!gpu && !(done = calloc((n + CHUNK - 1) / CHUNK, 1))) {
		brt_error(m, "out of memory");
		rc = BRT_EFAIL;
		goto close;
	}

	t0 = now();
	if (gpu) {
		if (b->run_gpu(&bt.r, err, sizeof err) != 0) {
			brt_error(m, "the GPU run failed: %s", err[0] ? err :
			          "no reason given");
			brt_note(m, "--cpu runs the instances on the CPU");
			rc = BRT_EFAIL;
			goto close;
		}
	} else
		used = run_cpu(b, &bt.r, bt.nthreads, done);
	secs = now() - t0;
	if ((sig = brt_signal_caught()) != 0) {
		/* what finished is kept: the outputs of those instances, the
		 * trace if every traced one finished; no statistics */
		size_t nf = done ? finished(&bt, done, &traced) : n;
		fprintf(stderr, "%s: interrupted: %zu of %zu instances finished; "
		        "the outputs list those%s\n", m->name, nf, n,
		        tro.fd < 0 ? "" : traced ? ", the trace is whole"
		        : ", the trace has its header only");
		rc = write_outputs(&bt, &out, done);
		if (rc == BRT_OK && tro.fd >= 0 && traced)
			rc = write_trace(&bt, &tro, 0);
		if (rc == BRT_OK)
			rc = BRT_ESIGNAL + sig;
		goto close;
	}
	if (checking) {
		run_cpu(b, &ck.r, team(bt.bo.threads, ck.r.n), NULL);
		if ((rc = check_compare(&bt, &ck)) != BRT_OK)
			goto close;
	}

	rc = write_outputs(&bt, &out, NULL);
	if (rc == BRT_OK && tro.fd >= 0)
		rc = write_trace(&bt, &tro, 1);
	if (rc == BRT_OK && sto.fd >= 0)
		rc = write_stats(&bt, &sto);
	if (rc >= BRT_ESIGNAL)
		fprintf(stderr, "%s: interrupted while writing the results: each "
		        "file ends at its last whole row\n", m->name);
close:
	rc2 = brt_out_close(&out);
	rc = rc == BRT_OK ? rc2 : rc;
	rc2 = brt_out_close(&tro);
	rc = rc == BRT_OK ? rc2 : rc;
	rc2 = brt_out_close(&sto);
	rc = rc == BRT_OK ? rc2 : rc;
	if (rc == BRT_OK && !bt.o.quiet) {
		if (gpu)
			snprintf(where, sizeof where, "the GPU");
		else
			snprintf(where, sizeof where, "%d CPU threads", used);
		fprintf(stderr, "%s: %zu instances, %lld steps of %s (%s) in "
		        "%.6f s: %.6g instance-steps/s on %s\n", m->name, n,
		        bt.r.nsteps, brt_fmtnum(hb, sizeof hb, bt.o.step),
		        brt_method_name(bt.o.method), secs, secs > 0 ?
		        (double)n * (double)bt.r.nsteps / secs : 0.0, where);
	}
out:
	if (checking)
		check_free(&ck);
	free(done);
	free_batch(&bt);
	return rc;
}
