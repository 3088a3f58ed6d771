/* tracediff.c - comparing traces (stub: being written). */
#include "commands.h"

int
tracediff_files(const char *path, const char *golden,
                const TraceDiffOptions *o, FILE *out)
{
	(void)path, (void)golden, (void)o, (void)out;
	fputs("blockc: error: trace comparison is not implemented yet\n", stderr);
	return 2;
}
