/*
 * testutil.c - the unit tests' temporary files and stderr capture (see
 * testutil.h).
 */
#define _POSIX_C_SOURCE 200809L
#include <check.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "testutil.h"

char tmppath[64];
static FILE *capfile;
static int savedfd = -1;

void
setup(void)
{
	diag_nerr = 0;
	tmppath[0] = 0;
}

void
teardown(void)
{
	if (tmppath[0])
		unlink(tmppath);
	xfree_all();
}

const char *
writetmp(const char *text)
{
	int fd;
	FILE *f;

	strcpy(tmppath, "/tmp/blockc_unit_XXXXXX");
	fd = mkstemp(tmppath);
	ck_assert_int_ge(fd, 0);
	f = fdopen(fd, "w");
	ck_assert_ptr_nonnull(f);
	fputs(text, f);
	fclose(f);
	return tmppath;
}

Diagram *
readtmp(const char *text)
{
	Diagram *d = xml_read(writetmp(text));
	unlink(tmppath);
	return d;
}

void
capture(void)
{
	fflush(stderr);
	capfile = tmpfile();
	ck_assert_ptr_nonnull(capfile);
	savedfd = dup(2);
	dup2(fileno(capfile), 2);
}

char *
captured(void)
{
	long n;
	char *s;

	fflush(stderr);
	dup2(savedfd, 2);
	close(savedfd);
	fseek(capfile, 0, SEEK_END);
	n = ftell(capfile);
	rewind(capfile);
	s = xalloc((size_t)n + 1);
	if (n > 0)
		ck_assert_int_eq(fread(s, 1, (size_t)n, capfile), n);
	fclose(capfile);
	return s;
}
