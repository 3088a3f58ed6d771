/*
 * mpi.c - brt_mpi_main(), the program every MPI model executable runs:
 *
 *   mpirun -np N ./model [options]
 *
 * Every rank runs the same loop as brt_simulate's fixed-step loop, over
 * the same brt_Grid, calling its own brt_Rank's outputs and step; the
 * signals that cross between ranks move through the cut buffer when the
 * rank code calls c->exchange (see brt_mpi.h).  Rank 0 computes the root
 * outputs, so it alone writes the trace, with brt_trace_*: the file is the
 * single-process executable's byte for byte, since every block does the
 * same arithmetic on the same values wherever it runs.
 *
 * Start-up is collective, and every way it can fail ends with all ranks
 * returning the same status after MPI_Finalize, the message printed once
 * by rank 0, never with a hang or an MPI_Abort:
 *
 *   identify  MPI_Allgather of each rank's partition hash and rank count
 *             (works for any world size): a rank that runs another model
 *             or partition (MPMD with two builds) -> 2; rank 0's check of
 *             the descriptor and the partition -> 3
 *   parse     rank 0 reads the command line (brt_parse_kind with the
 *             MPI options, mopts[]) and broadcasts the outcome, the
 *             options and the Params struct; --help -> 0
 *   size      world size != pt->nranks -> 2
 *   open      rank 0 reads the input CSV and opens the trace -> 1
 *
 * Once the loop runs, a failure is one rank's: it says so, naming itself,
 * and calls MPI_Abort.  A rank waiting for a peer that died or hangs
 * would otherwise wait forever, so every wait polls MPI_Testall and looks
 * at the clock every POLLS polls; after --timeout seconds without
 * completion it names the peers whose messages are missing and aborts.
 *
 * Exact coupling moves the messages of an exchange when it is called:
 * the rank's receives and sends of each (kind, phase) are listed once at
 * start-up, with their requests, so an exchange is its MPI_Irecv and
 * MPI_Isend calls and the completion loop, nothing else.  Decoupled
 * coupling (RT-LAB's and VeriStand's one-step delay) moves the crossing
 * signals of derivative evaluations once per major step: the exchange of
 * stage 0 completes the one posted a step earlier and posts the next, and
 * later stages see the slots as they are.  A posted exchange sends a copy
 * of the send slots (the outbox) and receives into an inbox that is copied
 * into the slots when it completes, since the rank keeps writing and
 * reading its slots in the later stages meanwhile.  Step 0 exchanges
 * exactly before posting, so every step n >= 1 sees the values its peers
 * computed at the first stage of step n-1.  Outputs, and the update of a
 * model with memory at the start of each step, are always exact: a
 * sample hit sees the values of its own step, and only the derivatives'
 * signals are late.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <mpi.h>

#include "brt.h"
#include "brt_mpi.h"

/* Polls of MPI_Testall between looks at the clock. */
enum { POLLS = 256 };

enum { EXACT, DECOUPLED };
enum { FAULT_NONE, FAULT_EXIT, FAULT_KILL, FAULT_HANG, FAULT_ABORT, NFAULT };

static const char *const coupling_names[] = { "exact", "decoupled" };
static const char *const fault_names[NFAULT] = {
	"none", "exit", "kill", "hang", "abort"
};
static const char *const kind_names[BRT_MSG_NKINDS] = {
	"derivatives", "outputs", "update"
};

typedef struct {
	int coupling;         /* EXACT or DECOUPLED */
	double timeout;       /* watchdog, seconds > 0 */
	int fault;            /* FAULT_NONE: no --fault */
	int fault_rank;
	long long fault_step;
} MpiOptions;

/* What rank 0 broadcasts after parsing the command line. */
typedef struct {
	int status;           /* BRT_OK, or what every rank returns */
	int help;             /* --help was printed: all return status */
	brt_Options o;        /* out and input mean something on rank 0 only */
	MpiOptions mo;
} Setup;

/* What each rank contributes to the identity check. */
typedef struct {
	char hash[40];
	int nranks;
	int status;           /* rank 0: its check of the descriptor */
} Ident;

/* One message as this rank sees it: count doubles to or from peer, from
 * or into buf; slot is where they live in the cut buffer (buf itself for
 * an exact exchange, the outbox or inbox for a posted one). */
typedef struct {
	double *buf, *slot;
	int count, peer;
} Xfer;

/* This rank's part of one exchange. */
typedef struct {
	int n, nrecv;         /* n transfers, the first nrecv receives */
	int tag;
	int kind, phase;      /* for messages; kind -1: the input broadcast */
	int posted;           /* decoupled: requests in flight */
	Xfer *x;
	MPI_Request *req;
} Plan;

typedef struct {
	const brt_Partition *pt;
	const brt_Model *m;
	brt_Model named;      /* *m named "<model>: rank R", for messages */
	char name[200];
	int rank, size;
	double timeout;
	double t;             /* the current major time, for messages */
	int nphases[BRT_MSG_NKINDS];
	Plan *plan[BRT_MSG_NKINDS];   /* [kind][phase]: exact exchanges */
	Plan *post;           /* [phase]: posted derivative exchanges */
	Xfer *xfers;          /* the pools the plans point into */
	MPI_Request *reqs;
	double *boxes;
	double *v;            /* the cut buffer */
	MPI_Comm wd;          /* the watchdog's questions and answers */
	int waiting;          /* the peer this rank waits on now, or -1 */
	int query, reply;     /* ask()'s buffers, which outlive its requests */
	double loop;          /* seconds in the simulation loop */
	brt_Trace *tr;        /* rank 0: the trace, closed on a signal */
	brt_ToFiles *tf;      /* rank 0: the ToFile blocks' files, likewise */
} Driver;

/* Rank 0, after SIGINT or SIGTERM (brt_signals_install): closes the
 * trace, which so ends with the last whole row, says so, and ends the
 * job with 128 + the signal.  The other ranks cannot be asked to stop at
 * the same step without one more message per step, so MPI_Abort ends
 * them; only rank 0 writes files.  Does nothing without a signal. */
static void
stop_on_signal(Driver *d)
{
	char tb[32];
	int sig = brt_signal_caught();

	if (d->rank != 0 || !sig)
		return;
	if (d->tr)
		brt_trace_close(d->tr);
	if (d->tf)
		brt_tofiles_close(d->tf);
	fprintf(stderr, "%s: interrupted at t = %s: the trace ends at the last "
	        "complete step\n", d->name, brt_fmtnum(tb, sizeof tb, d->t));
	MPI_Abort(MPI_COMM_WORLD, BRT_ESIGNAL + sig);
	_exit(BRT_ESIGNAL + sig);
}

/* ---- the watchdog ------------------------------------------------------- */

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

enum { QUERY = 1, ANSWER = 2 };

/* Answers the questions other ranks' watchdogs sent this rank: "whom
 * are you waiting on?" (d->waiting, -1 for no one). */
static void
answer(Driver *d)
{
	MPI_Status st;
	int flag, q;

	for (;;) {
		MPI_Iprobe(MPI_ANY_SOURCE, QUERY, d->wd, &flag, &st);
		if (!flag)
			return;
		MPI_Recv(&q, 1, MPI_INT, st.MPI_SOURCE, QUERY, d->wd,
		         MPI_STATUS_IGNORE);
		MPI_Send(&d->waiting, 1, MPI_INT, st.MPI_SOURCE, ANSWER, d->wd);
	}
}

/* Asks rank `peer` whom it is waiting on; -2 when it does not answer
 * within `patience` seconds (it has stopped or died: a live rank that
 * waits answers from its poll loop).  Answers others meanwhile.  The
 * send's request is let go either way (a dead peer never takes it), so
 * its buffer is in d, not on this stack; an unanswered receive is
 * cancelled, which completes locally. */
static int
ask(Driver *d, int peer, double patience)
{
	MPI_Request rq[2];
	double start = now();
	int flag = 0;

	d->query = d->rank;
	d->reply = -2;
	MPI_Isend(&d->query, 1, MPI_INT, peer, QUERY, d->wd, &rq[0]);
	MPI_Irecv(&d->reply, 1, MPI_INT, peer, ANSWER, d->wd, &rq[1]);
	MPI_Request_free(&rq[0]);
	while (now() - start < patience) {
		MPI_Test(&rq[1], &flag, MPI_STATUS_IGNORE);
		if (flag)
			return d->reply;
		answer(d);
	}
	MPI_Cancel(&rq[1]);
	MPI_Wait(&rq[1], MPI_STATUS_IGNORE);
	return -2;
}

/* The wait of pl ran out of time.  The silent peer may itself be
 * waiting on another rank; following the chain of "whom are you waiting
 * on?" to the rank that does not answer finds the one at fault, so the
 * message names it rather than an innocent neighbour.  Then stops the
 * job. */
static void
timed_out(Driver *d, Plan *pl)
{
	char tb[32], what[96], tmo[32], via[160] = "";
	int seen[64], nseen = 0, peer = -1, first, i, flag, hop;
	double patience = d->timeout < 2 ? d->timeout : 2;

	for (i = 0; i < pl->n && peer < 0; i++)   /* the receives come first */
		if (pl->req[i] != MPI_REQUEST_NULL) {
			MPI_Test(&pl->req[i], &flag, MPI_STATUS_IGNORE);
			if (!flag)
				peer = pl->x[i].peer;
		}
	if (peer < 0)           /* it completed just now; report it anyway */
		peer = pl->n ? pl->x[0].peer : 0;
	d->waiting = peer;
	brt_fmtnum(tmo, sizeof tmo, d->timeout);
	brt_fmtnum(tb, sizeof tb, d->t);
	if (pl->kind < 0)
		snprintf(what, sizeof what, "input broadcast");
	else
		snprintf(what, sizeof what, "exchange %s phase %d",
		         kind_names[pl->kind], pl->phase);
	seen[nseen++] = d->rank;
	first = peer;
	for (hop = 0; hop < 64; hop++) {
		int next = ask(d, peer, patience), loop = 0;
		size_t len = strlen(via);
		if (next < 0)
			break;
		for (i = 0; i < nseen; i++)
			loop |= seen[i] == next;
		if (loop)
			break;
		if (len + 40 < sizeof via)
			snprintf(via + len, sizeof via - len, "; rank %d waits on "
			         "rank %d", peer, next);
		if (nseen < 64)
			seen[nseen++] = peer;
		peer = next;
	}
	brt_error(&d->named, "no data from rank %d for %s s (%s at t = %s)%s; "
	          "rank %d does not answer: it has stopped or died", first, tmo,
	          what, tb, via, peer);
	MPI_Abort(MPI_COMM_WORLD, BRT_EFAIL);
	_exit(BRT_EFAIL);
}

/* Completes the requests of pl, polling; aborts the job when --timeout
 * seconds pass first.  Answers the other ranks' watchdogs meanwhile. */
static void
complete(Driver *d, Plan *pl)
{
	double start = 0;
	int flag, polls = 0, timing = 0, i;

	for (;;) {
		MPI_Testall(pl->n, pl->req, &flag, MPI_STATUSES_IGNORE);
		if (flag) {
			d->waiting = -1;
			return;
		}
		if (++polls < POLLS)
			continue;
		polls = 0;
		/* whom this rank waits on: the first receive still open (a
		 * request MPI_Test completes becomes MPI_REQUEST_NULL) */
		d->waiting = pl->n ? pl->x[0].peer : -1;
		for (i = 0; i < pl->nrecv; i++)
			if (pl->req[i] != MPI_REQUEST_NULL) {
				MPI_Test(&pl->req[i], &flag, MPI_STATUS_IGNORE);
				if (!flag) {
					d->waiting = pl->x[i].peer;
					break;
				}
			}
		stop_on_signal(d);
		if (!timing) {
			start = now();
			timing = 1;
		} else if (now() - start > d->timeout)
			timed_out(d, pl);
		else
			answer(d);
	}
}

/* ---- exchanges ---------------------------------------------------------- */

/* Posts the receives, then the sends, of pl. */
static void
start(Plan *pl)
{
	int i;

	for (i = 0; i < pl->nrecv; i++)
		MPI_Irecv(pl->x[i].buf, pl->x[i].count, MPI_DOUBLE,
		          pl->x[i].peer, pl->tag, MPI_COMM_WORLD, &pl->req[i]);
	for (; i < pl->n; i++)
		MPI_Isend(pl->x[i].buf, pl->x[i].count, MPI_DOUBLE,
		          pl->x[i].peer, pl->tag, MPI_COMM_WORLD, &pl->req[i]);
}

static void
bad_phase(Driver *d, int kind, int phase)
{
	brt_error(&d->named, "internal error: exchange of %s phase %d; the "
	          "partition has %d", kind_names[kind], phase,
	          d->nphases[kind]);
	MPI_Abort(MPI_COMM_WORLD, BRT_EINTERNAL);
	_exit(BRT_EINTERNAL);
}

static void
exchange_exact(brt_Cut *c, int eval, int phase)
{
	Driver *d = c->ctx;
	int kind = eval == BRT_EVAL_OUTPUTS ? BRT_MSG_OUTPUTS
	         : eval == BRT_EVAL_UPDATE ? BRT_MSG_UPDATE : BRT_MSG_DERIVS;
	Plan *pl;

	if ((unsigned)phase >= (unsigned)d->nphases[kind])
		bad_phase(d, kind, phase);
	pl = &d->plan[kind][phase];
	if (pl->n > 0) {
		start(pl);
		complete(d, pl);
	}
}

/* Copies the send slots of pl into its outbox and posts it. */
static void
post(Plan *pl)
{
	int i;

	for (i = pl->nrecv; i < pl->n; i++)
		memcpy(pl->x[i].buf, pl->x[i].slot,
		       (size_t)pl->x[i].count * sizeof(double));
	start(pl);
	pl->posted = 1;
}

/* Completes the posted pl and copies its inbox into the receive slots. */
static void
receive(Driver *d, Plan *pl)
{
	int i;

	complete(d, pl);
	pl->posted = 0;
	for (i = 0; i < pl->nrecv; i++)
		memcpy(pl->x[i].slot, pl->x[i].buf,
		       (size_t)pl->x[i].count * sizeof(double));
}

static void
exchange_decoupled(brt_Cut *c, int eval, int phase)
{
	Driver *d = c->ctx;
	Plan *pl;

	if (eval == BRT_EVAL_OUTPUTS || eval == BRT_EVAL_UPDATE) {
		exchange_exact(c, eval, phase);
		return;
	}
	if ((unsigned)phase >= (unsigned)d->nphases[BRT_MSG_DERIVS])
		bad_phase(d, BRT_MSG_DERIVS, phase);
	pl = &d->post[phase];
	if (eval > 0 || pl->n == 0)
		return;
	if (pl->posted)
		receive(d, pl);
	else
		exchange_exact(c, eval, phase);     /* step 0 */
	post(pl);
}

/* Completes whatever decoupled exchanges are still in flight. */
static void
drain(Driver *d)
{
	int k;

	for (k = 0; d->post && k < d->nphases[BRT_MSG_DERIVS]; k++)
		if (d->post[k].posted)
			receive(d, &d->post[k]);
}

/* ---- start-up ----------------------------------------------------------- */

/* Checks the partition against itself and its descriptor.  Returns BRT_OK,
 * or BRT_EINTERNAL after reporting. */
static int
check_partition(const brt_Partition *pt, int tag_ub)
{
	const brt_Model *m = pt->model;
	int i, r, maxph, ok = 1;

	if (pt->nranks < 1 || !pt->ranks || pt->nslots < 0 || pt->nmsgs < 0
	 || (pt->nmsgs > 0 && !pt->msgs) || pt->nphases[0] < 0
	 || pt->nphases[1] < 0 || pt->nphases[2] < 0
	 || (pt->nphases[2] > 0 && !pt->model->update)) {
		brt_error(m, "internal error: partition: %d ranks, %d slots, %d "
		          "messages, %d + %d + %d phases", pt->nranks, pt->nslots,
		          pt->nmsgs, pt->nphases[0], pt->nphases[1],
		          pt->nphases[2]);
		ok = 0;
	}
	for (r = 0; ok && r < pt->nranks; r++)
		if (!pt->ranks[r].outputs || !pt->ranks[r].step) {
			brt_error(m, "internal error: partition: rank %d lacks a "
			          "function", r);
			ok = 0;
		}
	for (i = 0; ok && i < pt->nmsgs; i++) {
		const brt_Msg *g = &pt->msgs[i];
		if (g->kind < 0 || g->kind >= BRT_MSG_NKINDS || g->phase < 0
		 || g->phase >= pt->nphases[g->kind] || g->src < 0
		 || g->src >= pt->nranks || g->dst < 0 || g->dst >= pt->nranks
		 || g->src == g->dst || g->count < 1 || g->offset < 0
		 || g->offset > pt->nslots - g->count) {
			brt_error(m, "internal error: partition: message %d (kind %d "
			          "phase %d, rank %d to %d, slots %d + %d) is out of "
			          "range", i, g->kind, g->phase, g->src, g->dst,
			          g->offset, g->count);
			ok = 0;
		}
	}
	/* tag BRT_MSG_NKINDS*phase + kind */
	for (i = maxph = 0; i < BRT_MSG_NKINDS; i++)
		if (pt->nphases[i] > maxph)
			maxph = pt->nphases[i];
	if (ok && (long)BRT_MSG_NKINDS * maxph - 1 > (long)tag_ub) {
		brt_error(m, "internal error: partition: %d phases need more MPI "
		          "tags than the %d there are", maxph, tag_ub + 1);
		ok = 0;
	}
	if (!ok)
		brt_note(m, "the generated partition is inconsistent; please "
		         "report this as a bug in blockc");
	return ok ? BRT_OK : BRT_EINTERNAL;
}

/* Out of memory on one rank at start-up or later: the job cannot go on. */
static void
no_memory(Driver *d)
{
	brt_error(&d->named, "out of memory");
	MPI_Abort(MPI_COMM_WORLD, BRT_EFAIL);
	_exit(BRT_EFAIL);
}

static void *
alloc(Driver *d, size_t n)
{
	void *p = calloc(1, n ? n : 1);

	if (!p)
		no_memory(d);
	return p;
}

/* Lists this rank's transfers of every exchange, exact and posted. */
static void
make_plans(Driver *d, int coupling)
{
	const brt_Partition *pt = d->pt;
	int kind, k, i, nx = 0, nbox = 0, copies;
	Xfer *x;
	MPI_Request *rq;
	double *box;

	for (kind = 0; kind < BRT_MSG_NKINDS; kind++) {
		d->nphases[kind] = pt->nphases[kind];
		d->plan[kind] = alloc(d, (size_t)pt->nphases[kind] * sizeof(Plan));
		for (k = 0; k < pt->nphases[kind]; k++) {
			d->plan[kind][k].kind = kind;
			d->plan[kind][k].phase = k;
			d->plan[kind][k].tag = BRT_MSG_NKINDS * k + kind;
		}
	}
	for (i = 0; i < pt->nmsgs; i++) {
		const brt_Msg *g = &pt->msgs[i];
		Plan *pl = &d->plan[g->kind][g->phase];
		if (g->dst == d->rank)
			pl->nrecv++;
		if (g->src == d->rank || g->dst == d->rank) {
			pl->n++;
			nx++;
			if (g->kind == BRT_MSG_DERIVS && coupling == DECOUPLED)
				nbox += g->count;
		}
	}
	copies = coupling == DECOUPLED ? 2 : 1;
	if (coupling == DECOUPLED) {
		d->post = alloc(d, (size_t)pt->nphases[BRT_MSG_DERIVS]
		                   * sizeof(Plan));
		for (k = 0; k < pt->nphases[BRT_MSG_DERIVS]; k++)
			d->post[k] = d->plan[BRT_MSG_DERIVS][k];
	}
	d->xfers = x = alloc(d, (size_t)nx * (size_t)copies * sizeof *x);
	d->reqs = rq = alloc(d, (size_t)nx * (size_t)copies * sizeof *rq);
	d->boxes = box = alloc(d, (size_t)nbox * sizeof *box);
	for (kind = 0; kind < BRT_MSG_NKINDS; kind++)
		for (k = 0; k < pt->nphases[kind]; k++) {
			Plan *pl = &d->plan[kind][k];
			int nr = 0, ns = pl->nrecv;
			pl->x = x;
			pl->req = rq;
			for (i = 0; i < pt->nmsgs; i++) {
				const brt_Msg *g = &pt->msgs[i];
				Xfer *e;
				if (g->kind != kind || g->phase != k)
					continue;
				if (g->dst == d->rank)
					e = &pl->x[nr++];
				else if (g->src == d->rank)
					e = &pl->x[ns++];
				else
					continue;
				e->buf = e->slot = d->v + g->offset;
				e->count = g->count;
				e->peer = g->dst == d->rank ? g->src : g->dst;
			}
			for (i = 0; i < pl->n; i++)
				rq[i] = MPI_REQUEST_NULL;
			x += pl->n;
			rq += pl->n;
			if (kind != BRT_MSG_DERIVS || coupling != DECOUPLED)
				continue;
			d->post[k].n = pl->n;
			d->post[k].nrecv = pl->nrecv;
			d->post[k].x = x;
			d->post[k].req = rq;
			for (i = 0; i < pl->n; i++) {
				x[i] = pl->x[i];
				x[i].buf = box;
				box += x[i].count;
				rq[i] = MPI_REQUEST_NULL;
			}
			x += pl->n;
			rq += pl->n;
		}
}

/* ---- the command line --------------------------------------------------- */

enum { M_COUPLING = BRT_NOPT, M_TIMEOUT, M_FAULT };

/* What the options of mopts[] write to and check against. */
typedef struct {
	const brt_Partition *pt;
	MpiOptions *mo;
} Cli;

/* The single-process loop's fault options are not the ranks' yet:
 * refused rather than ignored. */
#define NOT_YET ": not available on MPI ranks yet"

static const brt_Opt mopts[] = {
	{ "coupling", "MODE", M_COUPLING,
		"exact|decoupled: decoupled moves the signals that\n"
		"cross between ranks inside a step once per step, one\n"
		"step late, as RT-LAB and VeriStand do; outputs and\n"
		"memory updates are always exact", NULL },
	{ "timeout", "T", M_TIMEOUT,
		"seconds a rank waits for data from another before it\n"
		"names the missing rank and stops the run, T > 0", NULL },
	{ "fault", "R:K[:KIND]", M_FAULT,
		"testing aid: rank R fails at the start of step K\n"
		"without MPI_Finalize; KIND is exit (_exit(1), the\n"
		"default), kill (SIGKILL), hang (sleeps) or abort", NULL },
	{ "check-finite", NULL, BRT_O_CHECK_FINITE, NULL, NOT_YET },
	{ "stop-on-overrun", NULL, BRT_O_STOP_ON_OVERRUN, NULL, NOT_YET },
};

/* Parses "R:K[:KIND]" into mo.  Returns 1, or 0 after reporting. */
static int
parse_fault(const brt_Partition *pt, MpiOptions *mo, const char *val)
{
	const brt_Model *m = pt->model;
	const char *s = val;
	char *end;
	long r;
	long long k;
	int f;

	if (*s < '0' || *s > '9')
		goto bad;
	errno = 0;
	r = strtol(s, &end, 10);
	if (errno || *end != ':' || end[1] < '0' || end[1] > '9')
		goto bad;
	s = end + 1;
	k = strtoll(s, &end, 10);
	if (errno || (*end != '\0' && *end != ':'))
		goto bad;
	f = FAULT_EXIT;
	if (*end == ':') {
		for (f = FAULT_EXIT; f < NFAULT; f++)
			if (strcmp(end + 1, fault_names[f]) == 0)
				break;
		if (f == NFAULT)
			goto bad;
	}
	if (r >= pt->nranks) {
		brt_error(m, "--fault %s: rank %ld does not exist; the partition "
		          "has ranks 0 to %d", val, r, pt->nranks - 1);
		return 0;
	}
	mo->fault = f;
	mo->fault_rank = (int)r;
	mo->fault_step = k;
	return 1;
bad:
	brt_error(m, "--fault: expected RANK:STEP[:exit|kill|hang|abort], "
	          "not '%s'", val);
	return 0;
}

/* Applies MPI option opt with value val to the Cli at ctx.  Returns 1,
 * or 0 after reporting. */
static int
apply(void *ctx, const brt_Model *m, const brt_Opt *opt, const char *val)
{
	Cli *c = ctx;
	double v;

	switch (opt->id) {
	case M_COUPLING:
		if (strcmp(val, "exact") == 0)
			c->mo->coupling = EXACT;
		else if (strcmp(val, "decoupled") == 0)
			c->mo->coupling = DECOUPLED;
		else {
			brt_error(m, "--coupling: expected exact or decoupled, not "
			          "'%s'", val);
			return 0;
		}
		return 1;
	case M_TIMEOUT:
		if (!brt_number(val, &v) || !isfinite(v) || !(v > 0)) {
			brt_error(m, "--timeout: expected a number of seconds > 0, "
			          "not '%s'", val);
			return 0;
		}
		c->mo->timeout = v;
		return 1;
	case M_FAULT:
		return parse_fault(c->pt, c->mo, val);
	}
	return 0;
}

/* The default of MPI option id as help shows it, or NULL for none. */
static const char *
default_of(void *ctx, int id, char *buf, size_t n)
{
	const Cli *c = ctx;

	if (id == M_COUPLING)
		return coupling_names[c->mo->coupling];
	if (id == M_TIMEOUT)
		return brt_fmtnum(buf, n, c->mo->timeout);
	return NULL;
}

static void
mpi_usage(FILE *f, const brt_Partition *pt, const brt_Options *o,
          const brt_Kind *kind)
{
	fprintf(f, "\nMPI: this program is model %s cut into %d ranks\n"
	        "(partition hash %s); run it with mpirun -np %d.  Rank 0\n"
	        "reads the inputs and writes the trace, which is the single-"
	        "process\nprogram's with exact coupling.  The cvode solver does "
	        "not run under MPI.\n\nMPI options:\n",
	        pt->model->name, pt->nranks, pt->hash ? pt->hash : "?",
	        pt->nranks);
	brt_usage_options(f, o, kind);
	fputs("\nA failure on one rank once the run started stops every rank "
	      "(MPI_Abort) with\na message naming the rank; mpirun then exits "
	      "non-zero.\n", f);
}

/* Rank 0: parses the command line into su and p and prints the help or
 * the errors. */
static void
parse(const brt_Partition *pt, Setup *su, void *p, int argc, char **argv)
{
	const brt_Model *m = pt->model;
	Cli c = { pt, &su->mo };
	brt_Kind kind = { mopts, sizeof mopts / sizeof mopts[0], apply,
	                  default_of, &c };
	brt_Grid g;

	su->status = brt_parse_kind(&su->o, m, p, &kind, argc, argv);
	if (su->status != BRT_OK)
		return;
	if (su->o.help) {
		brt_usage(stdout, m, &su->o, p);
		mpi_usage(stdout, pt, &su->o, &kind);
		if (fflush(stdout) == EOF || ferror(stdout)) {
			brt_error(m, "cannot write the help: %s", strerror(errno));
			su->status = BRT_EFAIL;
		}
		su->help = 1;
		return;
	}
	if (su->o.method == BRT_CVODE) {
		brt_error(m, "the cvode solver does not run under MPI; choose a "
		          "fixed-step one (--solver euler|heun|bs3|rk4|dp5) or run "
		          "the single-process program");
		su->status = BRT_EUSAGE;
		return;
	}
	brt_grid_init(&g, su->o.step, su->o.stop);
	if (su->mo.fault != FAULT_NONE && su->mo.fault_step > g.n) {
		brt_error(m, "--fault: step %lld is after the last major time, "
		          "step %lld", su->mo.fault_step, g.n);
		su->status = BRT_EUSAGE;
	}
}

/* The collective identity check.  Returns the status every rank agrees
 * on, having printed the reason on rank 0. */
static int
identify(const brt_Partition *pt, int rank, int size)
{
	const brt_Model *m = pt->model;
	Ident me, *all;
	void *attr;
	int flag, tag_ub = 32767, r, bad = -1, nbad = 0, rc;

	memset(&me, 0, sizeof me);
	snprintf(me.hash, sizeof me.hash, "%s", pt->hash ? pt->hash : "?");
	me.nranks = pt->nranks;
	if (rank == 0) {
		MPI_Comm_get_attr(MPI_COMM_WORLD, MPI_TAG_UB, &attr, &flag);
		if (flag)
			tag_ub = *(int *)attr;
		me.status = brt_check_model(m);
		if (me.status == BRT_OK)
			me.status = check_partition(pt, tag_ub);
	}
	all = malloc((size_t)size * sizeof *all);
	if (!all) {
		brt_error(m, "rank %d: out of memory", rank);
		MPI_Abort(MPI_COMM_WORLD, BRT_EFAIL);
		return BRT_EFAIL;
	}
	MPI_Allgather(&me, (int)sizeof me, MPI_BYTE, all, (int)sizeof me,
	              MPI_BYTE, MPI_COMM_WORLD);
	for (r = 0; r < size; r++)
		all[r].hash[sizeof all[r].hash - 1] = '\0';
	for (r = 1; r < size; r++)
		if (strcmp(all[r].hash, all[0].hash) != 0
		 || all[r].nranks != all[0].nranks) {
			if (bad < 0)
				bad = r;
			nbad++;
		}
	rc = bad >= 0 ? BRT_EUSAGE : all[0].status;
	if (rank == 0 && bad >= 0) {
		if (all[bad].nranks != all[0].nranks)
			brt_error(m, "rank %d runs a different model or partition "
			          "(hash %s for %d ranks, rank 0 has %s for %d)", bad,
			          all[bad].hash, all[bad].nranks, all[0].hash,
			          all[0].nranks);
		else
			brt_error(m, "rank %d runs a different model or partition "
			          "(hash %s, rank 0 has %s)", bad, all[bad].hash,
			          all[0].hash);
		if (nbad > 1)
			brt_note(m, "%d ranks in all differ from rank 0", nbad);
	}
	free(all);
	return rc;
}

/* Rank 0 parses; every rank learns the outcome, the options and p. */
static int
agree(const brt_Partition *pt, int rank, Setup *su, void *p, int argc,
      char **argv)
{
	memset(su, 0, sizeof *su);
	brt_options_default(&su->o, pt->model);
	su->mo.coupling = EXACT;
	su->mo.timeout = 10;
	if (rank == 0)
		parse(pt, su, p, argc, argv);
	MPI_Bcast(su, (int)sizeof *su, MPI_BYTE, 0, MPI_COMM_WORLD);
	if (rank != 0) {
		su->o.out = NULL;
		su->o.input = NULL;
	}
	if (su->status != BRT_OK || su->help)
		return su->status;
	MPI_Bcast(p, (int)pt->model->sizeof_params, MPI_BYTE, 0,
	          MPI_COMM_WORLD);
	return BRT_OK;
}

/* ---- the run ------------------------------------------------------------ */

static void
inject(Driver *d, int fault, long long k)
{
	fprintf(stderr, "%s: injected fault '%s' at step %lld\n", d->name,
	        fault_names[fault], k);
	fflush(stderr);
	switch (fault) {
	case FAULT_EXIT:
		_exit(1);
	case FAULT_KILL:
		raise(SIGKILL);
		break;
	case FAULT_HANG:
		for (;;)
			sleep(1000);
	case FAULT_ABORT:
		abort();
	}
	_exit(1);
}

/* Every rank's loop: brt_simulate's fixed-step loop over the same grid,
 * with the inputs from rank 0 and the rows on rank 0.  Returns BRT_OK or
 * the status of a failed row on rank 0 (after MPI_Abort). */
static int
run(Driver *d, const Setup *su, const void *p, brt_Input *in,
    brt_Trace *tr, brt_Stats *st)
{
	const brt_Model *m = d->m;
	const brt_Rank *r = &d->pt->ranks[d->rank];
	const brt_Options *o = &su->o;
	brt_Cut cut;
	brt_Grid g;
	Plan bc;
	Xfer bcx;
	MPI_Request bcreq = MPI_REQUEST_NULL;
	void *x, *u, *y;
	long long k;
	double t;
	int write, stop = 0;
	int fault = su->mo.fault != FAULT_NONE
	            && su->mo.fault_rank == d->rank ? su->mo.fault : FAULT_NONE;

	brt_grid_init(&g, o->step, o->stop);
	x = alloc(d, m->sizeof_states);
	u = alloc(d, m->sizeof_inputs);
	y = alloc(d, m->sizeof_outputs);
	memset(&bc, 0, sizeof bc);
	bc.n = 1;
	bc.nrecv = d->rank != 0;
	bc.kind = -1;
	bc.x = &bcx;
	bc.req = &bcreq;
	bcx.peer = 0;
	cut.v = d->v;
	cut.exchange = su->mo.coupling == DECOUPLED ? exchange_decoupled
	                                            : exchange_exact;
	cut.ctx = d;
	m->init(x, p);
	if (o->realtime && d->rank == 0)
		brt_pacer_start(&st->pace);
	MPI_Barrier(MPI_COMM_WORLD);
	d->loop = MPI_Wtime();
	for (k = 0;; k++) {
		if (fault != FAULT_NONE && k == su->mo.fault_step)
			inject(d, fault, k);
		d->t = t = brt_grid_time(&g, k);
		if (m->ninputs > 0) {
			if (d->rank == 0)
				brt_input_fill(in, m, t, 1, u);
			MPI_Ibcast(u, (int)m->sizeof_inputs, MPI_BYTE, 0,
			           MPI_COMM_WORLD, &bcreq);
			complete(d, &bc);
		} else
			brt_input_fill(NULL, m, t, 1, u);
		/* the outputs are a pure function of t, x and u: evaluated (and
		 * gathered) only for the rows written, which saves their
		 * exchanges on the other steps without changing the trace, and
		 * at every step where a StopSimulation reads them */
		write = brt_grid_row(&g, k, o->decimate);
		if (write || m->nstops || m->ntofiles)
			r->outputs(t, x, u, p, y, &cut);
		if (m->nstops) {
			/* rank 0 holds the stop fields (the Outputs struct) and
			 * tells the others */
			stop = d->rank == 0 ? brt_stop_hit(m, y) : 0;
			MPI_Ibcast(&stop, 1, MPI_INT, 0, MPI_COMM_WORLD, &bcreq);
			complete(d, &bc);
			write |= stop != 0;
		}
		if (write) {
			if (d->rank == 0 && brt_trace_row(tr, t, x, y) != BRT_OK) {
				stop_on_signal(d);
				MPI_Abort(MPI_COMM_WORLD, BRT_EFAIL);
				_exit(BRT_EFAIL);
			}
			st->rows += d->rank == 0;
		}
		if (d->rank == 0 && m->ntofiles
		 && brt_tofiles_row(d->tf, k, k == g.n || stop, t, y) != BRT_OK) {
			stop_on_signal(d);
			MPI_Abort(MPI_COMM_WORLD, BRT_EFAIL);
			_exit(BRT_EFAIL);
		}
		stop_on_signal(d);
		if (stop) {
			if (d->rank == 0)
				brt_stop_note(m, stop, t);
			break;
		}
		if (k == g.n)
			break;
		r->step((brt_Method)o->method, t, brt_grid_step(&g, k), x, u, p,
		        &cut);
		st->steps++;
		if (o->realtime && d->rank == 0)
			brt_pacer_wait(&st->pace, brt_grid_time(&g, k + 1));
	}
	drain(d);
	d->loop = MPI_Wtime() - d->loop;
	if (d->rank == 0 && m->ndisplays)
		brt_display(m, y);   /* rank 0 holds the Outputs struct */
	free(x);
	free(u);
	free(y);
	return BRT_OK;
}

static void
free_driver(Driver *d)
{
	int kind;

	for (kind = 0; kind < BRT_MSG_NKINDS; kind++)
		free(d->plan[kind]);
	free(d->post);
	free(d->xfers);
	free(d->reqs);
	free(d->boxes);
	free(d->v);
}

int
brt_mpi_main(const brt_Partition *pt, int argc, char **argv)
{
	const brt_Model *m = pt->model;
	Driver d;
	Setup su;
	brt_Input input, *in = NULL;
	brt_Trace tr;
	brt_ToFiles tf;
	brt_Stats st;
	void *p = NULL;
	int rc;

	memset(&d, 0, sizeof d);
	memset(&st, 0, sizeof st);
	memset(&tr, 0, sizeof tr);
	memset(&tf, 0, sizeof tf);
	MPI_Init(&argc, &argv);
	MPI_Comm_rank(MPI_COMM_WORLD, &d.rank);
	MPI_Comm_size(MPI_COMM_WORLD, &d.size);
	d.pt = pt;
	d.m = m;
	d.named = *m;
	snprintf(d.name, sizeof d.name, "%s: rank %d", m->name, d.rank);
	d.named.name = d.name;
	d.waiting = -1;
	MPI_Comm_dup(MPI_COMM_WORLD, &d.wd);

	/* rank 0 stops the job on SIGINT or SIGTERM, after a whole row */
	if (d.rank == 0)
		brt_signals_install();
	if ((rc = identify(pt, d.rank, d.size)) != BRT_OK)
		goto out;
	p = alloc(&d, m->sizeof_params);
	m->default_params(p);
	if ((rc = agree(pt, d.rank, &su, p, argc, argv)) != BRT_OK || su.help)
		goto out;
	if (d.size != pt->nranks) {
		if (d.rank == 0)
			brt_error(m, "partitioned for %d ranks, started on %d (run it "
			          "with mpirun -np %d)", pt->nranks, d.size,
			          pt->nranks);
		rc = BRT_EUSAGE;
		goto out;
	}

	/* rank 0 opens the files, as brt_main does */
	if (d.rank == 0) {
		if (su.o.input) {
			rc = brt_input_read(&input, m, su.o.input, su.o.interp);
			if (rc == BRT_OK)
				in = &input;
		}
		/* the ToFile blocks' files first, as brt_main opens them */
		if (rc == BRT_OK && (rc = brt_tofiles_open(&tf, m, &su.o)) == BRT_OK)
			d.tf = &tf;
		if (rc == BRT_OK && (rc = brt_trace_open(&tr, m, &su.o))
		    != BRT_OK)
			brt_trace_close(&tr);
		tr.m = &d.named;        /* later failures name the rank */
		if (rc == BRT_OK)
			d.tr = &tr;
	}
	MPI_Bcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD);
	if (rc != BRT_OK)
		goto out;

	d.timeout = su.mo.timeout;
	d.v = alloc(&d, (size_t)pt->nslots * sizeof(double));
	make_plans(&d, su.mo.coupling);
	rc = run(&d, &su, p, in, &tr, &st);
	if (d.rank == 0) {
		if (rc == BRT_OK)
			rc = brt_trace_close(&tr);
		if (d.tf) {
			int rc2 = brt_tofiles_close(&tf);
			rc = rc == BRT_OK ? rc2 : rc;
			d.tf = NULL;
		}
		if (rc == BRT_OK && !su.o.quiet) {
			char extra[160];
			snprintf(extra, sizeof extra, " on %d ranks, %s coupling; "
			         "%.3f s in the loop, %.3f us per step", d.size,
			         coupling_names[su.mo.coupling], d.loop,
			         st.steps ? 1e6 * d.loop / (double)st.steps : 0.0);
			brt_summary(stderr, m, &su.o, &st, tr.path, extra);
		}
	}
	MPI_Bcast(&rc, 1, MPI_INT, 0, MPI_COMM_WORLD);
out:
	if (d.tf)
		brt_tofiles_close(d.tf);
	if (in)
		brt_input_free(in);
	free(p);
	free_driver(&d);
	MPI_Comm_free(&d.wd);
	MPI_Finalize();
	return rc;
}
