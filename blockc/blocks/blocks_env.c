/*
 * blocks_env.c - frames, earth and atmosphere: MatrixMultiply, the
 * rotation conversions (QuatToDcm, DcmToEuler, EulerToDcm, EulerToQuat,
 * QuatToEuler), GeodeticToEcef and EcefToGeodetic, Gravity, Atmosphere
 * and AirData.
 *
 * All are stateless and feed through.  Except MatrixMultiply, whose
 * elements are sums written out, each block's work is one call into
 * runtime/brt_env.h (or brt_vec.h), made in emit_pre as a const local
 * of a runtime struct, "const brt_M3 q2c_dcm = brt_quat_dcm(...);",
 * whose members the output elements read; pruning (body.c) drops the local
 * when no output is read.  The ports have fixed widths (a quaternion 4,
 * a DCM 9, row-major, a vector 3), checked with an error that says what
 * the port takes; a block's output widths are known before its inputs',
 * so these blocks never wait for width propagation (but MatrixMultiply's
 * transposed product, as wide as A has columns).  Numeric parameters
 * (ellipsoid, gravitation) become coefficients, so tunable ones reach
 * every backend; their diagram values are checked here.
 *
 * Conventions (brt_vec.h): a DCM C_br maps reference components to body
 * components, v_b = C_br v_r; Euler angles are 3-2-1, [phi theta psi];
 * a quaternion is [q0 q1 q2 q3], q0 scalar.  The algorithms and their
 * sources (Heikkinen/Zhu for geodetic coordinates, the US Standard
 * Atmosphere 1976) are cited in brt_env.h.
 */
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"
#include "../emit/emit.h"

/* ---- fixed ports ---------------------------------------------------------- */

enum { MAXPORTS = 6 };

/* A kind's ports: the width and meaning of each input, each output's
 * width. */
typedef struct {
	int nin, nout;
	int inw[MAXPORTS];
	const char *what[MAXPORTS];   /* "a quaternion": the error's words */
	int outw[MAXPORTS];
} Shape;

static const Shape shape_quattodcm = {1, 1, {4}, {"a quaternion"}, {9}};
static const Shape shape_dcmtoeuler = {1, 1, {9}, {"a DCM"}, {3}};
static const Shape shape_eulertodcm = {1, 1, {3}, {"Euler angles"}, {9}};
static const Shape shape_eulertoquat = {1, 1, {3}, {"Euler angles"}, {4}};
static const Shape shape_quattoeuler = {1, 1, {4}, {"a quaternion"}, {3}};
static const Shape shape_geodetictoecef = {1, 1, {3},
	{"[latitude longitude height]"}, {3}};
static const Shape shape_eceftogeodetic = {1, 1, {3}, {"a position"}, {3}};
static const Shape shape_gravity = {1, 1, {3}, {"a position"}, {3}};
static const Shape shape_atmosphere = {1, 4, {1}, {"a height"},
	{1, 1, 1, 1}};
static const Shape shape_airdata = {5, 6, {3, 9, 3, 1, 1},
	{"a velocity", "a DCM", "a wind velocity", "a density",
	 "a speed of sound"}, {3, 1, 1, 1, 1, 1}};

static const Shape *
shapeof(const Block *b)
{
	switch (b->kind) {
	case BK_QUATTODCM: return &shape_quattodcm;
	case BK_DCMTOEULER: return &shape_dcmtoeuler;
	case BK_EULERTODCM: return &shape_eulertodcm;
	case BK_EULERTOQUAT: return &shape_eulertoquat;
	case BK_QUATTOEULER: return &shape_quattoeuler;
	case BK_GEODETICTOECEF: return &shape_geodetictoecef;
	case BK_ECEFTOGEODETIC: return &shape_eceftogeodetic;
	case BK_GRAVITY: return &shape_gravity;
	case BK_ATMOSPHERE: return &shape_atmosphere;
	case BK_AIRDATA: return &shape_airdata;
	default: ICE("%s '%s' has no fixed ports", bk_typename(b), b->path);
	}
}

static int
fixed_ports(Block *b)
{
	b->nin = shapeof(b)->nin;
	b->nout = shapeof(b)->nout;
	return 1;
}

static int
fixed_widths(Block *b, int force)
{
	const Shape *s = shapeof(b);
	int p;
	(void)force;
	for (p = 0; p < s->nout; p++)
		b->out_width[p] = s->outw[p];
	return 1;
}

/* Every input as wide as the kind takes. */
static int
fixed_fit(const Block *b)
{
	const Shape *s = shapeof(b);
	int i, ok = 1;
	for (i = 0; i < b->nin; i++)
		if (b->in[i].width != s->inw[i]) {
			if (s->inw[i] == 1)
				diag_error(b->in[i].loc, "input %d of %s '%s' has width "
				           "%d; it takes %s, a scalar", i + 1,
				           bk_typename(b), b->path, b->in[i].width,
				           s->what[i]);
			else
				diag_error(b->in[i].loc, "input %d of %s '%s' has width "
				           "%d; it takes %s of %d", i + 1, bk_typename(b),
				           b->path, b->in[i].width, s->what[i],
				           s->inw[i]);
			ok = 0;
		}
	return ok;
}

static int
fixed_realize(Block *b)
{
	bk_allft(b);
	return fixed_fit(b);
}

/* ---- parameters ----------------------------------------------------------- */

enum { ANY, POSITIVE, FRACTION };

/* A finite scalar parameter, made a coefficient: any value, one > 0, or
 * a fraction in [0, 1).  Returns 1, or 0 after reporting. */
static int
scalarcoef(Block *b, const char *name, int range)
{
	double d;
	Buf s = {0};

	if (!bk_needscalar(b, name) || !bk_finite(b, name))
		return 0;
	d = bk_pval(b, name)->e[0]->val;
	buf_num(&s, d);
	if (range == POSITIVE && !(d > 0)) {
		diag_error(b->loc, "parameter '%s' of %s '%s' must be > 0, not %s",
		           name, bk_typename(b), b->path, s.s);
		free(s.s);
		return 0;
	}
	if (range == FRACTION && !(d >= 0 && d < 1)) {
		diag_error(b->loc, "parameter '%s' of %s '%s' must be >= 0 and "
		           "< 1, not %s", name, bk_typename(b), b->path, s.s);
		free(s.s);
		return 0;
	}
	free(s.s);
	bk_valcoef(b, name);
	return 1;
}

/* The ellipsoid: coefficients 0 (a) and 1 (f). */
static int
ellipsoid_realize(Block *b)
{
	int ok = fixed_realize(b);
	ok &= scalarcoef(b, "a", POSITIVE);
	ok &= scalarcoef(b, "f", FRACTION);
	return ok;
}

/* ---- emitting through the runtime ----------------------------------------- */

/* Declares input `port` of b (3, 4 or 9 wide) as a runtime struct,
 * "const brt_V3 <block>_u1 = brt_v3(...);", and returns its name, read
 * by the next statement: its own statement, so that emit_wrap can break
 * the list of elements. */
static const char *
in(Emit *e, const Block *b, int port)
{
	int n = shapeof(b)->inw[port], i;
	const char *name = bk_localdef(e, b, xprintf("u%d", port + 1));

	emit_decl(e);
	buf_printf(e->b, "\tconst brt_%s %s = %s(", n == 3 ? "V3" :
	           n == 4 ? "Q4" : "M3", name, n == 3 ? "brt_v3" : n == 4 ?
	           "brt_q4" : "brt_m3");
	for (i = 0; i < n; i++)
		buf_printf(e->b, "%s%s", i ? ", " : "", emit_in(e, b, port, i));
	buf_puts(e->b, ");\n");
	emit_decl_end(e, name);
	return bk_local(e, b, xprintf("u%d", port + 1));
}

/* Output element i of a block whose one output is member `member` of
 * its local `tag`. */
static void
member_el(Emit *e, const Block *b, const char *tag, const char *member, int i)
{
	buf_printf(e->b, "%s.%s[%d]", bk_local(e, b, tag), member, i);
}

/* ---- MatrixMultiply ------------------------------------------------------- */

static const char *const transpose_words[] = {"no", "yes", NULL};

static int
transposed(const Block *b)
{
	return strcmp(block_text(b, "transpose"), "yes") == 0;
}

static int
rowsof(const Block *b)
{
	return (int)bk_pval(b, "rows")->e[0]->val;
}

static int
mm_ports(Block *b)
{
	int rows, ok = bk_intparam(b, "rows", 1, &rows);
	ok &= bk_word(b, "transpose", transpose_words) >= 0;
	b->nin = 2;
	b->nout = 1;
	return ok;
}

/* A holds rows x n elements for a whole n >= 1. */
static int
mm_afits(const Block *b)
{
	int w = b->in[0].width, rows = rowsof(b);
	if (w >= rows && w % rows == 0)
		return 1;
	diag_error(b->in[0].loc, "input 1 of MatrixMultiply '%s' has width %d; "
	           "with rows = %d it takes a matrix of %d x n, a multiple of %d "
	           "elements", b->path, w, rows, rows, rows);
	return 0;
}

/* y = A u has `rows` elements, y = A' u as many as A has columns. */
static int
mm_widths(Block *b, int force)
{
	(void)force;
	if (!transposed(b)) {
		b->out_width[0] = rowsof(b);
		return 1;
	}
	if (!b->in[0].width)
		return 0;
	if (!mm_afits(b))
		return -1;
	b->out_width[0] = b->in[0].width / rowsof(b);
	return 1;
}

static int
mm_realize(Block *b)
{
	int rows = rowsof(b), n, want;

	bk_allft(b);
	if (!mm_afits(b))
		return 0;
	n = b->in[0].width / rows;
	want = transposed(b) ? rows : n;
	if (b->in[1].width != want) {
		diag_error(b->in[1].loc, "input 2 of MatrixMultiply '%s' has width "
		           "%d; with A%s of %d x %d it takes %d", b->path,
		           b->in[1].width, transposed(b) ? "'" : "",
		           transposed(b) ? n : rows, transposed(b) ? rows : n, want);
		return 0;
	}
	return 1;
}

/* Row i of A times u, or column i of A times u: A[i][k] = in0[i*n + k]. */
static void
mm_output(Emit *e, const Block *b, int port, int i)
{
	int rows = rowsof(b), n = b->in[0].width / rows, t = transposed(b);
	int k, len = t ? rows : n;
	(void)port;
	for (k = 0; k < len; k++)
		buf_printf(e->b, "%s%s * %s", k ? " + " : "",
		           emit_in(e, b, 0, t ? k * n + i : i * n + k),
		           emit_in(e, b, 1, k));
}

/* ---- rotations ------------------------------------------------------------ */

static void
quattodcm_pre(Emit *e, const Block *b, int deriv)
{
	if (!deriv)
		bk_decl(e, b, "brt_M3", "dcm", "brt_quat_dcm(%s)", in(e, b, 0));
}

static void
eulertodcm_pre(Emit *e, const Block *b, int deriv)
{
	if (!deriv)
		bk_decl(e, b, "brt_M3", "dcm", "brt_euler_dcm(%s)", in(e, b, 0));
}

static void
dcm_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	member_el(e, b, "dcm", "m", i);
}

static void
dcmtoeuler_pre(Emit *e, const Block *b, int deriv)
{
	if (!deriv)
		bk_decl(e, b, "brt_V3", "euler", "brt_dcm_euler(%s)", in(e, b, 0));
}

static void
quattoeuler_pre(Emit *e, const Block *b, int deriv)
{
	if (!deriv)
		bk_decl(e, b, "brt_V3", "euler", "brt_dcm_euler(brt_quat_dcm(%s))",
		        in(e, b, 0));
}

static void
euler_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	member_el(e, b, "euler", "v", i);
}

static void
eulertoquat_pre(Emit *e, const Block *b, int deriv)
{
	if (!deriv)
		bk_decl(e, b, "brt_Q4", "quat", "brt_euler_quat(%s)", in(e, b, 0));
}

static void
quat_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	member_el(e, b, "quat", "q", i);
}

/* ---- the ellipsoid -------------------------------------------------------- */

enum { EL_A, EL_F };

static void
geodetictoecef_pre(Emit *e, const Block *b, int deriv)
{
	if (!deriv)
		bk_decl(e, b, "brt_V3", "ecef", "brt_geodetic_to_ecef(%s, %s, %s)",
		     emit_coef(e, b, EL_A, 0), emit_coef(e, b, EL_F, 0),
		     in(e, b, 0));
}

static void
ecef_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	member_el(e, b, "ecef", "v", i);
}

static void
eceftogeodetic_pre(Emit *e, const Block *b, int deriv)
{
	if (!deriv)
		bk_decl(e, b, "brt_V3", "lla", "brt_ecef_to_geodetic(%s, %s, %s)",
		     emit_coef(e, b, EL_A, 0), emit_coef(e, b, EL_F, 0),
		     in(e, b, 0));
}

static void
lla_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	member_el(e, b, "lla", "v", i);
}

/* ---- Gravity -------------------------------------------------------------- */

enum { GR_J2, GR_SPHERICAL };
enum { GR_MU, GR_J2C, GR_A };
static const char *const gravity_words[] = {"j2", "spherical", NULL};

static int
gravity_ports(Block *b)
{
	return bk_word(b, "model", gravity_words) >= 0 && fixed_ports(b);
}

static int
gravity_model(const Block *b)
{
	return strcmp(block_text(b, "model"), "spherical") == 0 ? GR_SPHERICAL
	                                                        : GR_J2;
}

/* mu always; J2 and a for the J2 model only (coefficients 1 and 2). */
static int
gravity_realize(Block *b)
{
	int ok = fixed_realize(b);
	ok &= scalarcoef(b, "mu", POSITIVE);
	if (gravity_model(b) == GR_J2) {
		ok &= scalarcoef(b, "j2", ANY);
		ok &= scalarcoef(b, "a", POSITIVE);
	}
	return ok;
}

static void
gravity_pre(Emit *e, const Block *b, int deriv)
{
	if (deriv)
		return;
	if (gravity_model(b) == GR_J2)
		bk_decl(e, b, "brt_V3", "g", "brt_gravity_j2(%s, %s, %s, %s)",
		     emit_coef(e, b, GR_MU, 0), emit_coef(e, b, GR_J2C, 0),
		     emit_coef(e, b, GR_A, 0), in(e, b, 0));
	else
		bk_decl(e, b, "brt_V3", "g", "brt_gravity_spherical(%s, %s)",
		     emit_coef(e, b, GR_MU, 0), in(e, b, 0));
}

static void
gravity_output(Emit *e, const Block *b, int port, int i)
{
	(void)port;
	member_el(e, b, "g", "v", i);
}

/* ---- Atmosphere ----------------------------------------------------------- */

static const char *const units_words[] = {"si", "english", NULL};

static int
atmosphere_ports(Block *b)
{
	return bk_word(b, "units", units_words) >= 0 && fixed_ports(b);
}

static void
atmosphere_pre(Emit *e, const Block *b, int deriv)
{
	int english = strcmp(block_text(b, "units"), "english") == 0;
	if (!deriv)
		bk_decl(e, b, "brt_Atmos", "atm", "%s(%s)", english ?
		     "brt_us76_english" : "brt_us76", emit_in(e, b, 0, 0));
}

static void
atmosphere_output(Emit *e, const Block *b, int port, int i)
{
	static const char *const field[] = {"T", "p", "rho", "a"};
	(void)i;
	buf_printf(e->b, "%s.%s", bk_local(e, b, "atm"), field[port]);
}

/* ---- AirData -------------------------------------------------------------- */

static void
airdata_pre(Emit *e, const Block *b, int deriv)
{
	const char *vb, *v, *V;

	if (deriv)
		return;
	/* one after the other: each appends its declaration */
	vb = in(e, b, 0);
	if (bk_in_zero(e->m, b, 2))   /* still air: nothing to turn */
		v = vb;
	else {
		const char *cbn = in(e, b, 1), *wind = in(e, b, 2);
		v = xprintf("brt_v3_sub(%s, brt_m3_mul(%s, %s))", vb, cbn, wind);
	}
	bk_decl(e, b, "brt_V3", "v", "%s", v);
	/* each name asked for where it is read, so each read is its
	 * statement's */
	bk_decl(e, b, "double", "V", "brt_v3_norm(%s)", bk_local(e, b, "v"));
	v = bk_local(e, b, "v");
	bk_decl(e, b, "double", "alpha", "atan2(%s.v[2], %s.v[0])", v, v);
	v = bk_local(e, b, "v");
	V = bk_local(e, b, "V");
	bk_decl(e, b, "double", "beta", "brt_sideslip(%s, %s)", v, V);
}

static void
airdata_output(Emit *e, const Block *b, int port, int i)
{
	static const char *const tag[] = {NULL, "V", "alpha", "beta"};
	const char *V = bk_localdef(e, b, "V");
	if (port >= 4)
		emit_read(e, V, -1);
	if (port == 0)
		member_el(e, b, "v", "v", i);
	else if (port <= 3)
		bk_put(e, bk_local(e, b, tag[port]));
	else if (port == 4)   /* qbar */
		buf_printf(e->b, "0.5 * %s * %s * %s", emit_in(e, b, 3, 0), V, V);
	else                  /* Mach */
		buf_printf(e->b, "%s / %s", V, emit_in(e, b, 4, 0));
}

/* ---- the table ------------------------------------------------------------ */

const BlockOps bk_ops_MATRIXMULTIPLY = {
	.ports = mm_ports,
	.widths = mm_widths,
	.realize = mm_realize,
	.emit_output = mm_output,
};

const BlockOps bk_ops_QUATTODCM = {
	.ports = fixed_ports,
	.widths = fixed_widths,
	.realize = fixed_realize,
	.emit_output = dcm_output,
	.emit_pre = quattodcm_pre,
	.header = "brt_env.h",
};

const BlockOps bk_ops_DCMTOEULER = {
	.ports = fixed_ports,
	.widths = fixed_widths,
	.realize = fixed_realize,
	.emit_output = euler_output,
	.emit_pre = dcmtoeuler_pre,
	.header = "brt_env.h",
};

const BlockOps bk_ops_EULERTODCM = {
	.ports = fixed_ports,
	.widths = fixed_widths,
	.realize = fixed_realize,
	.emit_output = dcm_output,
	.emit_pre = eulertodcm_pre,
	.header = "brt_env.h",
};

const BlockOps bk_ops_EULERTOQUAT = {
	.ports = fixed_ports,
	.widths = fixed_widths,
	.realize = fixed_realize,
	.emit_output = quat_output,
	.emit_pre = eulertoquat_pre,
	.header = "brt_env.h",
};

const BlockOps bk_ops_QUATTOEULER = {
	.ports = fixed_ports,
	.widths = fixed_widths,
	.realize = fixed_realize,
	.emit_output = euler_output,
	.emit_pre = quattoeuler_pre,
	.header = "brt_env.h",
};

const BlockOps bk_ops_GEODETICTOECEF = {
	.ports = fixed_ports,
	.widths = fixed_widths,
	.realize = ellipsoid_realize,
	.emit_output = ecef_output,
	.emit_pre = geodetictoecef_pre,
	.header = "brt_env.h",
};

const BlockOps bk_ops_ECEFTOGEODETIC = {
	.ports = fixed_ports,
	.widths = fixed_widths,
	.realize = ellipsoid_realize,
	.emit_output = lla_output,
	.emit_pre = eceftogeodetic_pre,
	.header = "brt_env.h",
};

const BlockOps bk_ops_GRAVITY = {
	.ports = gravity_ports,
	.widths = fixed_widths,
	.realize = gravity_realize,
	.emit_output = gravity_output,
	.emit_pre = gravity_pre,
	.header = "brt_env.h",
};

const BlockOps bk_ops_ATMOSPHERE = {
	.ports = atmosphere_ports,
	.widths = fixed_widths,
	.realize = fixed_realize,
	.emit_output = atmosphere_output,
	.emit_pre = atmosphere_pre,
	.header = "brt_env.h",
};

const BlockOps bk_ops_AIRDATA = {
	.ports = fixed_ports,
	.widths = fixed_widths,
	.realize = fixed_realize,
	.emit_output = airdata_output,
	.emit_pre = airdata_pre,
	.header = "brt_env.h",
};
