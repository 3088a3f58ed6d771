/*
 * fuzz_blockc.c - a libFuzzer harness for the whole compiler: each input
 * is a diagram file, run through the pipeline of main.c (xml_read_mem ->
 * check_diagram -> elab_model -> sort_model -> rates_model -> every
 * backend: the C emitter's text in memory, then the batch, CUDA and MPI
 * backends (on the diagram's own partition and on --ranks 2) writing
 * their files into one scratch directory) with the invariant checks of
 * verify.c between passes.
 *
 * A user error is the expected outcome of most inputs; what the fuzzer
 * looks for is a crash, a sanitizer report, a hang, or an internal error.
 * diag.c exits (status 1) after 100 errors and ICE() exits with status 3,
 * so the harness is linked with -Wl,--wrap=exit: the first returns here
 * through a longjmp, the second aborts, which libFuzzer reports with the
 * input.  Between inputs the arena is freed and diag_nerr reset.
 * Diagnostics go to /dev/null unless BLOCKC_FUZZ_VERBOSE is set; the
 * sanitizers' reports, written to fd 2 directly, are not affected.
 * Build and run: tests/fuzz/run.sh.
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "blockc.h"
#include "emit/emit.h"

Diagram *xml_read_mem(const char *name, const char *buf, size_t len);
void __real_exit(int status);
void __wrap_exit(int status);
int LLVMFuzzerInitialize(int *argc, char ***argv);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static jmp_buf back;
static int running;
static char outdir[4096];   /* where the backends write: $TMPDIR/blockc-fuzz.* */

void
__wrap_exit(int status)
{
	if (running && status == EXIT_USER)
		longjmp(back, 1);
	if (running) {
		fprintf(stderr, "blockc exited with status %d\n", status);
		abort();
	}
	__real_exit(status);
}

int
LLVMFuzzerInitialize(int *argc, char ***argv)
{
	FILE *null;

	(void)argc;
	(void)argv;
	if (!getenv("BLOCKC_FUZZ_VERBOSE") && (null = fopen("/dev/null", "w")))
		stderr = null;
	snprintf(outdir, sizeof outdir, "%s/blockc-fuzz.XXXXXX",
	         getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
	if (!mkdtemp(outdir)) {
		perror("fuzz_blockc: mkdtemp");
		abort();
	}
	return 0;
}

static void
pipeline(const uint8_t *data, size_t size)
{
	Diagram *d;
	Model *m;
	Buf h = {0}, c = {0};
	EmitOptions eo = {0};

	if (!(d = xml_read_mem("fuzz.xml", (const char *)data, size)) ||
	    !check_diagram(d) || !(m = elab_model(d)))
		return;
	verify_model(m, 0);
	if (!sort_model(m) || !rates_model(m))
		return;
	verify_model(m, 1);
	lanes_model(m);
	emit_c_sources(m, &h, &c);
	free(h.s);
	free(c.s);
	eo.quiet = 1;
	backend_batch.emit(m, outdir, &eo);
	backend_cuda.emit(m, outdir, &eo);
	backend_mpi.emit(m, outdir, &eo);   /* its partition attributes */
	eo.ranks = 2;
	backend_mpi.emit(m, outdir, &eo);
}

int
LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	running = 1;
	if (setjmp(back) == 0)
		pipeline(data, size);
	running = 0;
	xfree_all();
	diag_nerr = 0;
	return 0;
}
