/* hand_soa.h - the hand-written SoA baseline of bench/batch (hand_soa.c). */
#ifndef HAND_SOA_H
#define HAND_SOA_H

#include <stddef.h>

typedef struct {
	size_t n;
	double *x;   /* [16][n]: TF f's state j at (f*4 + j)*n + k */
	double *q;   /* [4][n]: den[4-j]/den[0], j = 0..3 */
	double *c;   /* [16][n]: TF f's output coefficient of state j */
} HandSoa;

void hand_soa_run(const HandSoa *m, long long steps, double h);
double hand_soa_output(const HandSoa *m, int f, size_t k);

#endif
