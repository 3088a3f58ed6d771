/*
 * tofile.c - the traces of a model's ToFile blocks (brt_Model.tofiles):
 * one CSV each, beside the main trace, written by the main trace's own
 * writer (trace.c), so that its numbers are spelled alike.
 *
 * Each file is a trace of a model of one output: a copy of the model's
 * descriptor whose output_fields is the ToFile's field alone (its name
 * the block's path, the column header), handed to brt_trace_open.  All
 * are opened before the run, so that a path that cannot be written
 * fails before the first step; a run writes a row to each at every
 * `decimation`-th major step and at its last (the stop time, or a
 * StopSimulation's step).
 */
#include <stdlib.h>
#include <string.h>

#include "brt.h"

int
brt_tofiles_open(brt_ToFiles *tf, const brt_Model *m, const brt_Options *o)
{
	int i, j, rc = BRT_OK;

	memset(tf, 0, sizeof *tf);
	if (m->ntofiles == 0)
		return BRT_OK;
	for (i = 0; i < m->ntofiles; i++) {
		const brt_ToFile *a = &m->tofiles[i];
		for (j = 0; j < i; j++)
			if (strcmp(a->file, m->tofiles[j].file) == 0) {
				brt_error(m, "ToFile '%s' and ToFile '%s' both write '%s'",
				          m->tofiles[j].field.block, a->field.block,
				          a->file);
				return BRT_EUSAGE;
			}
		if (o->out && strcmp(o->out, a->file) == 0) {
			brt_error(m, "ToFile '%s' writes '%s', the trace's --out",
			          a->field.block, a->file);
			return BRT_EUSAGE;
		}
	}
	tf->fm = brt_alloc(m, (size_t)m->ntofiles * sizeof *tf->fm);
	tf->tr = brt_alloc(m, (size_t)m->ntofiles * sizeof *tf->tr);
	if (!tf->fm || !tf->tr) {
		free(tf->fm);
		free(tf->tr);
		tf->fm = NULL;
		tf->tr = NULL;
		return BRT_EFAIL;
	}
	tf->m = m;
	for (i = 0; i < m->ntofiles && rc == BRT_OK; i++) {
		brt_Options fo = *o;
		tf->fm[i] = *m;
		tf->fm[i].noutputs = 1;
		tf->fm[i].output_fields = &m->tofiles[i].field;
		fo.out = m->tofiles[i].file;
		fo.format = BRT_CSV;
		fo.signals = NULL;
		rc = brt_trace_open(&tf->tr[i], &tf->fm[i], &fo);
		tf->n = i + 1;
		if (rc != BRT_OK)
			brt_note(m, "the file of ToFile '%s' (its path relative to the "
			         "working directory)", m->tofiles[i].field.block);
	}
	if (rc != BRT_OK)
		brt_tofiles_close(tf);
	return rc;
}

int
brt_tofiles_row(brt_ToFiles *tf, long long k, int last, double t,
                const void *y)
{
	int i, rc = BRT_OK;

	for (i = 0; tf && i < tf->n && rc == BRT_OK; i++)
		if (last || k % tf->m->tofiles[i].decimation == 0)
			rc = brt_trace_row(&tf->tr[i], t, NULL, y);
	return rc;
}

int
brt_tofiles_close(brt_ToFiles *tf)
{
	int i, rc = BRT_OK, rc2;

	for (i = 0; i < tf->n; i++) {
		rc2 = brt_trace_close(&tf->tr[i]);
		rc = rc == BRT_OK ? rc2 : rc;
	}
	free(tf->fm);
	free(tf->tr);
	memset(tf, 0, sizeof *tf);
	return rc;
}
