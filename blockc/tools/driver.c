/*
 * driver.c - what `blockc trim` and `blockc linearize` share: the front
 * end on a diagram, the model's C and a one-line main() calling a
 * runtime driver (brt_trim_main, brt_linearize_main: runtime/brt_trim.h)
 * written into a new temporary directory, built with the C compiler
 * against libbrt_trim.a, libbrt.a and LAPACK, and run with the
 * command's options.  The driver's report reaches the user's terminal
 * as it is; the files it writes stay in the temporary directory until
 * the command moves them where the user asked (all or none).
 *
 * This is the build `blockc test` does (the runtime found beside an
 * installed blockc or where it was built, the compiler from --cc, $CC or
 * the configured one, split at blanks, signals killing the child's
 * process group and removing the directory: process.c), for the
 * one-process backend only.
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

#ifndef BLOCKC_CC
#define BLOCKC_CC "cc"
#endif
#ifndef BLOCKC_LINK
#define BLOCKC_LINK "-lm"
#endif
#ifndef BLOCKC_TRIM_LINK
#define BLOCKC_TRIM_LINK "-llapack -lblas"
#endif

int
driver_prepare(Driver *dv, const char *who, const char *diagram,
               const char *cc, const char *keep, const char *entry)
{
	const char *tmpdir, *inc, *lib, *ccfrom = "--cc";
	char **cmd;
	Diagram *d;
	Model *m;
	EmitOptions eo = {0, 1, 0};
	Buf main_c = {0};
	const char *driver, *src, *log;
	int k = 0, ok;

	memset(dv, 0, sizeof *dv);
	dv->who = who;
	if (!cc) {
		const char *env = getenv("CC");
		cc = env && *env ? env : BLOCKC_CC;
		ccfrom = env && *env ? "$CC" : "the configured compiler";
	}
	if (!proc_nwords(cc)) {
		fprintf(stderr, "%s: error: %s names no compiler\n", who, ccfrom);
		return EXIT_USAGE;
	}
	protect_input(diagram, "diagram");
	if (!(d = xml_read(diagram)) || !check_diagram(d) || !(m = elab_model(d)))
		return EXIT_USER;
	verify_model(m, 0);
	if (!sort_model(m) || !rates_model(m))
		return EXIT_USER;
	verify_model(m, 1);
	lanes_model(m);
	if (!proc_runtime_dirs(who, "brt_trim.h", "libbrt_trim.a", &inc, &lib))
		return EXIT_USAGE;

	proc_catch_signals();
	tmpdir = getenv("TMPDIR");
	if (keep) {
		if (mkdir(keep, 0777) != 0) {
			fprintf(stderr, "%s: error: --keep '%s': %s (name a new "
			        "directory)\n", who, keep, strerror(errno));
			return EXIT_USAGE;
		}
		dv->dir = keep;
		dv->keep = 1;
	} else if (!(dv->dir = mkdtemp(xprintf("%s/blockc-%s.XXXXXX",
	                       tmpdir && *tmpdir == '/' ? tmpdir : "/tmp",
	                       entry)))) {
		fprintf(stderr, "%s: error: cannot make a temporary directory: "
		        "%s\n", who, strerror(errno));
		return EXIT_USAGE;
	}
	if (proc_caught() || !backend_c.emit(m, dv->dir, &eo))
		return EXIT_USAGE;
	/* not an identifier: no model's files have this name */
	driver = xprintf("%s/blockc-%s-main.c", dv->dir, entry);
	src = xprintf("%s/%s.c", dv->dir, m->name);
	log = xprintf("%s/build.log", dv->dir);
	dv->exe = xprintf("%s/driver", dv->dir);
	buf_printf(&main_c, "#include \"brt_trim.h\"\n#include \"%s.h\"\n\nint\n"
	           "main(int argc, char **argv)\n{\n\treturn brt_%s_main(&%s_model, "
	           "argc, argv);\n}\n", m->name, entry, m->name);
	ok = write_files_atomic(1, &driver, &main_c);
	free(main_c.s);
	if (!ok)
		return EXIT_USAGE;
	cmd = xalloc(sizeof *cmd * (size_t)(proc_nwords(cc) + proc_nwords(BLOCKC_LINK) +
	             proc_nwords(BLOCKC_TRIM_LINK) + 16));
	proc_words(cmd, &k, cc);
	cmd[k++] = "-O2";
	cmd[k++] = "-std=c99";
	cmd[k++] = (char *)xprintf("-I%s", dv->dir);
	cmd[k++] = (char *)xprintf("-I%s", inc);
	cmd[k++] = (char *)src;
	cmd[k++] = (char *)driver;
	cmd[k++] = "-o";
	cmd[k++] = (char *)dv->exe;
	cmd[k++] = (char *)xprintf("%s/libbrt_trim.a", lib);
	cmd[k++] = (char *)xprintf("%s/libbrt.a", lib);
	proc_words(cmd, &k, BLOCKC_TRIM_LINK);
	proc_words(cmd, &k, BLOCKC_LINK);
	cmd[k] = NULL;
	if (proc_run(cmd, log) != 0) {
		if (!proc_caught()) {
			fprintf(stderr, "%s: error: building %s's model with %s "
			        "failed:\n", who, diagram, cc);
			proc_cat(log, stderr);
		}
		return EXIT_USAGE;
	}
	dv->model = m->name;
	return 0;
}

int
driver_run(Driver *dv, char **argv)
{
	int rc;

	if (proc_caught())
		return -1;
	argv[0] = (char *)dv->exe;
	rc = proc_run(argv, NULL);
	return proc_caught() ? -1 : rc;
}

int
driver_finish(Driver *dv, int rc)
{
	if (dv->dir && !dv->keep)
		proc_rmtree(dv->dir);
	if (proc_caught()) {
		int sig = proc_caught();
		fprintf(stderr, "%s: error: stopped by a signal; %s %s\n", dv->who,
		        dv->keep ? "kept" : "removed", dv->dir ? dv->dir : "nothing");
		stdout_flush();
		signal(sig, SIG_DFL);
		raise(sig);
		return 128 + sig;
	}
	return rc;
}

int
driver_slurp(const char *path, Buf *b)
{
	FILE *f = fopen(path, "rb");
	char chunk[4096];
	size_t n;

	if (!f)
		return 0;
	while ((n = fread(chunk, 1, sizeof chunk, f)) > 0)
		buf_printf(b, "%.*s", (int)n, chunk);   /* a full chunk has no NUL */
	n = (size_t)ferror(f);
	fclose(f);
	if (!b->s)
		buf_puts(b, "");
	return n == 0;
}
