/* blocks_env.c - frames, earth and atmosphere (stub: being written). */
#include "blockc.h"
#include "blocklib.h"
#include "emit.h"

static int
stub_ports(Block *b)
{
	diag_error(b->loc, "block type '%s' is not implemented yet", bk_typename(b));
	return 0;
}

const BlockOps bk_ops_MATRIXMULTIPLY = {
	.ports = stub_ports,
};

const BlockOps bk_ops_QUATTODCM = {
	.ports = stub_ports,
};

const BlockOps bk_ops_DCMTOEULER = {
	.ports = stub_ports,
};

const BlockOps bk_ops_EULERTODCM = {
	.ports = stub_ports,
};

const BlockOps bk_ops_EULERTOQUAT = {
	.ports = stub_ports,
};

const BlockOps bk_ops_QUATTOEULER = {
	.ports = stub_ports,
};

const BlockOps bk_ops_GEODETICTOECEF = {
	.ports = stub_ports,
};

const BlockOps bk_ops_ECEFTOGEODETIC = {
	.ports = stub_ports,
};

const BlockOps bk_ops_GRAVITY = {
	.ports = stub_ports,
};

const BlockOps bk_ops_ATMOSPHERE = {
	.ports = stub_ports,
};

const BlockOps bk_ops_AIRDATA = {
	.ports = stub_ports,
};

