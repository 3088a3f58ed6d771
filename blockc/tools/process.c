/*
 * process.c - what the commands that build and run generated code
 * (`blockc test`, trim and linearize: cmd_test.c, driver.c) share:
 * children run in process groups of their own, which a caught SIGINT,
 * SIGTERM or SIGHUP kills; temporary directories removed; compiler
 * command lines split into words; the runtime found beside an installed
 * blockc or where it was built.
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

#ifndef BLOCKC_BUILD_INCLUDE
#define BLOCKC_BUILD_INCLUDE ""
#endif
#ifndef BLOCKC_BUILD_LIBDIR
#define BLOCKC_BUILD_LIBDIR ""
#endif

/* The state a signal handler may touch: the first signal caught, and
 * the running child's process group (0: none). */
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

void
proc_catch_signals(void)
{
	static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
	struct sigaction sa, old;
	size_t i;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	for (i = 0; i < sizeof sigs / sizeof *sigs; i++)
		if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler != SIG_IGN)
			sigaction(sigs[i], &sa, NULL);
}

int
proc_caught(void)
{
	return caught;
}

const char *
proc_signame(int sig)
{
	return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM"
	       : sig == SIGHUP ? "SIGHUP" : "a signal";
}

int
proc_run(char *const *argv, const char *log)
{
	pid_t pid;
	int status;

	stdout_flush();
	fflush(stderr);
	pid = fork();
	if (pid < 0)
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
	setpgid(pid, pid);   /* as the child does: whichever runs first */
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

void
proc_cat(const char *path, FILE *f)
{
	FILE *in = fopen(path, "r");
	char line[1024];
	if (!in)
		return;
	while (fgets(line, sizeof line, in))
		fputs(line, f);
	fclose(in);
}

int
proc_exists(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0;
}

void
proc_rmtree(const char *dir)
{
	DIR *d = opendir(dir);
	const struct dirent *e;
	struct stat st;

	while (d && (e = readdir(d)) != NULL) {
		const char *p = xprintf("%s/%s", dir, e->d_name);
		if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
			continue;
		if (lstat(p, &st) == 0 && S_ISDIR(st.st_mode))
			proc_rmtree(p);
		else
			remove(p);
	}
	if (d)
		closedir(d);
	rmdir(dir);
}

int
proc_empty(const char *dir)
{
	DIR *d = opendir(dir);
	const struct dirent *e;
	int n = 0;

	if (!d)
		return 0;
	while ((e = readdir(d)) != NULL)
		n += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
	closedir(d);
	return n == 0;
}

void
proc_words(char **cmd, int *k, const char *s)
{
	char *w = xstrdup(s), *save = NULL;
	for (w = strtok_r(w, " \t", &save); w; w = strtok_r(NULL, " \t", &save))
		cmd[(*k)++] = w;
}

int
proc_nwords(const char *s)
{
	int n = 0;
	for (; *s; s++)
		n += (*s != ' ' && *s != '\t') && (s[1] == ' ' || s[1] == '\t' || !s[1]);
	return n;
}

int
proc_runtime_dirs(const char *who, const char *header, const char *lib,
                  const char **incdir, const char **libdir)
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
			if (proc_exists(xprintf("%s/include/blockc/%s", prefix, header)) &&
			    proc_exists(xprintf("%s/lib/%s", prefix, lib))) {
				*incdir = xprintf("%s/include/blockc", prefix);
				*libdir = xprintf("%s/lib", prefix);
				return 1;
			}
		}
	}
	if (*BLOCKC_BUILD_INCLUDE &&
	    proc_exists(xprintf("%s/%s", BLOCKC_BUILD_INCLUDE, header))) {
		*incdir = BLOCKC_BUILD_INCLUDE;
		*libdir = BLOCKC_BUILD_LIBDIR;
		return 1;
	}
	fprintf(stderr, "%s: error: cannot find the blockc runtime (%s, %s) "
	        "beside this blockc or where it was built\n", who, header, lib);
	return 0;
}
