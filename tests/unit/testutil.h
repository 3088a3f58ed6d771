/*
 * testutil.h - what the compiler's unit tests share: a temporary
 * diagram file and the capture of stderr, where diagnostics go.
 *
 * The compiler keeps global state (diag_nerr, the arena): setup() and
 * teardown() reset it around each test.
 */
#ifndef TESTUTIL_H
#define TESTUTIL_H

#include "blockc.h"

extern char tmppath[64];   /* the last file writetmp() made, or "" */

void setup(void);
void teardown(void);
/* Writes text to a new temporary file; returns its path (tmppath). */
const char *writetmp(const char *text);
/* Reads text as a diagram file, written to a temporary file that is
 * removed again at once: the Diagram keeps only the file's name. */
Diagram *readtmp(const char *text);
/* Sends stderr to a temporary file until captured(). */
void capture(void);
/* Restores stderr and returns what was written to it (arena memory). */
char *captured(void);

#endif
