/* fuzz_table.c -- the table reader (pc_table_read_fp): on success a non-empty
 * table of finite values with increasing line numbers, names either absent or
 * one per column, and column lookups that agree with the names; on failure one
 * error line and an empty table. */
#include "fuzz.h"
#include "pc_err.h"
#include "pc_table.h"
#include <math.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FILE *fp = fuzz_stream(data, size);
    if (!fp) return 0;
    pc_table t;
    char err[256] = "";
    int rc = pc_table_read_fp(fp, "fuzz.tsv", &t, err, sizeof err);
    fclose(fp);
    if (rc != PC_OK) {
        FUZZ_CHECK(rc == PC_EPARSE || rc == PC_ESHORT || rc == PC_EIO || rc == PC_ENOMEM);
        FUZZ_CHECK(fuzz_one_line(err));
        FUZZ_CHECK(t.nrow == 0 && t.ncol == 0 && !t.data && !t.line && !t.names);
        return 0;
    }
    FUZZ_CHECK(t.nrow > 0 && t.ncol > 0 && t.data && t.line);
    for (size_t i = 0; i < t.nrow * t.ncol; i++) FUZZ_CHECK(isfinite(t.data[i]));
    for (size_t r = 0; r < t.nrow; r++) FUZZ_CHECK(t.line[r] >= 1 && (r == 0 || t.line[r] > t.line[r - 1]));
    /* "1" is column 1 unless a column is named "1" (a name wins). */
    long named1 = pc_table_column(&t, "1");
    FUZZ_CHECK(pc_table_find(&t, "fuzz.tsv", "1", err, sizeof err) == (named1 >= 0 ? named1 : 0));
    char spec[32];
    snprintf(spec, sizeof spec, "%zu", t.ncol + 1);
    if (pc_table_column(&t, spec) < 0)
        FUZZ_CHECK(pc_table_find(&t, "fuzz.tsv", spec, err, sizeof err) == -1 && fuzz_one_line(err));
    long c = pc_table_find(&t, "fuzz.tsv", "no such column", err, sizeof err);
    FUZZ_CHECK(c == -1 ? fuzz_one_line(err) : (t.names && strcmp(t.names[c], "no such column") == 0));
    if (t.names) {
        for (size_t i = 0; i < t.ncol; i++) FUZZ_CHECK(t.names[i] != NULL);
        c = pc_table_find(&t, "fuzz.tsv", t.names[t.ncol - 1], err, sizeof err);
        FUZZ_CHECK(c >= 0 && (size_t)c < t.ncol && strcmp(t.names[c], t.names[t.ncol - 1]) == 0);
    } else {
        FUZZ_CHECK(pc_table_column(&t, "x") == -1);
    }
    pc_table_free(&t);
    FUZZ_CHECK(t.data == NULL && t.names == NULL);
    return 0;
}
