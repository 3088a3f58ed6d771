/*
 * emit.h - what block code generation needs from a backend.
 *
 * A block's code is written once, in blocks.c, as C expressions over its
 * inputs, states and coefficients.  The backend decides through Emit where
 * those live (a struct behind a pointer, a stage copy, scalar locals in a
 * lane loop, a structure of arrays indexed by instance) by its storage
 * table (Storage: how a state, a coefficient, a memory element is read)
 * and where the states are; blocks never spell a storage location
 * themselves.
 */
#ifndef BLOCKC_EMIT_H
#define BLOCKC_EMIT_H

#include "../blockc.h"

/* ---- the statement list -------------------------------------------------- */

/* A function body is built as a list of statements over one text: what
 * each statement declares (a const local, by its C name) and what it
 * reads, recorded by the accessors below as they hand out the names of
 * signals, flags and block locals.  Pruning keeps the declarations that
 * a kept statement reads, working backwards over the list; nothing reads
 * the generated text back.  A statement's reads are those recorded from
 * where the text stood when the previous statement was closed (a name is
 * asked for before the text that holds it is written). */

typedef struct {
	const char *name;  /* a C name as handed out: "Gain1_y", "s->Sum_y2" */
	int el;            /* the element read, -1 the whole */
	size_t pos;        /* where the body's text stood when it was read */
} Ref;

typedef struct {
	size_t from, to;   /* its text: Body.b->s[from .. to) */
	const char *def;   /* the local it declares; NULL: it declares none
	                    * and is always kept */
	int kind;          /* ST_TEXT, ST_DECL, ST_COMMENT, ST_SEP */
	int r0, nr;        /* its reads: Body.rd[r0 .. r0 + nr) */
	int e0, ne;        /* a vector declaration's elements: Body.el[...] */
} Stmt;

/* An element of a vector declaration, one line of its initialiser. */
typedef struct {
	size_t from, to;
	int r0, nr;
} Elem;

enum { ST_TEXT, ST_DECL, ST_COMMENT, ST_SEP };

typedef struct {
	Buf *b;            /* the text, which the Emit writing it appends to */
	size_t mark;       /* where the next statement starts */
	Stmt *st;
	int n, cap;
	Ref *rd;
	int nrd, caprd, pend;   /* reads; those from pend on are pending */
	Elem *el;
	int nel, capel;
	size_t open;       /* where the open declaration started */
	int inel;          /* an element is open */
	Map used;          /* after body_write: the names what it wrote reads */
} Body;

/* Where a backend keeps what block code reads: the text of one element,
 * its read recorded.  Emit.x and Emit.xm say, in the storage's own
 * terms, where the current stage's states and those at the step's start
 * are (emit_xmajor reads the states at Emit.xm). */
typedef struct {
	/* state i of b, where Emit.x says */
	const char *(*state)(const Emit *e, const Block *b, int i);
	/* element i of b's coefficient k, or NULL where it is a literal (a
	 * constant coefficient outside a lane loop) */
	const char *(*coef)(const Emit *e, const Block *b, const Coef *k, int i);
	/* member of the States struct that holds memory ("<b>_m[2]") */
	const char *(*mem)(const Emit *e, const char *member);
} Storage;

/* The model's structs, behind pointers: states at the prefix Emit.x
 * ("x->", "xs.", "dx->"; Emit.xm at the step's start), coefficients at
 * Emit.p, memory at Emit.xm, else Emit.x.  Emit.store NULL means these. */
extern const Storage storage_structs;

struct Emit {
	Buf *b;
	const Model *m;
	const char *t;    /* current time, e.g. "t" (read it by emit_time) */
	int stageh;       /* 1 where t is a stage time, which reads h */
	const Storage *store;   /* where states, coefficients and memory live;
	                         * NULL: storage_structs */
	const char *x;    /* where the states are, e.g. "x->" (Storage) */
	const char *xm;   /* the same for the states at the step's start */
	const char *u;    /* input access prefix, e.g. "u->" */
	const char *p;    /* parameter access prefix, e.g. "p->" */
	const char *sfx;  /* appended to signal names (stage copies), or "" */
	/* Inside a lane loop (lanes.c, emit_c.c): the lane variable; NULL
	 * elsewhere. */
	const char *lane;
	const char *const *lanein;   /* per input port: its value in lane k */
	const Ref *const *laneref;   /* per input port: what that reads */
	const int *nlaneref;
	/* 1 at a major time (outputs, update): a held block computes its
	 * outputs at its hits and reads them from memory between; 0 at the
	 * stages, where it always reads them. */
	int major;
	/* At a major step: states and memory of an enabled subsystem that
	 * resets them read as their initial values when it is enabled again
	 * (<gate>_rst), as the update is about to make them. */
	int subst;
	/* A function split into parts (emit_c.c): per block, 1 when its
	 * outputs and control flags live in the Signals struct behind `s`,
	 * read by other parts; NULL or 0: locals. */
	const unsigned char *spill;
	/* The statement list that e->b's text belongs to, or NULL where
	 * nothing is pruned (reads are then not recorded). */
	Body *body;
};

/* Starts y over the text b from its end (what b holds already is not
 * y's) and makes e (if not NULL) write it. */
void body_start(Body *y, Buf *b, Emit *e);
/* Appends y's statements to o, less the declarations that no kept
 * statement reads (and the comment just before one), with a vector's
 * unread elements 0.0; a blank line only between two kept statements.
 * With tick, first the hit flags of the rates that kept statements read
 * (brt_hit of the step counter tick).  The reads of what is kept go to
 * into (NULL: nowhere), as reads of the statement being written there.
 * Frees y's lists (not its text). */
void body_write(Buf *o, Body *y, const Model *m, const char *tick,
                Body *into);
/* Records that the code being written reads name (element el, -1: the
 * whole). */
void emit_read(const Emit *e, const char *name, int el);
/* Records a read of the variable that text, an access prefix ("x->",
 * "u.") or a macro call ("m_X(f)") of the backend's, starts with. */
void emit_read_root(const Emit *e, const char *text);
/* Brackets the text of a declaration of name (a const local): its reads
 * are those recorded after emit_decl's call that are its own.  Only
 * where e writes its body's text; elsewhere the text is an undivided
 * part of whatever statement holds it. */
void emit_decl(Emit *e);
void emit_decl_end(Emit *e, const char *name);
/* Brackets element i's line of a vector declaration's initialiser. */
void emit_elem(Emit *e);
void emit_elem_end(Emit *e);
/* A blank line between groups of statements. */
void emit_sep(Emit *e);
/* Appends text, a comment, as a statement that stays where the next one
 * does. */
void emit_note(Emit *e, const char *text);
/* Moves the reads recorded since read number since (body_reads) out of
 * y into *out (*n of them): what was read to build text that is not
 * written yet. */
void body_take(Body *y, int since, Ref **out, int *n);
/* Frees y's lists: a body whose text is not written. */
void body_free(Body *y);
/* 1 if name was read since read number since (body_reads). */
int body_read_since(const Body *y, int since, const char *name);
/* The number of reads recorded so far. */
int body_reads(const Body *y);


/* Text of element i of input `port` of b (the only element if the input
 * has width 1: scalar expansion). */
const char *emit_in(Emit *e, const Block *b, int port, int i);
/* Text of state i of b. */
const char *emit_x(Emit *e, const Block *b, int i);
/* Text of state i of b at the start of the solver step: blocks whose
 * mode (at a limit or not) is decided at step times read it. */
const char *emit_xmajor(Emit *e, const Block *b, int i);
/* The memory field that holds output `port` of a held block. */
const char *emit_heldname(const Block *b, int port);
/* Text of element i of held output `port` of b: an lvalue in the
 * update, the step's starting value everywhere else. */
const char *emit_heldref(Emit *e, const Block *b, int port, int i);
/* Appends the memory update of a major step (the blocks it needs, then
 * per rate the held outputs stored and emit_update, at the rate's hits,
 * then the step counter) and returns it after the hit flags it reads. */
const char *emit_update_body(Emit *e);
/* The update at a zero crossing that the variable-step solver located
 * between major times: that of the continuous-rate blocks whose kind
 * asks for it (BlockOps.zc_update: a Relay's state and held output, a
 * reset Integrator's last reset input and state) outside enabled and
 * triggered subsystems; no discrete rate's hit and no step count. */
const char *emit_zc_update_body(Emit *e);
/* The same after the statements in e's body, which compute every signal
 * the update reads: the stores and updates of the blocks with mine[i]
 * (NULL: every block), the step counter, the hit flags.  (The MPI
 * ranks.) */
const char *emit_update_rest(Emit *e, const unsigned char *mine);
/* Appends derivative i of b, 0 while its enabled subsystem is not. */
void emit_deriv_el(Emit *e, const Block *b, int i);
/* Appends the derivatives of state block k after their comment: the
 * declarations they read (BlockOps.emit_pre), then "\t<dx><k>... =
 * <derivative>;" per state, dx the prefix of the derivatives' struct
 * ("dx->").  The single process's and the MPI ranks' derivatives
 * functions; the batch kernels declare theirs as stage locals. */
void emit_derivs(Emit *e, const Block *k, const char *dx);
/* The flag, "<block>_on", that EnablePort or TriggerPort g sets. */
const char *emit_gatename(const Emit *e, const Block *g);
/* The name of rate r's hit flag ("hit2"), or NULL when every step is one
 * of its hits. */
const char *emit_hitname(const Model *m, int r);
/* Text of memory element i of b (see BlockOps.emit_update): an lvalue in
 * emit_update, the step's starting value everywhere else. */
const char *emit_mem(Emit *e, const Block *b, int i);
/* Appends an #include line for each runtime header (BlockOps.header)
 * that the blocks of m need, once each, in block-kind order; then the
 * file-scope data of each block that has some (BlockOps.emit_data), in
 * document order, each after a blank line.  Every generated file that
 * holds block code calls it. */
void emit_includes(Buf *o, const Model *m);
/* Text of element i of coefficient c of b (its only element when the
 * coefficient has one): a literal, or a field of the Params struct. */
const char *emit_coef(Emit *e, const Block *b, int c, int i);
/* Text of the root Inport b's value at the current time, element i. */
const char *emit_input(Emit *e, const Block *b, int i);
/* Text of the current time, read. */
const char *emit_time(Emit *e);
/* Text of the time of the last major step ("u->t0"), read. */
const char *emit_tmajor(Emit *e);

/* Tests on constant coefficient elements. */
int coef_is(const Block *b, int c, int i, double v);

/* Appends " + k*operand" (or " - |k|*operand", or the operand alone when
 * k is 1) for coefficient element (c, i); appends nothing when k is a
 * constant 0, which callers test first (coef_is) so as not to ask for an
 * operand they do not read.  *first tracks whether anything was written
 * yet. */
void emit_lin(Emit *e, int *first, const Block *b, int c, int i,
              const char *operand);

/* 1 if b's outputs are held between its sample hits (a discrete rate, or
 * memory without BlockOps.live): the stages read them from memory. */
int emit_held(const Block *b);
/* 1 if b writes a field of the Outputs struct in the outputs function: a
 * root Outport (its output), a StopSimulation, Display or ToFile (its
 * field, which is no output). */
int emit_sink(const Block *b);
/* 1 if b keeps its outputs in memory: held, or in an enabled subsystem
 * (which holds them while disabled). */
int emit_stored(const Block *b);
/* 1 if b lies in a triggered subsystem, at any depth. */
int emit_triggered(const Model *m, const Block *b);

/* ---- need.c: which blocks a function evaluates ---------------------------- */

typedef struct {
	unsigned char *block;      /* evaluate the block's outputs */
	unsigned char **port;      /* ... and which of them */
} Need;

enum { ALLSTATES = -2, NOTINLANES = -1 };
enum { NEED_OUTPUTS = 0, NEED_DERIVS = 1, NEED_UPDATE = 2, NEED_ZC = 3 };

/* forderivs NEED_DERIVS: for the derivatives of the state blocks b with
 * groupof[b] == group (groupof NULL: every block is in group -1), or of
 * all state blocks (group ALLSTATES); NEED_OUTPUTS: for the root
 * Outports; NEED_UPDATE: for the memory update of a major step (the
 * held outputs and the inputs of blocks with memory); NEED_ZC: for the
 * zero-crossing surfaces at a stage time (the inputs of the blocks that
 * have surfaces, held blocks read as at the stages). */
Need need_of(const Model *m, int forderivs, const int *groupof, int group);

/* ---- partition.c: blocks over MPI ranks ------------------------------------ */

/* The kinds of evaluation a step runs: the derivatives at each
 * Runge-Kutta stage, the outputs at each major time, and the memory
 * update at the start of each step (brt_mpi.h's BRT_MSG_DERIVS,
 * BRT_MSG_OUTPUTS and BRT_MSG_UPDATE). */
enum { EV_DERIVS, EV_OUTPUTS, EV_UPDATE, EV_NKINDS };

/* A signal that one rank computes and another reads, in one kind of
 * evaluation. */
typedef struct {
	int block, port;      /* output `port` of `block` */
	int width;
	int kind, phase;      /* it moves in exchange `phase` of `kind` */
	int from, to;         /* ranks */
	int slot;             /* its first slot in the cut buffer */
} Crossing;

typedef struct {
	int kind, phase, from, to;
	int offset, count;    /* slots */
	int first, n;         /* its crossings: Partition.x[first .. first+n) */
} Message;

typedef struct {
	int nranks;
	int chosen;           /* 1: chosen by --ranks, 0: the diagram's */
	int cut_through;      /* --ranks cut through blocks without direct
	                       * feedthrough for balance (autopartition) */
	int *owner;           /* per block: its rank */
	Need eval[EV_NKINDS]; /* what each kind of evaluation computes */
	int *phase[EV_NKINDS];/* per block in eval[k]: the phase it runs in */
	int maxphase[EV_NKINDS];
	int nphases[EV_NKINDS];   /* exchanges per evaluation */
	Crossing *x;          /* by kind, phase, from, to, execution order */
	int nx;
	Message *msg;
	int nmsg;
	int nslots;
	double *cost;         /* per rank: estimated operations per stage */
	char hash[17];        /* partition_hash: what the ranks compare */
} Partition;

/* Assigns every block to a rank: from the diagram's partition attributes
 * when ranks is 0, else automatically over `ranks` ranks.  Works out
 * what crosses the cut, in which phase.  NULL after reporting errors. */
Partition *partition_model(const Model *m, int ranks);
/* Appends the cut report: ranks, their blocks and estimated cost, the
 * signals that cross, messages and bytes per step of the model's method. */
void partition_report(Buf *b, const Model *m, const Partition *pt);
/* Sets pt->hash, which every rank compares with rank 0's at start-up:
 * the FNV-1a of the model's structure, the rank count, every block's
 * owner and the n texts of code[] (the generated <m>.h and <m>.c), so
 * that any value in them, tunable default or fixed coefficient folded
 * into an expression, the solver, the rates and the wiring all count,
 * not the structure alone. */
void partition_hash(Partition *pt, const Model *m, int n, const Buf *code);

/* ---- rk.c: the fixed-step methods ------------------------------------------ */

typedef struct {
	long num, den;
} Q;

typedef struct {
	const char *name;     /* "rk4": the step functions' suffix */
	const char *enumname; /* "BRT_RK4": its brt_Method */
	int stages;
	Q c[6];
	Q a[6][6];
	Q b[6];
} Tableau;

extern const Tableau rk_tableaux[];   /* [BRT_NMETHODS] */

/* A state field as the stage combinations see it: `n` doubles named
 * cname (n == 1: a scalar, which may be an element such as "f[2][1]"). */
typedef struct {
	const char *cname;
	int n;
} Field;

/* Widths up to this are written out element by element: GCC keeps the
 * elements of k1.. and xs in registers, where a 4-trip loop per field is
 * vectorised on its own and fed through the stack (bench/README.md). */
#define UNROLL_MAX 8

/* |q| as C: a short decimal when exact (0.5, 0.075), else (n.0 / d.0). */
void rk_qmag(Buf *b, Q q);
/* Appends " + h * w * (k1<after> + ...)": the weighted stage sum. */
void rk_wsum(Buf *b, const Q *w, int nw, const char *after);
/* Appends one statement per state element:
 * dst.f = src.f + h * (sum w_j k_j.f). */
void rk_combine(Buf *b, const Field *f, int nf, const char *dst,
                const char *src, const Q *w, int nw);
/* Appends the stage time: "t", "t + h" or "t + c * h". */
void rk_stagetime(Buf *b, Q c);
/* A big model's states, combined in loops: the continuous states lead
 * each state struct and are all doubles, so a combination is one loop
 * over its first n doubles, or (an MPI rank's states, which other
 * ranks' interleave) one per row {from, to} of the constant table
 * `runs`, nruns rows. */
typedef struct {
	int n;
	const char *runs;
	int nruns;
} Flat;
/* Appends the body of one step of tb over the fields f: the stage
 * derivatives k1.. and stage state xs, of struct type `type`, each stage
 * a call fn([stage, ]t_stage, x, xs, u, p, &kN<tail>), then the update.
 * With flat (not NULL), each combination is written as flat says
 * instead of per field. */
void rk_stages(Buf *b, const Tableau *tb, const Field *f, int nf,
               const char *type, const char *fn, int stagearg,
               const char *tail, const Flat *flat);
/* Appends " + h * w * (k1<after> + ...)" (rk_wsum), reading the stage
 * values k<j><after> it names. */
void emit_wsum(Emit *e, const Q *w, int nw, const char *after);
/* Appends the C expression of a set of methods: "1u << BRT_RK4 | ...". */
void rk_mask(Buf *b, unsigned methods);
/* Appends the choice among m's generated methods on the brt_Method
 * expression var, each line after ind: call with '$' made the method's
 * name ("rk4"); a method not generated takes the diagram's (the runtime
 * refuses it before). */
void rk_switch(Buf *b, const Model *m, const char *ind, const char *var,
               const char *call);

/* A function over more blocks than FUSE_MAX is written in parts of at
 * most PART_BLOCKS blocks each, in execution order, which the function
 * calls in turn: a C compiler's time grows faster than linearly in the
 * size of one function (register allocation, vectorisation, value
 * numbering), and a part's stays bounded.  The signals that one part
 * computes and a later one reads live in the Signals struct on the
 * function's stack (Emit.spill), the rest stay locals.  Up to FUSE_MAX
 * blocks a function stays whole, the stages fused by the C compiler
 * (bench/threshold.sh measures both sides of the threshold). */
enum { FUSE_MAX = 400, PART_BLOCKS = 200 };

/* What emit_update_some writes: the restarts of enabled subsystems, the
 * stores and memory updates of the blocks, the control ports' memory,
 * the step counter. */
enum { UPD_RESETS = 1, UPD_STORES = 2, UPD_CONTROL = 4, UPD_TICK = 8,
       UPD_ALL = 15,
       /* with UPD_STORES: only the continuous-rate blocks of a kind
        * with BlockOps.zc_update outside enabled and triggered
        * subsystems (the update at a located zero crossing, between the
        * grid's major times) */
       UPD_CONTINUOUS = 16 };

/* emit_update_rest of what, the stores and updates those of the blocks
 * at order[from .. to) alone (a big model's update in parts); e without
 * a body: nothing before.  What the text reads goes to into (NULL:
 * nowhere), as reads of the statement it is pasted into. */
const char *emit_update_some(Emit *e, const unsigned char *mine,
                             unsigned what, int from, int to, Body *into);
/* emit_update_some(e, mine, what, from, to)'s text, for a function of
 * its own: what it reads goes to y->used (y need not be started). */
const char *emit_update_text(Emit *e, const unsigned char *mine,
                             unsigned what, int from, int to, Body *y);
/* emit_blocks over the blocks at order[from .. to) alone. */
int emit_blocks_range(Emit *e, const Need *n, int from, int to);
/* Text of element i of output `port` of block `block`, read. */
const char *emit_sigel(const Emit *e, int block, int port, int i);
/* The C name of output `port` of block `block`, being declared. */
const char *emit_sigdef(const Emit *e, int block, int port);
/* Appends block k's trace comment (emit_comment_at) as a statement that
 * stays where the next one does. */
void emit_comment_stmt(Emit *e, const Model *m, const Block *k);
/* Appends block k's trace comment, with its rate when m is given and
 * the rate is discrete. */
void emit_comment_at(Buf *b, const Model *m, const Block *k);

/* ---- parts.c: where a big model's function parts go ---------------------- */

/* Static functions in the file being written, just before the function
 * that calls them (nfiles 0), or functions spread over nfiles part
 * files of about equal size, declared in a private header (blockc
 * --parts). */
typedef struct {
	int nfiles;
	int host_only;        /* 1: not BLOCKC_HOSTDEV (the MPI ranks' parts) */
	Buf *part;            /* the parts' definitions, in order */
	int n, cap;
	Buf protos;           /* their declarations */
} Files;

/* Starts part function decl ("m_derivs_3(double t, ...)") after its
 * comment: returns the buffer that its body and closing brace go to (o,
 * or a part of f's). */
Buf *parts_open(Files *f, Buf *o, const char *comment, const char *decl);
/* Writes f's parts into its nfiles files, <stem>_part1.c ..., in order,
 * cut where the files come nearest to equal sizes, each including
 * <stem>_private.h; what they hold ("the\n * model's functions") goes
 * in their comment.  A file without parts still declares something, as
 * a C file must. */
void parts_files(const Model *m, Files *f, Buf *file, const char *stem,
                 const char *what);

/* ---- emit_c.c: the single-process sources, which every backend includes */

/* The single-process <m>.h and <m>.c, before line wrapping. */
void emit_c_sources(const Model *m, Buf *h, Buf *c);
/* The single-process files, with parts > 0 its functions' parts in
 * that many part files beside the private header (blockc --parts):
 * *n names and texts, which the caller frees. */
void emit_c_files(const Model *m, int parts, int *n, const char ***names,
                  Buf **texts);
/* Appends the fields of a Signals struct (a function in parts): every
 * output and flag of the blocks that spill marks, less those done
 * marks already (which it marks). */
void emit_signals_fields(Buf *o, const Model *m, const unsigned char *spill,
                         unsigned char *done);

/* ---- emit.c: pieces every backend uses --------------------------------- */

/* Appends the code of the blocks in n, in execution order; a root
 * Outport writes its field of the Outputs struct.  Returns how many. */
int emit_blocks(Emit *e, const Need *n);
/* Appends tmpl with every '$' replaced by name. */
void emit_subst(Buf *o, const char *tmpl, const char *name);
/* Appends "	/" "* Type 'path': formula *" "/
". */
void emit_comment(Buf *b, const Block *k);
/* Appends the statements (after its comment) that keep k's states within
 * their limits; nothing when k has none. */
void emit_projection(Emit *e, const Block *k);
/* Appends text as a function body, with (void) casts for the arguments
 * in args (NULL-terminated) that are not in used (Body.used: what the
 * text reads). */
void emit_body(Buf *out, const char *text, const char *const *args,
               const Map *used);
/* Appends y's statements (body_write, no hit flags) as a function body
 * (emit_body). */
void emit_body_of(Buf *out, Body *y, const char *const *args);
/* Appends text with lines longer than 80 columns broken. */
void emit_wrap(Buf *out, const char *text);
/* 1 if m is a big model (more blocks than FUSE_MAX, or
 * blockc --split-blocks): its functions are written in parts, without
 * lane groups, and a batch step runs the single process's step on an
 * instance gathered into the model's structs. */
int emit_big(const Model *m);
/* 1 if b's states live in a lane group field (lanes.c). */
int emit_inlane(const Model *m, const Block *b);
/* The file name of path, without its directories. */
const char *emit_basename(const char *path);
/* Wraps texts[i] (emit_wrap) and writes them to outdir/<names[i]>, all
 * or none (write_files_atomic); frees the texts.  Returns 1 on success. */
int emit_files(const char *outdir, int n, const char *const *names, Buf *texts);
/* The C name of output `port` of block `block`, with e's suffix, read
 * whole. */
const char *emit_signame(const Emit *e, int block, int port);

#endif
