/*
 * simulink_style.c - variant (b) of rk4_kvasnica: the Kvasnica model in
 * the shape of code from a Simulink-Coder/Embedded-Coder style generator,
 * written by hand for this benchmark (no generated code is copied here).
 *
 * The shape, not the names, is the point: global structs per role (block
 * I/O 'B', continuous states 'X', their derivatives 'XDot', outputs 'Y',
 * parameters 'P', and a model object 'M' holding time and solver data),
 * a model step that computes the outputs of every block and then hands
 * the flat state vector to a generic fixed-step ODE4 update, which at
 * each of its stages recomputes the outputs of every block into 'B' (the
 * four TFs, both Sums, the Outports) and then the derivatives, block by
 * block, through one function per block kind.  The TFs use Simulink's
 * ordering of the controllable canonical form (state 0 is the highest
 * derivative), the reverse of blockc's; sl_state() maps back.
 */
#include <string.h>

#include "bench_variants.h"

#define NXC 16

typedef struct {
	double throttle;        /* Step */
	double elevator;        /* Step */
	double V_throttle;      /* TransferFcn */
	double V_elevator;      /* TransferFcn */
	double alpha_throttle;  /* TransferFcn */
	double alpha_elevator;  /* TransferFcn */
	double sum_V;           /* Sum */
	double sum_alpha;       /* Sum */
} B_kv;

typedef struct {
	double V_throttle_CSTATE[4];
	double V_elevator_CSTATE[4];
	double alpha_throttle_CSTATE[4];
	double alpha_elevator_CSTATE[4];
} X_kv;

typedef X_kv XDot_kv;

typedef struct {
	double V_from_throttle;
	double V_from_elevator;
	double alpha_from_throttle;
	double alpha_from_elevator;
	double dV;
	double dalpha;
} ExtY_kv;

typedef struct {
	double throttle_Time, throttle_Y0, throttle_YFinal;
	double elevator_Time, elevator_Y0, elevator_YFinal;
	double V_throttle_A[4], V_throttle_C[4];
	double V_elevator_A[4], V_elevator_C[4];
	double alpha_throttle_A[4], alpha_throttle_C[4];
	double alpha_elevator_A[4], alpha_elevator_C[4];
} P_kv;

typedef struct {
	double *y;
	double *f[4];
} ODE4_IntgData;

typedef struct {
	double t;              /* current (minor or major) time */
	double stepSize;
	unsigned long clockTick;
	int minorTimeStep;
	double *contStates;    /* flat view of kv_X */
	double *derivs;        /* where kv_derivatives writes */
	int nXc;
	ODE4_IntgData intgData;
	double odeY[NXC];
	double odeF[4][NXC];
} RT_MODEL_kv;

B_kv kv_B;
X_kv kv_X;
ExtY_kv kv_Y;
P_kv kv_P;
static RT_MODEL_kv kv_M_;
RT_MODEL_kv *const kv_M = &kv_M_;

/* --- the block library --------------------------------------------- */

static void
step_output(double t, double time, double y0, double yfinal, double *y)
{
	*y = t < time ? y0 : yfinal;
}

static void
tf_output(const double *C, const double *x, int n, double *y)
{
	int i;

	*y = 0.0;
	for (i = 0; i < n; i++)
		*y += C[i] * x[i];
}

static void
tf_derivatives(const double *A, const double *x, double u, int n, double *dx)
{
	int i;

	dx[0] = u;
	for (i = 0; i < n; i++)
		dx[0] += -A[i] * x[i];
	for (i = 1; i < n; i++)
		dx[i] = x[i - 1];
}

static void
sum2_output(double u1, double u2, double *y)
{
	*y = u1 + u2;
}

static void
outport_output(double u, double *y)
{
	*y = u;
}

/* --- the model ------------------------------------------------------ */

static void
kv_output(void)
{
	const double t = kv_M->t;

	step_output(t, kv_P.throttle_Time, kv_P.throttle_Y0, kv_P.throttle_YFinal, &kv_B.throttle);
	step_output(t, kv_P.elevator_Time, kv_P.elevator_Y0, kv_P.elevator_YFinal, &kv_B.elevator);
	tf_output(kv_P.V_throttle_C, kv_X.V_throttle_CSTATE, 4, &kv_B.V_throttle);
	tf_output(kv_P.V_elevator_C, kv_X.V_elevator_CSTATE, 4, &kv_B.V_elevator);
	tf_output(kv_P.alpha_throttle_C, kv_X.alpha_throttle_CSTATE, 4, &kv_B.alpha_throttle);
	tf_output(kv_P.alpha_elevator_C, kv_X.alpha_elevator_CSTATE, 4, &kv_B.alpha_elevator);
	sum2_output(kv_B.V_throttle, kv_B.V_elevator, &kv_B.sum_V);
	sum2_output(kv_B.alpha_throttle, kv_B.alpha_elevator, &kv_B.sum_alpha);
	outport_output(kv_B.V_throttle, &kv_Y.V_from_throttle);
	outport_output(kv_B.V_elevator, &kv_Y.V_from_elevator);
	outport_output(kv_B.alpha_throttle, &kv_Y.alpha_from_throttle);
	outport_output(kv_B.alpha_elevator, &kv_Y.alpha_from_elevator);
	outport_output(kv_B.sum_V, &kv_Y.dV);
	outport_output(kv_B.sum_alpha, &kv_Y.dalpha);
}

static void
kv_derivatives(void)
{
	XDot_kv *xdot = (XDot_kv *)kv_M->derivs;

	tf_derivatives(kv_P.V_throttle_A, kv_X.V_throttle_CSTATE, kv_B.throttle, 4, xdot->V_throttle_CSTATE);
	tf_derivatives(kv_P.V_elevator_A, kv_X.V_elevator_CSTATE, kv_B.elevator, 4, xdot->V_elevator_CSTATE);
	tf_derivatives(kv_P.alpha_throttle_A, kv_X.alpha_throttle_CSTATE, kv_B.throttle, 4, xdot->alpha_throttle_CSTATE);
	tf_derivatives(kv_P.alpha_elevator_A, kv_X.alpha_elevator_CSTATE, kv_B.elevator, 4, xdot->alpha_elevator_CSTATE);
}

/* The generic fixed-step ODE4 update: x is the flat state vector, and
 * every stage goes through the model's outputs and derivatives. */
static void
ode4_update_continuous_states(RT_MODEL_kv *M)
{
	const double t = M->t, h = M->stepSize;
	double *x = M->contStates;
	double *y = M->intgData.y;
	double *f0 = M->intgData.f[0], *f1 = M->intgData.f[1];
	double *f2 = M->intgData.f[2], *f3 = M->intgData.f[3];
	const int nXc = M->nXc;
	double temp;
	int i;

	M->minorTimeStep = 1;
	memcpy(y, x, (size_t)nXc * sizeof(double));
	M->derivs = f0;
	kv_derivatives();

	temp = 0.5 * h;
	for (i = 0; i < nXc; i++)
		x[i] = y[i] + temp * f0[i];
	M->t = t + temp;
	M->derivs = f1;
	kv_output();
	kv_derivatives();

	for (i = 0; i < nXc; i++)
		x[i] = y[i] + temp * f1[i];
	M->derivs = f2;
	kv_output();
	kv_derivatives();

	for (i = 0; i < nXc; i++)
		x[i] = y[i] + h * f2[i];
	M->t = t + h;
	M->derivs = f3;
	kv_output();
	kv_derivatives();

	temp = h / 6.0;
	for (i = 0; i < nXc; i++)
		x[i] = y[i] + temp * (f0[i] + 2.0 * f1[i] + 2.0 * f2[i] + f3[i]);
	M->minorTimeStep = 0;
}

void
sl_step(void)
{
	kv_output();
	ode4_update_continuous_states(kv_M);
	kv_M->clockTick++;
	kv_M->t = (double)kv_M->clockTick * kv_M->stepSize;
}

void
sl_initialize(double h)
{
	int i, j;

	kv_P.throttle_Time = 0.0; kv_P.throttle_Y0 = 0.0; kv_P.throttle_YFinal = 1.0;
	kv_P.elevator_Time = 0.0; kv_P.elevator_Y0 = 0.0; kv_P.elevator_YFinal = 1.0;
	for (i = 0; i < 4; i++) {
		/* Simulink order: A[i] multiplies x[i] = d^(3-i) of the
		 * lowest state, C[i] likewise. */
		kv_P.V_throttle_A[i] = kv_den[i + 1] / kv_den[0];
		kv_P.V_elevator_A[i] = kv_den[i + 1] / kv_den[0];
		kv_P.alpha_throttle_A[i] = kv_den[i + 1] / kv_den[0];
		kv_P.alpha_elevator_A[i] = kv_den[i + 1] / kv_den[0];
		kv_P.V_throttle_C[i] = kv_num[0][i] / kv_den[0];
		kv_P.V_elevator_C[i] = kv_num[1][i] / kv_den[0];
		kv_P.alpha_throttle_C[i] = kv_num[2][i] / kv_den[0];
		kv_P.alpha_elevator_C[i] = kv_num[3][i] / kv_den[0];
	}
	memset(&kv_X, 0, sizeof kv_X);
	memset(&kv_B, 0, sizeof kv_B);
	memset(&kv_Y, 0, sizeof kv_Y);
	kv_M->t = 0.0;
	kv_M->stepSize = h;
	kv_M->clockTick = 0;
	kv_M->minorTimeStep = 0;
	kv_M->contStates = (double *)&kv_X;
	kv_M->nXc = NXC;
	kv_M->intgData.y = kv_M->odeY;
	for (j = 0; j < 4; j++)
		kv_M->intgData.f[j] = kv_M->odeF[j];
	kv_M->derivs = kv_M->odeF[0];
}

double
sl_state(int tf, int j)
{
	const double *x = (const double *)&kv_X;

	return x[tf * 4 + (3 - j)];
}
