/* test_scaling.c -- the min-max scaling of eq. (13) and the dataset built on
 * it: the minimum maps to exactly 0 and the maximum to exactly 1 over ranges
 * of every magnitude (the product with a rounded reciprocal gave
 * 0.9999999999999999 for about one range in seven), everything between stays
 * in [0, 1]; pc_dataset_load keeps the raw record (pc_record_read) and
 * pc_dataset_refit scales those raw values with the re-fitted scaling, bit for
 * bit what a fresh scaling of the file's values gives; a refit that fails
 * changes nothing. */
#define _POSIX_C_SOURCE 200809L
#include "pc_err.h"
#include "pc_minmax.h"
#include "pc_protocol.h"
#include "pc_rng.h"
#include "pc_test.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void test_minmax_ends(void)
{
    pc_rng r;
    pc_rng_seed(&r, 13);
    enum { RANGES = 20000 };
    size_t bad_ends = 0, outside = 0;
    for (int i = 0; i < RANGES; i++) {
        /* ranges from 1e-6 to 1e6 wide, offsets up to 1e4 times the width */
        double w = pow(10.0, pc_rng_uniform_range(&r, -6, 6));
        double lo = pc_rng_uniform_range(&r, -1e4, 1e4) * w, hi = lo + w;
        if (!(hi > lo)) continue;
        double x[4] = {lo, hi, pc_rng_uniform_range(&r, lo, hi), nextafter(hi, lo)}, y[4];
        pc_minmax m = {lo, hi};
        pc_minmax_apply(&m, x, 4, y);
        bad_ends += y[0] != 0.0 || y[1] != 1.0;
        for (int k = 2; k < 4; k++) outside += !(y[k] >= 0.0 && y[k] <= 1.0);
    }
    pc_test_ok(bad_ends == 0, "minmax_min_to_0_max_to_1_exactly got=%zu of %d ranges wrong", bad_ends, RANGES);
    pc_test_ok(outside == 0, "minmax_inside_stays_in_0_1 got=%zu outside", outside);
}

static char dir[] = "/tmp/pc-test-scaling-XXXXXX";

static void test_dataset(void)
{
    if (!mkdtemp(dir)) {
        pc_test_ok(0, "dataset_tmpdir");
        return;
    }
    char path[256];
    snprintf(path, sizeof path, "%s/rec.tsv", dir);
    FILE *fp = fopen(path, "w");
    pc_rng r;
    pc_rng_seed(&r, 29);
    enum { N = 500, NFIT = 300 };
    double u[N], y[N];
    fprintf(fp, "u_mm\tfc_noisy_N\n");
    for (int k = 0; k < N; k++) {
        u[k] = pc_rng_uniform_range(&r, -0.5, 0.5);
        y[k] = 90.0 + 25.0 * sin(0.07 * k) + pc_rng_gauss(&r);
        fprintf(fp, "%.17g\t%.17g\n", u[k], y[k]);
    }
    fclose(fp);
    pc_dataset ds;
    char err[512];
    int rc = pc_dataset_load(path, "u_mm", "fc_noisy_N", 400, &ds, err, sizeof err);
    pc_test_ok(rc == PC_OK && ds.raw.n == N && memcmp(ds.raw.u, u, sizeof u) == 0 &&
                   memcmp(ds.raw.y, y, sizeof y) == 0,
               "dataset_keeps_the_raw_record rc=%d %s", rc, rc ? err : "");
    if (rc) return;
    /* the re-fit on the first NFIT samples, against a fresh scaling of the
     * file's values */
    pc_minmax su, sy;
    pc_minmax_fit(u, NFIT, &su);
    pc_minmax_fit(y, NFIT, &sy);
    double eu[N], ey[N];
    pc_minmax_apply(&su, u, N, eu);
    pc_minmax_apply(&sy, y, N, ey);
    rc = pc_dataset_refit(&ds, NFIT);
    pc_test_ok(rc == PC_OK && memcmp(ds.u, eu, sizeof eu) == 0 && memcmp(ds.y, ey, sizeof ey) == 0 &&
                   ds.su.min == su.min && ds.sy.max == sy.max,
               "dataset_refit_scales_the_raw_data_bitwise rc=%d", rc);
    /* twice: the same (no drift from repeated inversion) */
    rc = pc_dataset_refit(&ds, NFIT);
    pc_test_ok(rc == PC_OK && memcmp(ds.u, eu, sizeof eu) == 0, "dataset_refit_twice_same_bits");
    /* a constant stretch: refused, nothing changed */
    double keep0 = ds.u[0];
    ds.raw.y[1] = ds.raw.y[0];
    rc = pc_dataset_refit(&ds, 2);
    pc_test_ok(rc == PC_ENUMERIC && ds.u[0] == keep0 && ds.sy.max == sy.max, "dataset_refit_constant_refused rc=%d", rc);
    pc_test_ok(pc_dataset_refit(&ds, 1) == PC_EINVAL && pc_dataset_refit(&ds, N + 1) == PC_EINVAL,
               "dataset_refit_err_sizes");
    pc_dataset_free(&ds);
    /* errors of the record reader come through with their message */
    rc = pc_dataset_load(path, "u_mm", "force", 400, &ds, err, sizeof err);
    pc_test_ok(rc == PC_EINVAL && strstr(err, "no column named 'force'") && ds.u == NULL && ds.raw.u == NULL,
               "dataset_missing_column rc=%d msg=%s", rc, err);
    rc = pc_dataset_load(path, "u_mm", "fc_noisy_N", N, &ds, err, sizeof err);
    pc_test_ok(rc == PC_ESHORT && strstr(err, "cannot be split after sample 500") && ds.raw.u == NULL,
               "dataset_split_past_the_end rc=%d msg=%s", rc, err);
    remove(path);
    rmdir(dir);
}

int main(void)
{
    test_minmax_ends();
    test_dataset();
    return pc_test_summary();
}
