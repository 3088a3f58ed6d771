/*
 * brt_cuda.cuh - the host side of a generated CUDA batch (<m>_cuda.cu):
 * copies a brt_BatchRun's arrays to the GPU, launches the model's kernel
 * (one thread per instance) through the launcher the generated file
 * defines, and copies the results back.  Included by the generated .cu
 * only; everything else of the driver is runtime/batch.c.
 */
#ifndef BRT_CUDA_CUH
#define BRT_CUDA_CUH

#include <cuda_runtime.h>
#include <stdio.h>

/* Threads per block: the kernel is register-heavy (every state of an
 * instance in registers), so a modest block keeps occupancy up. */
#ifndef BRT_CUDA_THREADS
#define BRT_CUDA_THREADS 128
#endif

typedef void (*brt_CudaLaunch)(brt_BatchRun r, unsigned blocks,
                               unsigned threads);

static int
brt_cuda_fail(cudaError_t e, const char *what, char *err, size_t len)
{
	snprintf(err, len, "%s: %s", what, cudaGetErrorString(e));
	return -1;
}

/* Runs every instance of *hr (host arrays) on device 0. */
static int
brt_cuda_run(const brt_BatchRun *hr, size_t sizeof_params, size_t nx,
             size_t ny, brt_CudaLaunch launch, char *err, size_t len)
{
	brt_BatchRun r = *hr;
	cudaEvent_t ev[2] = {NULL, NULL};
	float ms = 0;
	double *x = NULL, *p = NULL, *y = NULL, *ty = NULL;
	size_t *tr = NULL;
	long long *st = NULL;
	size_t n = hr->n, nty = (size_t)hr->nrows * (size_t)hr->ntrace * ny;
	cudaError_t e;
	int count = 0, rc = -1;

	if ((e = cudaGetDeviceCount(&count)) != cudaSuccess || count == 0)
		return brt_cuda_fail(e == cudaSuccess ? cudaErrorNoDevice : e,
		                     "no GPU", err, len);
#define BRT_TRY(call, what) \
	if ((e = (call)) != cudaSuccess) { \
		brt_cuda_fail(e, what, err, len); \
		goto out; \
	}
	BRT_TRY(cudaMalloc((void **)&x, nx * n * sizeof *x + 1), "cudaMalloc");
	BRT_TRY(cudaMalloc((void **)&p, n * sizeof_params + 1), "cudaMalloc");
	BRT_TRY(cudaMalloc((void **)&y, ny * n * sizeof *y + 1), "cudaMalloc");
	BRT_TRY(cudaMalloc((void **)&ty, nty * sizeof *ty + 1), "cudaMalloc");
	BRT_TRY(cudaMalloc((void **)&tr, (size_t)hr->ntrace * sizeof *tr + 1),
	        "cudaMalloc");
	BRT_TRY(cudaMemcpy(x, hr->x, nx * n * sizeof *x, cudaMemcpyHostToDevice),
	        "copying the states");
	BRT_TRY(cudaMemcpy(p, hr->p, n * sizeof_params, cudaMemcpyHostToDevice),
	        "copying the parameters");
	if (hr->ntrace)
		BRT_TRY(cudaMemcpy(tr, hr->trace, (size_t)hr->ntrace * sizeof *tr,
		                   cudaMemcpyHostToDevice), "copying the trace list");
	if (hr->stopped) {
		BRT_TRY(cudaMalloc((void **)&st, n * sizeof *st), "cudaMalloc");
		BRT_TRY(cudaMemcpy(st, hr->stopped, n * sizeof *st,
		                   cudaMemcpyHostToDevice), "copying the stops");
	}
	r.stopped = st;
	r.x = x;
	r.p = p;
	r.y = y;
	r.trace = tr;
	r.trace_y = ty;
	BRT_TRY(cudaEventCreate(&ev[0]), "cudaEventCreate");
	BRT_TRY(cudaEventCreate(&ev[1]), "cudaEventCreate");
	BRT_TRY(cudaEventRecord(ev[0]), "cudaEventRecord");
	launch(r, (unsigned)((n + BRT_CUDA_THREADS - 1) / BRT_CUDA_THREADS),
	       BRT_CUDA_THREADS);
	BRT_TRY(cudaGetLastError(), "launching the kernel");
	BRT_TRY(cudaEventRecord(ev[1]), "cudaEventRecord");
	BRT_TRY(cudaDeviceSynchronize(), "running the kernel");
	BRT_TRY(cudaEventElapsedTime(&ms, ev[0], ev[1]), "timing the kernel");
	/* the kernel alone, for throughput figures; the driver's summary
	 * line that follows times the whole run, copies included */
	fprintf(stderr, "GPU kernel: %zu instances, %lld steps in %.6f s: %.6g "
	        "instance-steps/s\n", n, hr->nsteps, ms / 1e3,
	        ms > 0 ? (double)n * (double)hr->nsteps / (ms / 1e3) : 0.0);
	BRT_TRY(cudaMemcpy(hr->x, x, nx * n * sizeof *x, cudaMemcpyDeviceToHost),
	        "copying the states back");
	BRT_TRY(cudaMemcpy(hr->y, y, ny * n * sizeof *y, cudaMemcpyDeviceToHost),
	        "copying the outputs back");
	if (nty)
		BRT_TRY(cudaMemcpy(hr->trace_y, ty, nty * sizeof *ty,
		                   cudaMemcpyDeviceToHost), "copying the traces back");
	if (hr->stopped)
		BRT_TRY(cudaMemcpy(hr->stopped, st, n * sizeof *st,
		                   cudaMemcpyDeviceToHost), "copying the stops back");
#undef BRT_TRY
	rc = 0;
out:
	if (ev[0])
		cudaEventDestroy(ev[0]);
	if (ev[1])
		cudaEventDestroy(ev[1]);
	cudaFree(x);
	cudaFree(p);
	cudaFree(y);
	cudaFree(ty);
	cudaFree(tr);
	cudaFree(st);
	return rc;
}

#endif
