/* cmd_test.c - blockc test (stub: being written). */
#include "commands.h"

int
cmd_test(int argc, char **argv)
{
	(void)argc, (void)argv;
	fputs("blockc: error: test is not implemented yet\n", stderr);
	return EXIT_USAGE;
}
