/*
 * blocks_routing.c - signal routing that costs nothing at run time: Goto
 * and From (a line drawn by name), and GotoTagVisibility, which marks the
 * subsystem that scopes a scoped tag.
 *
 * These kinds are virtual, as a subsystem's Inport and Outport are: they
 * stay in Model.blocks so that dumps and messages can name them, but
 * elaborate.c (tags()) gives each From the Goto it sees as its one
 * hidden input and unvirtualize() then rewires every reader of the From
 * to the block that drives the Goto.  Later passes never see them, and
 * the generated code is that of the same diagram drawn with lines.  Here
 * are only their ports and the checks of their parameters; the
 * visibility rules (Simulink's) are elaborate.c's.
 */
#include <string.h>

#include "../blockc.h"
#include "blocklib.h"

static const char *const visibilities[] = {"local", "scoped", "global", NULL};

/* The tag of b: a non-empty word of letters, digits and '_'. */
static int
tagged(const Block *b)
{
	const char *t = block_text(b, "tag");
	size_t i;

	for (i = 0; t[i]; i++)
		if (!(t[i] == '_' || (t[i] >= '0' && t[i] <= '9') ||
		      (t[i] >= 'a' && t[i] <= 'z') || (t[i] >= 'A' && t[i] <= 'Z')))
			break;
	if (i == 0 || t[i]) {
		diag_error(b->loc, "tag '%s' of %s '%s' must be a word of letters, "
		           "digits and '_'", t, bk_typename(b), b->path);
		return 0;
	}
	return 1;
}

static int
goto_ports(Block *b)
{
	if (!tagged(b) || bk_word(b, "visibility", visibilities) < 0)
		return 0;
	b->nin = 1;
	b->nout = 0;
	return 1;
}

/* The one input is hidden: elaborate.c wires it to the Goto. */
static int
from_ports(Block *b)
{
	if (!tagged(b))
		return 0;
	b->nin = 1;
	b->nout = 1;
	return 1;
}

static int
visibility_ports(Block *b)
{
	if (!tagged(b))
		return 0;
	b->nin = b->nout = 0;
	return 1;
}

const BlockOps bk_ops_GOTO = {
	.ports = goto_ports,
};

const BlockOps bk_ops_FROM = {
	.ports = from_ports,
};

const BlockOps bk_ops_GOTOTAGVISIBILITY = {
	.ports = visibility_ports,
};
