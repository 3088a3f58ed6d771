/*
 * blockc.h - the types every pass of the compiler shares, and each pass's
 * one exported verb.
 *
 * The pipeline (main.c) is
 *
 *   xml_read     read.c       XML file -> Diagram (text attributes, lines)
 *                daveml.c     ... a DaveML block's model as a subsystem
 *   check_diagram check.c     names, block types, parameters, wiring ends
 *   elab_model   elaborate.c  Diagram -> Model: flat blocks, values, widths
 *                names.c      ... and the C name of everything it defines
 *   sort_model   sort.c       execution order, algebraic loops
 *   rates_model  rates.c      sample times: each block's rate
 *   lanes_model  lanes.c      the state blocks stepped together in loops
 *   emit         emit_c.c     Model -> C files, through a Backend (the
 *                             block code through emit.c, which all share)
 *                emit_mpi.c   ... or partitioned over MPI ranks (partition.c)
 *                emit_batch.c ... or as a batch of instances (CPU or CUDA)
 *
 * Only read.c sees libxml2.  After it every structure carries a Loc, so any
 * pass can report `file:line: error: ...`.  (blockc fmt reads the file
 * through read.c too, as an XNode tree that keeps the comments.)  Memory comes from xalloc(),
 * an arena that main() frees in one go.
 */
#ifndef BLOCKC_H
#define BLOCKC_H

#include <stdarg.h>
#include <stddef.h>

/* ---- util.c: arena, strings, buffers ------------------------------------ */

/* never NULL: out of memory exits (tells the analysers, too) */
#if defined(__GNUC__)
#define BLOCKC_NONNULL_RESULT __attribute__((returns_nonnull))
#else
#define BLOCKC_NONNULL_RESULT
#endif
void *xalloc(size_t n) BLOCKC_NONNULL_RESULT;     /* zeroed */
void *xrealloc_arr(void *p, size_t oldn, size_t newn, size_t elem)
	BLOCKC_NONNULL_RESULT;
char *xstrdup(const char *s) BLOCKC_NONNULL_RESULT;
char *xstrndup(const char *s, size_t n) BLOCKC_NONNULL_RESULT;
char *xprintf(const char *fmt, ...) BLOCKC_NONNULL_RESULT;
char *str_find(const char *s, const char *needle);
void xfree_all(void);

typedef struct {
	char *s;        /* always NUL-terminated once anything is written */
	size_t len, cap;
} Buf;

void buf_puts(Buf *b, const char *s);
void buf_putc(Buf *b, int c);
void buf_indent(Buf *b, int depth);          /* two spaces a level */
size_t utf8_columns(const char *s, size_t n);
void buf_printf(Buf *b, const char *fmt, ...);
void buf_vprintf(Buf *b, const char *fmt, va_list ap);
/* Appends v as a C double literal that reads back to the same value:
 * "%.17g"-shortest, always with a '.', an 'e', or as INFINITY/NAN. */
void buf_double(Buf *b, double v);
/* The same, but -0 as (-0.0): where the sign of a zero is what the
 * user wrote (a Constant's value), not arithmetic's by-product. */
void buf_double_signed(Buf *b, double v);
/* Shortest "%.Ng" spelling that round-trips, for dumps and messages. */
void buf_num(Buf *b, double v);

/* Writes data[i] to paths[i] for i < n: all to temporary files first,
 * then renamed into place, so a failure leaves no file half-written.
 * Each temporary is made beside its file, exclusively (O_EXCL, under a
 * name nobody can guess), with the mode a new file gets, 0666 less the
 * umask, or the mode, owner and group of the file it replaces.  A
 * symbolic link stays: the file it leads to is the one written.  A FIFO
 * or a device is written into, never replaced, and so is a file of
 * several hard links with WF_LINKS_IN_PLACE (truncated and rewritten:
 * every name sees the new text); otherwise such a file is replaced, as
 * a compiler replaces its output.  A directory is refused.  Returns 1 on
 * success; otherwise reports an error and returns 0. */
enum { WF_LINKS_IN_PLACE = 1 };
int write_files(int n, const char *const *paths, const Buf *data, int flags);
int write_files_atomic(int n, const char *const *paths, const Buf *data);
/* Makes write_files refuse to replace or write into file path (if it
 * exists), which this run reads: "cannot write 'F': it is the <what>
 * this run reads". */
void protect_input(const char *path, const char *what);
/* 1 if a and b both exist and are the same file (links followed). */
int same_file(const char *a, const char *b);
/* Makes directory path and the ones above it that are missing, as
 * mkdir -p does (0777 less the umask); with dry set, makes nothing but
 * checks that it could (no regular file on the way).  Returns 1, or 0
 * after reporting an error. */
int make_dirs(const char *path, int dry);
/* Flushes standard output, keeping the reason of the first failure for
 * stdout_close.  Returns 1, or 0 on a failure (not reported). */
int stdout_flush(void);
/* Flushes and closes standard output.  Returns 1, or 0 after reporting
 * "blockc: error: cannot write standard output: ..." if anything written
 * to it failed. */
int stdout_close(void);

/* A string -> int map (open addressing; keys are not copied). */
typedef struct {
	const char **keys;
	int *vals;
	size_t cap, n;
} Map;

void map_put(Map *m, const char *key, int val);
/* The value stored for the first len bytes of key, or -1. */
int map_get(const Map *m, const char *key, size_t len);

/* 64-bit FNV-1a, for model hashes. */
unsigned long long fnv1a(const char *s, size_t n, unsigned long long h);
#define FNV_OFFSET 1469598103934665603ULL

/* ---- diag.c: diagnostics ------------------------------------------------ */

typedef struct {
	const char *file;
	int line;       /* 0 when unknown */
} Loc;

extern int diag_nerr;
void diag_error(Loc loc, const char *fmt, ...);
void diag_note(Loc loc, const char *fmt, ...);
void diag_warning(Loc loc, const char *fmt, ...);
/* Internal compiler error: prints "blockc: internal error: ..." with the
 * source position of the caller and exits with status 3. */
#if defined(__GNUC__)
#define BLOCKC_NORETURN __attribute__((noreturn))
#else
#define BLOCKC_NORETURN
#endif
void diag_internal(const char *srcfile, int srcline, const char *fmt, ...)
	BLOCKC_NORETURN;
#define ICE(...) diag_internal(__FILE__, __LINE__, __VA_ARGS__)

enum { EXIT_USER = 1, EXIT_USAGE = 2, EXIT_INTERNAL = 3 };

/* ---- the diagram as read (read.c -> check.c -> elaborate.c) ------------- */

typedef struct {
	const char *name, *value;
} Attr;

typedef struct System System;

typedef struct {
	const char *type;     /* "Gain", ...; "Subsystem" for <subsystem> */
	const char *name;
	Attr *attrs;          /* every attribute but type and name */
	int nattrs;
	System *sub;          /* the contents of a <subsystem>, else NULL */
	const char *note;     /* for the generated code's comment, or NULL (a
	                       * DAVE-ML variable's varID, name and units) */
	Loc loc;
} RawBlock;

typedef struct {
	const char *from, *to;   /* "block" or "block:N" */
	Loc loc;
} RawLine;

struct System {
	const char *name;
	RawBlock *blocks;
	int nblocks;
	RawLine *lines;
	int nlines;
	Loc loc;
};

typedef struct {
	const char *name, *value;
	int tunable;          /* tunable="false" sets 0; default 1 */
	Loc loc;
} RawParam;

typedef struct {
	const char *file;
	const char *name;
	const char *method, *step, *stop;   /* <solver>; NULL when absent */
	const char *solvers;  /* <solver solvers="rk4 dp5">: more methods */
	Loc solver_loc;
	RawParam *params;
	int nparams;
	System root;
	Loc loc;
} Diagram;

Diagram *xml_read(const char *path);
int check_diagram(const Diagram *d);

/* A diagram file as a plain XML tree (read.c -> cmd_fmt.c): elements,
 * comments and processing instructions in document order.  Whitespace
 * between them is dropped, but each node records whether a blank line
 * (blank_before) or no line break at all (same_line) comes before it
 * since the node before it or its parent's start tag; both are 0 outside
 * the root element. */
typedef enum { XN_ELEMENT, XN_COMMENT, XN_PI } XNodeKind;

typedef struct XNode XNode;
struct XNode {
	XNodeKind kind;
	const char *name;     /* element name, PI target; NULL for a comment */
	const char *text;     /* comment text, PI content */
	Attr *attrs;          /* an element's attributes, as written */
	int nattrs;
	XNode *kids;
	int nkids;
	int blank_before, same_line;
	Loc loc;
};

/* Reads path as xml_read does, with the same refusals (DOCTYPE, size,
 * schema) and messages, and returns the document: an XN_ELEMENT with name
 * NULL whose kids are the root element and the comments around it.
 * NULL after reporting. */
XNode *xml_read_tree(const char *path);
/* Reads an XML data file (a DAVE-ML model) as xml_read_tree does, under
 * the same limits, but with no schema and allowing a DOCTYPE that names
 * an external DTD only (never fetched); each element's text is the
 * concatenation of its character data (its comments left out).  NULL
 * after reporting. */
XNode *xml_read_data(const char *path);

/* ---- daveml.c: DAVE-ML (AIAA S-119) models as blocks -------------------- */

/* A DAVE-ML model translated into blockc blocks: the model's System
 * (Inports for its input variables, Outports for its outputs, in
 * document order) and, per block, a note for readers (the variable's
 * name and units), or NULL. */
typedef struct {
	System sys;
	const char **notes;   /* sys.nblocks of them */
	const char *name;     /* fileHeader's name, or NULL */
	int ninputs, noutputs;
} DavemlModel;

/* Reads and translates DAVE-ML file path.  With internal set, every
 * variable that is neither input nor output gets an Outport too, named
 * after its varID (import-dml --internal, to compare with a file's
 * internalValues).  Returns the model, or NULL after reporting every
 * error as "path:line: error: ...". */
DavemlModel *daveml_read(const char *path, int internal);
/* Gives every DaveML block of d the System of the model its file names
 * (relative to the diagram's directory).  Returns 1, or 0 after
 * reporting. */
int daveml_expand(Diagram *d);

/* ---- expr.c: parameter expressions ------------------------------------- */

/* A scalar term of a parameter value.  Every term knows its numeric value
 * (computed with the diagram's parameter values), so passes can check
 * dimensions and ranges; terms that depend on tunable parameters also keep
 * their shape so the emitter can compute them at run time. */
typedef enum {
	TM_CONST, TM_PARAM, TM_NEG, TM_ADD, TM_SUB, TM_MUL, TM_DIV, TM_POW,
	TM_CALL,
	TM_INPUT              /* an element of a Fcn block's input (below) */
} TermKind;

typedef struct Param Param;
typedef struct Term Term;

struct Term {
	TermKind kind;
	double val;
	const Param *param;   /* TM_PARAM: the tunable parameter ... */
	int index;            /* ... and the element, row-major; TM_INPUT:
	                       * the input element, 0-based */
	const char *fn;       /* TM_CALL: "sqrt", "atan2", ... */
	Term *a, *b;          /* operands; b NULL for unary */
};

typedef struct {
	int rows, cols;
	Term **e;             /* rows*cols terms, row-major */
} Value;

struct Param {
	const char *name;     /* as the diagram and --param spell it */
	const char *cname;    /* its field of <m>_Params (names.c) */
	Loc loc;
	Value value;
	int tunable;          /* 1: a field of <m>_Params, settable by --param */
};

Term *term_const(double v);
Term *term_param(const Param *p, int index);
Term *term_unary(TermKind k, Term *a);              /* TM_NEG */
Term *term_binary(TermKind k, Term *a, Term *b);    /* folds constants */
Term *term_call(const char *fn, Term *a, Term *b);  /* b NULL: 1 argument */
int term_is_const(const Term *t);
int value_is_const(const Value *v);
int value_len(const Value *v);                      /* rows*cols */
int value_is_vector(const Value *v);                /* 1xN, Nx1 or 1x1 */

/* Resolves a name in an expression; NULL when unknown. */
typedef const Param *(*ParamLookup)(void *ctx, const char *name, size_t len);

/* Parses and evaluates src, the text of attribute `what` at loc.  On
 * success fills *out and returns 1.  Otherwise reports one error naming the
 * attribute and the column, with a note that shows the text and a caret,
 * and returns 0.  In the attribute EXPR_INPUTS_IN (the Fcn block's `expr`)
 * the name u also stands for the block's input: u[k] and u(k) are its
 * element k (1-based, a constant), u alone its first; they become
 * TM_INPUT terms (val NaN: known at run time only), which no other
 * parameter can hold. */
#define EXPR_INPUTS_IN "expr"
int expr_eval(const char *src, Loc loc, const char *what,
              ParamLookup look, void *ctx, Value *out);

/* 1 if name is a built-in constant or function of expressions. */
int expr_reserved(const char *name);

/* Appends t as a C expression; tunable parameters print as
 * <prefix><name> (1x1) or <prefix><name>[i]. */
void term_print_c(Buf *b, const Term *t, const char *prefix);
/* 1 if a and b are the same expression, term for term. */
int term_equal(const Term *a, const Term *b);
/* The same, with the caller spelling some subterms: leaf(ctx, b, s) is
 * asked first for every subterm s, and returns 1 if it appended s itself.
 * It must spell the TM_PARAM and TM_INPUT terms. */
typedef int (*TermLeaf)(void *ctx, Buf *b, const Term *t);
void term_print(Buf *b, const Term *t, TermLeaf leaf, void *ctx);

/* ---- the flat model (elaborate.c -> sort.c -> emit) --------------------- */

enum { BLOCKC_MAX_RANKS = 4096 };

/* Sizes no real model reaches, which bound the memory and time a diagram
 * can cost (docs/diagram-format.md, "Limits"): each is refused with a
 * located error.  A model at BLOCKC_MAX_SIGNALS takes blockc about 3 s
 * and 480 MB and gives 46 MB of C. */
enum {
	BLOCKC_MAX_VALUE = 1000000,     /* elements of one parameter value */
	BLOCKC_MAX_WIDTH = 100000,      /* elements of one signal */
	BLOCKC_MAX_SIGNALS = 1000000    /* elements of all signals together */
};

typedef enum {
#define BLOCK(id, name, params, formula) BK_##id,
#include "blocks/blocks.def"
#undef BLOCK
	BK_NKINDS
} BlockKind;

/* An EnablePort or an ActionPort: the port of a subsystem that runs
 * while its control input is > 0 (an action subsystem's is an If or
 * SwitchCase output, 1 or 0), its states and outputs held or reset
 * while it does not; the emitters treat the two alike. */
#define BK_ENABLING(kind) ((kind) == BK_ENABLEPORT || (kind) == BK_ACTIONPORT)

typedef struct {
	int block, port;      /* driving block (index into Model.blocks), port 0-based */
	int width;            /* 0 while unknown */
	Loc loc;              /* the <line> that drives it */
} Input;

/* A coefficient vector of a block.  When every term is constant the
 * emitter writes literals; otherwise the vector becomes a derived field of
 * <m>_Params, computed by <m>_derive_params. */
typedef struct {
	const char *name;     /* field name, "<block cname>_<coef>" */
	Term **t;
	int n;
	int derived;          /* 1: some term depends on a tunable parameter */
	int shared;           /* 1: an earlier derived coefficient has the very
	                       * same terms, and name is its field (lanes.c) */
	const char *same;     /* the field of the first derived coefficient,
	                       * lane members' included, with the very same
	                       * terms: the same double, which the batch
	                       * kernels read once for all (lanes.c) */
} Coef;

typedef struct Block Block;
struct Block {
	BlockKind kind;
	const char *path;     /* "pitch/sum" */
	const char *label;    /* the path with '/' made '_', "pitch_sum": the
	                       * name users see (brt_Field, trace columns) */
	const char *cname;    /* C identifier (names.c): the label when that
	                       * is safe, "pitch_sum" */
	Loc loc;
	int index;            /* position in Model.blocks = document order */
	const RawBlock *raw;
	Value *pv;            /* parameter values, in blocks.def order */
	int nin, nout;
	Input *in;
	int *out_width;
	unsigned char *ft;    /* per input: direct feedthrough */
	int nx;               /* continuous states */
	int nd;               /* memory: doubles kept from one major step to
	                       * the next (discrete states, a lookup's last
	                       * interval), written only by emit_update */
	int rate;             /* index into Model.rates, or RATE_CONT,
	                       * RATE_CONST, RATE_TRIGGERED (rates.c) */
	int port;             /* Inport/Outport: root port number, 1-based */
	int virt;             /* a subsystem's Inport/Outport: wired through */
	int root;             /* 1 if the block sits in the root system */
	int unsized;          /* on an algebraic loop: widths undetermined */
	int partition;        /* MPI rank from the diagram, or -1 (unmarked) */
	double sample[2];     /* the sample attribute: period, offset;
	                       * period -1: inherited (the default) */
	int gate;             /* the EnablePort, ActionPort or TriggerPort
	                       * block of the innermost enabled, action or
	                       * triggered subsystem
	                       * around b, or -1 */
	Coef *coef;           /* coefficient vectors, block-specific meaning */
	int ncoef;
	void *data;           /* block-specific */
	/* Conditions on tunable parameters that realize checked on their
	 * values in the diagram, for <m>_check_params to check on the
	 * values a run is given: lo <= hi (lo < hi when strict). */
	struct BlockCheck {
		const Term *lo, *hi;
		int strict;
		const char *msg;
	} *check;
	int ncheck;
};

/* A discrete sample time (rates.c): hits at offset + k*period seconds,
 * that is every `ticks` base steps starting at step `phase`. */
enum { RATE_CONT = -1, RATE_CONST = -2, RATE_TRIGGERED = -4 };

typedef struct {
	double period, offset;
	long ticks, phase;
	int first;            /* the first block (execution order) at it */
} Rate;

/* A lane group (lanes.c): state blocks that every step function steps
 * together, their states side by side in one field. */
typedef struct {
	const char *name;     /* the States field, "lanes_<first block>" */
	int *member;          /* block indices, document order */
	int n;
	int nx;
} Lane;

typedef struct Lanes {
	Lane *g;
	int ng;
	int *of;              /* per block: its group, or -1 */
	int *k;               /* per block: its lane */
} Lanes;

typedef struct {
	const char *name;
	const char *file;
	int method;           /* brt_Method */
	unsigned methods;     /* the methods generated: bit 1u << brt_Method
	                       * each, method among them */
	double step, stop;
	Param *params;
	int nparams;
	Block *blocks;
	int nblocks;
	int partitioned;      /* some block carries a partition attribute */
	Rate *rates;          /* discrete rates, fastest first (rates.c) */
	int nrates;
	int memory;           /* some block has memory or a discrete rate */
	int split;            /* blocks per generated function part: 0 for
	                       * blockc's choice by size, -1 never split
	                       * (blockc --split-blocks) */
	int *order;           /* execution order: block indices (sort.c) */
	const Lanes *lanes;   /* the lane groups (lanes.c) */
	int norder;
	char hash[17];
} Model;

Model *elab_model(const Diagram *d);
/* Adds to *mask the methods that list names ("rk4 dp5", "rk4,dp5",
 * "all"): bit 1u << brt_Method each.  Returns NULL, or the first word
 * that names no method. */
const char *methods_parse(const char *list, unsigned *mask);
/* The method names, ", "-separated, for messages. */
const char *methods_known(void);
int sort_model(Model *m);
/* Per block, the number of the algebraic loop it lies on (a cycle of
 * direct feedthrough: what sort_model reports), or -1; for blockc graph. */
int *sort_loops(const Model *m);
int rates_model(Model *m);
/* lanes.c: finds the lane groups of the sorted model, into m->lanes. */
void lanes_model(Model *m);
/* names.c: gives every block, tunable parameter and coefficient a C name
 * that no other identifier of the generated code takes (elab_model calls
 * it last, on a model without errors). */
void names_assign(Model *m);
/* The longest diagram name (check.c): every generated symbol starts
 * with it, and names.c keeps the rest within C99's 63 characters. */
#define NAMES_MODEL_MAX 40
/* verify.c: internal error unless the model keeps the passes' promises. */
void verify_model(const Model *m, int sorted);

/* ---- blocklib.c, blocks*.c: the block library ---------------------------------------- */

typedef struct Emit Emit;

typedef struct {
	/* Sets nin/nout from parameter values.  Returns 0 after reporting. */
	int (*ports)(Block *b);
	/* Sets out_width from in[].width (0 = unknown).  Returns 1 when done,
	 * 0 when it needs more input widths, -1 after reporting an error. */
	int (*widths)(Block *b, int force);
	/* Sets nx, ft and coef once widths are known.  Returns 0 on error. */
	int (*realize)(Block *b);
	/* Append a C expression: output element i of port; derivative of
	 * state i; initial value of state i. */
	void (*emit_output)(Emit *e, const Block *b, int port, int i);
	void (*emit_deriv)(Emit *e, const Block *b, int i);
	void (*emit_init)(Emit *e, const Block *b, int i);
	/* Appends statements that keep the states within limits; NULL or
	 * writing nothing when the block has none. */
	void (*emit_project)(Emit *e, const Block *b);
	/* Appends declarations that the block's output expressions (deriv 0)
	 * or derivative expressions (deriv 1) refer to, just before them:
	 * "const <type> <block>_<name><sfx> = ...;" locals, each of a
	 * double or of a runtime struct (brt_V3, ...), the names for outputs
	 * and for derivatives distinct, declared through bk_decl (or between
	 * emit_decl and emit_decl_end) and read through bk_local, so that
	 * those no kept statement reads are dropped (body.c).  NULL for most
	 * kinds. */
	void (*emit_pre)(Emit *e, const Block *b, int deriv);
	/* Memory (Block.nd doubles, set by realize): the initial value of
	 * element i, and the statements that run at each of the block's
	 * sample hits once every output of that hit is computed; they write
	 * emit_mem(e, b, i) from the block's inputs, memory and coefficients.
	 * At a hit the block's outputs are computed from its memory before
	 * the update; between hits (and at the stages of a step) they hold
	 * the value of the last hit, unless `live` says they are computed at
	 * every stage all the same: a lookup's memory is only where its
	 * search starts, a resettable Integrator's is its last reset input
	 * while its output is its state.  emit_update may also set the
	 * block's continuous states (emit_x): a reset. */
	void (*emit_minit)(Emit *e, const Block *b, int i);
	void (*emit_update)(Emit *e, const Block *b);
	int live;
	/* 1: the block needs a discrete sample time (UnitDelay, ...). */
	int discrete;
	/* A runtime header the block's code calls into ("brt_lookup.h"), or
	 * NULL: included by every generated file that holds the block. */
	const char *header;
	/* Appends file-scope definitions the block's code refers to (a
	 * lookup's constant table), or NULL: emit_includes writes them after
	 * the #include lines of every generated file that holds block code. */
	void (*emit_data)(Emit *e, const Block *b);
	/* The coefficients (bit c for Block.coef[c]) that emit_deriv reads.
	 * Nonzero marks a kind whose derivative reads nothing but these, its
	 * own states and its inputs, so that alike blocks can share a lane
	 * loop (lanes.c). */
	unsigned dcoefs;
	/* Outputs from this port on feed through from the inputs while the
	 * ones before do not (0: no such split).  elaborate.c then gives
	 * them to a second block of kind `late_kind`, which reads the
	 * block's inputs and then its first late_port outputs, so that the
	 * early outputs (positions, rates) close loops without an
	 * algebraic loop: SixDofEcef's accelerations. */
	int late_port;
	int late_kind;
	/* Zero-crossing surfaces, for the variable-step solver's root
	 * finding (--solver cvode): how many the block has (NULL: none), and
	 * the C expression of surface j, a function of the block's inputs or
	 * states at a stage time that changes sign where the block's output
	 * or derivative jumps or its memory would change (a Relay's
	 * thresholds, a Switch's criterion, a limit, a reset edge). */
	int (*zcs)(const Block *b);
	void (*emit_zc)(Emit *e, const Block *b, int j);
	/* 1: the block's memory is updated at a located crossing as at a
	 * major time (a Relay's state, a reset Integrator's last reset
	 * input); every other block's memory keeps to the grid's major
	 * times, so that a one-step pulse still shows on the grid. */
	int zc_update;
} BlockOps;

typedef struct {
	const char *name;
	const char *dflt;     /* NULL: required */
	int text;             /* a word, not an expression */
} ParamSpec;

extern const BlockOps *const block_ops[BK_NKINDS];   /* blocklib.c */
int block_kind(const char *type);                 /* -1 if unknown */
const char *block_type(int kind);                 /* "Gain" */
const char *block_formula(int kind);              /* "y = k*u ..." */
/* Sets *specs to kind's parameter list and returns its length. */
int block_params(int kind, const ParamSpec **specs);
/* Index of parameter `name` in kind's list, -1 if none. */
int block_param_index(int kind, const char *name);
/* The text of parameter `name` of b: its attribute, else the default. */
const char *block_text(const Block *b, const char *name);
/* The value of attribute `name` as the diagram writes it, or NULL. */
const char *raw_attr(const RawBlock *rb, const char *name);
int is_identifier(const char *s);                 /* and not a C keyword */
/* blocks_routing.c, for elaborate.c's buses (each in constant time,
 * from the lists that ports() split): the name of element i of
 * BusCreator b (word i of its names, or signal<i+1>); the number of its
 * element called name[0..len), or -1; the number of signals BusSelector
 * b selects, and the i-th ("a.b": element b of the nested bus a).  A
 * BusSelector that concatenates them (outputmode=vector) is the one
 * that ports() left not virtual. */
const char *bk_busname(const Block *b, int i);
int bk_buselement(const Block *b, const char *name, size_t len);
int bk_nselected(const Block *b);
const char *bk_selected(const Block *b, int i);

/* ---- emit: backends ------------------------------------------------------ */

typedef struct {
	int ranks;            /* --ranks N: partition automatically; 0: no */
	int quiet;            /* -q: no reports on stderr */
	int parts;            /* --parts N: the c target's functions' parts in
	                       * N files of their own; 0: in <m>.c */
} EmitOptions;

typedef struct {
	const char *name;     /* --target value */
	int (*emit)(const Model *m, const char *outdir, const EmitOptions *o);
} Backend;

extern const Backend backend_c;     /* emit_c.c */
extern const Backend backend_mpi;   /* emit_mpi.c */
extern const Backend backend_batch; /* emit_batch.c: CPU cores */
extern const Backend backend_cuda;  /* emit_batch.c: a CUDA GPU */

/* dump.c: stable text dumps for -d */
void dump_diagram(Buf *b, const Diagram *d);
void dump_model(Buf *b, const Model *m);
void dump_order(Buf *b, const Model *m);

#endif
