/*
 * brt_random.h - the pseudo-random numbers of the RandomNumber,
 * UniformRandomNumber and BandLimitedWhiteNoise blocks (docs/blocks.md).
 *
 * Portable and stateless: draw n of a block with seed s is a pure
 * function of (s, n), so that the single process, the MPI ranks, every
 * lane of a batch and a CUDA thread give the same bits wherever the
 * block runs, and the block's only memory is its count of draws n (a
 * double, exact to 2^53).  Every function is static inline and
 * BLOCKC_HOSTDEV, like brt_lookup.h's.
 *
 * The algorithm, which tests/blocks/sources/reference.py repeats in
 * Python integers:
 *
 *   uniform k of seed s (k >= 1): z = s + k*0x9E3779B97F4A7C15 mod 2^64,
 *     then SplitMix64's finalizer (Steele, Lea and Flood, "Fast
 *     splittable pseudorandom number generators", OOPSLA 2014):
 *       z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9 mod 2^64
 *       z = (z ^ (z >> 27)) * 0x94D049BB133111EB mod 2^64
 *       z =  z ^ (z >> 31)
 *     and u_k = (z >> 11) * 2^-53, in [0, 1);
 *   normal draw n (n >= 0): Box-Muller on uniforms 2n+1 and 2n+2,
 *       g_n = sqrt(-2 log(1 - u_{2n+1})) * cos(2 pi u_{2n+2})
 *     (1 - u is in (0, 1]: the log is finite), the cosine branch only;
 *   uniform draw n (n >= 0): u_{n+1}.
 *
 * The integer part is exact everywhere; log, sqrt and cos are the C
 * library's (sqrt correctly rounded, log and cos glibc's, to within an
 * ulp of NumPy's).
 */
#ifndef BRT_RANDOM_H
#define BRT_RANDOM_H

#include <math.h>
#include <stdint.h>

#include "brt_model.h"

/* SplitMix64's output for the state z. */
static inline BLOCKC_HOSTDEV uint64_t
brt_splitmix64(uint64_t z)
{
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
	return z ^ (z >> 31);
}

/* Uniform k (k >= 1) of seed s, in [0, 1), a multiple of 2^-53. */
static inline BLOCKC_HOSTDEV double
brt_uniform(uint64_t s, uint64_t k)
{
	return (double)(brt_splitmix64(s + k * 0x9E3779B97F4A7C15ull) >> 11) *
	       0x1.0p-53;
}

/* Normal draw n of seed s (both whole numbers >= 0 held in doubles, s
 * below 2^32, n below 2^53): mean 0, variance 1. */
static inline BLOCKC_HOSTDEV double
brt_randn(double s, double n)
{
	uint64_t seed = (uint64_t)s, k = (uint64_t)n;
	double u1 = 1.0 - brt_uniform(seed, 2 * k + 1);
	double u2 = brt_uniform(seed, 2 * k + 2);
	return sqrt(-2.0 * log(u1)) * cos(6.283185307179586 * u2);
}

/* Uniform draw n of seed s (as brt_randn's arguments): u_{n+1}, in
 * [0, 1); the UniformRandomNumber block's. */
static inline BLOCKC_HOSTDEV double
brt_randu(double s, double n)
{
	return brt_uniform((uint64_t)s, (uint64_t)n + 1);
}

#endif
