/*
 * commands.h - blockc's subcommands beside compiling: each takes the
 * arguments after its name (argv[0] is the name) and returns the exit
 * status.  main.c dispatches on argv[1].
 *
 *   test        cmd_test.c       generate, build, run, compare with a
 *                                golden trace (--update writes it)
 *   diff-trace  cmd_difftrace.c  compare two traces (tracediff.c)
 *   fmt         cmd_fmt.c        rewrite a diagram in canonical form
 *   graph       cmd_graph.c      the flattened diagram as Graphviz DOT
 *   trim        cmd_trim.c       solve for a trimmed operating point
 *   linearize   cmd_linearize.c  A, B, C, D and the modes about one
 *   import-dml  cmd_importdml.c  a DAVE-ML model as a blockc diagram
 */
#ifndef BLOCKC_COMMANDS_H
#define BLOCKC_COMMANDS_H

#include <stdio.h>

#include "../blockc.h"

int cmd_test(int argc, char **argv);
int cmd_diff_trace(int argc, char **argv);
int cmd_fmt(int argc, char **argv);
int cmd_graph(int argc, char **argv);
int cmd_trim(int argc, char **argv);
int cmd_linearize(int argc, char **argv);
int cmd_import_dml(int argc, char **argv);

/* ---- driver.c: a model built around a runtime driver (trim, linearize) -- */

typedef struct {
	const char *who;      /* "blockc trim": for messages */
	const char *dir;      /* the build directory */
	const char *exe;      /* the driver built there */
	const char *model;    /* the model's name */
	int keep;             /* 1: dir is --keep's, not removed */
} Driver;

/* Reads, checks and compiles `diagram`, writes its C and a main() that
 * calls brt_<entry>_main into a new temporary directory (or `keep`, which
 * must not exist), and builds it with cc (NULL: $CC, else the configured
 * compiler).  Returns 0, or the exit status after reporting. */
int driver_prepare(Driver *dv, const char *who, const char *diagram,
                   const char *cc, const char *keep, const char *entry);
/* Runs the driver with argv[1...] (argv[0] is set here, the list ends
 * with NULL), its output on this process's.  Returns its exit status, or
 * -1 if it did not run or a signal stopped it. */
int driver_run(Driver *dv, char **argv);
/* Removes the build directory (unless kept); after a caught signal ends
 * the process by it.  Returns rc. */
int driver_finish(Driver *dv, int rc);
/* Appends the whole of file path to b.  Returns 1, or 0 if it cannot be
 * read. */
int driver_slurp(const char *path, Buf *b);

/* ---- tracediff.c: comparing traces (diff-trace and test) -------------- */

/* A tolerance for the columns whose header is `name` (NULL: every column
 * not named by another). */
typedef struct {
	const char *name;
	double atol, rtol;
} ColumnTol;

typedef struct {
	ColumnTol *cols;      /* [0] is the default (name NULL) */
	int ncols;
	double shift;         /* time-shift tolerance, s: a value passes when
	                       * the golden one within +-shift of its time is
	                       * within tolerance (0: none) */
	int tube;             /* 1: tube comparison (envelope of the golden
	                       * trace widened by the tolerance over +-shift) */
	const char *plot;     /* write a picture of the failing columns here
	                       * (.svg), or NULL */
	int quiet;            /* 1: only the verdict line and divergences */
} TraceDiffOptions;

/* Compares trace `path` against `golden` (CSV with a header; '#' lines
 * are comments and provenance), matching columns by name and
 * interpolating the golden trace at the trace's times.  Writes the
 * report to out: per column the maximum error and its time, then the
 * first divergence (time, column, both values, tolerance).  Returns 0
 * when every column passes, 1 when one does not, 2 on unreadable input
 * (reported as "file:line: error: ..."). */
int tracediff_files(const char *path, const char *golden,
                    const TraceDiffOptions *o, FILE *out);

/* ---- cmd_fmt.c: the canonical form of a diagram ------------------------ */

/* Appends the canonical text of diagram file `path` to out (the text
 * `blockc fmt` writes).  Returns 1, or 0 after reporting an error. */
int diagram_canonical(const char *path, Buf *out);

#endif
