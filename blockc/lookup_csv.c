/*
 * lookup_csv.c - reads the table files of lookup blocks (the `file`
 * parameter, docs/diagram-format.md): plain comma-separated text, one
 * row per line, cells trimmed of blanks, no quoting.  Blank lines and
 * lines whose first non-blank character is '#' are left out, but every
 * row keeps its line number so that messages can point into the file.
 * What the rows mean is the block's business (blocks_lookup.c).
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "blockc.h"
#include "lookup.h"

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
	out->row = xrealloc_arr(out->row, (size_t)out->nrows,
	                        (size_t)out->nrows + 1, sizeof *out->row);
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

int
csv_read(const char *path, Csv *out)
{
	FILE *f = fopen(path, "rb");
	Buf text = {0};
	char chunk[4096];
	size_t got;
	const char *s;
	int line = 1;

	memset(out, 0, sizeof *out);
	out->path = path;
	if (!f)
		return 0;
	while ((got = fread(chunk, 1, sizeof chunk, f)) > 0) {
		buf_printf(&text, "%.*s", (int)got, chunk);
	}
	if (ferror(f)) {
		int err = errno;
		fclose(f);
		free(text.s);
		errno = err ? err : EIO;
		return 0;
	}
	fclose(f);
	for (s = text.s ? text.s : ""; *s; line++) {
		const char *nl = strchr(s, '\n');
		size_t n = nl ? (size_t)(nl - s) : strlen(s);
		size_t lead = strspn(s, " \t\r");
		if (lead < n && s[lead] != '#')
			addrow(out, line, s, n);
		s += n + (nl != NULL);
	}
	free(text.s);
	return 1;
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
