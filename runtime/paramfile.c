/*
 * paramfile.c - a file of tunable parameter values, for --params FILE of
 * the single-process executable (and of blockc trim and linearize, whose
 * drivers read the command line the same way).
 *
 *   # a comment, to the end of the line
 *   k = 4
 *   den = [1 1.1338 62.7975 28.6585 4.09291]
 *   euler[2] = 0.0523
 *
 * Each line sets one tunable parameter (the whole of it, as --param
 * NAME=VALUE does) or one element of a vector or matrix (1-based over
 * its flattened, row-major value, as a batch's parameter columns name
 * them).  blockc trim writes the trimmed values in this form, every
 * number in %.17g so that it reads back to the very double.  The file is
 * read with the limits of any CSV the runtime reads (brt_CsvFile: a
 * regular file or a FIFO, 1 MiB a line, no NUL bytes).  A parameter set
 * twice is an error, not "the last one wins": a file is meant to be
 * reviewed, and two lines for one value are a mistake in it.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "brt.h"

enum { MAXERR = 20 };

/* The tunable field whose name is the len characters at s, or NULL. */
static const brt_Field *
field(const brt_Model *m, const char *s, size_t len)
{
	int i;

	for (i = 0; i < m->ntunable; i++)
		if (strncmp(m->tunable_fields[i].name, s, len) == 0
		 && m->tunable_fields[i].name[len] == '\0')
			return &m->tunable_fields[i];
	return NULL;
}

int
brt_params_file(const brt_Model *m, void *p, const char *path)
{
	brt_CsvFile f;
	char *line, *eq, *name, *val, *br, *end;
	long *seen;   /* per tunable element: the line that set it, or 0 */
	int *base, ntot = 0, i, nerr = 0, rc;
	const brt_Field *fl;

	if ((rc = brt_csv_open(&f, m, "--params", path)) != BRT_OK)
		return rc;
	base = malloc(((size_t)m->ntunable + 1) * sizeof *base);
	for (i = 0; base && i < m->ntunable; i++) {
		base[i] = ntot;
		ntot += m->tunable_fields[i].width;
	}
	seen = calloc((size_t)ntot + 1, sizeof *seen);
	if (!base || !seen) {
		brt_error(m, "out of memory reading '%s'", path);
		free(base);
		free(seen);
		brt_csv_close(&f);
		return BRT_EFAIL;
	}
	while (nerr < MAXERR && brt_csv_next(&f, &line)) {
		long ln = f.lineno;
		int e0, n, el = -1;
		double v;
		if ((end = strchr(line, '#')) != NULL)
			*end = '\0';
		if (*(line = brt_csv_trim(line)) == '\0')
			continue;
		if (!(eq = strchr(line, '='))) {
			brt_error_at(path, ln, "expected NAME = VALUE");
			nerr++;
			continue;
		}
		*eq = '\0';
		name = brt_csv_trim(line);
		val = brt_csv_trim(eq + 1);
		if ((br = strchr(name, '[')) != NULL) {
			long k = strtol(br + 1, &end, 10);
			if (end == br + 1 || strcmp(end, "]") != 0 || k < 1
			 || k > 1000000000L) {
				brt_error_at(path, ln, "'%s': an element is NAME[i], i "
				             "from 1", name);
				nerr++;
				continue;
			}
			el = (int)k - 1;
			*br = '\0';
		}
		if (!(fl = field(m, name, strlen(name)))) {
			brt_error_at(path, ln, "no tunable parameter '%s'", name);
			nerr++;
			continue;
		}
		if (el >= fl->width) {
			brt_error_at(path, ln, "'%s' has %d element%s, not %d", name,
			             fl->width, fl->width == 1 ? "" : "s", el + 1);
			nerr++;
			continue;
		}
		e0 = base[fl - m->tunable_fields];
		for (i = el < 0 ? 0 : el; i < (el < 0 ? fl->width : el + 1); i++)
			if (seen[e0 + i]) {
				brt_error_at(path, ln, "'%s' was set already, on line %ld",
				             name, seen[e0 + i]);
				nerr++;
				break;
			}
		if (i < (el < 0 ? fl->width : el + 1))
			continue;
		if (el >= 0) {
			if (!brt_number(val, &v) || isnan(v)) {
				brt_error_at(path, ln, "the value of %s[%d] is not a "
				             "number", name, el + 1);
				nerr++;
				continue;
			}
			BRT_AT(p, fl->offset)[el] = v;
			seen[e0 + el] = ln;
			continue;
		}
		n = brt_parse_value(val, NULL, 0);
		if (n < 0) {
			brt_error_at(path, ln, "the value of %s is neither a number "
			             "nor a vector like [1 2 3]", name);
			nerr++;
			continue;
		}
		if (n != fl->width) {
			brt_error_at(path, ln, "%s takes %d value%s, not %d", name,
			             fl->width, fl->width == 1 ? "" : "s", n);
			nerr++;
			continue;
		}
		brt_parse_value(val, BRT_AT(p, fl->offset), n);
		for (i = 0; i < fl->width; i++)
			seen[e0 + i] = ln;
	}
	rc = f.rc != BRT_OK ? f.rc : nerr ? BRT_EUSAGE : BRT_OK;
	brt_csv_close(&f);
	free(base);
	free(seen);
	return rc;
}
