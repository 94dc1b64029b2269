/* fuzz_params.c -- pcsim's parameter file (pc_sim_params_read_fp): on success
 * every parameter finite, and the parameters checked and, when valid, a short
 * simulation run on them; on failure one error line and the parameters
 * untouched (all or nothing). */
#include "fuzz.h"
#include "pc_err.h"
#include "pc_sim.h"
#include <math.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FILE *fp = fuzz_stream(data, size);
    if (!fp) return 0;
    pc_sim_params p, before;
    pc_sim_params_default(&p);
    before = p;
    char err[256] = "";
    int rc = pc_sim_params_read_fp(fp, "fuzz.par", &p, err, sizeof err);
    fclose(fp);
    if (rc != PC_OK) {
        FUZZ_CHECK(rc == PC_EPARSE || rc == PC_EINVAL || rc == PC_EIO || rc == PC_ENOMEM);
        FUZZ_CHECK(fuzz_one_line(err));
        FUZZ_CHECK(memcmp(&p, &before, sizeof p) == 0);
        return 0;
    }
    for (size_t i = 0; i < pc_sim_param_count; i++) FUZZ_CHECK(isfinite(pc_sim_param_get(&p, i)));
    const char *why = NULL;
    if (pc_sim_params_check(&p, &why) == PC_OK) {
        double u[4] = {0.0, 1e-4, -2e-4, 0.0}, fc[4];
        int r = pc_sim_run(&p, u, 4, 100.0, 2, fc, NULL);
        FUZZ_CHECK(r == PC_OK || r == PC_ENUMERIC);
    } else {
        FUZZ_CHECK(why != NULL);
    }
    return 0;
}
