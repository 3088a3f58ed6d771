/*
 * args.c - the command line of a model executable: options, --param, and
 * the --help text.
 *
 *   ./model [--out F] [--format csv|mat] [--signals a,b]
 *           [--stop T] [--step H] [--solver S] [--decimate N]
 *           [--param name=value ...] [--params F] [--input F]
 *           [--interp linear|hold]
 *           [--rtol R] [--atol A] [--realtime [--stop-on-overrun]]
 *           [--check-finite] [--quiet] [--help]
 *
 * One table lists the options; the parser and the help text both read
 * it, so they cannot drift apart.  The one parser serves every kind of
 * executable: a batch (batch.c) or an MPI program (mpi.c) passes a
 * brt_Kind, a table of its own options and of the common ones it shows in
 * its own words or refuses, looked up before the common table.  Every bad
 * option is reported, not just the first (the caller exits 2 after the
 * lot).  --param writes straight into the caller's Params struct through
 * the descriptor's tunable fields; the derived fields are recomputed
 * once, after the last option.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "brt.h"

static const brt_Opt opts[BRT_NOPT] = {
	[BRT_O_OUT] = { "out", "FILE", BRT_O_OUT,
		"write the trace to FILE; '-' is standard output", NULL },
	[BRT_O_FORMAT] = { "format", "NAME", BRT_O_FORMAT,
		"csv|mat: the trace's format; mat is a MAT-file v5\n"
		"(MATLAB, Octave, SciPy's loadmat) of one variable\n"
		"per output (rows x width) and 'time', written at\n"
		"the end of the run; it needs --out FILE", NULL },
	[BRT_O_SIGNALS] = { "signals", "LIST", BRT_O_SIGNALS,
		"trace only the outputs LIST (a,b,...: the names of\n"
		"--help's list of outputs), in that order", NULL },
	[BRT_O_STOP] = { "stop", "T", BRT_O_STOP,
		"stop time in seconds, T >= 0", NULL },
	[BRT_O_STEP] = { "step", "H", BRT_O_STEP,
		"fixed step and output interval in seconds, H > 0", NULL },
	[BRT_O_SOLVER] = { "solver", "NAME", BRT_O_SOLVER,
		"euler|heun|bs3|rk4|dp5|cvode; also ode1 = euler,\n"
		"ode2 = heun, ode3 = bogacki-shampine = bs3, ode4 = rk4,\n"
		"ode5 = dormand-prince = dp5", NULL },
	[BRT_O_DECIMATE] = { "decimate", "N", BRT_O_DECIMATE,
		"write every N-th step (the first and the last always)", NULL },
	[BRT_O_PARAM] = { "param", "NAME=VALUE", BRT_O_PARAM,
		"set a tunable parameter (repeatable); VALUE is a\n"
		"number, or a vector [1 2 3] or [1,2,3] of its width", NULL },
	[BRT_O_PARAMS] = { "params", "FILE", BRT_O_PARAMS,
		"set tunable parameters from FILE, lines NAME = VALUE\n"
		"('#' a comment; blockc trim writes such files),\n"
		"in order with the --param options", NULL },
	[BRT_O_INPUT] = { "input", "FILE", BRT_O_INPUT,
		"input CSV: header 'time,<input columns>', then rows\n"
		"of finite numbers, times strictly increasing;\n"
		"absent inputs read 0, unknown columns are an error", NULL },
	[BRT_O_INTERP] = { "interp", "MODE", BRT_O_INTERP,
		"linear|hold: the inputs between rows", NULL },
	[BRT_O_RTOL] = { "rtol", "R", BRT_O_RTOL,
		"cvode relative tolerance, R > 0", NULL },
	[BRT_O_ATOL] = { "atol", "A", BRT_O_ATOL,
		"cvode absolute tolerance, A >= 0", NULL },
	[BRT_O_REALTIME] = { "realtime", NULL, BRT_O_REALTIME,
		"pace each step to the wall clock (not with cvode);\n"
		"a late step counts as an overrun and the next one\n"
		"starts at once, no step is skipped; the lateness of\n"
		"every step's start is summed up on stderr", NULL },
	[BRT_O_STOP_ON_OVERRUN] = { "stop-on-overrun", NULL,
		BRT_O_STOP_ON_OVERRUN,
		"with --realtime: stop at the first overrun, exit 1", NULL },
	[BRT_O_CHECK_FINITE] = { "check-finite", NULL, BRT_O_CHECK_FINITE,
		"stop at the first NaN or Inf in a state or an output\n"
		"(checked at every step), exit 1; the trace ends with\n"
		"the last finite row", NULL },
	[BRT_O_QUIET] = { "quiet", NULL, BRT_O_QUIET,
		"no summary on stderr (errors are still reported)", NULL },
	[BRT_O_HELP] = { "help", NULL, BRT_O_HELP, "show this help and exit",
		NULL },
};

static const struct {
	const char *name;
	int method;
} solvers[] = {
#define METHOD(name, method) { name, method },
	BRT_METHOD_NAMES(METHOD)
#undef METHOD
	{ "cvode", BRT_CVODE },
};

static const char *const method_names[BRT_NMETHODS + 1] = {
	"euler", "heun", "bs3", "rk4", "dp5", "cvode"
};

/* "rk4, dp5 and cvode": the methods m can run, into buf. */
static const char *
methods_list(const brt_Model *m, char *buf, size_t n)
{
	size_t len = 0;
	int i;

	buf[0] = 0;
	for (i = 0; i < BRT_NMETHODS; i++)
		if (!m->methods || m->methods & 1u << i)
			len += (size_t)snprintf(buf + len, len < n ? n - len : 0, "%s, ",
			                        method_names[i]);
	if (len < n)
		snprintf(buf + len, n - len, "cvode");
	return buf;
}

int
brt_method_parse(const char *name)
{
	size_t i;

	for (i = 0; i < sizeof solvers / sizeof solvers[0]; i++)
		if (strcmp(name, solvers[i].name) == 0)
			return solvers[i].method;
	return -1;
}

const char *
brt_method_name(int method)
{
	if (method < 0 || method > BRT_CVODE)
		return "?";
	return method_names[method];
}

void
brt_options_default(brt_Options *o, const brt_Model *m)
{
	memset(o, 0, sizeof *o);
	o->method = m->method;
	o->step = m->step_size;
	o->stop = m->stop_time;
	o->decimate = 1;
	o->interp = BRT_LINEAR;
	o->rtol = 1e-10;
	o->atol = 1e-12;
}

static const char *
skipblank(const char *s)
{
	while (*s == ' ' || *s == '\t')
		s++;
	return s;
}

/* If a number starts at *sp and ends before a blank, ',', ']' or the end,
 * sets *d, moves *sp past it and returns 1; otherwise returns 0. */
static int
scannum(const char **sp, double *d)
{
	char *end;
	const char *s = *sp;

	if (*s == '\0' || *s == ' ' || *s == '\t')
		return 0;
	errno = 0;
	*d = strtod(s, &end);
	if (end == s || isnan(*d) || (errno == ERANGE && isinf(*d)))
		return 0;
	if (*end != '\0' && *end != ' ' && *end != '\t' && *end != ','
	 && *end != ']')
		return 0;
	*sp = end;
	return 1;
}

int
brt_parse_value(const char *s, double *v, int cap)
{
	double d;
	int n = 0;

	s = skipblank(s);
	if (*s != '[') {
		if (!scannum(&s, &d) || *skipblank(s) != '\0')
			return -1;
		if (cap > 0)
			v[0] = d;
		return 1;
	}
	s = skipblank(s + 1);
	if (*s != ']') {
		for (;;) {
			if (!scannum(&s, &d))
				return -1;
			if (n < cap)
				v[n] = d;
			n++;
			s = skipblank(s);
			if (*s == ']')
				break;
			if (*s == ',')
				s = skipblank(s + 1);
		}
	}
	if (*skipblank(s + 1) != '\0')
		return -1;
	return n;
}

static void
list_tunables(const brt_Model *m)
{
	int i;

	if (m->ntunable == 0) {
		brt_note(m, "model '%s' has no tunable parameters", m->name);
		return;
	}
	fprintf(stderr, "%s: note: the tunable parameters are:", m->name);
	for (i = 0; i < m->ntunable; i++) {
		fprintf(stderr, "%s %s", i ? "," : "",
		        m->tunable_fields[i].name);
		if (m->tunable_fields[i].width > 1)
			fprintf(stderr, "[%d]", m->tunable_fields[i].width);
	}
	fputc('\n', stderr);
}

int
brt_set_param(const brt_Model *m, void *p, const char *assign)
{
	const char *eq = strchr(assign, '=');
	const brt_Field *f = NULL;
	size_t len;
	int i, n;

	if (!eq || eq == assign) {
		brt_error(m, "--param '%s': expected NAME=VALUE", assign);
		return BRT_EUSAGE;
	}
	len = (size_t)(eq - assign);
	for (i = 0; i < m->ntunable; i++)
		if (strncmp(m->tunable_fields[i].name, assign, len) == 0
		 && m->tunable_fields[i].name[len] == '\0')
			f = &m->tunable_fields[i];
	if (!f) {
		brt_error(m, "--param: no tunable parameter '%.*s'", (int)len,
		          assign);
		list_tunables(m);
		return BRT_EUSAGE;
	}
	n = brt_parse_value(eq + 1, NULL, 0);
	if (n < 0) {
		brt_error(m, "--param %s: '%s' is neither a number nor a vector "
		          "like [1 2 3]", f->name, eq + 1);
		return BRT_EUSAGE;
	}
	if (n != f->width) {
		if (f->width == 1)
			brt_error(m, "--param %s: expected one number, got %d",
			          f->name, n);
		else
			brt_error(m, "--param %s: expected %d values, got %d",
			          f->name, f->width, n);
		return BRT_EUSAGE;
	}
	brt_parse_value(eq + 1, BRT_AT(p, f->offset), n);
	return BRT_OK;
}

/* If val is a finite number (> 0 when `positive`, else >= 0), sets *d and
 * returns 1; otherwise reports and returns 0. */
static int
numberarg(const brt_Model *m, int opt, const char *val, double *d,
          int positive)
{
	double v;

	if (!brt_number(val, &v) || !isfinite(v)) {
		brt_error(m, "--%s: '%s' is not a number", opts[opt].name, val);
		return 0;
	}
	if (positive ? !(v > 0) : !(v >= 0)) {
		brt_error(m, "--%s: must be %s 0, not %s", opts[opt].name,
		          positive ? ">" : ">=", val);
		return 0;
	}
	*d = v;
	return 1;
}

/* Applies option opt with value val (NULL for flags).  Returns 1, or 0
 * after reporting. */
static int
apply(brt_Options *o, const brt_Model *m, void *p, int opt, const char *val)
{
	char *end;
	long long n;
	int method;

	switch (opt) {
	case BRT_O_OUT:
		o->out = val;
		return 1;
	case BRT_O_FORMAT:
		if (strcmp(val, "csv") == 0)
			o->format = BRT_CSV;
		else if (strcmp(val, "mat") == 0) {
#ifndef BRT_HAVE_MATIO
			brt_error(m, "--format mat: this runtime was built without "
			          "libmatio (Debian: libmatio-dev, then rebuild)");
			return 0;
#endif
			o->format = BRT_MAT;
		} else {
			brt_error(m, "--format: expected csv or mat, not '%s'", val);
			return 0;
		}
		return 1;
	case BRT_O_SIGNALS:
		o->signals = val;
		return 1;
	case BRT_O_STOP:
		return numberarg(m, opt, val, &o->stop, 0);
	case BRT_O_STEP:
		return numberarg(m, opt, val, &o->step, 1);
	case BRT_O_RTOL:
		return numberarg(m, opt, val, &o->rtol, 1);
	case BRT_O_ATOL:
		return numberarg(m, opt, val, &o->atol, 0);
	case BRT_O_SOLVER:
		method = brt_method_parse(val);
		if (method < 0) {
			brt_error(m, "--solver: unknown solver '%s'; expected "
			          "euler, heun, bs3, rk4, dp5 or cvode", val);
			return 0;
		}
		o->method = method;
		return 1;
	case BRT_O_DECIMATE:
		errno = 0;
		n = strtoll(val, &end, 10);
		if (*val < '0' || *val > '9' || *end || errno || n < 1) {
			brt_error(m, "--decimate: expected a whole number >= 1, "
			          "not '%s'", val);
			return 0;
		}
		o->decimate = n;
		return 1;
	case BRT_O_PARAM:
		return brt_set_param(m, p, val) == BRT_OK;
	case BRT_O_PARAMS:
		return brt_params_file(m, p, val) == BRT_OK;
	case BRT_O_INPUT:
		o->input = val;
		return 1;
	case BRT_O_INTERP:
		if (strcmp(val, "linear") == 0)
			o->interp = BRT_LINEAR;
		else if (strcmp(val, "hold") == 0)
			o->interp = BRT_HOLD;
		else {
			brt_error(m, "--interp: expected linear or hold, not '%s'",
			          val);
			return 0;
		}
		return 1;
	case BRT_O_REALTIME:
		o->realtime = 1;
		return 1;
	case BRT_O_STOP_ON_OVERRUN:
		o->stop_on_overrun = 1;
		return 1;
	case BRT_O_CHECK_FINITE:
		o->check_finite = 1;
		return 1;
	case BRT_O_QUIET:
		o->quiet = 1;
		return 1;
	}
	return 0;
}

/* The option named by the len characters at name: k's entry for it, else
 * the common one, or NULL for none. */
static const brt_Opt *
lookup(const brt_Kind *k, const char *name, size_t len)
{
	int i;

	for (i = 0; k && i < k->nopts; i++)
		if (strncmp(k->opts[i].name, name, len) == 0
		 && k->opts[i].name[len] == '\0')
			return &k->opts[i];
	for (i = 0; i < BRT_NOPT; i++)
		if (strncmp(opts[i].name, name, len) == 0 && opts[i].name[len] == '\0')
			return &opts[i];
	return NULL;
}

int
brt_parse_args(brt_Options *o, const brt_Model *m, void *p, int argc,
               char **argv)
{
	return brt_parse_kind(o, m, p, NULL, argc, argv);
}

int
brt_parse_kind(brt_Options *o, const brt_Model *m, void *p,
               const brt_Kind *k, int argc, char **argv)
{
	const brt_Opt *opt;
	brt_Grid g;
	int i, ok, nerr = 0;
	char buf[64];

	for (i = 1; i < argc; i++) {
		const char *a = argv[i], *val = NULL, *eq;
		size_t len;

		if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
			if (nerr)
				return BRT_EUSAGE;
			o->help = 1;
			return BRT_OK;
		}
		if (strncmp(a, "--", 2) != 0) {
			brt_error(m, "unexpected argument '%s'; try --help", a);
			nerr++;
			continue;
		}
		eq = strchr(a, '=');
		len = eq ? (size_t)(eq - a - 2) : strlen(a + 2);
		if (!(opt = lookup(k, a + 2, len))) {
			brt_error(m, "unknown option '%.*s'; try --help",
			          (int)len + 2, a);
			nerr++;
			continue;
		}
		if (opt->arg && eq)
			val = eq + 1;
		else if (opt->arg && i + 1 < argc)
			val = argv[++i];
		else if (opt->arg) {
			brt_error(m, "--%s: missing %s", opt->name, opt->arg);
			nerr++;
			continue;
		} else if (eq) {
			brt_error(m, "--%s takes no value", opt->name);
			nerr++;
			continue;
		}
		if (opt->refuse) {
			brt_error(m, "--%s%s", opt->name, opt->refuse);
			ok = 0;
		} else if (k && opt->id >= BRT_NOPT)
			ok = k->apply(k->ctx, m, opt, val);
		else
			ok = apply(o, m, p, opt->id, val);
		nerr += !ok;
	}
	if (m->fixed_step && o->step != m->step_size) {
		brt_error(m, "--step %g: the model's discrete rates are counted "
		          "in its steps of %g s, which a run must keep", o->step,
		          m->step_size);
		nerr++;
	}
	if (o->method != BRT_CVODE && m->methods &&
	    !(m->methods & 1u << o->method)) {
		brt_error(m, "--solver %s: not generated for this model (it has "
		          "%s); regenerate it with <solver solvers=\"%s\"> or "
		          "blockc --solvers %s", brt_method_name(o->method),
		          methods_list(m, buf, sizeof buf),
		          brt_method_name(o->method), brt_method_name(o->method));
		nerr++;
	}
	if (o->realtime && o->method == BRT_CVODE) {
		brt_error(m, "--realtime works with the fixed-step solvers, "
		          "not with cvode");
		nerr++;
	}
	if (o->stop_on_overrun && !o->realtime) {
		brt_error(m, "--stop-on-overrun needs --realtime");
		nerr++;
	}
	if (o->format == BRT_MAT && (!o->out || strcmp(o->out, "-") == 0)) {
		brt_error(m, "--format mat writes a file: give --out FILE");
		nerr++;
	}
	if (o->signals) {
		int *sel = brt_alloc(m, (size_t)m->noutputs * sizeof *sel);
		if (!sel)
			return BRT_EFAIL;
		nerr += brt_signals_select(m, o->signals, sel) < 0;
		free(sel);
	}
	if (!nerr && brt_grid_init(&g, o->step, o->stop) < 0) {
		brt_error(m, "--stop %g with --step %g makes more than 1e15 "
		          "steps", o->stop, o->step);
		nerr++;
	} else if (!nerr && g.n > BRT_MANY_STEPS)
		brt_warning(m, "--stop %g with --step %g makes %lld steps, more "
		            "than 1e9: this run will take long (SIGINT stops it "
		            "at a whole row)", o->stop, o->step, g.n);
	if (nerr)
		return BRT_EUSAGE;
	m->derive_params(p);
	{
		char buf[512];
		void *d = brt_default_params(m);
		const char *why;
		if (!d)
			return BRT_EFAIL;
		why = brt_check_params(m, p, d, buf, sizeof buf);
		free(d);
		if (why) {
			brt_error(m, "the parameter values given do not fit the "
			          "model: %s", why);
			return BRT_EUSAGE;
		}
	}
	return BRT_OK;
}

/* The default of option opt as help shows it, or NULL for none. */
static const char *
default_of(const brt_Options *o, int opt, char *buf, size_t n)
{
	switch (opt) {
	case BRT_O_OUT:
		return o->out ? o->out : "standard output";
	case BRT_O_FORMAT:
		return o->format == BRT_MAT ? "mat" : "csv";
	case BRT_O_SIGNALS:
		return o->signals ? o->signals : "every output";
	case BRT_O_STOP:
		return brt_fmtnum(buf, n, o->stop);
	case BRT_O_STEP:
		return brt_fmtnum(buf, n, o->step);
	case BRT_O_SOLVER:
		return brt_method_name(o->method);
	case BRT_O_DECIMATE:
		snprintf(buf, n, "%lld", o->decimate);
		return buf;
	case BRT_O_INPUT:
		return o->input ? o->input : "none, every input is 0";
	case BRT_O_INTERP:
		return o->interp == BRT_HOLD ? "hold" : "linear";
	case BRT_O_RTOL:
		return brt_fmtnum(buf, n, o->rtol);
	case BRT_O_ATOL:
		return brt_fmtnum(buf, n, o->atol);
	}
	return NULL;
}

void
brt_usage_options(FILE *f, const brt_Options *o, const brt_Kind *k)
{
	const brt_Opt *list = k ? k->opts : opts, *opt;
	int n = k ? k->nopts : BRT_NOPT;
	char buf[64], left[40];
	const char *s, *d;
	size_t col;

	for (opt = list; opt < list + n; opt++) {
		if (!opt->help)
			continue;
		snprintf(left, sizeof left, "--%s%s%s", opt->name,
		         opt->arg ? " " : "", opt->arg ? opt->arg : "");
		if (strlen(left) >= 20)
			fprintf(f, "  %s\n  %-20s", left, "");
		else
			fprintf(f, "  %-20s", left);
		col = 22;
		for (s = opt->help; *s; s++) {
			fputc(*s, f);
			col++;
			if (*s == '\n') {
				fprintf(f, "  %-20s", "");
				col = 22;
			}
		}
		d = k && k->default_of ? k->default_of(k->ctx, opt->id, buf,
		                                       sizeof buf) : NULL;
		if (!d && opt->id < BRT_NOPT)
			d = default_of(o, opt->id, buf, sizeof buf);
		if (d && col + strlen(d) + 12 <= 79)
			fprintf(f, " (default: %s)", d);
		else if (d)
			fprintf(f, "\n  %-20s(default: %s)", "", d);
		fputc('\n', f);
	}
}

/* Writes "  <heading>  a, b[1]..b[3], c\n" for the n fields of f. */
static void
usage_fields(FILE *f, const char *heading, const brt_Field *fl, int n)
{
	int i;

	fprintf(f, "%-26s", heading);
	if (n == 0)
		fputs(" none", f);
	for (i = 0; i < n; i++) {
		fprintf(f, "%s %s", i ? "," : "", fl[i].name);
		if (fl[i].width > 1)
			fprintf(f, "[1]..%s[%d]", fl[i].name, fl[i].width);
	}
	fputc('\n', f);
}

void
brt_usage(FILE *f, const brt_Model *m, const brt_Options *o, const void *p)
{
	char buf[64];
	int i, j;

	fprintf(f, "usage: %s [options]\n\n", m->name);
	fprintf(f, "Simulates model %s (hash %s) from t = 0 to the stop\n"
	        "time and writes its trace: CSV with a header 'time,<output\n"
	        "columns>' and one row per output time, each number the\n"
	        "shortest decimal that reads back to its double.\n"
	        "The stop time is cut into whole steps of H plus, if they fall\n"
	        "short, one shorter last step; cvode writes its rows on the\n"
	        "same grid.\n\n", m->name, m->hash ? m->hash : "?");
	fputs("options:\n", f);
	brt_usage_options(f, o, NULL);
	fputs("\nOptions take their value as the next argument or after '='"
	      " (--stop=2).\nInputs hold their first row's values before it and"
	      " their last row's\nafter it.  Fixed-step runs see each input as"
	      " its value at the step's\nstart plus the slope of its row segment"
	      " (0 with --interp hold).\n\n", f);
	fputs("tunable parameters (current values):\n", f);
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
	usage_fields(f, "inputs (--input columns):", m->input_fields,
	             m->ninputs);
	usage_fields(f, "outputs (trace columns):", m->output_fields,
	             m->noutputs);
	fputs("\nexit status: 0 done; 1 runtime failure (a trace or input file,"
	      " the\nsolver, --check-finite, --stop-on-overrun); 2 bad command"
	      " line;\n3 internal error (the model's descriptor); 130 and 143:"
	      " stopped by\nSIGINT and SIGTERM, the trace closed after its last"
	      " complete row.\nA full disk or a closed pipe (SIGPIPE is ignored)"
	      " is a write error, 1.\n", f);
}
