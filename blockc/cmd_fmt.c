/* cmd_fmt.c - blockc fmt (stub: being written). */
#include "commands.h"

int
diagram_canonical(const char *path, Buf *out)
{
	(void)path, (void)out;
	fputs("blockc: error: fmt is not implemented yet\n", stderr);
	return 0;
}

int
cmd_fmt(int argc, char **argv)
{
	(void)argc, (void)argv;
	fputs("blockc: error: fmt is not implemented yet\n", stderr);
	return EXIT_USAGE;
}
