/* fuzz_model.c -- the saved-model reader (pc_model_parse): on success the model
 * passes pc_model_check and survives a write / parse round trip bit for bit;
 * on failure one error line and the model left empty. */
#include "fuzz.h"
#include "pc_err.h"
#include "pc_model.h"
#include <math.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    pc_model m;
    char err[512] = "";
    int rc = pc_model_parse((const char *)data, size, "fuzz-model.txt", &m, err, sizeof err);
    if (rc != PC_OK) {
        FUZZ_CHECK(rc == PC_EPARSE || rc == PC_EINVAL || rc == PC_ENOMEM);
        FUZZ_CHECK(fuzz_one_line(err));
        FUZZ_CHECK(m.w == NULL && m.n_param == 0);
        return 0;
    }
    char cerr[512];
    FUZZ_CHECK(pc_model_check(&m, cerr, sizeof cerr) == PC_OK);
    for (size_t i = 0; i < m.n_param; i++) FUZZ_CHECK(isfinite(m.w[i]));
    /* Round trip: what pc_model_write makes of it parses to the same model. */
    char *buf = NULL;
    size_t len = 0;
    FILE *fp = open_memstream(&buf, &len);
    if (fp) {
        int wrc = pc_model_write(fp, &m, "fuzz_model", NULL, 0);
        fclose(fp);
        if (wrc == PC_OK) {
            pc_model m2;
            FUZZ_CHECK(pc_model_parse(buf, len, "round-trip", &m2, err, sizeof err) == PC_OK);
            FUZZ_CHECK(m2.kind == m.kind && m2.n_param == m.n_param && m2.n_hid == m.n_hid);
            FUZZ_CHECK(memcmp(m2.w, m.w, m.n_param * sizeof *m.w) == 0);
            pc_model_free(&m2);
        }
        free(buf);
    }
    pc_model_free(&m);
    return 0;
}
