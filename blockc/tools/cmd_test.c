/*
 * cmd_test.c - blockc test: a golden-trace test in one command.
 *
 *   blockc test DIAGRAM.xml --golden GOLDEN.csv [options] [-- RUN OPTIONS]
 *
 * In a temporary directory it generates the model's C (the backend that
 * --target names), builds it against the blockc runtime with the C
 * compiler, runs it, and compares its trace with the golden one
 * (tracediff.c); --update writes the golden file instead.  A golden file
 * starts with '#' lines of provenance: the hash of the diagram's
 * canonical form (blockc fmt), the solver and step, the run's options,
 * blockc's version.  When the diagram has changed since the golden trace
 * was made, the test says so before it compares.
 *
 * Where the runtime lives: an installed blockc finds it beside itself
 * (<prefix>/bin/blockc, <prefix>/include/blockc, <prefix>/lib); a blockc
 * in its build tree uses the paths CMake compiled in (BLOCKC_BUILD_*).
 * The compiler is --cc, else $CC, else the one CMake found, else cc,
 * split into words at blanks (no quoting), as many as it has.
 *
 * Misuse (docs/hardening.md): the build directory is a new one under
 * $TMPDIR (else /tmp), or --keep's, which must be new or empty, so no
 * file of the user's is overwritten; the driver is blockc-test-main.c,
 * a name no model's files can have.  --golden with --update and --plot
 * may not name the diagram, nor --plot the golden trace.  SIGINT,
 * SIGTERM and SIGHUP (unless ignored when blockc started) kill the
 * compiler or the model that runs, in its own process group, remove the
 * temporary directory, and end blockc by the same signal: status
 * 128 + its number.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include "commands.h"
#include "../emit/emit.h"

#ifndef BLOCKC_VERSION
#define BLOCKC_VERSION "unknown"
#endif
#ifndef BLOCKC_CC
#define BLOCKC_CC "cc"
#endif
#ifndef BLOCKC_LINK
#define BLOCKC_LINK "-lm"
#endif
#ifndef BLOCKC_OPENMP
#define BLOCKC_OPENMP "-fopenmp"
#endif

static void
usage(FILE *f)
{
	fputs("usage: blockc test DIAGRAM.xml --golden GOLDEN.csv [options]\n"
	      "                   [-- RUN OPTIONS]\n"
	      "\n"
	      "Generates the diagram's C, builds and runs it in a temporary\n"
	      "directory, and compares its trace with GOLDEN.csv (as blockc\n"
	      "diff-trace does).  Exit status 0: the trace matches; 1: it does\n"
	      "not, or the diagram has errors; 2: bad command line, a golden\n"
	      "file that cannot be read, or a build or run that failed.\n"
	      "\n"
	      "  --golden FILE   the golden trace (required)\n"
	      "  --update        write FILE from this run instead of comparing\n"
	      "                  (with provenance: the diagram's canonical hash,\n"
	      "                  solver, step, run options, blockc version)\n"
	      "  --target NAME   c (default: one process) or batch (one instance\n"
	      "                  of the CPU batch backend, traced): one golden\n"
	      "                  trace guards every backend\n"
	      "  --atol A, --rtol R, --col NAME=ATOL[,RTOL], --shift S, --tube,\n"
	      "  --plot FILE.svg  the comparison's tolerances and picture, as\n"
	      "                  for blockc diff-trace (see its --help)\n"
	      "  --cc CC         the C compiler, with any flags after it (default:\n"
	      "                  $CC, else the one blockc was configured with)\n"
	      "  --keep DIR      build in DIR (a new or empty directory) and keep\n"
	      "                  it, instead of a temporary directory\n"
	      "  --split-blocks N  as for blockc: at most N blocks in a part of\n"
	      "                  a generated function (0: blockc's choice)\n"
	      "  -q              print only the verdict and divergences\n"
	      "  -- OPTIONS      passed to the model's executable (--param,\n"
	      "                  --stop, --decimate, --solver, ...)\n", f);
}

/* ---- small process helpers ----------------------------------------------- */

/* The batch program traces instance 0 with columns "0:<name>": makes
 * them "<name>" in the header of trace file `path`, in place. */
static int
unprefix(const char *path)
{
	FILE *f = fopen(path, "r");
	Buf b = {0};
	char *line = NULL;
	size_t cap = 0;
	int first = 1, ok;

	if (!f)
		return 0;
	while (getline(&line, &cap, f) > 0) {
		if (first) {
			char *s = line;
			for (;;) {
				char *comma = strchr(s, ',');
				if (strncmp(s, "0:", 2) == 0)
					s += 2;
				if (!comma) {
					buf_puts(&b, s);
					break;
				}
				buf_printf(&b, "%.*s,", (int)(comma - s), s);
				s = comma + 1;
			}
			first = 0;
		} else
			buf_puts(&b, line);
	}
	free(line);
	fclose(f);
	ok = write_files_atomic(1, &path, &b);
	free(b.s);
	return ok;
}

/* ---- provenance ------------------------------------------------------------ */

typedef struct {
	char diagram[17];   /* canonical hash, "" when the golden has none */
	char solver[128];
} Provenance;

/* The provenance lines of golden file `path`, if it has them. */
static void
read_provenance(const char *path, Provenance *p)
{
	FILE *f = fopen(path, "r");
	char line[512];

	memset(p, 0, sizeof *p);
	if (!f)
		return;
	while (fgets(line, sizeof line, f) && line[0] == '#') {
		char *v;
		line[strcspn(line, "\r\n")] = 0;
		if ((v = strstr(line, "canonical hash ")) != NULL)
			snprintf(p->diagram, sizeof p->diagram, "%.16s", v + 15);
		else if (strncmp(line, "# solver: ", 10) == 0)
			snprintf(p->solver, sizeof p->solver, "%.127s", line + 10);
	}
	fclose(f);
}

static const char *
method_name(int method)
{
	static const char *const names[] = {"euler", "heun", "bs3", "rk4", "dp5",
	                                    "cvode"};
	return method >= 0 && method <= 5 ? names[method] : "?";
}

/* ---- the command --------------------------------------------------------- */

int
cmd_test(int argc, char **argv)
{
	const char *diagram = NULL, *golden = NULL, *cc = NULL, *keep = NULL;
	const char *inc, *lib, *target = "c";
	char **runargs = NULL;
	int nrun = 0, update = 0, quiet = 0, i, rc, split = 0;
	TraceDiffOptions td;
	ColumnTol *cols = xalloc(sizeof *cols * (size_t)(argc + 1));
	Diagram *d;
	Model *m;
	EmitOptions eo = {0, 1, 0};
	const Backend *be;
	Buf canon = {0}, solver = {0}, runline = {0};
	char hash[17], *tmpl;
	const char *dir = NULL, *exe, *trace, *log, *tmpdir, *ccfrom = "--cc";
	Provenance prov;

	memset(&td, 0, sizeof td);
	cols[0].name = NULL;
	cols[0].atol = 1e-9;
	cols[0].rtol = 1e-9;
	td.cols = cols;
	td.ncols = 1;
	for (i = 1; i < argc; i++) {
		const char *a = argv[i];
		char *end;
		if (strcmp(a, "--") == 0) {
			runargs = argv + i + 1;
			nrun = argc - i - 1;
			break;
		} else if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
			usage(stdout);
			return 0;
		} else if (strcmp(a, "--golden") == 0 && i + 1 < argc)
			golden = argv[++i];
		else if (strcmp(a, "--update") == 0)
			update = 1;
		else if (strcmp(a, "--target") == 0 && i + 1 < argc) {
			target = argv[++i];
			if (strcmp(target, "c") != 0 && strcmp(target, "batch") != 0) {
				fprintf(stderr, "blockc test: error: unknown target '%s' "
				        "(c or batch)\n", target);
				return EXIT_USAGE;
			}
		} else if ((strcmp(a, "--atol") == 0 || strcmp(a, "--rtol") == 0 ||
		            strcmp(a, "--shift") == 0) && i + 1 < argc) {
			double v = strtod(argv[++i], &end);
			if (end == argv[i] || *end || !(v >= 0)) {
				fprintf(stderr, "blockc test: error: %s takes a number >= "
				        "0, not '%s'\n", a, argv[i]);
				return EXIT_USAGE;
			}
			if (a[2] == 'a')
				cols[0].atol = v;
			else if (a[2] == 'r')
				cols[0].rtol = v;
			else
				td.shift = v;
		} else if (strcmp(a, "--col") == 0 && i + 1 < argc) {
			char *eq = strchr(argv[++i], '='), *comma;
			ColumnTol *c = &cols[td.ncols];
			if (!eq || eq == argv[i]) {
				fprintf(stderr, "blockc test: error: --col takes "
				        "NAME=ATOL[,RTOL], not '%s'\n", argv[i]);
				return EXIT_USAGE;
			}
			c->name = xstrndup(argv[i], (size_t)(eq - argv[i]));
			c->atol = strtod(eq + 1, &comma);
			c->rtol = *comma == ',' ? strtod(comma + 1, &end) : 0;
			if (comma == eq + 1 || (*comma && *comma != ',') ||
			    (*comma == ',' && *end) || !(c->atol >= 0) ||
			    !(c->rtol >= 0)) {
				fprintf(stderr, "blockc test: error: --col takes "
				        "NAME=ATOL[,RTOL], not '%s'\n", argv[i]);
				return EXIT_USAGE;
			}
			td.ncols++;
		} else if (strcmp(a, "--tube") == 0)
			td.tube = 1;
		else if (strcmp(a, "--plot") == 0 && i + 1 < argc)
			td.plot = argv[++i];
		else if (strcmp(a, "--cc") == 0 && i + 1 < argc)
			cc = argv[++i];
		else if (strcmp(a, "--keep") == 0 && i + 1 < argc)
			keep = argv[++i];
		else if (strcmp(a, "--split-blocks") == 0 && i + 1 < argc) {
			split = (int)strtol(argv[++i], &end, 10);
			if (end == argv[i] || *end || split < -1) {
				fprintf(stderr, "blockc test: error: --split-blocks takes "
				        "a number of blocks, 0 or -1, not '%s'\n", argv[i]);
				return EXIT_USAGE;
			}
		} else if (strcmp(a, "-q") == 0)
			quiet = 1;
		else if (a[0] == '-' && a[1]) {
			fprintf(stderr, "blockc test: error: unknown or incomplete "
			        "option '%s'\n", a);
			usage(stderr);
			return EXIT_USAGE;
		} else if (diagram) {
			fprintf(stderr, "blockc test: error: more than one diagram "
			        "given\n");
			return EXIT_USAGE;
		} else
			diagram = a;
	}
	td.quiet = quiet;
	if (!diagram || !golden) {
		fprintf(stderr, "blockc test: error: %s\n", !diagram ?
		        "no diagram given" : "--golden FILE is required");
		usage(stderr);
		return EXIT_USAGE;
	}
	if (!update && !proc_exists(golden)) {
		fprintf(stderr, "blockc test: error: no golden trace '%s' (make it "
		        "with --update)\n", golden);
		return EXIT_USAGE;
	}
	if (!cc) {
		const char *env = getenv("CC");
		cc = env && *env ? env : BLOCKC_CC;
		ccfrom = env && *env ? "$CC" : "the configured compiler";
	}
	if (!proc_nwords(cc)) {
		fprintf(stderr, "blockc test: error: %s names no compiler\n", ccfrom);
		return EXIT_USAGE;
	}
	/* never over an input */
	protect_input(diagram, "diagram");
	if (!update)
		protect_input(golden, "golden trace");
	if (update && same_file(golden, diagram)) {
		fprintf(stderr, "blockc test: error: --golden '%s' is the diagram; "
		        "--update would write over it\n", golden);
		return EXIT_USAGE;
	}
	if (td.plot && (same_file(td.plot, diagram) || same_file(td.plot, golden))) {
		fprintf(stderr, "blockc test: error: --plot '%s' is the %s\n",
		        td.plot, same_file(td.plot, diagram) ? "diagram"
		                                             : "golden trace");
		return EXIT_USAGE;
	}
	if (keep) {
		struct stat st;
		if (stat(keep, &st) == 0 && !S_ISDIR(st.st_mode)) {
			fprintf(stderr, "blockc test: error: --keep '%s' is not a "
			        "directory\n", keep);
			return EXIT_USAGE;
		}
		if (stat(keep, &st) == 0 && !proc_empty(keep)) {
			fprintf(stderr, "blockc test: error: --keep '%s' is not empty; "
			        "name a new or empty directory\n", keep);
			return EXIT_USAGE;
		}
	}

	/* the front end, as `blockc` runs it */
	if (!(d = xml_read(diagram)) || !check_diagram(d) || !(m = elab_model(d)))
		return EXIT_USER;
	verify_model(m, 0);
	if (!sort_model(m) || !rates_model(m))
		return EXIT_USER;
	verify_model(m, 1);
	m->split = split;
	lanes_model(m);
	/* a run with --solver M needs M generated */
	for (i = 0; i < nrun; i++) {
		const char *a = runargs[i];
		if (strcmp(a, "--solver") == 0 && i + 1 < nrun)
			methods_parse(runargs[i + 1], &m->methods);
		else if (strncmp(a, "--solver=", 9) == 0)
			methods_parse(a + 9, &m->methods);
	}
	if (!diagram_canonical(diagram, &canon))
		return EXIT_USER;
	snprintf(hash, sizeof hash, "%016llx",
	         fnv1a(canon.s, canon.len, FNV_OFFSET));
	free(canon.s);
	buf_printf(&solver, "%s", method_name(m->method));
	if (m->method < 5) {
		buf_puts(&solver, " step ");
		buf_num(&solver, m->step);
	}
	buf_puts(&solver, " stop ");
	buf_num(&solver, m->stop);
	for (i = 0; i < nrun; i++)
		buf_printf(&runline, "%s%s", i ? " " : "", runargs[i]);

	if (!proc_runtime_dirs("blockc", "brt.h", "libbrt.a", &inc, &lib))
		return EXIT_USAGE;
	tmpdir = getenv("TMPDIR");
	tmpl = xprintf("%s/blockc-test.XXXXXX",
	               tmpdir && *tmpdir == '/' ? tmpdir : "/tmp");
	proc_catch_signals();
	if (keep) {
		if (mkdir(keep, 0777) != 0 && errno != EEXIST) {
			fprintf(stderr, "blockc test: error: cannot create %s: %s\n",
			        keep, strerror(errno));
			return EXIT_USAGE;
		}
		dir = keep;
	} else if (!(dir = mkdtemp(tmpl))) {
		fprintf(stderr, "blockc test: error: cannot make a temporary "
		        "directory: %s\n", strerror(errno));
		return EXIT_USAGE;
	}
	be = strcmp(target, "batch") == 0 ? &backend_batch : &backend_c;
	exe = xprintf("%s/model", dir);
	trace = xprintf("%s/trace.csv", dir);
	log = xprintf("%s/build.log", dir);
	rc = EXIT_USAGE;
	if (proc_caught() || !backend_c.emit(m, dir, &eo) ||
	    (be != &backend_c && !be->emit(m, dir, &eo)))
		goto out;
	{
		/* a name that no model's files can have: not an identifier */
		const char *driver = xprintf("%s/blockc-test-main.c", dir);
		const char *src = xprintf("%s/%s.c", dir, m->name);
		char **cmd = xalloc(sizeof *cmd * (size_t)(proc_nwords(cc) +
		                    proc_nwords(BLOCKC_LINK) + 16));
		Buf main_c = {0};
		int k = 0, ok;
		if (be == &backend_batch)
			buf_printf(&main_c, "#include \"brt_batch.h\"\n\nextern const "
			           "brt_Batch %s_batch;\n\nint\nmain(int argc, char "
			           "**argv)\n{\n\treturn brt_batch_main(&%s_batch, argc, "
			           "argv);\n}\n", m->name, m->name);
		else
			buf_printf(&main_c, "#include \"brt.h\"\n#include \"%s.h\"\n\n"
			           "int\nmain(int argc, char **argv)\n{\n\treturn "
			           "brt_main(&%s_model, argc, argv);\n}\n", m->name,
			           m->name);
		ok = write_files_atomic(1, &driver, &main_c);
		free(main_c.s);
		if (!ok)
			goto out;
		/* CC may carry flags ("gcc -fsanitize=address"): one word each */
		proc_words(cmd, &k, cc);
		cmd[k++] = "-O2";
		cmd[k++] = "-std=c99";
		if (be == &backend_batch)
			cmd[k++] = BLOCKC_OPENMP;
		cmd[k++] = (char *)xprintf("-I%s", dir);
		cmd[k++] = (char *)xprintf("-I%s", inc);
		/* <model>_batch.c includes <model>.c */
		cmd[k++] = be == &backend_batch
		           ? (char *)xprintf("%s/%s_batch.c", dir, m->name)
		           : (char *)src;
		cmd[k++] = (char *)driver;
		cmd[k++] = "-o";
		cmd[k++] = (char *)exe;
		if (be == &backend_batch)
			cmd[k++] = (char *)xprintf("%s/libbrt_batch.a", lib);
		cmd[k++] = (char *)xprintf("%s/libbrt.a", lib);
		/* the libraries the runtime needs, one word each */
		proc_words(cmd, &k, BLOCKC_LINK);
		cmd[k] = NULL;
		if (proc_run(cmd, log) != 0) {
			if (proc_caught())
				goto out;
			fprintf(stderr, "blockc test: error: building %s's model with "
			        "%s failed:\n", diagram, cc);
			proc_cat(log, stderr);
			goto out;
		}
	}
	{
		char **cmd = xalloc(sizeof *cmd * (size_t)(nrun + 12));
		int k = 0;
		cmd[k++] = (char *)exe;
		cmd[k++] = "--quiet";
		if (be == &backend_batch) {
			cmd[k++] = "--instances";
			cmd[k++] = "1";
			cmd[k++] = "--trace";
			cmd[k++] = "0";
			cmd[k++] = "--trace-out";
			cmd[k++] = (char *)trace;
			cmd[k++] = "--out";
			cmd[k++] = (char *)xprintf("%s/final.csv", dir);
		} else {
			cmd[k++] = "--out";
			cmd[k++] = (char *)trace;
		}
		for (i = 0; i < nrun; i++)
			cmd[k++] = runargs[i];
		cmd[k] = NULL;
		if (proc_run(cmd, log) != 0) {
			if (proc_caught())
				goto out;
			fprintf(stderr, "blockc test: error: running %s's model "
			        "failed:\n", diagram);
			proc_cat(log, stderr);
			goto out;
		}
	}
	if (proc_caught() || (be == &backend_batch && !unprefix(trace)))
		goto out;
	if (update) {
		Buf g = {0};
		FILE *in = fopen(trace, "r");
		char line[4096];
		size_t n;
		buf_printf(&g, "# blockc golden trace of %s; rewrite it with "
		           "blockc test --update\n", emit_basename(diagram));
		buf_printf(&g, "# diagram: %s, canonical hash %s\n", m->name, hash);
		buf_printf(&g, "# solver: %s\n", solver.s);
		buf_printf(&g, "# run: %s\n", runline.s ? runline.s : "");
		buf_printf(&g, "# blockc: %s, target %s\n", BLOCKC_VERSION, target);
		if (!in)
			goto out;
		while ((n = fread(line, 1, sizeof line - 1, in)) > 0) {
			line[n] = 0;
			buf_puts(&g, line);
		}
		fclose(in);
		if (proc_caught() || !write_files_atomic(1, &golden, &g)) {
			free(g.s);
			goto out;
		}
		free(g.s);
		printf("blockc test: wrote %s (%s, canonical hash %s)\n", golden,
		       solver.s, hash);
		rc = 0;
		goto out;
	}
	read_provenance(golden, &prov);
	if (!*prov.diagram)
		printf("%s: note: no blockc provenance lines (an outside reference, "
		       "or made by hand)\n", golden);
	else if (strcmp(prov.diagram, hash) != 0)
		printf("%s: note: %s has changed since this golden trace was made "
		       "(canonical hash %s then, %s now); if the change is meant, "
		       "review the differences and rewrite it with --update\n",
		       golden, diagram, prov.diagram, hash);
	if (*prov.solver && strcmp(prov.solver, solver.s) != 0)
		printf("%s: note: made with solver %s, the diagram now has %s\n",
		       golden, prov.solver, solver.s);
	rc = tracediff_files(trace, golden, &td, stdout);
out:
	if (!keep)
		proc_rmtree(dir);
	free(solver.s);
	free(runline.s);
	if (proc_caught()) {
		int sig = proc_caught();
		fprintf(stderr, "blockc test: error: stopped by %s; %s %s\n",
		        proc_signame(sig), keep ? "kept" : "removed", dir);
		stdout_flush();
		signal(sig, SIG_DFL);
		raise(sig);
		return 128 + sig;
	}
	return rc;
}
