/*
 * names.c - gives every block, tunable parameter and coefficient of the
 * elaborated model its C identifier: Block.cname, Param.cname, Coef.name.
 *
 * Assumes elaborate.c has flattened and realized the blocks: it set
 * Block.label (the path with '/' made '_') and a provisional cname equal
 * to it, from which realize named the coefficients "<label>_<coef>".
 * Users never see a C name: trace columns, --param, --input and the
 * brt_Field name strings keep the label and the parameter's own name;
 * comments name the block by its path.
 *
 * A name is kept as the user wrote it when it is safe; an ordinary
 * diagram's generated code is then what it always was.  Otherwise it
 * becomes its first NAMES_HEAD characters, '_' and 8 hex digits of the
 * FNV-1a hash of the block's path (of the parameter's name), with a 'b'
 * in front of a reserved prefix; a name that collides still is hashed
 * again with a salt "#1", "#2", ... until it does not.  Blocks are named
 * in document order, so of two colliding names the later one changes.
 *
 * Every identifier the generated code defines, by where it lives (<c> a
 * block's cname, <p> a parameter's, <N> <G> <S> <i> <j> numbers, <tag> a
 * word of the block library: bk_local's tags and bk_addcoef's names,
 * letters and digits (one '_' in inertia_inv, and no tag "inv") that
 * never read as "s<N>" or "g<N>s<N>"):
 *
 *   pattern                        where                     made by
 *   <c>                            Inputs, Outputs (root     emit_c.c
 *                                  ports, sinks), States
 *                                  (nx > 0)
 *   <c>_rate                       Inputs (root Inport)      emit_c.c
 *   <c>_m                          States (memory)           emit_mem
 *   <c>_h, <c>_h<N>                States (held outputs)     emit_heldname
 *   lanes_<c>                      States (lane group)       findlanes
 *   tick_, t0, none                States, Inputs, any       emit_c.c
 *   <p>                            Params (tunable)          params_c
 *   <c>_<tag>                      Params (derived coef)     bk_addcoef
 *   lanes_<c>_<tag>                Params (lane coef)        structs_h
 *   <c>_y, <c>_y<N>  [+ sfx]       locals (outputs)          emit_signame
 *   <c>_on [+ sfx], <c>_rst        locals (gate flags)       emit_gatename
 *   <c>_<tag> [+ sfx]              locals (block helpers)    bk_local
 *   lanes_<c>_in<j>_g<G>s<S>       locals (lane inputs)      lanestep_raw
 *   x_<c>_<i>, s<N>_<c>_<i>,       locals (batch kernels)    emit_batch.c
 *   k<N>_<c>_<i>
 *   <model>_<c>_table              file scope (lookup data)  blocks_lookup.c
 *   <model>_stop_fields,           file scope (sinks'        emit_c.c
 *   <model>_display_fields,        descriptor tables)
 *   <model>_tofiles
 *   sfx: _s<N> (batch stage), _g<G>s<S> (lane stage), "" elsewhere
 *
 *   fixed locals: t h x xm xs u p y dx c stage k k1..k6 n i j s s0 s1 r l
 *   pb Xb times cap hit<N> x<N> s<N>_<i> k<N>_<i>; file scope: <model>_*
 *   functions and types, the macros <model>_X _P _NX _NY _NP _INLINE and
 *   <MODEL>_H, brt_*, BRT_*, BLOCKC_*, the libm functions the blocks call.
 *
 * Why the rules below suffice: a block's own locals are <c> followed by
 * '_' and a letter, and end in a letter-led word or its digits, so they
 * differ from the fixed locals (digits after the '_', or no '_') and from
 * the batch locals (which end in "_<digits>"); those of two blocks can
 * only meet when one cname extends the other by a suffix of the table,
 * which for locals would need a tag spelled like a stage suffix.  What
 * is left are the struct members, where a bare <c> meets <c'>_m, <c'>_h,
 * <c'>_rate or a fixed member: those are claimed here, and a name whose
 * claim is taken is renamed.  Keeping every cname to NAMES_MAX
 * characters keeps the longest pattern (a lane input, a tag with a stage
 * suffix) within the 63 significant characters C99 promises for
 * internal identifiers; a lookup block's table adds the model's name,
 * so its limit is shorter by that.  A name is reserved when it is a
 * keyword of C or C++ (nvcc compiles the model as C++), a macro or
 * identifier of the C library headers, MPI or CUDA, or in the project's
 * own namespaces.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../blockc.h"

enum {
	NAMES_MAX = 40,    /* the longest cname, of any block or parameter */
	NAMES_HEAD = 31,   /* of a hashed one: head, '_', 8 hex digits */
	NAMES_TRIES = 100
};

/* Words that must not stand alone as a struct member or a field name:
 * keywords of C and C++ (nvcc), and the object-like (and some function-
 * like) macros and identifiers of the headers the generated files include,
 * directly or through the runtime. */
static const char *const reserved[] = {
	/* C99 (check.c refuses these as names already) and C11 */
	"auto", "break", "case", "char", "const", "continue", "default", "do",
	"double", "else", "enum", "extern", "float", "for", "goto", "if",
	"inline", "int", "long", "register", "restrict", "return", "short",
	"signed", "sizeof", "static", "struct", "switch", "typedef", "union",
	"unsigned", "void", "volatile", "while",
	/* C++ */
	"alignas", "alignof", "and", "and_eq", "asm", "bitand", "bitor", "bool",
	"catch", "char8_t", "char16_t", "char32_t", "class", "compl", "concept",
	"consteval", "constexpr", "constinit", "const_cast", "co_await",
	"co_return", "co_yield", "decltype", "delete", "dynamic_cast",
	"explicit", "export", "false", "friend", "mutable", "namespace", "new",
	"noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq",
	"private", "protected", "public", "reinterpret_cast", "requires",
	"static_assert", "static_cast", "template", "this", "thread_local",
	"throw", "true", "try", "typeid", "typename", "using", "virtual",
	"wchar_t", "xor", "xor_eq", "final", "override", "import", "module",
	/* math.h (C99, glibc's extras) */
	"NAN", "INFINITY", "HUGE_VAL", "HUGE_VALF", "HUGE_VALL", "HUGE",
	"MAXFLOAT", "MATH_ERRNO", "MATH_ERREXCEPT", "math_errhandling",
	"DOMAIN", "SING", "OVERFLOW", "UNDERFLOW", "TLOSS", "PLOSS",
	"isnan", "isinf", "isfinite", "isnormal", "signbit", "fpclassify",
	"isgreater", "isgreaterequal", "isless", "islessequal",
	"islessgreater", "isunordered", "float_t", "double_t",
	/* stddef.h, stdio.h, stdlib.h, errno.h, limits.h, stdbool.h */
	"NULL", "offsetof", "size_t", "ptrdiff_t", "max_align_t",
	"EOF", "BUFSIZ", "FILENAME_MAX", "FOPEN_MAX", "TMP_MAX", "L_tmpnam",
	"P_tmpdir", "SEEK_SET", "SEEK_CUR", "SEEK_END", "stdin", "stdout",
	"stderr", "FILE", "fpos_t", "getc", "putc", "getchar", "putchar",
	"EXIT_SUCCESS", "EXIT_FAILURE", "RAND_MAX", "MB_CUR_MAX", "MB_LEN_MAX",
	"errno", "CHAR_BIT", "CHAR_MAX", "CHAR_MIN", "CLOCKS_PER_SEC",
	"assert", "NDEBUG", "va_list", "va_start", "va_end", "va_arg",
	"va_copy", "setjmp", "longjmp", "jmp_buf", "complex", "imaginary",
	"__bool_true_false_are_defined", "main",
};

/* Prefixes that mark a macro family or a namespace of the C library,
 * MPI, CUDA or the project: a name that starts with one is reserved. */
static const char *const reserved_prefix[] = {
	"_", "brt_", "BRT_", "blockc_", "BLOCKC_", "lanes_",
	"FP_", "M_", "FLT_", "DBL_", "LDBL_", "INT8_", "INT16_", "INT32_",
	"INT64_", "UINT", "INT_", "INTMAX_", "INTPTR_", "LONG_", "ULONG_",
	"LLONG_", "ULLONG_", "SHRT_", "USHRT_", "SCHAR_", "UCHAR_", "WCHAR_",
	"WINT_", "SIZE_", "PTRDIFF_", "SIG_", "_IO", "PRI", "SCN", "LC_",
	"FE_", "CLOCK_", "TIME_", "MPI_", "MPIX_", "PMPI_", "OMPI_", "OPAL_",
	"cuda", "CUDA", "__",
};

static int
reserved_word(const char *s)
{
	size_t i;
	for (i = 0; i < sizeof reserved / sizeof *reserved; i++)
		if (strcmp(s, reserved[i]) == 0)
			return 1;
	/* errno's macros: E followed by a capital or a digit (EDOM, E2BIG) */
	if (s[0] == 'E' && ((s[1] >= 'A' && s[1] <= 'Z') ||
	                    (s[1] >= '0' && s[1] <= '9')))
		return 1;
	return 0;
}

/* 1 if s starts with one of the reserved prefixes, names the project's
 * namespace without its '_' ("brt": its locals would be brt_...), or is
 * one of the model's macros: the batch layout's and the header guard.
 * (Other names that start with the model's are free: members and locals
 * do not meet the model's functions and types.) */
static int
reserved_start(const Model *m, const char *s)
{
	size_t i, n = strlen(m->name);
	const char *ns[] = {"brt", "BRT", "blockc", "BLOCKC", "lanes"};
	const char *macros[] = {"X", "P", "NX", "NY", "NP", "INLINE"};
	char *guard;

	for (i = 0; i < sizeof reserved_prefix / sizeof *reserved_prefix; i++)
		if (strncmp(s, reserved_prefix[i], strlen(reserved_prefix[i])) == 0)
			return 1;
	for (i = 0; i < sizeof ns / sizeof *ns; i++)
		if (strcmp(s, ns[i]) == 0)
			return 1;
	for (i = 0; i < sizeof macros / sizeof *macros; i++)
		if (strncmp(s, m->name, n) == 0 && s[n] == '_' &&
		    strcmp(s + n + 1, macros[i]) == 0)
			return 1;
	guard = xprintf("%s_H", m->name);
	for (i = 0; guard[i]; i++)
		if (guard[i] >= 'a' && guard[i] <= 'z')
			guard[i] = (char)(guard[i] - 'a' + 'A');
	return strcmp(s, guard) == 0;
}

/* 1 if s may be a cname as it is, of at most max characters. */
static int
fits(const Model *m, const char *s, size_t max)
{
	size_t n = strlen(s);
	return n > 0 && n <= max && s[n - 1] != '_' && !strstr(s, "__") &&
	       !reserved_word(s) && !reserved_start(m, s);
}

/* The hashed form of name (for the key `key`, try `salt`): its first
 * head characters, with a 'b' in front when it starts reserved, doubled
 * and trailing '_' folded, then '_' and 8 hex digits. */
static const char *
hashed(const Model *m, const char *name, const char *key, int salt,
       size_t head)
{
	unsigned long long h = fnv1a(key, strlen(key), FNV_OFFSET);
	Buf b = {0};
	const char *s;
	char *r;

	if (salt) {
		char tail[16];
		snprintf(tail, sizeof tail, "#%d", salt);
		h = fnv1a(tail, strlen(tail), h);
	}
	if (reserved_start(m, name) || reserved_word(name))
		buf_putc(&b, 'b');
	for (s = name; *s && b.len < head; s++)
		if (*s != '_' || (b.len > 0 && b.s[b.len - 1] != '_'))
			buf_putc(&b, *s);
	while (b.len > 0 && b.s[b.len - 1] == '_')
		b.s[--b.len] = 0;
	if (!b.len)
		buf_putc(&b, 'b');
	buf_printf(&b, "_%08lx", (unsigned long)(h & 0xffffffffUL));
	r = xstrdup(b.s);
	free(b.s);
	return r;
}

/* The struct members block b would define under the name c (c itself
 * first when it is one), into ids; returns how many.  Held outputs are
 * claimed for every block with outputs: whether it holds them is known
 * only once rates.c ran. */
static int
members(const Block *b, const char *c, const char **ids, int max)
{
	int n = 0, p;

	if (b->virt)
		return 0;   /* a subsystem's port: wired through, no code */
	if (b->nx > 0 || (b->root && (b->kind == BK_INPORT ||
	                             b->kind == BK_OUTPORT)))
		ids[n++] = c;
	if (b->root && b->kind == BK_INPORT)
		ids[n++] = xprintf("%s_rate", c);
	if (b->nd > 0)
		ids[n++] = xprintf("%s_m", c);
	if (b->nout == 1)
		ids[n++] = xprintf("%s_h", c);
	for (p = 0; b->nout > 1 && p < b->nout && n < max; p++)
		ids[n++] = xprintf("%s_h%d", c, p + 1);
	return n;
}

/* 1 if c is free for b: no other block has it, and no member it would
 * define is taken. */
static int
isfree(const Map *cnames, const Map *taken, const Block *b, const char *c)
{
	const char **ids = xalloc(((size_t)b->nout + 4) * sizeof *ids);
	int n = members(b, c, ids, b->nout + 4), i;

	if (map_get(cnames, c, strlen(c)) >= 0)
		return 0;
	for (i = 0; i < n; i++)
		if (map_get(taken, ids[i], strlen(ids[i])) >= 0)
			return 0;
	return 1;
}

static void
claim(Map *cnames, Map *taken, const Block *b)
{
	const char **ids = xalloc(((size_t)b->nout + 4) * sizeof *ids);
	int n = members(b, b->cname, ids, b->nout + 4), i;

	map_put(cnames, b->cname, b->index);
	for (i = 0; i < n; i++)
		map_put(taken, ids[i], b->index);
}

/* The longest cname of b: a lookup block's table is named after the
 * model too. */
static size_t
limit(const Model *m, const Block *b)
{
	size_t n = NAMES_MAX, t = strlen(m->name) + sizeof "__table" - 1;
	if (b->kind < BK_NKINDS && block_ops[b->kind]->emit_data && t + n > 63)
		n = 63 - t;
	return n;
}

static void
blocks(Model *m)
{
	Map cnames = {0}, taken = {0};
	int i, j;

	map_put(&taken, "t0", 0);
	map_put(&taken, "tick_", 0);
	map_put(&taken, "none", 0);
	for (i = 0; i < m->nblocks; i++) {
		Block *b = &m->blocks[i];
		size_t max = limit(m, b), head = max - 9;
		const char *c = b->label;
		int salt = 0;

		if (!fits(m, c, max))
			c = hashed(m, b->label, b->path, salt++, head);
		while (!isfree(&cnames, &taken, b, c)) {
			if (salt == NAMES_TRIES)
				ICE("no free C name for block '%s'", b->path);
			c = hashed(m, b->label, b->path, salt++, head);
		}
		b->cname = c;
		claim(&cnames, &taken, b);
		/* realize named the coefficients after the label */
		for (j = 0; j < b->ncoef; j++)
			if (c != b->label)
				b->coef[j].name = xprintf("%s_%s", c, b->coef[j].name +
				                          strlen(b->label) + 1);
	}
}

/* The tunable parameters share <m>_Params with the derived coefficients
 * and the lane groups' coefficients (lanes_...). */
static void
params(Model *m)
{
	Map fields = {0};
	int i, j;

	for (i = 0; i < m->nblocks; i++)
		for (j = 0; j < m->blocks[i].ncoef; j++) {
			const Coef *c = &m->blocks[i].coef[j];
			if (!c->derived)
				continue;   /* a literal, no field */
			if (map_get(&fields, c->name, strlen(c->name)) >= 0)
				ICE("two coefficients named '%s'", c->name);
			map_put(&fields, c->name, i);
		}
	for (i = 0; i < m->nparams; i++) {
		Param *p = &m->params[i];
		const char *c = p->name;
		int salt = 0;

		if (!p->tunable) {
			p->cname = p->name;   /* never spelled: folded into literals */
			continue;
		}
		if (!fits(m, c, NAMES_MAX))
			c = hashed(m, p->name, p->name, salt++, NAMES_HEAD);
		while (map_get(&fields, c, strlen(c)) >= 0) {
			if (salt == NAMES_TRIES)
				ICE("no free C name for parameter '%s'", p->name);
			c = hashed(m, p->name, p->name, salt++, NAMES_HEAD);
		}
		p->cname = c;
		map_put(&fields, c, i);
	}
}

void
names_assign(Model *m)
{
	if (strlen(m->name) > NAMES_MODEL_MAX)
		ICE("diagram name '%s' passed check.c", m->name);
	blocks(m);
	params(m);
}
