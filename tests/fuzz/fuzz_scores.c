/* fuzz_scores.c -- the metrics-file reader (pc_scores_read_fp): on success the
 * eight metrics finite; on failure one error line and the scores untouched. */
#include "fuzz.h"
#include "pc_err.h"
#include "pc_protocol.h"
#include <math.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FILE *fp = fuzz_stream(data, size);
    if (!fp) return 0;
    pc_scores s, before;
    memset(&s, 0, sizeof s);
    s.train_rmse = s.test_rmse = s.train_r = s.test_r = 2.385;
    s.train_a = s.train_b = s.test_a = s.test_b = -2.385;
    s.n_train = 1300, s.n_test = 700;
    before = s;
    char err[256] = "";
    int rc = pc_scores_read_fp(fp, "fuzz-metrics.tsv", &s, err, sizeof err);
    fclose(fp);
    if (rc == PC_OK) {
        const double v[8] = {s.train_rmse, s.test_rmse, s.train_r, s.test_r,
                             s.train_a,    s.train_b,   s.test_a,  s.test_b};
        for (int i = 0; i < 8; i++) FUZZ_CHECK(isfinite(v[i]));
    } else {
        FUZZ_CHECK(rc == PC_EPARSE || rc == PC_EINVAL || rc == PC_EIO || rc == PC_ENOMEM);
        FUZZ_CHECK(fuzz_one_line(err));
        FUZZ_CHECK(memcmp(&s, &before, sizeof s) == 0);
    }
    return 0;
}
