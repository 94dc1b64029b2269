/* pc_protocol.c -- record loading, normalisation and split of the paper's
 * section 4.1 and eq. (13), and the metrics files of section 4.2. */
#define _POSIX_C_SOURCE 200809L
#include "pc_protocol.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_metrics.h"
#include "pc_table.h"
#include <errno.h>
#include <stdlib.h>
#include <string.h>

int pc_dataset_load(const char *path, const char *ucol, const char *ycol,
                    size_t n_train, pc_dataset *ds, char *err, size_t errlen)
{
    memset(ds, 0, sizeof *ds);
    pc_table t;
    int rc = pc_table_read(path, &t, err, errlen);
    if (rc != PC_OK) return rc;
    long cu = pc_table_find(&t, path, ucol, err, errlen), cy = -1;
    if (cu >= 0) cy = pc_table_find(&t, path, ycol, err, errlen);
    if (cu < 0 || cy < 0) {
        pc_table_free(&t);
        return PC_EINVAL;
    }
    if (n_train == 0 || n_train >= t.nrow) {
        snprintf(err, errlen, "%s: %zu samples cannot be split after sample %zu", path,
                 t.nrow, n_train);
        pc_table_free(&t);
        return PC_ESHORT;
    }
    ds->n = t.nrow;
    ds->n_train = n_train;
    ds->u = malloc(t.nrow * sizeof *ds->u);
    ds->y = malloc(t.nrow * sizeof *ds->y);  /* nrow * ncol doubles fit: no overflow */
    if (!ds->u || !ds->y) {
        pc_table_free(&t);
        pc_dataset_free(ds);
        snprintf(err, errlen, "%s: out of memory", path);
        return PC_ENOMEM;
    }
    for (size_t i = 0; i < t.nrow; i++) {
        ds->u[i] = t.data[i * t.ncol + cu];
        ds->y[i] = t.data[i * t.ncol + cy];
    }
    pc_table_free(&t);
    int bad_u = pc_minmax_fit(ds->u, ds->n, &ds->su) != PC_OK;
    if (bad_u || pc_minmax_fit(ds->y, ds->n, &ds->sy) != PC_OK) {
        snprintf(err, errlen, "%s: column '%s' is constant (min-max scaling, eq. 13, would "
                 "divide by zero)", path, bad_u ? ucol : ycol);
        pc_dataset_free(ds);
        return PC_ENUMERIC;
    }
    pc_minmax_apply(&ds->su, ds->u, ds->n, ds->u);
    pc_minmax_apply(&ds->sy, ds->y, ds->n, ds->y);
    return PC_OK;
}

int pc_dataset_refit(pc_dataset *ds, size_t n_fit)
{
    if (n_fit < 2 || n_fit > ds->n) return PC_EINVAL;
    pc_minmax nu, ny;
    pc_minmax_invert(&ds->su, ds->u, ds->n, ds->u);
    pc_minmax_invert(&ds->sy, ds->y, ds->n, ds->y);
    int rc = pc_minmax_fit(ds->u, n_fit, &nu);
    if (rc == PC_OK) rc = pc_minmax_fit(ds->y, n_fit, &ny);
    if (rc != PC_OK) { /* restore the old scaling */
        nu = ds->su;
        ny = ds->sy;
    }
    ds->su = nu;
    ds->sy = ny;
    pc_minmax_apply(&ds->su, ds->u, ds->n, ds->u);
    pc_minmax_apply(&ds->sy, ds->y, ds->n, ds->y);
    return rc;
}

void pc_dataset_free(pc_dataset *ds)
{
    free(ds->u);
    free(ds->y);
    memset(ds, 0, sizeof *ds);
}
