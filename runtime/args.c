/*
 * args.c - the command line of a model executable: options, --param, and
 * the --help text.
 *
 *   ./model [--out F] [--stop T] [--step H] [--solver S] [--decimate N]
 *           [--param name=value ...] [--input F] [--interp linear|hold]
 *           [--rtol R] [--atol A] [--realtime [--stop-on-overrun]]
 *           [--check-finite] [--quiet] [--help]
 *
 * One table lists the options; the parser and the help text both read
 * it, so they cannot drift apart.  Every bad option is reported, not just
 * the first (the caller exits 2 after the lot).  --param writes straight
 * into the caller's Params struct through the descriptor's tunable
 * fields; the derived fields are recomputed once, after the last option.
 */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "brt.h"

enum {
	O_OUT, O_STOP, O_STEP, O_SOLVER, O_DECIMATE, O_PARAM, O_INPUT,
	O_INTERP, O_RTOL, O_ATOL, O_REALTIME, O_STOP_ON_OVERRUN,
	O_CHECK_FINITE, O_QUIET, O_HELP, NOPT
};

static const struct {
	const char *name;
	const char *arg;      /* NULL: a flag */
	const char *help;
} opts[NOPT] = {
	[O_OUT] = { "out", "FILE",
		"write the trace to FILE; '-' is standard output" },
	[O_STOP] = { "stop", "T", "stop time in seconds, T >= 0" },
	[O_STEP] = { "step", "H",
		"fixed step and output interval in seconds, H > 0" },
	[O_SOLVER] = { "solver", "NAME",
		"euler|heun|bs3|rk4|dp5|cvode; also ode1 = euler,\n"
		"ode2 = heun, ode3 = bogacki-shampine = bs3, ode4 = rk4,\n"
		"ode5 = dormand-prince = dp5" },
	[O_DECIMATE] = { "decimate", "N",
		"write every N-th step (the first and the last always)" },
	[O_PARAM] = { "param", "NAME=VALUE",
		"set a tunable parameter (repeatable); VALUE is a\n"
		"number, or a vector [1 2 3] or [1,2,3] of its width" },
	[O_INPUT] = { "input", "FILE",
		"input CSV: header 'time,<input columns>', then rows\n"
		"of finite numbers, times strictly increasing;\n"
		"absent inputs read 0, unknown columns are an error" },
	[O_INTERP] = { "interp", "MODE", "linear|hold: the inputs between rows" },
	[O_RTOL] = { "rtol", "R", "cvode relative tolerance, R > 0" },
	[O_ATOL] = { "atol", "A", "cvode absolute tolerance, A >= 0" },
	[O_REALTIME] = { "realtime", NULL,
		"pace each step to the wall clock (not with cvode);\n"
		"a late step counts as an overrun and the next one\n"
		"starts at once, no step is skipped; the lateness of\n"
		"every step's start is summed up on stderr" },
	[O_STOP_ON_OVERRUN] = { "stop-on-overrun", NULL,
		"with --realtime: stop at the first overrun, exit 1" },
	[O_CHECK_FINITE] = { "check-finite", NULL,
		"stop at the first NaN or Inf in a state or an output\n"
		"(checked at every step), exit 1; the trace ends with\n"
		"the last finite row" },
	[O_QUIET] = { "quiet", NULL,
		"no summary on stderr (errors are still reported)" },
	[O_HELP] = { "help", NULL, "show this help and exit" },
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

/* Parses a parameter value: a number, or '[' numbers separated by blanks
 * or by a comma ']'.  Stores the first cap numbers in v and returns how
 * many there are; returns -1 if s is malformed. */
static int
parsevalue(const char *s, double *v, int cap)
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
	n = parsevalue(eq + 1, NULL, 0);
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
	parsevalue(eq + 1, BRT_AT(p, f->offset), n);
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
	case O_OUT:
		o->out = val;
		return 1;
	case O_STOP:
		return numberarg(m, opt, val, &o->stop, 0);
	case O_STEP:
		return numberarg(m, opt, val, &o->step, 1);
	case O_RTOL:
		return numberarg(m, opt, val, &o->rtol, 1);
	case O_ATOL:
		return numberarg(m, opt, val, &o->atol, 0);
	case O_SOLVER:
		method = brt_method_parse(val);
		if (method < 0) {
			brt_error(m, "--solver: unknown solver '%s'; expected "
			          "euler, heun, bs3, rk4, dp5 or cvode", val);
			return 0;
		}
		o->method = method;
		return 1;
	case O_DECIMATE:
		errno = 0;
		n = strtoll(val, &end, 10);
		if (*val < '0' || *val > '9' || *end || errno || n < 1) {
			brt_error(m, "--decimate: expected a whole number >= 1, "
			          "not '%s'", val);
			return 0;
		}
		o->decimate = n;
		return 1;
	case O_PARAM:
		return brt_set_param(m, p, val) == BRT_OK;
	case O_INPUT:
		o->input = val;
		return 1;
	case O_INTERP:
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
	case O_REALTIME:
		o->realtime = 1;
		return 1;
	case O_STOP_ON_OVERRUN:
		o->stop_on_overrun = 1;
		return 1;
	case O_CHECK_FINITE:
		o->check_finite = 1;
		return 1;
	case O_QUIET:
		o->quiet = 1;
		return 1;
	}
	return 0;
}

int
brt_parse_args(brt_Options *o, const brt_Model *m, void *p, int argc,
               char **argv)
{
	brt_Grid g;
	int i, opt, nerr = 0;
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
		for (opt = 0; opt < NOPT; opt++)
			if (strncmp(opts[opt].name, a + 2, len) == 0
			 && opts[opt].name[len] == '\0')
				break;
		if (opt == NOPT) {
			brt_error(m, "unknown option '%.*s'; try --help",
			          (int)len + 2, a);
			nerr++;
			continue;
		}
		if (opts[opt].arg && eq)
			val = eq + 1;
		else if (opts[opt].arg && i + 1 < argc)
			val = argv[++i];
		else if (opts[opt].arg) {
			brt_error(m, "--%s: missing %s", opts[opt].name,
			          opts[opt].arg);
			nerr++;
			continue;
		} else if (eq) {
			brt_error(m, "--%s takes no value", opts[opt].name);
			nerr++;
			continue;
		}
		if (!apply(o, m, p, opt, val))
			nerr++;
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
	if (!nerr && brt_grid_init(&g, o->step, o->stop) < 0) {
		brt_error(m, "--stop %g with --step %g makes more than 1e15 "
		          "steps", o->stop, o->step);
		nerr++;
	}
	if (nerr)
		return BRT_EUSAGE;
	m->derive_params(p);
	return BRT_OK;
}

/* The default of option opt as help shows it, or NULL for none. */
static const char *
default_of(const brt_Options *o, int opt, char *buf, size_t n)
{
	switch (opt) {
	case O_OUT:
		return o->out ? o->out : "standard output";
	case O_STOP:
		return brt_fmtnum(buf, n, o->stop);
	case O_STEP:
		return brt_fmtnum(buf, n, o->step);
	case O_SOLVER:
		return brt_method_name(o->method);
	case O_DECIMATE:
		snprintf(buf, n, "%lld", o->decimate);
		return buf;
	case O_INPUT:
		return o->input ? o->input : "none, every input is 0";
	case O_INTERP:
		return o->interp == BRT_HOLD ? "hold" : "linear";
	case O_RTOL:
		return brt_fmtnum(buf, n, o->rtol);
	case O_ATOL:
		return brt_fmtnum(buf, n, o->atol);
	}
	return NULL;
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
	char buf[64], left[40];
	const char *s, *d;
	size_t col;
	int opt, i, j;

	fprintf(f, "usage: %s [options]\n\n", m->name);
	fprintf(f, "Simulates model %s (hash %s) from t = 0 to the stop\n"
	        "time and writes its trace: CSV with a header 'time,<output\n"
	        "columns>' and one row per output time, numbers in %%.17g.\n"
	        "The stop time is cut into whole steps of H plus, if they fall\n"
	        "short, one shorter last step; cvode writes its rows on the\n"
	        "same grid.\n\n", m->name, m->hash ? m->hash : "?");
	fputs("options:\n", f);
	for (opt = 0; opt < NOPT; opt++) {
		snprintf(left, sizeof left, "--%s%s%s", opts[opt].name,
		         opts[opt].arg ? " " : "",
		         opts[opt].arg ? opts[opt].arg : "");
		fprintf(f, "  %-20s", left);
		col = 22;
		for (s = opts[opt].help; *s; s++) {
			fputc(*s, f);
			col++;
			if (*s == '\n') {
				fprintf(f, "  %-20s", "");
				col = 22;
			}
		}
		d = default_of(o, opt, buf, sizeof buf);
		if (d && col + strlen(d) + 12 <= 79)
			fprintf(f, " (default: %s)", d);
		else if (d)
			fprintf(f, "\n  %-20s(default: %s)", "", d);
		fputc('\n', f);
	}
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
