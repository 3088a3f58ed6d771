/* cmd_difftrace.c - blockc diff-trace (stub: being written). */
#include "commands.h"

int
cmd_diff_trace(int argc, char **argv)
{
	(void)argc, (void)argv;
	fputs("blockc: error: diff-trace is not implemented yet\n", stderr);
	return EXIT_USAGE;
}
