/*
 * brt.h - the blockc runtime: what turns a generated model into a program.
 *
 * A model's executable is one line, written by CMake from model_main.c.in:
 *
 *   int main(int argc, char **argv) { return brt_main(&m_model, argc, argv); }
 *
 * brt_main() is the command line.  Its pieces are exported so that tests
 * and benchmarks can drive a model without it:
 *
 *   brt_options_default, brt_parse_args   args.c      options, --param
 *   brt_input_read, brt_input_fill        input.c     input CSV, interpolation
 *   brt_trace_open, _row, _close          trace.c     CSV trace
 *   brt_grid_*, brt_simulate              simulate.c  fixed-step loop
 *   brt_check_finite, brt_step_done       simulate.c  faults that stop a run
 *   brt_stop_hit, brt_stop_note           simulate.c  StopSimulation blocks
 *   brt_display                           simulate.c  Display blocks
 *   brt_cvode                             cvode.c     CVODE reference run
 *   brt_pacer_*                           realtime.c  wall-clock pacing
 *   brt_main, brt_summary                 main.c      the whole program
 *   brt_signals_install, brt_error, ...   util.c      shared helpers
 *
 * Every function that can fail reports the failure itself on stderr, in
 * GCC form ("osc: error: ...", "in.csv:3: error: ..."; the prefix is the
 * model's name), and returns one of the exit statuses below, so a caller
 * only passes the status on.  Nothing here keeps mutable global state but
 * the flag a caught SIGINT or SIGTERM sets (util.c): a run is its
 * brt_Options, its structs, and the objects below.
 */
#ifndef BRT_H
#define BRT_H

#include <stdio.h>

#include "brt_model.h"

/* Exit statuses: success, runtime failure (I/O, input file, solver, a
 * non-finite value under --check-finite, an overrun under
 * --stop-on-overrun), bad command line, inconsistent model descriptor (a
 * bug in blockc); a run stopped by signal s returns BRT_ESIGNAL + s
 * (130 for SIGINT, 143 for SIGTERM), as a shell reports a killed child. */
enum { BRT_OK = 0, BRT_EFAIL = 1, BRT_EUSAGE = 2, BRT_EINTERNAL = 3,
       BRT_ESIGNAL = 128 };

/* brt_Options.method: the variable-step CVODE reference solver. */
#define BRT_CVODE BRT_NMETHODS

typedef enum { BRT_LINEAR, BRT_HOLD } brt_Interp;

/* brt_Options.format: the trace's.  BRT_MAT: a MAT-file, level 5 (mat.c;
 * only in a runtime built with libmatio, BRT_HAVE_MATIO). */
typedef enum { BRT_CSV, BRT_MAT } brt_Format;

typedef struct brt_Input brt_Input;   /* input.c */

typedef struct {
	const char *out;      /* trace file; NULL or "-": standard output */
	brt_Format format;    /* the trace's format */
	const char *signals;  /* "a,b": the outputs traced; NULL: all */
	const char *input;    /* input CSV; NULL: every input is 0 */
	int method;           /* brt_Method, or BRT_CVODE */
	double step;          /* fixed step = output interval, > 0 */
	double stop;          /* >= 0 */
	long long decimate;   /* write every decimate-th step, >= 1 */
	brt_Interp interp;    /* input between rows */
	double rtol, atol;    /* CVODE tolerances */
	int realtime;         /* pace steps to the wall clock */
	int stop_on_overrun;  /* with realtime: the first overrun fails */
	int check_finite;     /* a NaN or Inf in an output or state fails */
	int quiet;            /* no summary on stderr */
	int help;             /* --help was given; nothing else was checked */
	/* The ToFile blocks' traces, opened by the caller of brt_simulate
	 * (main.c), which writes their rows; NULL: none written. */
	struct brt_ToFiles *tofiles;
} brt_Options;

/* ---- args.c ------------------------------------------------------------- */

/* Fills o with the defaults: method, step and stop from the descriptor,
 * decimate 1, linear inputs, rtol 1e-10, atol 1e-12, trace to stdout. */
void brt_options_default(brt_Options *o, const brt_Model *m);

/* Parses argv[1..argc-1] into o and applies each --param to p, which the
 * caller filled with m->default_params; then calls m->derive_params(p).
 * Reports every bad option and returns BRT_EUSAGE, else BRT_OK.  On
 * --help it sets o->help and returns BRT_OK at once (unless an earlier
 * option was bad); the caller prints brt_usage(). */
int brt_parse_args(brt_Options *o, const brt_Model *m, void *p,
                   int argc, char **argv);

/* The common options, brt_parse_args's; an executable kind's own options
 * number from BRT_NOPT. */
enum {
	BRT_O_OUT, BRT_O_FORMAT, BRT_O_SIGNALS, BRT_O_STOP, BRT_O_STEP,
	BRT_O_SOLVER, BRT_O_DECIMATE,
	BRT_O_PARAM, BRT_O_PARAMS, BRT_O_INPUT, BRT_O_INTERP, BRT_O_RTOL, BRT_O_ATOL,
	BRT_O_REALTIME, BRT_O_STOP_ON_OVERRUN, BRT_O_CHECK_FINITE, BRT_O_QUIET,
	BRT_O_HELP, BRT_NOPT
};

/* One option: the kind's own (id >= BRT_NOPT), or a common one (id its
 * BRT_O_*) that the kind describes in its own words or refuses. */
typedef struct {
	const char *name;     /* without the "--" */
	const char *arg;      /* the value's name; NULL: a flag */
	int id;
	const char *help;     /* NULL: not in --help */
	const char *refuse;   /* non-NULL: the error "--<name><refuse>" */
} brt_Opt;

/* An executable kind's command line: its table, looked up before the
 * common options; apply(ctx, m, opt, val) takes one of its own options
 * (val NULL for a flag) and returns 1, or 0 after reporting; default_of(
 * ctx, id, buf, n) is the default --help shows for option id, or NULL for
 * the common option's (or none). */
typedef struct {
	const brt_Opt *opts;
	int nopts;
	int (*apply)(void *ctx, const brt_Model *m, const brt_Opt *opt,
	             const char *val);
	const char *(*default_of)(void *ctx, int id, char *buf, size_t n);
	void *ctx;
} brt_Kind;

/* brt_parse_args for kind k (NULL: the single process). */
int brt_parse_kind(brt_Options *o, const brt_Model *m, void *p,
                   const brt_Kind *k, int argc, char **argv);

/* Writes the --help lines of k's options that have a help text (k NULL:
 * the common options), each with its default from k or o. */
void brt_usage_options(FILE *f, const brt_Options *o, const brt_Kind *k);

/* Applies one "name=value" to p (derived fields are left stale).  Value
 * is a number or a bracketed vector "[1 2 3]" / "[1,2,3]" with exactly
 * the field's width.  Returns BRT_OK, or BRT_EUSAGE after reporting. */
int brt_set_param(const brt_Model *m, void *p, const char *assign);
/* Parses a parameter value as --param takes it (a number, or '[' numbers
 * separated by blanks or commas ']'): stores the first cap in v and
 * returns how many there are, or -1 if s is malformed. */
int brt_parse_value(const char *s, double *v, int cap);
/* Applies the parameter file at path to p (paramfile.c; derived fields
 * are left stale): lines 'NAME = VALUE' or 'NAME[i] = NUMBER', '#' to the
 * end of a line a comment, each tunable parameter at most once.  Returns
 * BRT_OK; BRT_EUSAGE after reporting every bad line as "path:line:
 * error: ..."; BRT_EFAIL when it cannot be read. */
int brt_params_file(const brt_Model *m, void *p, const char *path);
/* NULL if the derived parameters p meet what blockc checked on the
 * diagram's values (m->check_params) and keep every tunable parameter
 * and every coefficient in m->derived_fields finite where the model's
 * derived defaults dflt are; else what fails, in buf (n bytes, or a
 * static string when buf is NULL). */
const char *brt_check_params(const brt_Model *m, const void *p,
                             const void *dflt, char *buf, size_t n);
/* The model's default parameters, derived, for brt_check_params; NULL
 * (after a message) when out of memory.  The caller frees it. */
void *brt_default_params(const brt_Model *m);

/* The method a solver name or alias denotes (ode4, rk4, ...), BRT_CVODE
 * for "cvode", or -1 if the name is unknown. */
int brt_method_parse(const char *name);
const char *brt_method_name(int method);   /* "rk4", ..., "cvode" */

/* Writes the --help text, with the defaults of o and the values in p. */
void brt_usage(FILE *f, const brt_Model *m, const brt_Options *o,
               const void *p);

/* ---- simulate.c: the output grid and the fixed-step loop ---------------- */

/* The major times of a run: t_k = k*h for k < n, and t_n = stop.  n is
 * the number of whole steps in stop (floor(stop/h + 1e-9)), plus one
 * shorter last step when the whole steps end more than 1e-12*stop short
 * of stop. */
typedef struct {
	double h, stop;
	long long n;          /* steps; t_0 = 0 and t_n = stop */
} brt_Grid;

/* Fills g and returns 0; returns -1 if h <= 0, stop < 0, either is not
 * finite, or the run would take more than 1e15 steps. */
int brt_grid_init(brt_Grid *g, double h, double stop);
double brt_grid_time(const brt_Grid *g, long long k);
/* t_{k+1} - t_k: h itself for every whole step, the rest for the last. */
double brt_grid_step(const brt_Grid *g, long long k);
/* Whether major time k gets a trace row: every decimate-th, and the last. */
int brt_grid_row(const brt_Grid *g, long long k, long long decimate);

/* Where the rows of a run go.  x and y are the model's States and
 * Outputs structs at time t.  Returns BRT_OK, or a status that stops the
 * run (after reporting). */
typedef int (*brt_RowFn)(void *ctx, double t, const void *x, const void *y);

/* Wall-clock pacing statistics (realtime.c). */
typedef struct {
	long long start_ns;   /* CLOCK_MONOTONIC at t = 0 */
	long long steps;      /* deadlines met or missed */
	long long overruns;   /* steps that ended after their deadline */
	double min, max;      /* lateness of the next step's start, seconds */
	double last;          /* the last step's lateness */
	double mean, m2;      /* Welford's running mean and sum of squares */
} brt_Pacer;

typedef struct {
	long long steps;      /* major steps taken */
	long long rows;       /* rows handed to the brt_RowFn */
	brt_Pacer pace;       /* --realtime */
	long cv_steps;        /* CVODE internal steps, over all pieces */
	long cv_rhs;          /* right-hand side evaluations */
	long cv_reinits;      /* restarts at events and projections */
	long cv_roots;        /* zero crossings located and restarted at */
} brt_Stats;

/* Runs model m with parameters p (derived fields current) from t = 0 to
 * o->stop, with inputs from in (NULL: all 0), handing rows to row(ctx,...)
 * at the major times brt_grid_row picks.  o->method BRT_CVODE goes to
 * brt_cvode().  Allocates the model's structs once, before the loop.
 * Fills *st (may be NULL) and returns BRT_OK or the failing status. */
int brt_simulate(const brt_Model *m, const brt_Options *o, const void *p,
                 brt_Input *in, brt_RowFn row, void *ctx, brt_Stats *st);

/* --check-finite: if every state field of x and every output of y at
 * time t is finite, returns BRT_OK; otherwise reports the first that is
 * not ("state plant[2]", "output pos") with t and its value, and returns
 * BRT_EFAIL.  The run stops before handing on the row at t, so a trace
 * ends with its last finite row. */
int brt_check_finite(const brt_Model *m, double t, const void *x,
                     const void *y);

/* What the loops of brt_simulate and brt_cvode do once per major time
 * after the row at t: returns BRT_OK to go on, or, after reporting, the
 * status that ends the run: BRT_ESIGNAL + s once brt_signals_install's
 * handler has caught signal s. */
int brt_step_done(const brt_Model *m, double t);

/* StopSimulation (brt_Model.stop_fields): if an element of one of m's
 * stop fields in the outputs y is nonzero (NaN included), returns the
 * first such field's index + 1, else 0.  Every loop calls it after the
 * outputs of each major time; a hit there ends the run with that time's
 * row (written even off the --decimate grid) as the last. */
int brt_stop_hit(const brt_Model *m, const void *y);
/* The note of a stop by field `which` (brt_stop_hit's value) at t, on
 * stderr: "<model>: stopped by StopSimulation 'path' at t = ...". */
void brt_stop_note(const brt_Model *m, int which, double t);
/* The Display blocks' lines on stderr, "name = v1 v2 ...", each value
 * as brt_dtoa writes it, from the outputs y of the last major time (the
 * loops call it once, after a run that ended well). */
void brt_display(const brt_Model *m, const void *y);

/* ---- cvode.c ------------------------------------------------------------ */

/* brt_simulate() for o->method == BRT_CVODE: BDF with a dense Newton
 * solver at o->rtol, o->atol, stopping exactly at every major time, and
 * restarting at every discontinuity: m->events() and the input rows. */
int brt_cvode(const brt_Model *m, const brt_Options *o, const void *p,
              brt_Input *in, brt_RowFn row, void *ctx, brt_Stats *st);

/* ---- input.c ------------------------------------------------------------ */

struct brt_Input {
	const char *path;
	brt_Interp interp;
	int nu;               /* scalars per row: the model's inputs, flattened */
	long nrows;
	double *time;         /* [nrows], strictly increasing */
	double *value;        /* [nrows*nu], row-major; absent columns are 0 */
	long cur;             /* last row at or before the last lookup; a hint */
};

/* Reads the input CSV at path for model m.  Returns BRT_OK with *in
 * filled, or BRT_EFAIL after reporting every bad line (up to a limit) as
 * "path:line: error: ...": a header that does not start with 'time' or
 * names no input, bad field counts, values that are no finite numbers,
 * times that do not increase, no rows.  Absent inputs read 0. */
int brt_input_read(brt_Input *in, const brt_Model *m, const char *path,
                   brt_Interp interp);
void brt_input_free(brt_Input *in);

/* Sets the Inputs struct u for a step from t: t0 = t, every value to the
 * input at t, every rate to the slope of the row segment holding t when
 * `rates` is set and interpolation is linear, else 0.  in NULL: zeros. */
void brt_input_fill(brt_Input *in, const brt_Model *m, double t, int rates,
                    void *u);

/* A run of more steps than this is warned of (args.c): 10^15, the most
 * brt_grid_init takes, would run for weeks. */
#define BRT_MANY_STEPS 1000000000LL

/* ---- dtoa.c ------------------------------------------------------------- */

/* The most bytes brt_dtoa writes, its NUL included. */
enum { BRT_DTOA_SIZE = 32 };
/* Writes v into buf (BRT_DTOA_SIZE bytes) as the shortest decimal that
 * strtod reads back to the very same double, in %.17g's layout (an
 * exponent only below 1e-4 and from 1e17 on: 0.01, 1e-05, 1e+17),
 * "-0", "inf", "-inf", "nan", "-nan"; NUL-terminated.  Returns the
 * length.  Exact for every double (Schubfach; dtoa.c). */
int brt_dtoa(char *buf, double v);

/* ---- trace.c ------------------------------------------------------------ */

/* A file of CSV rows that always ends at a whole row (trace.c). */
typedef struct {
	const brt_Model *m;
	const char *what;     /* "trace", "outputs": for messages */
	const char *path;     /* the file, or "<stdout>" */
	int fd;
	int own;              /* 1: fd was opened here and is closed here */
	int regular;          /* a regular file: cut back on a failed write */
	int failed;           /* a write failed and was reported */
	int cut;              /* a failed file could not be cut back */
	char *buf;            /* rows not yet written, then the row begun */
	size_t len, whole, cap;   /* bytes in buf, of them whole rows, room */
	long long written;    /* bytes written */
	long long at_row;     /* of them, up to the end of the last whole row */
	long long rows;       /* rows ended */
	long long rows_out;   /* lines that reached the file */
	long long dropped;    /* rows dropped after a signal (reader stalled) */
} brt_Out;

/* Opens path (NULL or "-": stdout) for rows of `what`.  Returns BRT_OK,
 * or BRT_EFAIL after reporting. */
int brt_out_open(brt_Out *o, const brt_Model *m, const char *what,
                 const char *path);
/* Appends printf text to the row being built.  BRT_OK or BRT_EFAIL. */
int brt_out_printf(brt_Out *o, const char *fmt, ...)
#if defined(__GNUC__)
	__attribute__((format(printf, 2, 3)))
#endif
	;
/* Appends v[0..n-1] to the row being built as brt_dtoa writes them,
 * separated by commas, with one before the first too if `comma`.  BRT_OK
 * or BRT_EFAIL. */
int brt_out_nums(brt_Out *o, const double *v, int n, int comma);
/* Ends the row, writing whole rows when enough are buffered.  BRT_OK;
 * BRT_EFAIL after reporting (the file then ends at a whole row); or
 * BRT_ESIGNAL + s when caught signal s interrupted the write. */
int brt_out_endrow(brt_Out *o);
/* Writes the whole rows still buffered (after a signal, only what the
 * file takes without blocking), drops a row begun, closes.  BRT_EFAIL
 * if this or any earlier write failed, else BRT_OK. */
int brt_out_close(brt_Out *o);

typedef struct {
	const brt_Model *m;
	const char *path;     /* for messages: the file, or "<stdout>" */
	brt_Format format;
	int *sel, nsel;       /* the outputs traced: indices into output_fields */
	int ncols;            /* numbers per row: time and the outputs' */
	brt_Out out;          /* CSV: the file */
	void *mat;            /* BRT_MAT: the file (libmatio's mat_t) */
	double *buf;          /* BRT_MAT: the rows so far, ncols a row */
	long long cap;        /* BRT_MAT: rows buf holds */
	long long rows;
} brt_Trace;

/* If every name of list ("a,b": output names, as brt_Field.name) is an
 * output of m, named once, stores their indices in sel (room for
 * m->noutputs) in list order and returns how many; list NULL: every
 * output, in order.  Otherwise reports each bad name and returns -1. */
int brt_signals_select(const brt_Model *m, const char *list, int *sel);

/* Opens the trace of a run with options o (o->out NULL or "-": stdout;
 * o->format, o->signals) and writes a CSV's header; a MAT-file is made
 * now and written at brt_trace_close (room for the rows of o's grid is
 * taken now).  Returns BRT_OK, or BRT_EFAIL after reporting. */
int brt_trace_open(brt_Trace *tr, const brt_Model *m, const brt_Options *o);
/* Writes one row; a brt_RowFn with ctx a brt_Trace.  BRT_OK, BRT_EFAIL,
 * or BRT_ESIGNAL + s (see brt_out_endrow). */
int brt_trace_row(void *tr, double t, const void *x, const void *y);
/* Flushes and closes (a MAT-file: writes its variables); returns
 * BRT_EFAIL if this or any earlier write failed, else BRT_OK. */
int brt_trace_close(brt_Trace *tr);

/* mat.c (BRT_HAVE_MATIO): brt_mat_create makes the MAT-file at path and
 * returns it, or NULL after reporting; brt_mat_finish writes `time` and
 * the outputs sel[0..nsel-1] from the nrows rows at rows (ncols numbers a
 * row, time first, then the outputs' elements in sel's order) and closes
 * it: BRT_OK, or BRT_EFAIL after reporting. */
void *brt_mat_create(const brt_Model *m, const char *path);
int brt_mat_finish(void *mat, const brt_Model *m, const char *path,
                   const int *sel, int nsel, const double *rows,
                   long long nrows, int ncols);
/* Writes "time,name,v[1],v[2],...\n" for m's outputs.  Returns a negative
 * number on a write error, like fprintf. */
int brt_trace_header(FILE *f, const brt_Model *m);

/* ---- tofile.c ----------------------------------------------------------- */

/* The CSV traces of m's ToFile blocks. */
typedef struct brt_ToFiles {
	const brt_Model *m;
	brt_Model *fm;        /* [n]: m with the ToFile's field as its output */
	brt_Trace *tr;        /* [n] */
	int n;                /* opened */
} brt_ToFiles;

/* Opens (creates) the file of every ToFile block of m and writes its
 * header: BRT_OK (also for a model with none), or after reporting
 * BRT_EFAIL (a file that cannot be created: the others are closed) or
 * BRT_EUSAGE (two blocks, or a block and o->out, naming one file). */
int brt_tofiles_open(brt_ToFiles *tf, const brt_Model *m,
                     const brt_Options *o);
/* The rows of major step k at time t from the outputs y: each file's
 * whose decimation divides k, and every file's when `last`.  tf may be
 * NULL.  Returns BRT_OK or the failing status (as brt_trace_row). */
int brt_tofiles_row(brt_ToFiles *tf, long long k, int last, double t,
                    const void *y);
/* Closes every file: BRT_EFAIL if a write failed, else BRT_OK. */
int brt_tofiles_close(brt_ToFiles *tf);

/* ---- realtime.c --------------------------------------------------------- */

/* Resets pc and takes the current time as t = 0. */
void brt_pacer_start(brt_Pacer *pc);
/* Sleeps until start + t (an absolute deadline, so errors never add up),
 * or counts an overrun and returns at once if that time has passed.
 * Returns 1 for an overrun, else 0; a caught signal (brt_signal_caught)
 * cuts the sleep short. */
int brt_pacer_wait(brt_Pacer *pc, double t);
/* One line on f: steps, overruns, lateness min/mean/max/stddev in us. */
void brt_pacer_report(FILE *f, const brt_Model *m, const brt_Pacer *pc);

/* ---- main.c ------------------------------------------------------------- */

int brt_main(const brt_Model *m, int argc, char **argv);

/* The summary brt_main writes on stderr after a run: method, steps, stop
 * time, rows and where they went (dest, the trace's path), with `extra`
 * ("" for none) just before the line end; then the realtime statistics
 * when o->realtime is set.  The MPI driver adds its ranks in `extra`. */
void brt_summary(FILE *f, const brt_Model *m, const brt_Options *o,
                 const brt_Stats *st, const char *dest, const char *extra);

/* ---- util.c ------------------------------------------------------------- */

#if defined(__GNUC__)
#define BRT_PRINTF(a, b) __attribute__((format(printf, a, b)))
#else
#define BRT_PRINTF(a, b)
#endif

/* "<model>: error: <message>\n" on stderr; _warning and _note alike. */
void brt_error(const brt_Model *m, const char *fmt, ...) BRT_PRINTF(2, 3);
void brt_warning(const brt_Model *m, const char *fmt, ...) BRT_PRINTF(2, 3);
void brt_note(const brt_Model *m, const char *fmt, ...) BRT_PRINTF(2, 3);
/* "<file>:<line>: error: <message>\n" on stderr. */
void brt_error_at(const char *file, long line, const char *fmt, ...)
	BRT_PRINTF(3, 4);
void brt_warning_at(const char *file, long line, const char *fmt, ...)
	BRT_PRINTF(3, 4);

/* brt_main's signal handling, the runtime's one piece of global state:
 * brt_signals_install ignores SIGPIPE (so a write to a closed pipe fails
 * with EPIPE and is reported like any write error) and has SIGINT and
 * SIGTERM set a flag (unless they were ignored when the program started,
 * as in a background job), once: a second one kills.  brt_signal_caught
 * returns the caught signal's number, or 0. */
void brt_signals_install(void);
int brt_signal_caught(void);

/* If the whole of s (no blanks) is a number strtod accepts, sets *v and
 * returns 1; otherwise returns 0. */
int brt_number(const char *s, double *v);

/* CSV fields (input.c, batch.c): brt_csv_trim strips blanks and line
 * ends from both ends of s in place; brt_csv_split cuts line at its
 * commas into trimmed fields, stores the first cap in f and returns how
 * many there are. */
char *brt_csv_trim(char *s);
int brt_csv_split(char *line, char **f, int cap);

/* A CSV file read at run time (an --input, a --params), line by line:
 * a regular file or a FIFO (a stream a user asked for), nothing else
 * (/dev/zero would never end), at most BRT_CSV_MAXBYTES in all and
 * BRT_CSV_MAXLINE per line; a UTF-8 byte-order mark at the start is
 * skipped, a NUL byte refused at its line.  A caught signal interrupts
 * the open of a FIFO and a read that waits. */
enum { BRT_CSV_MAXLINE = 1 << 20 };
#define BRT_CSV_MAXBYTES (1L << 30)
#define BRT_CSV_MAXROWS 10000000L
typedef struct {
	const brt_Model *m;
	const char *what;     /* "input", "--params": for messages */
	const char *path;
	FILE *f;
	char *line;
	size_t cap;
	long lineno;          /* of the line last returned */
	long bytes;
	int eof;
	int rc;               /* BRT_OK, or how reading failed (reported) */
} brt_CsvFile;

/* Opens path.  Returns BRT_OK; BRT_EFAIL after reporting; BRT_ESIGNAL +
 * s when signal s interrupted the open. */
int brt_csv_open(brt_CsvFile *c, const brt_Model *m, const char *what,
                 const char *path);
/* Sets *line to the next line (without its '\n'; valid until the next
 * call) and returns 1; returns 0 at the end of the file or after a
 * failure, reported, with c->rc set. */
int brt_csv_next(brt_CsvFile *c, char **line);
void brt_csv_close(brt_CsvFile *c);

/* Writes v into buf (n >= 32) in the shortest %g form that reads back
 * as v, with whole numbers below 1e16 in full (20, not 2e+01), for
 * messages and help; returns buf.  Traces use brt_dtoa. */
const char *brt_fmtnum(char *buf, size_t n, double v);

/* Checks that m's fields lie inside their structs, that inputs have rate
 * fields and that the state widths add up to nx.  Returns BRT_OK, or
 * BRT_EINTERNAL after reporting an internal error. */
int brt_check_model(const brt_Model *m);

/* calloc(1, n) that never returns NULL for n == 0; NULL when out of
 * memory, after reporting. */
void *brt_alloc(const brt_Model *m, size_t n);

/* The double at byte offset off of struct s. */
#define BRT_AT(s, off) ((double *)((char *)(s) + (off)))
#define BRT_CAT(s, off) ((const double *)((const char *)(s) + (off)))

#endif
