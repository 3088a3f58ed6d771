/* cmd_graph.c - blockc graph (stub: being written). */
#include "commands.h"

int
cmd_graph(int argc, char **argv)
{
	(void)argc, (void)argv;
	fputs("blockc: error: graph is not implemented yet\n", stderr);
	return EXIT_USAGE;
}
