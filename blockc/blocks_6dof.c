/* blocks_6dof.c - equations of motion (stub: being written). */
#include "blockc.h"
#include "blocklib.h"
#include "emit.h"

static int
stub_ports(Block *b)
{
	diag_error(b->loc, "block type '%s' is not implemented yet", bk_typename(b));
	return 0;
}

const BlockOps bk_ops_SIXDOFBODY = {
	.ports = stub_ports,
};

const BlockOps bk_ops_SIXDOFECEF = {
	.ports = stub_ports,
};

const BlockOps bk_ops_SIXDOFACCEL = {
	.ports = stub_ports,
};

