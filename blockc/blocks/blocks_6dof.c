/*
 * blocks_6dof.c - the rigid-body equations of motion: SixDofBody (flat
 * earth, fixed mass) and SixDofEcef (rotating ellipsoidal earth, variable
 * mass and inertia), and SixDofAccel, the companion that blockc makes
 * for their acceleration outputs.
 *
 * The equations live once, in runtime/brt_sixdof.h (its comment states
 * them, the states and how |q| is kept at 1); the code of these blocks
 * declares the state pieces and the frames they need as const locals
 * (emit_pre) and reads the outputs from them.  Locals no output reads
 * are pruned, so a model pays only for the outputs it wires.
 *
 * The initial states are coefficients: terms built here from the
 * parameters (position from latitude, longitude and height; the attitude
 * quaternion as a product of single-axis ones), so they fold to literals
 * for constant parameters and are computed by <m>_derive_params when a
 * parameter is tunable: a reposition is a --param away.
 *
 * Accelerations depend on the force and moment inputs while every other
 * output depends on the states alone; the blocks say so through
 * BlockOps.late_port, and elaborate.c moves the acceleration outputs to a
 * SixDofAccel block (Block.port: the index of the block it serves) when
 * a diagram reads them.  The block itself thus has no feedthrough, and
 * gravity computed from its position closes no algebraic loop.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

/* ---- terms ------------------------------------------------------------ */

static Term *K(double v) { return term_const(v); }
static Term *add(Term *a, Term *b) { return term_binary(TM_ADD, a, b); }
static Term *sub(Term *a, Term *b) { return term_binary(TM_SUB, a, b); }
static Term *mul(Term *a, Term *b) { return term_binary(TM_MUL, a, b); }
static Term *dvd(Term *a, Term *b) { return term_binary(TM_DIV, a, b); }
static Term *fsin(Term *a) { return term_call("sin", a, NULL); }
static Term *fcos(Term *a) { return term_call("cos", a, NULL); }
static Term *fsqrt(Term *a) { return term_call("sqrt", a, NULL); }

/* Element i of parameter name. */
static Term *
el(const Block *b, const char *name, int i)
{
	return bk_pval(b, name)->e[i];
}

typedef struct {
	Term *q[4];
} TQ;

/* The Hamilton product a (x) b.  With brt_quat_dcm's convention,
 * C_ac = C_ab C_bc has the quaternion q_bc (x) q_ab. */
static TQ
tq_mul(TQ a, TQ b)
{
	TQ r;
	r.q[0] = sub(sub(sub(mul(a.q[0], b.q[0]), mul(a.q[1], b.q[1])),
	                 mul(a.q[2], b.q[2])), mul(a.q[3], b.q[3]));
	r.q[1] = add(add(mul(a.q[0], b.q[1]), mul(a.q[1], b.q[0])),
	             sub(mul(a.q[2], b.q[3]), mul(a.q[3], b.q[2])));
	r.q[2] = add(add(mul(a.q[0], b.q[2]), mul(a.q[2], b.q[0])),
	             sub(mul(a.q[3], b.q[1]), mul(a.q[1], b.q[3])));
	r.q[3] = add(add(mul(a.q[0], b.q[3]), mul(a.q[3], b.q[0])),
	             sub(mul(a.q[1], b.q[2]), mul(a.q[2], b.q[1])));
	return r;
}

/* The quaternion of the frame rotation R_axis(angle), axis 1, 2 or 3. */
static TQ
tq_axis(int axis, Term *angle)
{
	Term *half = mul(K(0.5), angle);
	TQ r;
	int i;
	for (i = 1; i < 4; i++)
		r.q[i] = K(0);
	r.q[0] = fcos(half);
	r.q[axis] = fsin(half);
	return r;
}

/* The 3-2-1 Euler angles [phi theta psi] as a quaternion. */
static TQ
tq_euler(const Block *b)
{
	return tq_mul(tq_mul(tq_axis(3, el(b, "euler", 2)),
	                     tq_axis(2, el(b, "euler", 1))),
	              tq_axis(1, el(b, "euler", 0)));
}

/* Row-major DCM of a unit quaternion. */
static void
tq_dcm(TQ q, Term **c)
{
	Term *a = q.q[0], *b = q.q[1], *d = q.q[2], *e = q.q[3];
	Term *two = K(2);
	c[0] = sub(sub(add(mul(a, a), mul(b, b)), mul(d, d)), mul(e, e));
	c[1] = mul(two, add(mul(b, d), mul(a, e)));
	c[2] = mul(two, sub(mul(b, e), mul(a, d)));
	c[3] = mul(two, sub(mul(b, d), mul(a, e)));
	c[4] = sub(sub(add(mul(a, a), mul(d, d)), mul(b, b)), mul(e, e));
	c[5] = mul(two, add(mul(d, e), mul(a, b)));
	c[6] = mul(two, add(mul(b, e), mul(a, d)));
	c[7] = mul(two, sub(mul(d, e), mul(a, b)));
	c[8] = sub(sub(add(mul(a, a), mul(e, e)), mul(b, b)), mul(d, d));
}

/* ---- checks ----------------------------------------------------------- */

static int
need3(const Block *b, const char *name)
{
	if (value_len(bk_pval(b, name)) == 3)
		return 1;
	diag_error(b->loc, "parameter '%s' of %s '%s' must have 3 elements, "
	           "not %d", name, bk_typename(b), b->path,
	           value_len(bk_pval(b, name)));
	return 0;
}

/* A constant scalar parameter must be > lo (strict) or >= lo. */
static int
needmin(Block *b, const char *name, double lo, int strict, const char *what)
{
	const Term *t;
	if (!bk_needscalar(b, name))
		return 0;
	t = bk_pval(b, name)->e[0];
	if (!isfinite(t->val) || (strict ? t->val <= lo : t->val < lo)) {
		diag_error(b->loc, "parameter '%s' of %s '%s' is %g; it must be %s",
		           name, bk_typename(b), b->path, t->val, what);
		return 0;
	}
	bk_runtime_check(b, term_const(lo), t, strict, xprintf("parameter '%s' "
	                 "of %s '%s' must be %s", name, bk_typename(b), b->path,
	                 what));
	return 1;
}

/* Input `port` must have one of the widths w1, w2 (w2 0: only w1). */
static int
inwidth(const Block *b, int port, int w1, int w2, const char *what)
{
	int w = b->in[port].width;
	if (w == w1 || (w2 && w == w2))
		return 1;
	if (w2)
		diag_error(b->in[port].loc, "wrong vector size: input %d of %s '%s' "
		           "(%s) has width %d, expected %d or %d", port + 1,
		           bk_typename(b), b->path, what, w, w1, w2);
	else
		diag_error(b->in[port].loc, "wrong vector size: input %d of %s '%s' "
		           "(%s) has width %d, expected %d", port + 1,
		           bk_typename(b), b->path, what, w, w1);
	return 0;
}

/* The inertia parameter as 9 terms: a 3x3 matrix, or 3 principal
 * moments.  Constant ones must be symmetric with a positive determinant. */
static int
inertia_terms(const Block *b, Term **I)
{
	const Value *v = bk_pval(b, "inertia");
	int n = value_len(v), i;

	if (n == 3) {
		for (i = 0; i < 9; i++)
			I[i] = i % 4 == 0 ? v->e[i / 4] : K(0);
	} else if (n == 9) {
		for (i = 0; i < 9; i++)
			I[i] = v->e[i];
	} else {
		diag_error(b->loc, "parameter 'inertia' of %s '%s' must be a 3x3 "
		           "matrix or 3 principal moments, not %d elements",
		           bk_typename(b), b->path, n);
		return 0;
	}
	if (value_is_const(v)) {
		double m[9], det, scale = 0;
		for (i = 0; i < 9; i++) {
			m[i] = I[i]->val;
			if (fabs(m[i]) > scale)
				scale = fabs(m[i]);
		}
		det = m[0] * (m[4] * m[8] - m[5] * m[7]) -
		      m[1] * (m[3] * m[8] - m[5] * m[6]) +
		      m[2] * (m[3] * m[7] - m[4] * m[6]);
		if (fabs(m[1] - m[3]) > 1e-12 * scale ||
		    fabs(m[2] - m[6]) > 1e-12 * scale ||
		    fabs(m[5] - m[7]) > 1e-12 * scale) {
			diag_error(b->loc, "the inertia of %s '%s' is not symmetric",
			           bk_typename(b), b->path);
			return 0;
		}
		if (!(det > 0) || !isfinite(det) || m[0] <= 0 || m[4] <= 0 ||
		    m[8] <= 0) {
			diag_error(b->loc, "the inertia of %s '%s' is not positive "
			           "definite", bk_typename(b), b->path);
			return 0;
		}
	}
	return 1;
}

/* The inverse of the 3x3 term matrix m, by cofactors. */
static void
inverse_terms(Term **m, Term **r)
{
	Term *det;
	int i;
	r[0] = sub(mul(m[4], m[8]), mul(m[5], m[7]));
	r[1] = sub(mul(m[2], m[7]), mul(m[1], m[8]));
	r[2] = sub(mul(m[1], m[5]), mul(m[2], m[4]));
	r[3] = sub(mul(m[5], m[6]), mul(m[3], m[8]));
	r[4] = sub(mul(m[0], m[8]), mul(m[2], m[6]));
	r[5] = sub(mul(m[2], m[3]), mul(m[0], m[5]));
	r[6] = sub(mul(m[3], m[7]), mul(m[4], m[6]));
	r[7] = sub(mul(m[1], m[6]), mul(m[0], m[7]));
	r[8] = sub(mul(m[0], m[4]), mul(m[1], m[3]));
	det = add(add(mul(m[0], r[0]), mul(m[1], r[3])), mul(m[2], r[6]));
	for (i = 0; i < 9; i++)
		r[i] = dvd(r[i], det);
}

static Term **
terms(int n)
{
	return xalloc((size_t)n * sizeof(Term *));
}

/* ---- emitting ---------------------------------------------------------- */

/* "brt_v3(in0, in1, in2)" of input port, or of states at..at+2. */
static const char *
in3(Emit *e, const Block *b, int port)
{
	return xprintf("brt_v3(%s, %s, %s)", emit_in(e, b, port, 0),
	               emit_in(e, b, port, 1), emit_in(e, b, port, 2));
}

static const char *
x3(Emit *e, const Block *b, int at)
{
	return xprintf("brt_v3(%s, %s, %s)", emit_x(e, b, at),
	               emit_x(e, b, at + 1), emit_x(e, b, at + 2));
}

static const char *
coef3(Emit *e, const Block *b, int c)
{
	return xprintf("brt_v3(%s, %s, %s)", emit_coef(e, b, c, 0),
	               emit_coef(e, b, c, 1), emit_coef(e, b, c, 2));
}

/* "brt_m3(...)" of 9 elements of input port (3: a diagonal), or of a
 * coefficient. */
static const char *
in33(Emit *e, const Block *b, int port)
{
	Buf s = {0};
	const char *r;
	int i, diag = b->in[port].width == 3;
	buf_puts(&s, "brt_m3(");
	for (i = 0; i < 9; i++)
		buf_printf(&s, "%s%s", i ? ", " : "",
		           !diag ? emit_in(e, b, port, i)
		           : i % 4 ? "0.0" : emit_in(e, b, port, i / 4));
	buf_putc(&s, ')');
	r = xstrdup(s.s);
	free(s.s);
	return r;
}

static const char *
coef33(Emit *e, const Block *b, int c)
{
	Buf s = {0};
	const char *r;
	int i;
	buf_puts(&s, "brt_m3(");
	for (i = 0; i < 9; i++)
		buf_printf(&s, "%s%s", i ? ", " : "", emit_coef(e, b, c, i));
	buf_putc(&s, ')');
	r = xstrdup(s.s);
	free(s.s);
	return r;
}

/* "const brt_X13 <b>_xs = {{x0, ..., x12}};" */
static void
decl_states(Emit *e, const Block *b)
{
	const char *name = bk_localdef(e, b, "xs");
	int i;

	emit_decl(e);
	buf_printf(e->b, "\tconst brt_X13 %s = {\n\t\t{", name);
	for (i = 0; i < 13; i++)
		buf_printf(e->b, "%s%s", !i ? "" : i % 4 ? ", " : ",\n\t\t ",
		           emit_x(e, b, i));
	buf_puts(e->b, "}\n\t};\n");
	emit_decl_end(e, name);
}

/* ---- SixDofBody ------------------------------------------------------- */

enum { SB_MASS, SB_I, SB_IINV, SB_K, SB_X0 };
enum { SB_XE, SB_VE, SB_EUL, SB_DCM, SB_VB, SB_W, SB_Q, SB_LATE,
       SB_NOUT = SB_LATE + 2 };

static int
body_ports(Block *b)
{
	b->nin = 2;
	b->nout = SB_NOUT;
	return 1;
}

static int
body_widths(Block *b, int force)
{
	static const int w[SB_NOUT] = {3, 3, 3, 9, 3, 3, 4, 3, 3};
	(void)force;
	memcpy(b->out_width, w, (size_t)b->nout * sizeof *w);
	return 1;
}

static int
body_realize(Block *b)
{
	Term *I[9], **inv = terms(9), **x0 = terms(13), *c[9], *nq;
	const Value *qv = bk_pval(b, "quaternion");
	TQ q;
	int i, ok = 1;

	b->nx = 13;
	ok &= inwidth(b, 0, 3, 0, "force");
	ok &= inwidth(b, 1, 3, 0, "moment");
	ok &= needmin(b, "mass", 0, 1, "positive");
	ok &= needmin(b, "qgain", 0, 0, "0 or more (1/s)");
	ok &= need3(b, "position") & need3(b, "velocity") & need3(b, "euler") &
	      need3(b, "rates");
	ok &= inertia_terms(b, I);
	if (value_len(qv) != 0 && value_len(qv) != 4) {
		diag_error(b->loc, "parameter 'quaternion' of SixDofBody '%s' must "
		           "have 4 elements (or none: the attitude is 'euler')",
		           b->path);
		ok = 0;
	}
	if (!ok)
		return 0;
	if (value_len(qv) == 4) {
		nq = fsqrt(add(add(mul(qv->e[0], qv->e[0]), mul(qv->e[1], qv->e[1])),
		               add(mul(qv->e[2], qv->e[2]), mul(qv->e[3], qv->e[3]))));
		if (term_is_const(nq) && !(nq->val > 0 && isfinite(nq->val))) {
			diag_error(b->loc, "parameter 'quaternion' of SixDofBody '%s' is "
			           "not a rotation: its norm is %g", b->path, nq->val);
			return 0;
		}
		bk_runtime_check(b, term_const(0.0), nq, 1, xprintf("parameter "
		                 "'quaternion' of SixDofBody '%s' is not a rotation: "
		                 "its norm is 0", b->path));
		for (i = 0; i < 4; i++)
			q.q[i] = dvd(qv->e[i], nq);
	} else
		q = tq_euler(b);
	bk_valcoef(b, "mass");
	bk_addcoef(b, "inertia", memcpy(terms(9), I, sizeof I), 9);
	inverse_terms(I, inv);
	bk_addcoef(b, "inertia_inv", inv, 9);
	bk_valcoef(b, "qgain");
	/* position; velocity in the earth frame from the body's; q; rates */
	tq_dcm(q, c);
	for (i = 0; i < 3; i++) {
		const Value *vb = bk_pval(b, "velocity");
		x0[i] = el(b, "position", i);
		x0[3 + i] = add(add(mul(c[i], vb->e[0]), mul(c[3 + i], vb->e[1])),
		                mul(c[6 + i], vb->e[2]));
		x0[10 + i] = el(b, "rates", i);
	}
	for (i = 0; i < 4; i++)
		x0[6 + i] = q.q[i];
	bk_addcoef(b, "x0", x0, 13);
	return 1;
}

static void
body_pre(Emit *e, const Block *b, int deriv)
{
	if (deriv) {
		decl_states(e, b);
		bk_decl(e, b, "brt_X13", "dx", "brt_sixdof_body_deriv(%s, %s, %s, %s, "
		     "%s, %s, %s)", bk_local(e, b, "xs"), in3(e, b, 0), in3(e, b, 1),
		     emit_coef(e, b, SB_MASS, 0), coef33(e, b, SB_I),
		     coef33(e, b, SB_IINV), emit_coef(e, b, SB_K, 0));
		return;
	}
	bk_decl(e, b, "brt_M3", "C", "brt_quat_dcm(brt_q4(%s, %s, %s, %s))",
	     emit_x(e, b, 6), emit_x(e, b, 7), emit_x(e, b, 8), emit_x(e, b, 9));
	bk_decl(e, b, "brt_V3", "eul", "brt_dcm_euler(%s)", bk_local(e, b, "C"));
	bk_decl(e, b, "brt_V3", "vb", "brt_m3_mul(%s, %s)", bk_local(e, b, "C"),
	     x3(e, b, 3));
}

static void
body_output(Emit *e, const Block *b, int port, int i)
{
	switch (port) {
	case SB_XE: bk_put(e, emit_x(e, b, i)); break;
	case SB_VE: bk_put(e, emit_x(e, b, 3 + i)); break;
	case SB_EUL: buf_printf(e->b, "%s.v[%d]", bk_local(e, b, "eul"), i); break;
	case SB_DCM: buf_printf(e->b, "%s.m[%d]", bk_local(e, b, "C"), i); break;
	case SB_VB: buf_printf(e->b, "%s.v[%d]", bk_local(e, b, "vb"), i); break;
	case SB_W: bk_put(e, emit_x(e, b, 10 + i)); break;
	case SB_Q: bk_put(e, emit_x(e, b, 6 + i)); break;
	default: ICE("SixDofBody '%s': output %d is its SixDofAccel's", b->path,
	             port + 1);
	}
}

static void
sixdof_deriv(Emit *e, const Block *b, int i)
{
	buf_printf(e->b, "%s.x[%d]", bk_local(e, b, "dx"), i);
}

static void
sixdof_init(Emit *e, const Block *b, int i)
{
	bk_put(e, emit_coef(e, b, b->ncoef - 1, i));
}

/* ---- SixDofEcef ------------------------------------------------------- */

enum { SE_A, SE_F, SE_W, SE_G, SE_VRE, SE_K, SE_X0 };
enum { SE_XECEF, SE_VECEF, SE_XECI, SE_VECI, SE_LLA, SE_VNED, SE_EUL,
       SE_CBI, SE_CEN, SE_CBN, SE_VB, SE_WBI, SE_WBE, SE_Q, SE_LATE,
       SE_NOUT = SE_LATE + 2 };
enum { SE_IN_F, SE_IN_M, SE_IN_MASS, SE_IN_MDOT, SE_IN_I, SE_IN_IDOT,
       SE_NIN };

static int
ecef_ports(Block *b)
{
	static const char *const frames[] = {"inertial", "earth", "ned", NULL};
	b->nin = SE_NIN;
	b->nout = SE_NOUT;
	return bk_word(b, "ratesframe", frames) >= 0;
}

static int
ecef_widths(Block *b, int force)
{
	static const int w[SE_NOUT] = {3, 3, 3, 3, 3, 3, 3, 9, 9, 9, 3, 3, 3, 4,
	                               3, 3};
	(void)force;
	memcpy(b->out_width, w, (size_t)b->nout * sizeof *w);
	return 1;
}

static int
ecef_realize(Block *b)
{
	static const char *const frames[] = {"inertial", "earth", "ned", NULL};
	Term **x0 = terms(13), *c[9];
	Term *a, *f, *om, *th, *lat, *lon, *h, *e2, *sl, *cl, *so, *co, *N;
	Term *re[3], *ve[3], *cen[9], *vn[3], *ct, *st;
	TQ q;
	int i, frame, ok = 1;

	b->nx = 13;
	ok &= inwidth(b, SE_IN_F, 3, 0, "force");
	ok &= inwidth(b, SE_IN_M, 3, 0, "moment");
	ok &= inwidth(b, SE_IN_MASS, 1, 0, "mass");
	ok &= inwidth(b, SE_IN_MDOT, 1, 0, "mass rate");
	ok &= inwidth(b, SE_IN_I, 9, 3, "inertia");
	ok &= inwidth(b, SE_IN_IDOT, 9, 3, "inertia rate");
	ok &= needmin(b, "a", 0, 1, "positive");
	ok &= needmin(b, "f", 0, 0, "in [0, 1)");
	ok &= bk_needscalar(b, "omega") & bk_needscalar(b, "gst0") &
	      bk_needscalar(b, "latitude") & bk_needscalar(b, "longitude") &
	      bk_needscalar(b, "altitude");
	ok &= needmin(b, "qgain", 0, 0, "0 or more (1/s)");
	ok &= need3(b, "velocity") & need3(b, "euler") & need3(b, "rates") &
	      need3(b, "vre");
	if (ok && bk_pval(b, "f")->e[0]->val >= 1) {
		diag_error(b->loc, "parameter 'f' of SixDofEcef '%s' is %g; it must "
		           "be in [0, 1)", b->path, bk_pval(b, "f")->e[0]->val);
		ok = 0;
	}
	if (ok)
		bk_runtime_check(b, bk_pval(b, "f")->e[0], term_const(1.0), 1,
		                 xprintf("parameter 'f' of SixDofEcef '%s' must be "
		                         "in [0, 1)", b->path));
	if (!ok)
		return 0;
	bk_valcoef(b, "a");
	bk_valcoef(b, "f");
	bk_valcoef(b, "omega");
	bk_valcoef(b, "gst0");
	bk_valcoef(b, "vre");
	bk_valcoef(b, "qgain");

	/* the position: geodetic to ECEF, then to ECI at t = 0 */
	a = el(b, "a", 0);
	f = el(b, "f", 0);
	om = el(b, "omega", 0);
	th = el(b, "gst0", 0);
	lat = el(b, "latitude", 0);
	lon = el(b, "longitude", 0);
	h = el(b, "altitude", 0);
	e2 = mul(f, sub(K(2), f));
	sl = fsin(lat), cl = fcos(lat), so = fsin(lon), co = fcos(lon);
	N = dvd(a, fsqrt(sub(K(1), mul(e2, mul(sl, sl)))));
	re[0] = mul(add(N, h), mul(cl, co));
	re[1] = mul(add(N, h), mul(cl, so));
	re[2] = mul(add(mul(N, sub(K(1), e2)), h), sl);
	ct = fcos(th), st = fsin(th);
	x0[0] = sub(mul(ct, re[0]), mul(st, re[1]));
	x0[1] = add(mul(st, re[0]), mul(ct, re[1]));
	x0[2] = re[2];
	/* the velocity: NED to ECEF, plus the earth's turning, then to ECI */
	cen[0] = mul(K(-1), mul(sl, co)), cen[1] = mul(K(-1), so);
	cen[2] = mul(K(-1), mul(cl, co));
	cen[3] = mul(K(-1), mul(sl, so)), cen[4] = co;
	cen[5] = mul(K(-1), mul(cl, so));
	cen[6] = cl, cen[7] = K(0), cen[8] = mul(K(-1), sl);
	for (i = 0; i < 3; i++)
		vn[i] = el(b, "velocity", i);
	for (i = 0; i < 3; i++)
		ve[i] = add(add(mul(cen[3 * i], vn[0]), mul(cen[3 * i + 1], vn[1])),
		            mul(cen[3 * i + 2], vn[2]));
	ve[0] = sub(ve[0], mul(om, re[1]));
	ve[1] = add(ve[1], mul(om, re[0]));
	x0[3] = sub(mul(ct, ve[0]), mul(st, ve[1]));
	x0[4] = add(mul(st, ve[0]), mul(ct, ve[1]));
	x0[5] = ve[2];
	/* C_bi = C_bn C_ne C_ei, C_ne = R2(-pi/2 - lat) R3(lon), C_ei = R3(gst0) */
	q = tq_mul(tq_mul(tq_axis(3, add(th, lon)),
	                  tq_axis(2, sub(K(-1.57079632679489661923), lat))), tq_euler(b));
	for (i = 0; i < 4; i++)
		x0[6 + i] = q.q[i];
	tq_dcm(q, c);
	frame = bk_word(b, "ratesframe", frames);
	for (i = 0; i < 3; i++) {
		x0[10 + i] = el(b, "rates", i);
		if (frame >= 1)   /* relative to earth, or to NED */
			x0[10 + i] = add(x0[10 + i], mul(c[3 * i + 2], om));
	}
	if (frame == 2) {
		/* relative to NED: the NED frame turns over the ellipsoid at the
		 * transport rate w_en = [vE/(N + h), -vN/(M + h),
		 * -vE tan(lat)/(N + h)] (M = N (1 - e2)/(1 - e2 sin^2 lat), the
		 * meridian radius), in body axes C_bn w_en */
		Term *cbn[9], *wen[3], *rn = add(N, h);
		Term *rm = add(dvd(mul(N, sub(K(1), e2)),
		                   sub(K(1), mul(e2, mul(sl, sl)))), h);
		tq_dcm(tq_euler(b), cbn);
		wen[0] = dvd(vn[1], rn);
		wen[1] = mul(K(-1), dvd(vn[0], rm));
		wen[2] = mul(K(-1), dvd(mul(vn[1], dvd(sl, cl)), rn));
		for (i = 0; i < 3; i++)
			x0[10 + i] = add(x0[10 + i],
			                 add(add(mul(cbn[3 * i], wen[0]),
			                         mul(cbn[3 * i + 1], wen[1])),
			                     mul(cbn[3 * i + 2], wen[2])));
	}
	bk_addcoef(b, "x0", x0, 13);
	return 1;
}

static void
ecef_pre(Emit *e, const Block *b, int deriv)
{
	const char *om = emit_coef(e, b, SE_W, 0);
	if (deriv) {
		decl_states(e, b);
		bk_decl(e, b, "brt_X13", "dx", "brt_sixdof_ecef_deriv(%s, %s, %s, %s, "
		     "%s, %s, %s, %s, %s)", bk_local(e, b, "xs"), in3(e, b, SE_IN_F),
		     in3(e, b, SE_IN_M), emit_in(e, b, SE_IN_MASS, 0),
		     emit_in(e, b, SE_IN_MDOT, 0), in33(e, b, SE_IN_I),
		     in33(e, b, SE_IN_IDOT), coef3(e, b, SE_VRE),
		     emit_coef(e, b, SE_K, 0));
		return;
	}
	bk_decl(e, b, "brt_V3", "r", "%s", x3(e, b, 0));
	bk_decl(e, b, "brt_M3", "Cbi", "brt_quat_dcm(brt_q4(%s, %s, %s, %s))",
	     emit_x(e, b, 6), emit_x(e, b, 7), emit_x(e, b, 8), emit_x(e, b, 9));
	bk_decl(e, b, "brt_M3", "Cei", "brt_rot3(%s + %s * %s)",
	     emit_coef(e, b, SE_G, 0), om, emit_time(e));
	bk_decl(e, b, "brt_V3", "xe", "brt_m3_mul(%s, %s)", bk_local(e, b, "Cei"),
	     bk_local(e, b, "r"));
	bk_decl(e, b, "brt_V3", "vr", "brt_sixdof_vrel(%s, %s, %s)", om,
	     bk_local(e, b, "r"), x3(e, b, 3));
	bk_decl(e, b, "brt_V3", "ve", "brt_m3_mul(%s, %s)", bk_local(e, b, "Cei"),
	     bk_local(e, b, "vr"));
	/* the height from the ECI position, the same as from the ECEF one
	 * (brt_geodetic_foot reads only |(x, y)| and z): a model that needs
	 * nothing else of the position pays for no rotation nor arctangent */
	bk_decl(e, b, "brt_V3", "geo", "brt_geodetic_foot(%s, %s, %s)",
	     emit_coef(e, b, SE_A, 0), emit_coef(e, b, SE_F, 0),
	     bk_local(e, b, "r"));
	bk_decl(e, b, "double", "lat", "atan2(%s.v[0], %s.v[1])", bk_local(e, b, "geo"),
	     bk_local(e, b, "geo"));
	bk_decl(e, b, "double", "lon", "atan2(%s.v[1], %s.v[0])", bk_local(e, b, "xe"),
	     bk_local(e, b, "xe"));
	bk_decl(e, b, "brt_M3", "Cen", "brt_ned_to_ecef(%s, %s)", bk_local(e, b, "lat"),
	     bk_local(e, b, "lon"));
	bk_decl(e, b, "brt_V3", "vned", "brt_m3_tmul(%s, %s)", bk_local(e, b, "Cen"),
	     bk_local(e, b, "ve"));
	bk_decl(e, b, "brt_M3", "Cbn", "brt_sixdof_cbn(%s, %s, %s)",
	     bk_local(e, b, "Cbi"), bk_local(e, b, "Cei"), bk_local(e, b, "Cen"));
	bk_decl(e, b, "brt_V3", "eul", "brt_dcm_euler(%s)", bk_local(e, b, "Cbn"));
	bk_decl(e, b, "brt_V3", "vb", "brt_m3_mul(%s, %s)", bk_local(e, b, "Cbi"),
	     bk_local(e, b, "vr"));
	bk_decl(e, b, "brt_V3", "wbe", "brt_sixdof_wrel(%s, %s, %s)", om,
	     bk_local(e, b, "Cbi"), x3(e, b, 10));
}

static void
ecef_output(Emit *e, const Block *b, int port, int i)
{
	static const char *const lla[3] = {"lat", "lon", "geo"};
	static const char *const v3[SE_LATE] = {
		[SE_XECEF] = "xe", [SE_VECEF] = "ve",
		[SE_VNED] = "vned", [SE_EUL] = "eul", [SE_VB] = "vb",
		[SE_WBE] = "wbe",
	};
	static const char *const m3[SE_LATE] = {
		[SE_CBI] = "Cbi", [SE_CEN] = "Cen", [SE_CBN] = "Cbn",
	};
	if (port >= SE_LATE)
		ICE("SixDofEcef '%s': output %d is its SixDofAccel's", b->path,
		    port + 1);
	if (port == SE_LLA)
		buf_printf(e->b, i < 2 ? "%s" : "%s.v[2]", bk_local(e, b, lla[i]));
	else if (v3[port])
		buf_printf(e->b, "%s.v[%d]", bk_local(e, b, v3[port]), i);
	else if (m3[port])
		buf_printf(e->b, "%s.m[%d]", bk_local(e, b, m3[port]), i);
	else if (port == SE_XECI)
		bk_put(e, emit_x(e, b, i));
	else if (port == SE_VECI)
		bk_put(e, emit_x(e, b, 3 + i));
	else if (port == SE_WBI)
		bk_put(e, emit_x(e, b, 10 + i));
	else
		bk_put(e, emit_x(e, b, 6 + i));   /* SE_Q */
}

/* ---- SixDofAccel ------------------------------------------------------- */

static int
accel_ports(Block *b)
{
	diag_error(b->loc, "SixDofAccel '%s' cannot be placed in a diagram: "
	           "blockc makes it when a diagram reads the acceleration outputs "
	           "of a SixDofBody or SixDofEcef", b->path);
	return 0;
}

static int
accel_widths(Block *b, int force)
{
	(void)force;
	b->out_width[0] = b->out_width[1] = 3;
	return 1;
}

static int
accel_realize(Block *b)
{
	bk_allft(b);
	return 1;
}

static const Block *
served(const Emit *e, const Block *c)
{
	return &e->m->blocks[c->port];
}

static void
accel_pre(Emit *e, const Block *c, int deriv)
{
	const Block *b = served(e, c);
	(void)deriv;
	if (b->kind == BK_SIXDOFBODY) {
		bk_decl(e, c, "brt_V3", "wd", "brt_sixdof_wdot_fixed(%s, %s, %s, %s)",
		     in3(e, c, 2 + SB_W), in3(e, c, 1), coef33(e, b, SB_I),
		     coef33(e, b, SB_IINV));
		bk_decl(e, c, "brt_V3", "ab", "brt_v3_scale(1.0 / %s, %s)",
		     emit_coef(e, b, SB_MASS, 0), in3(e, c, 0));
		return;
	}
	bk_decl(e, c, "brt_M3", "I", "%s", in33(e, c, SE_IN_I));
	bk_decl(e, c, "brt_V3", "wd", "brt_sixdof_wdot(%s, %s, %s, "
	     "brt_m3_inverse(%s), %s)", in3(e, c, SE_NIN + SE_WBI),
	     in3(e, c, SE_IN_M), bk_local(e, c, "I"), bk_local(e, c, "I"),
	     in33(e, c, SE_IN_IDOT));
	bk_decl(e, c, "brt_V3", "ab", "brt_v3_scale(1.0 / %s, brt_v3_add(%s, "
	     "brt_v3_scale(%s, %s)))", emit_in(e, c, SE_IN_MASS, 0),
	     in3(e, c, SE_IN_F), emit_in(e, c, SE_IN_MDOT, 0),
	     coef3(e, b, SE_VRE));
}

static void
accel_output(Emit *e, const Block *c, int port, int i)
{
	buf_printf(e->b, "%s.v[%d]", bk_local(e, c, port ? "ab" : "wd"), i);
}

const BlockOps bk_ops_SIXDOFBODY = {
	.ports = body_ports,
	.widths = body_widths,
	.realize = body_realize,
	.emit_pre = body_pre,
	.emit_output = body_output,
	.emit_deriv = sixdof_deriv,
	.emit_init = sixdof_init,
	.header = "brt_sixdof.h",
	.late_port = SB_LATE,
	.late_kind = BK_SIXDOFACCEL,
};

const BlockOps bk_ops_SIXDOFECEF = {
	.ports = ecef_ports,
	.widths = ecef_widths,
	.realize = ecef_realize,
	.emit_pre = ecef_pre,
	.emit_output = ecef_output,
	.emit_deriv = sixdof_deriv,
	.emit_init = sixdof_init,
	.header = "brt_sixdof.h",
	.late_port = SE_LATE,
	.late_kind = BK_SIXDOFACCEL,
};

const BlockOps bk_ops_SIXDOFACCEL = {
	.ports = accel_ports,
	.widths = accel_widths,
	.realize = accel_realize,
	.emit_pre = accel_pre,
	.emit_output = accel_output,
	.header = "brt_sixdof.h",
};
