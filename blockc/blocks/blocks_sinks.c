/*
 * blocks_sinks.c - blocks that end in the runtime rather than in a
 * signal: StopSimulation, Display and ToFile.
 *
 * A StopSimulation block writes its input into a field of the Outputs
 * struct that is no output (brt_Model.stop_fields), in the outputs
 * function, as a root Outport writes its own (emit.c); need.c evaluates
 * it with the root Outports and partition.c keeps it on rank 0 beside
 * them.  The runtime looks at the field after the outputs of every major
 * step and ends the run there when an element is nonzero, as Simulink's
 * Stop Simulation block does at the end of the step (the step's outputs
 * are written, no step is taken after).  A Display's field
 * (brt_Model.display_fields) the runtime prints once, after the last
 * major time; a ToFile's (brt_Model.tofiles) it writes to a CSV of its
 * own, with the main trace's writer.
 */
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"

static int
stop_ports(Block *b)
{
	b->nin = 1;
	b->nout = 0;
	return 1;
}

static int
stop_widths(Block *b, int force)
{
	(void)b, (void)force;
	return 1;   /* no output */
}

static int
stop_realize(Block *b)
{
	bk_allft(b);
	return 1;
}

/* If text parameter `param` of b (a Display's label, a ToFile's file,
 * which go into the generated descriptor as C strings) is printable
 * ASCII without quotes or backslashes, returns 1; otherwise reports it
 * and returns 0. */
static int
plaintext(const Block *b, const char *param)
{
	const char *s = block_text(b, param);

	for (; *s; s++)
		if (*s < ' ' || *s > '~' || *s == '"' || *s == '\\') {
			diag_error(b->loc, "the %s of %s '%s' may hold only printable "
			           "ASCII characters other than '\"' and '\\'", param,
			           bk_typename(b), b->path);
			return 0;
		}
	return 1;
}

static int
display_realize(Block *b)
{
	bk_allft(b);
	return plaintext(b, "label");
}

static int
tofile_realize(Block *b)
{
	int d;

	bk_allft(b);
	if (!plaintext(b, "file") || !bk_intparam(b, "decimation", 1, &d))
		return 0;
	if (!*block_text(b, "file")) {
		diag_error(b->loc, "ToFile '%s' has an empty file name", b->path);
		return 0;
	}
	return 1;
}

const BlockOps bk_ops_STOPSIMULATION = {
	.ports = stop_ports,
	.widths = stop_widths,
	.realize = stop_realize,
};

const BlockOps bk_ops_DISPLAY = {
	.ports = stop_ports,
	.widths = stop_widths,
	.realize = display_realize,
};

const BlockOps bk_ops_TOFILE = {
	.ports = stop_ports,
	.widths = stop_widths,
	.realize = tofile_realize,
};
