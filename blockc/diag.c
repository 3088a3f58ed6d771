/*
 * diag.c - diagnostics in GCC form.
 *
 *   diagrams/x.xml:42: error: input 2 of block 'pitch/sum' is not connected
 *   diagrams/x.xml:17: note: ...
 *
 * Passes report every error they find and count them in diag_nerr; main()
 * stops after a pass that reported any.  After 100 errors the compiler
 * stops at once (nothing has been written by then).  Internal errors look different on
 * purpose ("internal error", the compiler's own source position) and exit
 * with their own status, so a user can tell our bug from theirs.
 */
#include <stdio.h>
#include <stdlib.h>

#include "blockc.h"

int diag_nerr;

static void
report(Loc loc, const char *kind, const char *fmt, va_list ap)
{
	if (loc.file && loc.line > 0)
		fprintf(stderr, "%s:%d: %s: ", loc.file, loc.line, kind);
	else if (loc.file)
		fprintf(stderr, "%s: %s: ", loc.file, kind);
	else
		fprintf(stderr, "blockc: %s: ", kind);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
}

enum { MAX_ERRORS = 100 };

void
diag_error(Loc loc, const char *fmt, ...)
{
	va_list ap;
	if (diag_nerr == MAX_ERRORS) {
		fprintf(stderr, "blockc: error: too many errors (%d), stopping\n",
		        MAX_ERRORS);
		exit(EXIT_USER);
	}
	va_start(ap, fmt);
	report(loc, "error", fmt, ap);
	va_end(ap);
	diag_nerr++;
}

void
diag_warning(Loc loc, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report(loc, "warning", fmt, ap);
	va_end(ap);
}

void
diag_note(Loc loc, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	report(loc, "note", fmt, ap);
	va_end(ap);
}

void
diag_internal(const char *srcfile, int srcline, const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, "blockc: internal error (%s:%d): ", srcfile, srcline);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputs("\nplease report this as a bug in blockc\n", stderr);
	exit(EXIT_INTERNAL);
}
