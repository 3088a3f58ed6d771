/*
 * brt_delay.h - the ring buffer that generated code of the
 * TransportDelay and VariableTransportDelay blocks reads and writes
 * (docs/blocks.md).
 *
 * Every function is static inline and BLOCKC_HOSTDEV, so one definition
 * serves C, C++ and CUDA device code; none allocates or keeps state.
 * The buffer lies in the block's memory, whose elements may be strided
 * (a batch backend interleaves the instances): element k of an array
 * starting at b is b[k * s].  The generated code passes s as the distance
 * between two consecutive memory elements, so the same call serves every
 * backend.
 *
 * Layout, for n samples of a signal of width w:
 *
 *   count   samples stored so far, at most n
 *   head    the slot the next sample goes to, 0 <= head < n
 *   t0      the time of the first sample
 *   n times, then n values of each element: slot (head - count + k)
 *   mod n holds sample k, k = 0 the oldest.
 */
#ifndef BRT_DELAY_H
#define BRT_DELAY_H

#include <stddef.h>

#include "brt_model.h"

/* Element k of the array at b with stride s, for k in [0, n): sample k
 * of a buffer of count samples whose next slot is head. */
static inline BLOCKC_HOSTDEV ptrdiff_t
brt_delay_slot(int n, int count, int head, int k)
{
	int j = head - count + k;
	return (ptrdiff_t)(j < 0 ? j + n : j);
}

/* The delayed value at time td, read at time t: ic if no sample was
 * stored or td < t0; else the linear interpolation between the stored
 * samples around td, a sample stored at time t or later not read (the
 * block has no direct feedthrough: at a major step its output is the
 * one before the step stores its input); the newest sample read where
 * td is later than it, the oldest where td is earlier (a buffer too
 * short for the delay).  tb: the times, vb: the element's values. */
static inline BLOCKC_HOSTDEV double
brt_delay_read(const double *tb, const double *vb, ptrdiff_t s, int n,
               double count, double head, double t0, double t, double td,
               double ic)
{
	int c = (int)count, h = (int)head, lo = 0, hi;
	ptrdiff_t a, b;
	double ta, tz;

	if (c == 0 || !(td >= t0))
		return ic;
	hi = c - 1;
	if (tb[brt_delay_slot(n, c, h, hi) * s] >= t)
		hi--;
	if (hi < 0)
		return ic;
	b = brt_delay_slot(n, c, h, hi);
	if (td >= tb[b * s])
		return vb[b * s];
	a = brt_delay_slot(n, c, h, 0);
	if (td <= tb[a * s])
		return vb[a * s];
	/* tb[slot lo] < td < tb[slot hi] */
	while (hi - lo > 1) {
		int mid = lo + (hi - lo) / 2;
		if (tb[brt_delay_slot(n, c, h, mid) * s] <= td)
			lo = mid;
		else
			hi = mid;
	}
	a = brt_delay_slot(n, c, h, lo);
	b = brt_delay_slot(n, c, h, hi);
	ta = tb[a * s];
	tz = tb[b * s];
	return vb[a * s] + (td - ta) / (tz - ta) * (vb[b * s] - vb[a * s]);
}

/* Stores v in slot head of the array at b with stride s. */
static inline BLOCKC_HOSTDEV void
brt_delay_put(double *b, ptrdiff_t s, double head, double v)
{
	b[(ptrdiff_t)head * s] = v;
}

#endif
