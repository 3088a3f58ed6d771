/*
 * osc_fakegpu.c - osc_batch.c with a stand-in for the CUDA target's
 * run_gpu, so that the driver's GPU path (the summary, --cpu, --check, a
 * failed GPU) is tested on machines without one.  The "GPU" runs the CPU
 * code; for the tests of --check and of failures, the environment can
 * make it wrong or fail:
 *
 *   OSC_FAKEGPU_ERROR=R   multiplies instance 0's final 'pos' by 1 + R
 *   OSC_FAKEGPU_FAIL=1    fails with a message, as with no device
 */
#include <stdio.h>
#include <stdlib.h>

#include "osc_batch.c"

static int
osc_fakegpu_run_gpu(const brt_BatchRun *r, char *err, size_t len)
{
	const char *e = getenv("OSC_FAKEGPU_FAIL");

	if (e && *e) {
		snprintf(err, len, "no GPU: no CUDA-capable device is detected "
		         "(a fake)");
		return -1;
	}
	osc_run(r, 0, r->n);
	e = getenv("OSC_FAKEGPU_ERROR");
	if (e && *e)
		r->y[0] *= 1 + strtod(e, NULL);
	return 0;
}

const brt_Batch osc_fakegpu_batch = {
	&osc_model,
	OSC_NX,
	OSC_NY,
	OSC_NP,
	osc_run,
	osc_fakegpu_run_gpu
};
