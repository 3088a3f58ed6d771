/*
 * blocklib.h - what the block family files (blocks*.c) share: parameter
 * access and checks, coefficients, and the port and width rules many
 * kinds have in common.  Each check reports its own error (naming the
 * block, the parameter and what was expected) and returns 0.
 */
#ifndef BLOCKC_BLOCKLIB_H
#define BLOCKC_BLOCKLIB_H

#include "../blockc.h"

/* The value of parameter `name` of b (internal error if b has none). */
const Value *bk_pval(const Block *b, const char *name);
const char *bk_typename(const Block *b);            /* "Gain" */
/* A constant integer parameter >= lo, into *out. */
int bk_intparam(const Block *b, const char *name, int lo, int *out);
int bk_needscalar(const Block *b, const char *name);
/* A scalar, or a vector of w elements. */
int bk_needwidth(const Block *b, const char *name, int w);
int bk_finite(const Block *b, const char *name);    /* no inf or nan */
/* After realize has checked lo <= hi (lo < hi when strict) on the
 * values in the diagram: where either depends on a tunable parameter,
 * the run checks it again on its own values, failing with msg
 * (<m>_check_params). */
void bk_runtime_check(Block *b, const Term *lo, const Term *hi, int strict,
                      const char *msg);
/* Adds a coefficient vector (see Coef); returns its index. */
int bk_addcoef(Block *b, const char *name, Term **t, int n);
int bk_valcoef(Block *b, const char *name);         /* from a parameter */
/* Every input has width 1 or w. */
int bk_inputs_fit(const Block *b, int w);
void bk_allft(Block *b);                            /* every input feeds through */
/* The widest input (0 if one is unknown and not force). */
int bk_maxin(const Block *b, int force);
void bk_put(Emit *e, const char *s);                /* appends to e->b */
/* For BlockOps.emit_pre: the name of b's local `tag` in the function
 * being written, "<block>_<tag><sfx>", read (bk_local) or declared
 * (bk_localdef, for a declaration written between emit_decl and
 * emit_decl_end); and its declaration "\tconst <type> <name> = <fmt,
 * ...>;\n" appended to e->b, whose arguments' reads are its own. */
const char *bk_local(const Emit *e, const Block *b, const char *tag);
const char *bk_localdef(const Emit *e, const Block *b, const char *tag);
void bk_decl(Emit *e, const Block *b, const char *type, const char *tag,
             const char *fmt, ...);
/* 1 if input `port` of b is a constant 0 in every element: driven by a
 * Constant whose value is all zeros and not tunable (still air, say), so
 * that the block may leave out what the input multiplies. */
int bk_in_zero(const Model *m, const Block *b, int port);

/* Shared BlockOps pieces. */
int bk_ports_src(Block *b);                         /* no input, one output */
int bk_ports_siso(Block *b);                        /* one input, one output */
int bk_width_one(Block *b, int force);              /* output width 1 */
int bk_elementwise_widths(Block *b, int force);     /* width of the widest input */
int bk_elementwise_realize(Block *b);               /* all ft, inputs fit */
/* Mux and Concatenate: the inputs one after the other. */
int bk_concat_widths(Block *b, int force);
void bk_concat_output(Emit *e, const Block *b, int port, int i);
/* Each names[i] a finite scalar, made a coefficient in order. */
int bk_scalars_realize(Block *b, const char *const *names);
int bk_clock_realize(Block *b);                     /* nothing to realize */
/* Blocks with an initial condition `ic` on input 0: the output is as
 * wide as a vector ic, else as the input; the two must agree. */
int bk_ic_widths(Block *b, int force);
int bk_ic_fits(const Block *b);
void bk_zero_init(Emit *e, const Block *b, int i);  /* "0.0" */

/* The sample period of b's discrete rate, as a C literal
 * (blocks_discrete.c). */
const char *bk_period(Emit *e, const Block *b);
/* Whether parameter `name` is a vector of finite values, or empty when
 * empty_ok; reports it if not (blocks_discrete.c). */
int bk_coefvector(const Block *b, const char *name, int empty_ok);

/* The index of text parameter `param` of b in the NULL-terminated
 * words, or -1 after reporting that it is none of them. */
int bk_word(const Block *b, const char *param, const char *const *words);
/* The same index for a block whose ports() (or realize()) checked the
 * parameter with bk_word already: an internal error if it is none. */
int bk_theword(const Block *b, const char *param, const char *const *words);

/* BlockOps.zcs and emit_zc of the kinds with one zero-crossing surface
 * per output element, input 0's element itself (blocks_nonlinear.c). */
int bk_zc_width(const Block *b);

/* 1 for an Integrator with stateport=yes (blocks.c): elaborate.c gives
 * its output to an IntegratorOutput and keeps the state port. */
int bk_int_stateport(const Block *b);
void bk_zc_input(Emit *e, const Block *b, int j);

/* Reset and trigger edges: a signal's value now against the one at the
 * previous major step (or hit), as Simulink defines them: rising from
 * <= 0 to > 0 or from < 0 to 0, falling from >= 0 to < 0 or from > 0 to
 * 0; level: while nonzero. */
enum { RS_NONE, RS_RISING, RS_FALLING, RS_EITHER, RS_LEVEL };
extern const char *const bk_resets[];   /* "none", "rising", ... */
/* The condition as C, for kind RS_RISING .. RS_LEVEL. */
const char *bk_edge(int kind, const char *now, const char *before);

/* TriggerPort b's edge (RS_RISING, RS_FALLING or RS_EITHER); whether
 * EnablePort b resets its subsystem's "states" or "outputs". */
int bk_trigger_edge(const Block *b);
int bk_enable_resets(const Block *b, const char *what);

/* Linear blocks, continuous and discrete: they realize alike (states in
 * Block.nx; a discrete kind moves them to Block.nd).  A transfer function
 * gets coefficients a (den[1..n]/den[0]), c (output row), d (direct
 * term) in controllable canonical form; a state space keeps A, B, C, D
 * and x0. */
enum { TF_A, TF_C, TF_D };
enum { SS_A, SS_B, SS_C, SS_D, SS_X0 };
int bk_tf_realize(Block *b);
/* The same from the nn numerator and nd denominator terms, in
 * descending powers, leading zeros stripped (DiscreteFilter and
 * DiscreteZeroPole make theirs); b->ft[0] is 0 and in[0] scalar. */
int bk_tf_terms(Block *b, Term **num, int nn, Term **den, int nd);
/* A zero-pole kind (ZeroPole, DiscreteZeroPole): gain (s - zeros(1))...
 * / ((s - poles(1))...), real zeros and poles, expanded and realized
 * as bk_tf_terms does; states in Block.nx (blocks_discrete.c). */
int bk_zp_realize(Block *b);
int bk_ss_widths(Block *b, int force);
int bk_ss_realize(Block *b);
/* Their code over n states that x spells (emit_x, or emit_mem for the
 * discrete kinds): a transfer function's output and its last state's
 * derivative or next value (u - a_n x1 - ... - a_1 xn); a state space's
 * output element i and row i of A x + B u. */
typedef const char *(*StateText)(Emit *e, const Block *b, int i);
void bk_tf_output(Emit *e, const Block *b, int n, StateText x);
void bk_tf_last(Emit *e, const Block *b, int n, StateText x);
void bk_ss_output(Emit *e, const Block *b, int i, int n, StateText x);
void bk_ss_row(Emit *e, const Block *b, int i, int n, StateText x);

#endif
