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
 * This is the build `blockc test` does (cmd_test.c: the runtime found
 * beside an installed blockc or where it was built, the compiler from
 * --cc, $CC or the configured one, split at blanks, signals killing the
 * child's process group and removing the directory), for the one-process
 * backend only; cmd_test.c keeps its own copy, which a later refactor
 * can fold into this one.
 */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "commands.h"

#ifndef BLOCKC_CC
#define BLOCKC_CC "cc"
#endif
#ifndef BLOCKC_BUILD_INCLUDE
#define BLOCKC_BUILD_INCLUDE ""
#endif
#ifndef BLOCKC_BUILD_LIBDIR
#define BLOCKC_BUILD_LIBDIR ""
#endif
#ifndef BLOCKC_LINK
#define BLOCKC_LINK "-lm"
#endif
#ifndef BLOCKC_TRIM_LINK
#define BLOCKC_TRIM_LINK "-llapack -lblas"
#endif

static volatile sig_atomic_t caught;
static volatile sig_atomic_t child;

static void
on_signal(int sig)
{
	if (!caught)
		caught = sig;
	if (child > 0)
		kill(-(pid_t)child, SIGKILL);
}

static int
exists(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0;
}

static void
rmtree(const char *dir)
{
	DIR *d = opendir(dir);
	const struct dirent *e;
	struct stat st;

	while (d && (e = readdir(d)) != NULL) {
		const char *p = xprintf("%s/%s", dir, e->d_name);
		if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
			continue;
		if (lstat(p, &st) == 0 && S_ISDIR(st.st_mode))
			rmtree(p);
		else
			remove(p);
	}
	if (d)
		closedir(d);
	rmdir(dir);
}

static void
words(char **cmd, int *k, const char *s)
{
	char *w = xstrdup(s), *save = NULL;
	for (w = strtok_r(w, " \t", &save); w; w = strtok_r(NULL, " \t", &save))
		cmd[(*k)++] = w;
}

static int
nwords(const char *s)
{
	int n = 0;
	for (; *s; s++)
		n += (*s != ' ' && *s != '\t') && (s[1] == ' ' || s[1] == '\t' || !s[1]);
	return n;
}

/* Runs argv in a process group of its own, its output into log when
 * not NULL; returns its exit status, or -1 if it did not run or was
 * killed. */
static int
run(char *const *argv, const char *log)
{
	pid_t pid;
	int status;

	stdout_flush();
	fflush(stderr);
	if ((pid = fork()) < 0)
		return -1;
	if (pid == 0) {
		setpgid(0, 0);
		if (log && !freopen(log, "w", stdout))
			_exit(127);
		if (log && dup2(fileno(stdout), 2) < 0)
			_exit(127);
		execvp(argv[0], argv);
		fprintf(stderr, "blockc: cannot run %s: %s\n", argv[0],
		        strerror(errno));
		_exit(127);
	}
	setpgid(pid, pid);
	child = pid;
	if (caught)
		kill(-pid, SIGKILL);
	while (waitpid(pid, &status, 0) < 0)
		if (errno != EINTR) {
			child = 0;
			return -1;
		}
	child = 0;
	return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

static void
cat(const char *path, FILE *f)
{
	FILE *in = fopen(path, "r");
	char line[1024];
	if (!in)
		return;
	while (fgets(line, sizeof line, in))
		fputs(line, f);
	fclose(in);
}

/* The runtime's include and library directories. */
static int
runtime_dirs(const char *who, const char **inc, const char **lib)
{
	char exe[PATH_MAX];
	ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);

	if (n > 0) {
		char *slash;
		exe[n] = 0;
		if ((slash = strrchr(exe, '/')) != NULL) {
			const char *prefix;
			*slash = 0;
			prefix = xprintf("%s/..", exe);
			if (exists(xprintf("%s/include/blockc/brt_trim.h", prefix)) &&
			    exists(xprintf("%s/lib/libbrt_trim.a", prefix))) {
				*inc = xprintf("%s/include/blockc", prefix);
				*lib = xprintf("%s/lib", prefix);
				return 1;
			}
		}
	}
	if (*BLOCKC_BUILD_INCLUDE && exists(BLOCKC_BUILD_INCLUDE "/brt_trim.h")) {
		*inc = BLOCKC_BUILD_INCLUDE;
		*lib = BLOCKC_BUILD_LIBDIR;
		return 1;
	}
	fprintf(stderr, "%s: error: cannot find the blockc runtime (brt_trim.h, "
	        "libbrt_trim.a) beside this blockc or where it was built\n", who);
	return 0;
}

int
driver_prepare(Driver *dv, const char *who, const char *diagram,
               const char *cc, const char *keep, const char *entry)
{
	static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
	struct sigaction sa, old;
	const char *tmpdir, *inc, *lib, *ccfrom = "--cc";
	char **cmd;
	Diagram *d;
	Model *m;
	EmitOptions eo = {0, 1, 0};
	Buf main_c = {0};
	const char *driver, *src, *log;
	size_t i;
	int k = 0, ok;

	memset(dv, 0, sizeof *dv);
	dv->who = who;
	if (!cc) {
		const char *env = getenv("CC");
		cc = env && *env ? env : BLOCKC_CC;
		ccfrom = env && *env ? "$CC" : "the configured compiler";
	}
	if (!nwords(cc)) {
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
	if (!runtime_dirs(who, &inc, &lib))
		return EXIT_USAGE;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	for (i = 0; i < sizeof sigs / sizeof *sigs; i++)
		if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler != SIG_IGN)
			sigaction(sigs[i], &sa, NULL);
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
	if (caught || !backend_c.emit(m, dv->dir, &eo))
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
	cmd = xalloc(sizeof *cmd * (size_t)(nwords(cc) + nwords(BLOCKC_LINK) +
	             nwords(BLOCKC_TRIM_LINK) + 16));
	words(cmd, &k, cc);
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
	words(cmd, &k, BLOCKC_TRIM_LINK);
	words(cmd, &k, BLOCKC_LINK);
	cmd[k] = NULL;
	if (run(cmd, log) != 0) {
		if (!caught) {
			fprintf(stderr, "%s: error: building %s's model with %s "
			        "failed:\n", who, diagram, cc);
			cat(log, stderr);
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

	if (caught)
		return -1;
	argv[0] = (char *)dv->exe;
	rc = run(argv, NULL);
	return caught ? -1 : rc;
}

int
driver_finish(Driver *dv, int rc)
{
	if (dv->dir && !dv->keep)
		rmtree(dv->dir);
	if (caught) {
		int sig = caught;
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
	while ((n = fread(chunk, 1, sizeof chunk, f)) > 0) {
		chunk[n] = 0;
		buf_printf(b, "%.*s", (int)n, chunk);
	}
	n = (size_t)ferror(f);
	fclose(f);
	if (!b->s)
		buf_puts(b, "");
	return n == 0;
}
