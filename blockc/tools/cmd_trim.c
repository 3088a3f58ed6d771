/*
 * cmd_trim.c - blockc trim: a diagram's trimmed operating point.
 *
 *   blockc trim DIAGRAM.xml -o FILE.params [--spec FILE] [options]
 *
 * The trim specification (default: the diagram's path with .xml
 * replaced by .trim) says which tunable parameters are free and which
 * derivatives and outputs must take which values (runtime/trim.c has
 * the format, docs/trim-linearize.md the guide).  blockc builds the
 * model with the runtime's trim driver (driver.c), runs it on the
 * specification, shows its report (every unknown, every condition's
 * residual), and when every condition holds writes the parameter file
 * that `./model --params FILE` starts a run from.  When the trim fails
 * (a bad specification, no convergence) nothing is written.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "commands.h"

static void
usage(FILE *f)
{
	fputs("usage: blockc trim DIAGRAM.xml -o FILE.params [--spec FILE] "
	      "[options]\n"
	      "\n"
	      "Solves for the free tunable parameters of the trim specification\n"
	      "(Levenberg-Marquardt on the generated derivatives and outputs),\n"
	      "prints every unknown and every condition's residual, and writes\n"
	      "the trimmed values as a parameter file for the model's --params.\n"
	      "Exit status 0: trimmed; 1: errors in the diagram or the\n"
	      "specification, or no trim (nothing is written); 2: bad command\n"
	      "line or a build that failed.\n"
	      "\n"
	      "  -o FILE         the parameter file to write (required)\n"
	      "  --spec FILE     the trim specification (default: DIAGRAM with\n"
	      "                  .xml replaced by .trim)\n"
	      "  --params FILE   start from these parameter values (repeatable)\n"
	      "  --param N=V     and this one (repeatable, in order with --params)\n"
	      "  --input N=V     a root input's value (default 0)\n"
	      "  --time T        the time of the operating point (default 0, or\n"
	      "                  the specification's 'time')\n"
	      "  --cc CC         the C compiler, with any flags after it\n"
	      "  --keep DIR      build in DIR (must not exist) and keep it\n"
	      "\n"
	      "The file format and the solver: docs/trim-linearize.md.\n", f);
}

int
cmd_trim(int argc, char **argv)
{
	const char *diagram = NULL, *out = NULL, *spec = NULL, *cc = NULL;
	const char *keep = NULL, *res;
	char **dargv = xalloc(sizeof *dargv * (size_t)(argc + 8));
	int nd = 1, i, rc;
	Driver dv;
	Buf b = {0};

	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
			usage(stdout);
			return 0;
		} else if (strcmp(a, "-o") == 0 && i + 1 < argc)
			out = argv[++i];
		else if (strcmp(a, "--spec") == 0 && i + 1 < argc)
			spec = argv[++i];
		else if (strcmp(a, "--cc") == 0 && i + 1 < argc)
			cc = argv[++i];
		else if (strcmp(a, "--keep") == 0 && i + 1 < argc)
			keep = argv[++i];
		else if ((strcmp(a, "--params") == 0 || strcmp(a, "--param") == 0 ||
		          strcmp(a, "--input") == 0 || strcmp(a, "--time") == 0) &&
		         i + 1 < argc) {
			if (strcmp(a, "--params") == 0)
				protect_input(argv[i + 1], "parameter file");
			dargv[nd++] = argv[i];
			dargv[nd++] = argv[++i];
		} else if (a[0] == '-' && a[1]) {
			fprintf(stderr, "blockc trim: error: unknown or incomplete "
			        "option '%s'\n", a);
			usage(stderr);
			return EXIT_USAGE;
		} else if (diagram) {
			fprintf(stderr, "blockc trim: error: more than one diagram "
			        "given\n");
			return EXIT_USAGE;
		} else
			diagram = a;
	}
	if (!diagram || !out) {
		fprintf(stderr, "blockc trim: error: %s\n", !diagram ?
		        "no diagram given" : "-o FILE.params is required");
		usage(stderr);
		return EXIT_USAGE;
	}
	if (!spec) {
		size_t n = strlen(diagram);
		spec = n > 4 && strcmp(diagram + n - 4, ".xml") == 0
		       ? xprintf("%.*s.trim", (int)(n - 4), diagram)
		       : xprintf("%s.trim", diagram);
	}
	if (access(spec, R_OK) != 0) {
		fprintf(stderr, "blockc trim: error: cannot read the trim "
		        "specification '%s': %s (docs/trim-linearize.md has the "
		        "format)\n", spec, strerror(errno));
		return EXIT_USAGE;
	}
	protect_input(spec, "trim specification");
	if (same_file(out, diagram) || same_file(out, spec)) {
		fprintf(stderr, "blockc trim: error: -o '%s' is the %s\n", out,
		        same_file(out, diagram) ? "diagram" : "trim specification");
		return EXIT_USAGE;
	}
	if ((rc = driver_prepare(&dv, "blockc trim", diagram, cc, keep, "trim")))
		return driver_finish(&dv, rc);
	res = xprintf("%s/trim.params", dv.dir);
	dargv[nd++] = "--spec";
	dargv[nd++] = (char *)spec;
	dargv[nd++] = "--out";
	dargv[nd++] = (char *)res;
	dargv[nd] = NULL;
	rc = driver_run(&dv, dargv);
	if (rc == 0) {
		if (!driver_slurp(res, &b)) {
			fprintf(stderr, "blockc trim: error: the driver wrote no %s\n",
			        res);
			rc = EXIT_INTERNAL;
		} else if (!write_files_atomic(1, &out, &b))
			rc = EXIT_USAGE;
		else
			printf("blockc trim: wrote %s\n", out);
		free(b.s);
	} else
		rc = rc == 3 ? EXIT_INTERNAL : rc < 0 ? EXIT_USAGE : EXIT_USER;
	return driver_finish(&dv, rc);
}
