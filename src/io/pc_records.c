/* pc_records.c -- paired columns of measured records and their scaling over
 * several records (eq. 13; see pc_records.h). */
#include "pc_records.h"
#include "pc_err.h"
#include "pc_table.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A copy of column j's name, or "column N" (N its file column). */
static char *column_name(const pc_table *t, size_t j)
{
    char buf[32];
    const char *s = buf;
    if (t->names) s = t->names[j];
    else snprintf(buf, sizeof buf, "column %zu", t->col[j] + 1);
    size_t len = strlen(s);
    char *name = malloc(len + 1);
    if (name) memcpy(name, s, len + 1);
    return name;
}

int pc_record_read_opt(const char *path, const char *ucol, const char *ycol, int output_optional,
                       pc_record *r, char *err, size_t errlen)
{
    memset(r, 0, sizeof *r);
    if (!path || !ucol || !ycol) return PC_EINVAL;
    const char *specs[2] = {ucol, ycol};
    pc_table t;
    int rc = pc_table_read_columns(path, specs, 2, output_optional ? 2u : 0u, &t, err, errlen);
    if (rc != PC_OK) return rc;
    const int has_y = t.col[1] != PC_TABLE_ABSENT;
    if (has_y && t.col[0] == t.col[1]) {
        pc_err_set(err, errlen, "%s: the input ('%s') and the output ('%s') are the same column "
                   "(column %zu%s%s%s): choose two different columns", path, ucol, ycol,
                   t.col[0] + 1, t.names ? ", '" : "", t.names ? t.names[0] : "", t.names ? "'" : "");
        pc_table_free(&t);
        return PC_EINVAL;
    }
    const size_t n = t.nrow, len = strlen(path);
    r->n = n;
    r->ucol = t.col[0];
    r->ycol = has_y ? t.col[1] : PC_TABLE_ABSENT;
    r->path = malloc(len + 1);
    r->u = malloc(n * sizeof *r->u); /* nrow * ncol doubles fit: no overflow */
    r->y = has_y ? malloc(n * sizeof *r->y) : NULL;
    r->line = malloc(n * sizeof *r->line);
    r->uname = column_name(&t, 0);
    r->yname = has_y ? column_name(&t, 1) : NULL;
    if (!r->path || !r->u || (has_y && !r->y) || !r->line || !r->uname || (has_y && !r->yname)) {
        pc_table_free(&t);
        pc_record_free(r);
        pc_err_set(err, errlen, "%s: out of memory", path);
        return PC_ENOMEM;
    }
    memcpy(r->path, path, len + 1);
    for (size_t i = 0; i < n; i++) {
        r->u[i] = t.data[i * 2];
        if (has_y) r->y[i] = t.data[i * 2 + 1];
        r->line[i] = t.line[i];
    }
    pc_table_free(&t);
    return PC_OK;
}

int pc_record_read(const char *path, const char *ucol, const char *ycol, pc_record *r,
                   char *err, size_t errlen)
{
    return pc_record_read_opt(path, ucol, ycol, 0, r, err, errlen);
}

void pc_record_free(pc_record *r)
{
    if (!r) return;
    free(r->path);
    free(r->u);
    free(r->y);
    free(r->line);
    free(r->uname);
    free(r->yname);
    memset(r, 0, sizeof *r);
}

/* Smallest and largest of x over several records' parts; 0 if all are empty. */
static int range(const pc_record *rec, const size_t *n_use, size_t n_rec, int output,
                 double *lo, double *hi)
{
    int any = 0;
    for (size_t i = 0; i < n_rec; i++) {
        const double *x = output ? rec[i].y : rec[i].u;
        const size_t n = n_use ? n_use[i] : rec[i].n;
        for (size_t k = 0; k < n; k++) {
            if (!any || x[k] < *lo) *lo = x[k];
            if (!any || x[k] > *hi) *hi = x[k];
            any = 1;
        }
    }
    return any;
}

int pc_records_scaling(const pc_record *rec, const size_t *n_use, size_t n_rec,
                       int input_may_be_constant, pc_minmax *su, pc_minmax *sy,
                       int *constant, double *value)
{
    if (!rec || n_rec == 0 || !su || !sy || !constant || !value) return PC_EINVAL;
    *constant = 0;
    double lo = 0.0, hi = 0.0;
    if (!range(rec, n_use, n_rec, 0, &lo, &hi)) return PC_EINVAL;
    if (!(lo < hi)) {
        if (!input_may_be_constant) {
            *constant = PC_RECORDS_INPUT;
            *value = lo;
            return PC_ENUMERIC;
        }
        hi = lo + (lo == 0.0 ? 1.0 : fabs(lo)); /* any non-empty range */
    }
    su->min = lo;
    su->max = hi;
    range(rec, n_use, n_rec, 1, &lo, &hi);
    if (!(lo < hi)) {
        *constant = PC_RECORDS_OUTPUT;
        *value = lo;
        return PC_ENUMERIC;
    }
    sy->min = lo;
    sy->max = hi;
    return PC_OK;
}

size_t pc_records_outside(const pc_minmax *m, const double *x, size_t n)
{
    size_t c = 0;
    for (size_t i = 0; i < n; i++)
        if (x[i] < m->min || x[i] > m->max) c++;
    return c;
}
