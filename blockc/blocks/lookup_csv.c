/*
 * lookup_csv.c - reads the table files of lookup blocks (the `file`
 * parameter, docs/diagram-format.md): plain comma-separated text, one
 * row per line, cells trimmed of blanks, no quoting.  Blank lines and
 * lines whose first non-blank character is '#' are left out, but every
 * row keeps its line number so that messages can point into the file.
 * What the rows mean is the block's business (blocks_lookup.c).
 *
 * A table file is read under the diagram's own limits (read.c): only a
 * regular file (a FIFO or /dev/zero would block or never end; it is
 * opened without blocking, then checked), at most 64 MiB, at most 10^6
 * rows.  A UTF-8 byte-order mark before the first row is skipped (a
 * spreadsheet's "CSV UTF-8" export starts with one, and the first row
 * would otherwise not look like a number, so be taken for a header); a
 * NUL byte is refused at its line, as text that no editor shows.  Each
 * refusal is reported here, "FILE[:LINE]: error: ...", and errno set
 * for the caller's own message.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "../blockc.h"
#include "lookup.h"

enum {
	MAX_TABLE_BYTES = 64 << 20,   /* read.c's MAX_FILE_BYTES */
	MAX_TABLE_ROWS = 1000000      /* read.c's MAX_ELEMENTS */
};

static char *
trim(const char *s, size_t n)
{
	while (n && (*s == ' ' || *s == '\t'))
		s++, n--;
	while (n && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r'))
		n--;
	return xstrndup(s, n);
}

static void
addrow(Csv *out, int line, const char *s, size_t n)
{
	CsvRow *r;
	const char *end = s + n, *c;
	int k = 1;

	for (c = s; c < end; c++)
		k += *c == ',';
	r = &out->row[out->nrows++];
	r->line = line;
	r->ncells = k;
	r->cell = xalloc((size_t)k * sizeof *r->cell);
	for (k = 0; s <= end; k++) {
		const char *comma = memchr(s, ',', (size_t)(end - s));
		if (!comma)
			comma = end;
		r->cell[k] = trim(s, (size_t)(comma - s));
		s = comma + 1;
	}
}

/* Reads the whole regular file at path, at most MAX_TABLE_BYTES (a file
 * that grows while it is read is cut off there and refused).  Returns
 * the bytes (*len of them, then a NUL), or NULL after reporting, with
 * errno set. */
static char *
slurp(const char *path, size_t *len)
{
	Loc l = {path, 0};
	struct stat st;
	char *text;
	size_t n = 0, cap;
	ssize_t got;
	int fd, err;

	/* O_NONBLOCK: opening a FIFO must not wait for a writer */
	fd = open(path, O_RDONLY | O_NONBLOCK);
	if (fd < 0)
		return NULL;
	if (fstat(fd, &st) != 0) {
		err = errno;
		close(fd);
		errno = err;
		return NULL;
	}
	if (!S_ISREG(st.st_mode)) {
		diag_error(l, "not a regular file");
		close(fd);
		errno = S_ISDIR(st.st_mode) ? EISDIR : EINVAL;
		return NULL;
	}
	if (st.st_size > MAX_TABLE_BYTES)
		goto toobig;
	cap = (size_t)st.st_size + 1;
	text = malloc(cap + 1);
	for (;;) {
		if (!text) {
			close(fd);
			errno = ENOMEM;
			return NULL;
		}
		got = read(fd, text + n, cap - n);
		if (got < 0 && errno == EINTR)
			continue;
		if (got <= 0)
			break;
		n += (size_t)got;
		if (n > MAX_TABLE_BYTES) {
			free(text);
			goto toobig;
		}
		if (n == cap) {
			char *t;
			cap = cap * 2 > (size_t)MAX_TABLE_BYTES + 1
			      ? (size_t)MAX_TABLE_BYTES + 1 : cap * 2;
			t = realloc(text, cap + 1);
			if (!t)
				free(text);
			text = t;
		}
	}
	err = errno;
	close(fd);
	if (got < 0) {
		free(text);
		errno = err ? err : EIO;
		return NULL;
	}
	text[n] = '\0';
	*len = n;
	return text;
toobig:
	diag_error(l, "file is more than the limit of %d bytes",
	           MAX_TABLE_BYTES);
	close(fd);
	errno = EFBIG;
	return NULL;
}

/* Whether the line of n bytes at s is a row: not blank, not a comment. */
static int
isrow(const char *s, size_t n)
{
	size_t lead = 0;

	while (lead < n && (s[lead] == ' ' || s[lead] == '\t' || s[lead] == '\r'))
		lead++;
	return lead < n && s[lead] != '#';
}

int
csv_read(const char *path, Csv *out)
{
	Loc l = {path, 0};
	char *text;
	const char *s, *start, *end;
	size_t len;
	int line, nrows = 0, pass;

	memset(out, 0, sizeof *out);
	out->path = path;
	if (!(text = slurp(path, &len)))
		return 0;
	start = text;
	end = text + len;
	if (len >= 3 && memcmp(start, "\xEF\xBB\xBF", 3) == 0)
		start += 3;
	/* pass 0 checks and counts the rows, pass 1 stores them */
	for (pass = 0; pass < 2; pass++) {
		if (pass == 1)
			out->row = xalloc((size_t)(nrows ? nrows : 1)
			                  * sizeof *out->row);
		for (s = start, line = 1; s < end; line++) {
			const char *nl = memchr(s, '\n', (size_t)(end - s));
			size_t n = nl ? (size_t)(nl - s) : (size_t)(end - s);
			const char *nul = memchr(s, '\0', n);
			if (nul) {
				l.line = line;
				diag_error(l, "NUL byte in column %d: a table file "
				           "is text", (int)(nul - s) + 1);
				goto refuse;
			}
			if (isrow(s, n)) {
				if (pass == 1)
					addrow(out, line, s, n);
				else if (++nrows > MAX_TABLE_ROWS) {
					l.line = line;
					diag_error(l, "more than the limit of %d rows",
					           MAX_TABLE_ROWS);
					goto refuse;
				}
			}
			s += n + (nl != NULL);
		}
	}
	free(text);
	return 1;
refuse:
	free(text);
	errno = EINVAL;
	return 0;
}

int
csv_number(const char *s, double *v)
{
	char *end;
	if (!*s)
		return 0;
	errno = 0;
	*v = strtod(s, &end);
	return *end == 0;
}
