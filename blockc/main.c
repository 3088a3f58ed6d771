/*
 * main.c - the blockc driver.  The whole compiler is the list of passes
 * below; each stops the run if it reported an error, so nothing is written
 * unless every pass succeeded.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "blockc.h"
#include "tools/commands.h"

static const Backend *const backends[] = {&backend_c, &backend_mpi,
                                           &backend_batch, &backend_cuda};

/* Each command, and its exit status when standard output cannot be
 * written: the one it gives for a file it cannot write. */
static const struct {
	const char *name;
	int (*run)(int argc, char **argv);
	int outfail;
} commands[] = {
	{"test", cmd_test, EXIT_USAGE},
	{"diff-trace", cmd_diff_trace, EXIT_USAGE},
	{"fmt", cmd_fmt, EXIT_USER},
	{"graph", cmd_graph, EXIT_USER},
	{"trim", cmd_trim, EXIT_USER}, {"linearize", cmd_linearize, EXIT_USER},
	{"import-dml", cmd_import_dml, EXIT_USER},
};

static void
usage(FILE *f)
{
	fputs("usage: blockc [options] DIAGRAM.xml\n"
	      "       blockc test DIAGRAM.xml --golden GOLDEN.csv [options]\n"
	      "       blockc diff-trace TRACE.csv GOLDEN.csv [options]\n"
	      "       blockc fmt [--check | --stdout] DIAGRAM.xml...\n"
	      "       blockc graph DIAGRAM.xml [-o FILE.dot]\n"
	      "       blockc trim DIAGRAM.xml -o FILE.params [--spec FILE] [options]\n"
	      "       blockc linearize DIAGRAM.xml [-o DIR] [options]\n"
	      "       blockc import-dml MODEL.dml [-o DIAGRAM.xml]\n"
	      "\n"
	      "Compiles a block diagram into C: DIR/<model>.h and DIR/<model>.c,\n"
	      "and DIR/<model>_mpi.c, _batch.c or _cuda.cu for those targets.\n"
	      "\n"
	      "  -o DIR          write the files into DIR (default: .), made\n"
	      "                  with its parents if missing, as by mkdir -p\n"
	      "  --target NAME   backend: c (default, one process) or mpi (the\n"
	      "                  model split over MPI ranks by the diagram's\n"
	      "                  partition attributes; prints the cut report),\n"
	      "                  batch (many instances on CPU cores) or cuda\n"
	      "                  (many instances on a GPU, one thread each)\n"
	      "  --ranks N       with --target mpi: choose the partition over N\n"
	      "                  ranks from estimated costs instead\n"
	      "  --solvers LIST  generate these fixed-step methods too, beside\n"
	      "                  the diagram's (\"rk4,dp5\" or all; the\n"
	      "                  diagram's <solver solvers=...> adds to it)\n"
	      "  --split-blocks N  at most N blocks in a generated function\n"
	      "                  part (0: blockc's choice by size, the default;\n"
	      "                  -1: one function however large)\n"
	      "  --parts N       with --target c or mpi: write the parts of the\n"
	      "                  functions of a big model into N files of\n"
	      "                  their own, DIR/<model>_part1.c ... _partN.c,\n"
	      "                  beside <model>_private.h, to compile in\n"
	      "                  parallel (always N, some maybe empty)\n"
	      "  -q              no cut report on stderr\n"
	      "  -d PASS         print the program after PASS to stdout: read,\n"
	      "                  elab or sort (repeatable); with -d, files are\n"
	      "                  written only if -o is given too\n"
	      "  -h, --help      print this help\n"
	      "\n"
	      "Each command takes --help.\n"
	      "\n"
	      "Exit status: 0 success, 1 errors in the diagram, 2 bad command\n"
	      "line, 3 internal compiler error.\n", f);
}

/* The compiler: the command line, then the passes. */
static int
compile(int argc, char **argv)
{
	const char *path = NULL, *outdir = NULL;
	const Backend *be = &backend_c;
	EmitOptions eo = {0, 0, 0};
	int dread = 0, delab = 0, dsort = 0, i;
	unsigned methods = 0;
	int split = 0;
	Diagram *d;
	Model *m;
	Buf dump = {0};
	struct stat st;

	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
			usage(stdout);
			return 0;
		} else if (strcmp(a, "-o") == 0 && i + 1 < argc)
			outdir = argv[++i];
		else if (strcmp(a, "--target") == 0 && i + 1 < argc) {
			size_t k;
			const char *t = argv[++i];
			be = NULL;
			for (k = 0; k < sizeof backends / sizeof *backends; k++)
				if (strcmp(backends[k]->name, t) == 0)
					be = backends[k];
			if (!be) {
				fprintf(stderr, "blockc: error: unknown target '%s'\n", t);
				return EXIT_USAGE;
			}
		} else if (strcmp(a, "--ranks") == 0 && i + 1 < argc) {
			char *end;
			long n = strtol(argv[++i], &end, 10);
			if (end == argv[i] || *end || n < 1 || n > BLOCKC_MAX_RANKS) {
				fprintf(stderr, "blockc: error: --ranks takes a number of "
				        "ranks, 1 to %d, not '%s'\n", BLOCKC_MAX_RANKS,
				        argv[i]);
				return EXIT_USAGE;
			}
			eo.ranks = (int)n;
		} else if (strcmp(a, "--solvers") == 0 && i + 1 < argc) {
			const char *bad = methods_parse(argv[++i], &methods);
			if (bad) {
				fprintf(stderr, "blockc: error: --solvers: unknown solver "
				        "method '%s'; the methods are %s, or all\n", bad,
				        methods_known());
				return EXIT_USAGE;
			}
		} else if (strcmp(a, "--split-blocks") == 0 && i + 1 < argc) {
			char *end;
			long n = strtol(argv[++i], &end, 10);
			if (end == argv[i] || *end || n < -1 || n > 1000000000L) {
				fprintf(stderr, "blockc: error: --split-blocks takes a "
				        "number of blocks, or 0 (blockc's choice) or -1 "
				        "(never), not '%s'\n", argv[i]);
				return EXIT_USAGE;
			}
			split = (int)n;
		} else if (strcmp(a, "--parts") == 0 && i + 1 < argc) {
			char *end;
			long n = strtol(argv[++i], &end, 10);
			if (end == argv[i] || *end || n < 1 || n > 1000) {
				fprintf(stderr, "blockc: error: --parts takes a number of "
				        "files, 1 to 1000, not '%s'\n", argv[i]);
				return EXIT_USAGE;
			}
			eo.parts = (int)n;
		} else if (strcmp(a, "-q") == 0)
			eo.quiet = 1;
		else if (strcmp(a, "-d") == 0 && i + 1 < argc) {
			const char *p = argv[++i];
			if (strcmp(p, "read") == 0)
				dread = 1;
			else if (strcmp(p, "elab") == 0)
				delab = 1;
			else if (strcmp(p, "sort") == 0)
				dsort = 1;
			else {
				fprintf(stderr, "blockc: error: unknown pass '%s' for -d "
				        "(read, elab, sort)\n", p);
				return EXIT_USAGE;
			}
		} else if (a[0] == '-' && a[1]) {
			fprintf(stderr, "blockc: error: unknown or incomplete option "
			        "'%s'\n", a);
			usage(stderr);
			return EXIT_USAGE;
		} else if (path) {
			fprintf(stderr, "blockc: error: more than one diagram given\n");
			return EXIT_USAGE;
		} else
			path = a;
	}
	if (!path) {
		usage(stderr);
		return EXIT_USAGE;
	}
	if (eo.parts && be != &backend_c && be != &backend_mpi) {
		fprintf(stderr, "blockc: error: --parts needs --target c or mpi\n");
		return EXIT_USAGE;
	}
	if (eo.ranks && be != &backend_mpi) {
		fprintf(stderr, "blockc: error: --ranks needs --target mpi\n");
		return EXIT_USAGE;
	}
	if (!outdir && !(dread || delab || dsort))
		outdir = ".";
	if (outdir && stat(outdir, &st) == 0 && !S_ISDIR(st.st_mode)) {
		fprintf(stderr, "blockc: error: output '%s' is not a directory\n",
		        outdir);
		return EXIT_USAGE;
	}
	/* a missing one is made once the diagram has compiled */
	if (outdir && !make_dirs(outdir, 1))
		return EXIT_USAGE;

	protect_input(path, "diagram");   /* blockc m.h, for a model m */
	if (!(d = xml_read(path)))
		return EXIT_USER;
	if (dread)
		dump_diagram(&dump, d);
	if (!check_diagram(d) || !(m = elab_model(d)))
		goto out;
	m->methods |= methods;
	m->split = split;
	verify_model(m, 0);
	if (delab)
		dump_model(&dump, m);
	if (!sort_model(m) || !rates_model(m))
		goto out;
	lanes_model(m);
	verify_model(m, 1);
	if (dsort)
		dump_order(&dump, m);
	if (outdir) {
		if (!make_dirs(outdir, 0)) {
			free(dump.s);
			return EXIT_USAGE;
		}
		be->emit(m, outdir, &eo);
	}
out:
	if (dump.s)
		fputs(dump.s, stdout);
	free(dump.s);
	return diag_nerr ? EXIT_USER : 0;
}

/* Runs the command that argv[1] names, or the compiler.  Whatever it
 * printed must have reached standard output (a full disk, a closed
 * pipe's EPIPE when SIGPIPE is ignored): if not, that is an error. */
int
main(int argc, char **argv)
{
	int i, rc = -1, outfail = EXIT_USER;

	for (i = 0; argc > 1 && i < (int)(sizeof commands / sizeof *commands);
	     i++)
		if (strcmp(argv[1], commands[i].name) == 0) {
			rc = commands[i].run(argc - 1, argv + 1);
			outfail = commands[i].outfail;
			break;
		}
	if (rc < 0)
		rc = compile(argc, argv);
	if (!stdout_close() && rc < outfail)
		rc = outfail;
	xfree_all();
	return rc;
}
