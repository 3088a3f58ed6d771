/*
 * bench_variants.h - the two hand-written RK4 steps that rk4_kvasnica.c
 * times against the step blockc generates for kvasnica_longitudinal.xml.
 *
 * Both integrate the same 16 states: four transfer functions of order 4
 * in controllable canonical form, driven by the two unit steps (throttle
 * drives TFs 0 and 2, elevator TFs 1 and 3).  Each lives in a translation
 * unit of its own, as the generated step does, so that no variant is
 * inlined into the timing loop.
 */
#ifndef BENCH_VARIANTS_H
#define BENCH_VARIANTS_H

#define KV_NTF 4  /* transfer functions: V_throttle, V_elevator, alpha_throttle, alpha_elevator */
#define KV_ORD 4  /* order of each */

/* The model as numbers: den[5] common to all TFs, num[tf][4] with the
 * coefficient of s^3 first (leading zeros kept). */
extern const double kv_den[5];
extern const double kv_num[KV_NTF][4];

/* (a) Hand-fused.  States transposed so that the four TFs lie side by
 * side: x[j][tf] is state j (generated order: x0 the lowest derivative)
 * of TF tf, and every stage is four-wide arithmetic the compiler can
 * vectorise.  q[j][tf] is the coefficient of x[j] in dx[3]. */
typedef struct {
	double x[KV_ORD][KV_NTF];
} HandStates;

typedef struct {
	double q[KV_ORD][KV_NTF];  /* den[4-j]/den[0] */
	double u[KV_NTF];          /* the constant inputs, 1.0 */
} HandCoef;

void hand_setup(HandCoef *c, HandStates *x);
void hand_rk4_step(double h, HandStates *x, const HandCoef *c);
/* A plain, block-by-block scalar version with the generated layout
 * (x[tf][j]), for comparison with the transposed one. */
void hand_aos_rk4_step(double h, double x[KV_NTF][KV_ORD], const HandCoef *c);
/* state j of TF tf, in generated order */
double hand_state(const HandStates *x, int tf, int j);

/* (b) Simulink-Coder style: global block-I/O, state and parameter structs,
 * one function per block, and an ODE4 update over the flat state vector
 * that calls outputs + derivatives at every stage. */
void sl_initialize(double h);
void sl_step(void);
/* state j of TF tf, in generated order */
double sl_state(int tf, int j);

#endif
