/*
 * cmd_linearize.c - blockc linearize: the linear model about an
 * operating point.
 *
 *   blockc linearize DIAGRAM.xml [-o DIR] [--params FILE] [options]
 *
 * Builds the model with the runtime's linearisation driver (driver.c,
 * runtime/linearize.c), which prints A, B, C and D (central differences
 * of the generated derivatives and outputs functions) and each mode of
 * A: eigenvalue (LAPACK dgeev), damping ratio, natural frequency.  With
 * -o the matrices and modes are written as DIR/A.csv, B.csv, C.csv,
 * D.csv and modes.csv too, all five or none.  The operating point is the
 * diagram's values, or a parameter file such as blockc trim writes.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "commands.h"

static void
usage(FILE *f)
{
	fputs("usage: blockc linearize DIAGRAM.xml [-o DIR] [options]\n"
	      "\n"
	      "Prints the matrices A, B, C, D of the model linearised about an\n"
	      "operating point (states from the parameters, as a run starts),\n"
	      "and the eigenvalues of A with each mode's damping ratio and\n"
	      "natural frequency.  Exit status 0: done; 1: errors in the\n"
	      "diagram or parameter file, or derivatives that are not finite;\n"
	      "2: bad command line or a build that failed.\n"
	      "\n"
	      "  -o DIR          also write DIR/A.csv, B.csv, C.csv, D.csv and\n"
	      "                  modes.csv (DIR made if missing)\n"
	      "  --params FILE   the operating point's parameters (repeatable;\n"
	      "                  blockc trim's output)\n"
	      "  --param N=V     a parameter's value (repeatable, in order)\n"
	      "  --input N=V     a root input's value (default 0)\n"
	      "  --time T        the time of the operating point (default 0)\n"
	      "  --rel-step H    the relative difference step (default\n"
	      "                  cbrt(eps) = 6.06e-6): h = H max(|v|, 1)\n"
	      "  --cc CC         the C compiler, with any flags after it\n"
	      "  --keep DIR      build in DIR (must not exist) and keep it\n"
	      "\n"
	      "docs/trim-linearize.md describes the method and the files.\n", f);
}

int
cmd_linearize(int argc, char **argv)
{
	static const char *const names[] = {"A", "B", "C", "D", "modes"};
	const char *diagram = NULL, *out = NULL, *cc = NULL, *keep = NULL;
	char **dargv = xalloc(sizeof *dargv * (size_t)(argc + 8));
	int nd = 1, i, rc;
	Driver dv;
	struct stat st;

	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
			usage(stdout);
			return 0;
		} else if (strcmp(a, "-o") == 0 && i + 1 < argc)
			out = argv[++i];
		else if (strcmp(a, "--cc") == 0 && i + 1 < argc)
			cc = argv[++i];
		else if (strcmp(a, "--keep") == 0 && i + 1 < argc)
			keep = argv[++i];
		else if ((strcmp(a, "--params") == 0 || strcmp(a, "--param") == 0 ||
		          strcmp(a, "--input") == 0 || strcmp(a, "--time") == 0 ||
		          strcmp(a, "--rel-step") == 0) && i + 1 < argc) {
			if (strcmp(a, "--params") == 0)
				protect_input(argv[i + 1], "parameter file");
			dargv[nd++] = argv[i];
			dargv[nd++] = argv[++i];
		} else if (a[0] == '-' && a[1]) {
			fprintf(stderr, "blockc linearize: error: unknown or incomplete "
			        "option '%s'\n", a);
			usage(stderr);
			return EXIT_USAGE;
		} else if (diagram) {
			fprintf(stderr, "blockc linearize: error: more than one diagram "
			        "given\n");
			return EXIT_USAGE;
		} else
			diagram = a;
	}
	if (!diagram) {
		fprintf(stderr, "blockc linearize: error: no diagram given\n");
		usage(stderr);
		return EXIT_USAGE;
	}
	if (out && stat(out, &st) == 0 && !S_ISDIR(st.st_mode)) {
		fprintf(stderr, "blockc linearize: error: output '%s' is not a "
		        "directory\n", out);
		return EXIT_USAGE;
	}
	if (out && !make_dirs(out, 1))
		return EXIT_USAGE;
	if ((rc = driver_prepare(&dv, "blockc linearize", diagram, cc, keep,
	                         "linearize")))
		return driver_finish(&dv, rc);
	dargv[nd++] = "--dir";
	dargv[nd++] = (char *)dv.dir;
	dargv[nd] = NULL;
	rc = driver_run(&dv, dargv);
	if (rc == 0 && out) {
		const char *paths[5];
		Buf b[5];
		memset(b, 0, sizeof b);
		for (i = 0; i < 5; i++) {
			paths[i] = xprintf("%s/%s.csv", out, names[i]);
			if (!driver_slurp(xprintf("%s/%s.csv", dv.dir, names[i]), &b[i])) {
				fprintf(stderr, "blockc linearize: error: the driver wrote "
				        "no %s.csv\n", names[i]);
				rc = EXIT_INTERNAL;
			}
		}
		if (rc == 0 && (!make_dirs(out, 0) ||
		                !write_files_atomic(5, paths, b)))
			rc = EXIT_USAGE;
		else if (rc == 0)
			printf("blockc linearize: wrote %s/{A,B,C,D,modes}.csv\n", out);
		for (i = 0; i < 5; i++)
			free(b[i].s);
	} else if (rc != 0)
		rc = rc == 3 ? EXIT_INTERNAL : rc < 0 ? EXIT_USAGE : EXIT_USER;
	return driver_finish(&dv, rc);
}
