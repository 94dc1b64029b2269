/* test_trainbr.c -- checks of the Bayesian-regularisation trainer (trainbr):
 * on a linear model with a diagonal Jacobian the effective number of parameters
 * has the closed form sum_i beta a_i^2 / (beta a_i^2 + alpha); on a small network
 * with noisy data the regularised fit keeps gamma_eff inside (0, P]; reruns are
 * bit-identical; error paths. */
#include "pc_err.h"
#include "pc_nn.h"
#include "pc_rng.h"
#include "pc_test.h"
#include "pc_trainbr.h"
#include <math.h>
#include <string.h>

enum { LP = 4, LN = 10 };
static const double la[LP] = {2.31, 0.47, 1.13, 0.089}; /* diagonal of A */
static const double lb[LN] = {1.7, -0.6, 0.93, 0.21, 0.35, -0.42, 0.18, -0.27, 0.51, 0.09};

/* r_i = a_i w_i - b_i for i < LP, r_i = -b_i beyond: J = [diag(a); 0]. */
static int lin_fn(void *c, const double *w, double *r, double *J)
{
    (void)c;
    for (int i = 0; i < LN; i++) r[i] = (i < LP ? la[i] * w[i] : 0.0) - lb[i];
    if (J) {
        memset(J, 0, LN * LP * sizeof *J);
        for (int i = 0; i < LP; i++) J[i * LP + i] = la[i];
    }
    return 0;
}

static void test_linear(void)
{
    double w[LP] = {0.5, -0.3, 0.8, 0.2}, gam[21], al[21], be[21], sse[21], ssw[21];
    pc_trainbr_param par;
    pc_trainbr_param_default(&par);
    par.epochs = 20;
    pc_trainbr_workspace *ws = pc_trainbr_workspace_alloc(LN, LP);
    pc_trainbr_record rec = {sse, ssw, gam, al, be, NULL, 0, 0};
    int rc = pc_trainbr_train(lin_fn, NULL, LN, LP, w, &par, ws, &rec);
    pc_test_ok(rc == PC_OK && rec.n_epochs >= 2, "trainbr_linear_rc epochs=%zu", rec.n_epochs);
    for (size_t e = 1; e <= 2 && e <= rec.n_epochs; e++) {
        /* gamma_eff of epoch e uses alpha, beta of the end of epoch e-1 */
        double want = 0.0;
        for (int i = 0; i < LP; i++) {
            double q = be[e - 1] * la[i] * la[i];
            want += q / (q + al[e - 1]);
        }
        char nm[64];
        snprintf(nm, sizeof nm, "trainbr_gamma_eff_closed_form_epoch%zu", e);
        pc_test_rel(gam[e], want, 1e-12, nm);
        snprintf(nm, sizeof nm, "trainbr_alpha_beta_update_epoch%zu", e);
        pc_test_ok(fabs(al[e] - gam[e] / (2 * ssw[e])) <= 1e-14 * al[e] &&
                       fabs(be[e] - (LN - gam[e]) / (2 * sse[e])) <= 1e-14 * be[e],
                   "%s", nm);
    }
    pc_test_abs(gam[0], LP, 0.0, "trainbr_initial_gamma_is_P");
    pc_trainbr_workspace_free(ws);
}

static void test_network(void)
{
    pc_nn net;
    pc_nn_shape(&net, 2, 6, 2.0);
    enum { N = 60 };
    const size_t P = pc_nn_nparam(&net);
    double X[N * 2], d[N], w[32], w2[32], hid[6], gam[101], sse[101];
    pc_rng rng;
    pc_rng_seed(&rng, 31337);
    for (int k = 0; k < N * 2; k++) X[k] = pc_rng_uniform(&rng);
    for (int k = 0; k < N; k++) d[k] = sin(4.1 * X[2 * k]) * X[2 * k + 1] + 0.1 * pc_rng_gauss(&rng);
    pc_nn_init_nw(&net, w, 0.0, 1.0, &rng);
    memcpy(w2, w, sizeof w);
    pc_nn_lm_ctx c = {&net, X, d, N, hid};
    pc_trainbr_param par;
    pc_trainbr_param_default(&par);
    par.epochs = 100;
    pc_trainbr_workspace *ws = pc_trainbr_workspace_alloc(N, P);
    pc_trainbr_record rec = {sse, NULL, gam, NULL, NULL, NULL, 0, 0};
    pc_trainbr_train(pc_nn_lm_fn, &c, N, P, w, &par, ws, &rec);
    pc_trainbr_train(pc_nn_lm_fn, &c, N, P, w2, &par, ws, NULL);
    pc_test_ok(memcmp(w, w2, P * sizeof(double)) == 0, "trainbr_bit_identical_rerun");
    pc_test_range(gam[rec.n_epochs], 1.0, (double)P, "trainbr_gamma_eff_in_range");
    pc_test_range(sse[rec.n_epochs] / sse[0], 0.0, 0.5, "trainbr_sse_falls");
    /* data noise sigma 0.1 over 60 samples: SSE near N*sigma^2 = 0.6 for a good fit */
    pc_test_range(sse[rec.n_epochs], 0.2, 1.5, "trainbr_sse_near_noise_level");
    par.mu_inc = 0.5;
    pc_test_ok(pc_trainbr_train(pc_nn_lm_fn, &c, N, P, w, &par, ws, NULL) == PC_EINVAL, "trainbr_err_mu_inc");
    pc_trainbr_param_default(&par);
    pc_test_ok(pc_trainbr_train(pc_nn_lm_fn, &c, N + 1, P, w, &par, ws, NULL) == PC_EINVAL, "trainbr_err_workspace");
    pc_test_ok(pc_trainbr_train(NULL, &c, N, P, w, &par, ws, NULL) == PC_EINVAL, "trainbr_err_null_fn");
    pc_test_ok(pc_trainbr_workspace_alloc(0, 1) == NULL, "trainbr_err_alloc_zero");
    pc_trainbr_workspace_free(NULL);
    pc_trainbr_workspace_free(ws);
}

int main(void)
{
    test_linear();
    test_network();
    return pc_test_summary();
}
