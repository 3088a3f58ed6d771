/*
 * brt_model.h - the contract between code that blockc generates and the
 * blockc runtime (brt).
 *
 * A generated model <m> defines four plain structs that hold only doubles
 * (and nothing but arrays of doubles as fields):
 *
 *   <m>_Inputs   t0 first, then per root Inport: value at t0, rate per second
 *   <m>_Outputs  per root Outport: its value
 *   <m>_States   per state-owning block: its continuous states; then,
 *                in models with memory, the memory (a step counter,
 *                discrete states, held outputs) that only update() sets
 *   <m>_Params   tunable model parameters, then block coefficients derived
 *                from them by <m>_derive_params
 *
 * and a constant descriptor `const brt_Model <m>_model` whose function
 * pointers take those structs as void pointers.  The runtime never looks
 * inside a struct except through the brt_Field offsets of the descriptor,
 * so one runtime serves every model and every backend.
 *
 * All per-instance functions carry BLOCKC_HOSTDEV, which is empty for C and
 * `__host__ __device__` under nvcc, so the same model source compiles into a
 * CUDA kernel.  The structs handed to one call must not overlap (the step
 * functions declare them BLOCKC_RESTRICT).  None of them allocates or touches mutable global state: N
 * instances are N sets of structs.
 */
#ifndef BRT_MODEL_H
#define BRT_MODEL_H

#include <stddef.h>

#if defined(__CUDACC__)
#define BLOCKC_HOSTDEV __host__ __device__
#else
#define BLOCKC_HOSTDEV
#endif

/* The parts of a function that blockc splits (models of many blocks)
 * stay functions of their own, so that each is compiled at its size. */
#if defined(__CUDACC__)
#define BLOCKC_NOINLINE __noinline__
#elif defined(__GNUC__)
#define BLOCKC_NOINLINE __attribute__((noinline))
#else
#define BLOCKC_NOINLINE
#endif

/* The structs handed to one call never overlap; saying so lets the C
 * compiler keep values in registers and vectorise lane loops. */
#if defined(__cplusplus)
#define BLOCKC_RESTRICT __restrict__
#else
#define BLOCKC_RESTRICT restrict
#endif

/* The fixed-step methods a generated model can carry, in order of
 * accuracy (brt_Model.methods says which it does).  BRT_NMETHODS is also
 * "no fixed-step method" (CVODE). */
typedef enum {
	BRT_EULER,   /* ode1, forward Euler, 1 stage, order 1 */
	BRT_HEUN,    /* ode2, Heun, 2 stages, order 2 */
	BRT_BS3,     /* ode3, Bogacki-Shampine, 3 stages, order 3 */
	BRT_RK4,     /* ode4, classical Runge-Kutta, 4 stages, order 4 */
	BRT_DP5,     /* ode5, Dormand-Prince 5th-order solution, 6 stages */
	BRT_NMETHODS
} brt_Method;

/* Every spelling of each method, for the diagram's <solver method=...>
 * and the runtime's --solver: X(name, method). */
#define BRT_METHOD_NAMES(X) \
	X("euler", BRT_EULER) X("ode1", BRT_EULER) \
	X("heun", BRT_HEUN) X("ode2", BRT_HEUN) \
	X("bs3", BRT_BS3) X("bogacki-shampine", BRT_BS3) X("ode3", BRT_BS3) \
	X("rk4", BRT_RK4) X("ode4", BRT_RK4) \
	X("dp5", BRT_DP5) X("dormand-prince", BRT_DP5) X("ode5", BRT_DP5)

/* One named field of a model struct: `width` doubles at byte `offset`.
 * For inputs, `rate_offset` locates the matching rate-of-change field;
 * it is 0 for every other kind of field. */
typedef struct {
	const char *name;   /* signal, state or parameter name, e.g. "den" */
	const char *block;  /* hierarchical path of the owning block, or "" */
	size_t offset;
	size_t rate_offset;
	int width;
} brt_Field;

/* A ToFile block: its input (`field`, of the Outputs struct; name and
 * block its path) goes to a CSV of its own at path `file`, relative to
 * the working directory, a row every `decimation` major steps and at the
 * last one, written as the main trace is (runtime/tofile.c). */
typedef struct {
	const char *file;
	brt_Field field;
	long long decimation;
} brt_ToFile;

typedef struct brt_Model {
	const char *name;
	const char *hash;        /* FNV-1a of the flattened model, hex */
	brt_Method method;       /* solver, step and stop from the diagram */
	double step_size;
	double stop_time;

	size_t sizeof_inputs, sizeof_outputs, sizeof_states, sizeof_params;
	int ninputs;  const brt_Field *input_fields;
	int noutputs; const brt_Field *output_fields;
	int nstates;  const brt_Field *state_fields;  /* nx scalars in all */
	int nx;
	int ntunable; const brt_Field *tunable_fields; /* settable by --param */

	/* Fills p with the diagram's parameter values, derived fields included. */
	void (*default_params)(void *p);
	/* Recomputes p's derived fields after tunable ones changed. */
	void (*derive_params)(void *p);
	/* Sets the initial states. */
	void (*init)(void *x, const void *p);
	/* y = outputs at time t. */
	void (*outputs)(double t, const void *x, const void *u, const void *p, void *y);
	/* dx = dx/dt at time t. */
	void (*derivatives)(double t, const void *x, const void *u, const void *p, void *dx);
	/* Advances x from t to t + h with the given fixed-step method. */
	void (*step)(brt_Method m, double t, double h, void *x, const void *u, const void *p);
	/* Keeps states inside their limits (limited integrators); called after
	 * every step by variable-step solvers too. */
	void (*project)(void *x, const void *p);
	/* Writes up to cap discontinuity times (Step blocks) into times, in
	 * increasing order; returns how many there are. */
	int (*events)(const void *p, double *times, int cap);
	/* Models with memory (discrete states, held outputs; they follow the
	 * continuous states in the States struct): the major-step update at
	 * time t, which step() calls first and a variable-step solver calls
	 * at every major time; NULL when the model has none. */
	void (*update)(double t, void *x, const void *u, const void *p);
	/* 1 when the model has discrete rates: they are counted in steps of
	 * step_size, so a run must keep that step. */
	int fixed_step;
	/* The fixed-step methods generated, bit 1u << brt_Method each (the
	 * diagram's method, and those its solvers attribute or blockc
	 * --solvers asked for); step() takes no other.  0: all of them. */
	unsigned methods;
	/* The coefficients derived from tunable parameters that are finite
	 * with the diagram's values: a run's values must make them finite
	 * too (brt_check_params). */
	int nderived; const brt_Field *derived_fields;
	/* NULL if p (derived) meets the conditions on tunable parameters
	 * that blockc checked on the diagram's values, else the one it does
	 * not meet; the member is NULL when the model has none. */
	const char *(*check_params)(const void *p);
	/* 1: a tunable parameter must be finite, as blockc requires of the
	 * diagram's (generated models); 0: the model takes any value (a
	 * hand-written model may, the runtime's tests inject inf so). */
	int finite_params;
	/* 1 when the model's memory (update above) is only the lookup tables'
	 * search hints, which change how fast a table is read and never what
	 * it gives: trim and linearize then take the model as continuous. */
	int memory_hints;
	/* Zero-crossing surfaces (--solver cvode): nzc of them, g[0 .. nzc)
	 * = zcross(t, x, u, p, g) at a stage time, each changing sign where
	 * the right-hand side or the memory jumps; zc_update (NULL without
	 * memory) updates the continuous-rate memory at a crossing located
	 * between major times.  0 and NULL when the model has none. */
	int nzc;
	void (*zcross)(double t, const void *x, const void *u, const void *p,
	               double *g);
	void (*zc_update)(double t, void *x, const void *u, const void *p);
	/* The sinks, whose inputs are fields of the Outputs struct that are
	 * no outputs (the counts side by side, which packs the struct).
	 * StopSimulation blocks (name and block: the block's path), each
	 * the block's input as the outputs function leaves it: a run ends at
	 * the first major step whose outputs leave an element of one of them
	 * nonzero (NaN included), after that step's row (brt_stop_hit).
	 * Display blocks (name: the block's label, or its path), printed once
	 * on stderr after a run's last major time (brt_display).  ToFile
	 * blocks, written to files of their own (runtime/tofile.c). */
	int nstops, ndisplays;
	const brt_Field *stop_fields, *display_fields;
	const brt_ToFile *tofiles;
	int ntofiles;
} brt_Model;

/* 1 at the sample hits of a discrete rate of `ticks` steps from step
 * `phase`, tick being the number of major steps taken (exact as a double
 * up to 2^53 steps). */
static inline BLOCKC_HOSTDEV int
brt_hit(double tick, long ticks, long phase)
{
	long long k = (long long)tick - phase;
	return k >= 0 && k % ticks == 0;
}

#endif
