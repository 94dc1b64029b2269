/* pc_protocol.c -- record loading (pc_record_read), normalisation and split of
 * the paper's section 4.1 and eq. (13). */
#include "pc_protocol.h"
#include "pc_err.h"
#include <stdlib.h>
#include <string.h>

int pc_dataset_load(const char *path, const char *ucol, const char *ycol,
                    size_t n_train, pc_dataset *ds, char *err, size_t errlen)
{
    memset(ds, 0, sizeof *ds);
    int rc = pc_record_read(path, ucol, ycol, &ds->raw, err, errlen);
    if (rc != PC_OK) return rc;
    const size_t n = ds->raw.n;
    if (n_train == 0 || n_train >= n) {
        pc_err_set(err, errlen, "%s: %zu samples cannot be split after sample %zu", path, n,
                   n_train);
        pc_dataset_free(ds);
        return PC_ESHORT;
    }
    ds->n = n;
    ds->n_train = n_train;
    ds->u = malloc(n * sizeof *ds->u);
    ds->y = malloc(n * sizeof *ds->y);
    if (!ds->u || !ds->y) {
        pc_dataset_free(ds);
        pc_err_set(err, errlen, "%s: out of memory", path);
        return PC_ENOMEM;
    }
    int bad_u = pc_minmax_fit(ds->raw.u, n, &ds->su) != PC_OK;
    if (bad_u || pc_minmax_fit(ds->raw.y, n, &ds->sy) != PC_OK) {
        pc_err_set(err, errlen, "%s: column '%s' is constant (min-max scaling, eq. 13, would "
                   "divide by zero)", path, bad_u ? ucol : ycol);
        pc_dataset_free(ds);
        return PC_ENUMERIC;
    }
    pc_minmax_apply(&ds->su, ds->raw.u, n, ds->u);
    pc_minmax_apply(&ds->sy, ds->raw.y, n, ds->y);
    return PC_OK;
}

int pc_dataset_refit(pc_dataset *ds, size_t n_fit)
{
    if (n_fit < 2 || n_fit > ds->n) return PC_EINVAL;
    pc_minmax nu, ny;
    int rc = pc_minmax_fit(ds->raw.u, n_fit, &nu);
    if (rc == PC_OK) rc = pc_minmax_fit(ds->raw.y, n_fit, &ny);
    if (rc != PC_OK) return rc;
    ds->su = nu;
    ds->sy = ny;
    pc_minmax_apply(&ds->su, ds->raw.u, ds->n, ds->u);
    pc_minmax_apply(&ds->sy, ds->raw.y, ds->n, ds->y);
    return PC_OK;
}

void pc_dataset_free(pc_dataset *ds)
{
    free(ds->u);
    free(ds->y);
    pc_record_free(&ds->raw);
    memset(ds, 0, sizeof *ds);
}
