/* test_gn.c -- the numerics of the damped Gauss-Newton core (pc_gn.h) beyond its
 * early exits (test_gn_fail.c): parameters that would make the trial loop run
 * forever are refused, the trial cap ends an epoch with its own stop reason,
 * the reduced (tridiagonal) form gives the Cholesky step, failed
 * factorisations are counted and never accepted, a null direction of J'J is
 * left alone, and the trace for trainbr comes out of both of its paths.  Each
 * run that could hang runs under alarm(): a hang is a FAIL line, not a stuck
 * make check. */
#define _POSIX_C_SOURCE 200809L
#include "pc_err.h"
#include "pc_gn.h"
#include "pc_lm.h"
#include "pc_test.h"
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static const char *current = "none";

static void on_alarm(int sig)
{
    (void)sig;
    /* async-signal-safe: write and _exit only */
    static const char a[] = "FAIL gn_hang in ";
    (void)!write(1, a, sizeof a - 1);
    (void)!write(1, current, strlen(current));
    (void)!write(1, " (did not end within 20 s)\n", 27);
    _exit(1);
}

static void guard(const char *name)
{
    current = name;
    alarm(20);
}

/* ---- a 5-point exponential fit: y = b0 exp(b1 x) ---- */
static const double X5[5] = {0.0, 0.5, 1.0, 1.5, 2.0};
static const double Y5[5] = {1.02, 1.61, 2.75, 4.41, 7.43};

static int exp_fn(void *c, const double *b, double *r, double *J)
{
    (void)c;
    for (int k = 0; k < 5; k++) {
        double e = exp(b[1] * X5[k]);
        r[k] = b[0] * e - Y5[k];
        if (J) J[2 * k] = e, J[2 * k + 1] = b[0] * X5[k] * e;
    }
    return PC_OK;
}

static void test_refused_parameters(void)
{
    pc_lm_param par;
    pc_lm_workspace *ws = pc_lm_workspace_alloc(5, 2, 0);
    double b[2] = {1.0, 0.5};
    pc_lm_record rec = {0};

    /* mu_max = inf: at the minimum every trial is rejected, and while (mu <=
     * mu_max) never ended once mu overflowed (min_grad 0, so that the run goes
     * on to the minimum) */
    guard("lm_mu_max_infinite");
    pc_lm_param_default(&par);
    par.min_grad = 0.0;
    par.mu_max = INFINITY;
    int rc = pc_lm_train(exp_fn, NULL, 5, 2, b, &par, NULL, NULL, 0, ws, &rec);
    pc_test_ok(rc == PC_EINVAL && b[0] == 1.0 && b[1] == 0.5, "lm_mu_max_infinite_refused rc=%d", rc);

    /* mu_dec = 4.9e-324 with mu_min = 0: mu underflows to 0, and 0 * mu_inc
     * stays 0 */
    guard("lm_mu_min_zero");
    pc_lm_param_default(&par);
    par.min_grad = 0.0;
    par.mu_dec = 4.9e-324;
    par.mu_min = 0.0;
    rc = pc_lm_train(exp_fn, NULL, 5, 2, b, &par, NULL, NULL, 0, ws, &rec);
    pc_test_ok(rc == PC_EINVAL && b[0] == 1.0, "lm_mu_min_zero_refused rc=%d", rc);

    /* the same smallest mu_dec with a positive mu_min: a valid run, which ends */
    guard("lm_mu_dec_denormal");
    par.mu_min = 1e-300;
    rc = pc_lm_train(exp_fn, NULL, 5, 2, b, &par, NULL, NULL, 0, ws, &rec);
    pc_test_ok(rc == PC_OK && rec.stop != 0, "lm_mu_dec_denormal_with_mu_min_ends rc=%d stop=%s epochs=%zu",
               rc, pc_gn_stop_name(rec.stop), rec.n_epochs);

    pc_lm_param_default(&par);
    par.mu_inc = INFINITY;
    rc = pc_lm_train(exp_fn, NULL, 5, 2, b, &par, NULL, NULL, 0, ws, &rec);
    pc_test_ok(rc == PC_EINVAL, "lm_mu_inc_infinite_refused rc=%d", rc);
    pc_lm_param_default(&par);
    par.mu_max = NAN;
    rc = pc_lm_train(exp_fn, NULL, 5, 2, b, &par, NULL, NULL, 0, ws, &rec);
    pc_test_ok(rc == PC_EINVAL, "lm_mu_max_nan_refused rc=%d", rc);
    alarm(0);
    pc_lm_workspace_free(ws);
}

/* Residuals that are NaN for every trial (J = NULL): every trial is rejected. */
static int nan_trial_fn(void *c, const double *b, double *r, double *J)
{
    int rc = exp_fn(c, b, r, J);
    if (!J) r[2] = NAN;
    return rc;
}

static void test_trial_cap(void)
{
    /* mu_inc = the double after 1: from 1e-3 to 1e10 would take about 7e16
     * trials; the cap ends the epoch with its own stop reason */
    guard("gn_trial_cap");
    pc_gn_param gp = {5, -1.0, 1e-3, 0.1, nextafter(1.0, 2.0), 1e10, 1e-20, 0.0};
    pc_gn_workspace *ws = pc_gn_workspace_alloc(5, 2);
    size_t rej[6] = {0}, fail[6] = {0};
    pc_gn_record rec = {0};
    rec.n_reject = rej, rec.n_fail = fail;
    double b[2] = {1.0, 0.5};
    int rc = pc_gn_train(nan_trial_fn, NULL, 5, 2, b, &gp, 1.0, 0.0, NULL, NULL, ws, &rec);
    alarm(0);
    pc_test_ok(rc == PC_OK && rec.stop == PC_GN_STOP_TRIALS && rec.n_epochs == 1 &&
                   rec.n_trials == PC_GN_MAX_TRIALS && rej[1] == PC_GN_MAX_TRIALS && b[0] == 1.0 &&
                   b[1] == 0.5,
               "gn_trial_cap_stops rc=%d stop=%s epochs=%zu trials=%zu rejected=%zu want=%d",
               rc, pc_gn_stop_name(rec.stop), rec.n_epochs, rec.n_trials, rej[1], PC_GN_MAX_TRIALS);
    pc_test_ok(strcmp(pc_gn_stop_name(PC_GN_STOP_TRIALS), "trial limit") == 0 &&
                   strcmp(pc_gn_stop_name(PC_GN_STOP_LAPACK), "") != 0,
               "gn_stop_reasons_named");
    pc_gn_workspace_free(ws);
}

/* The first `reject` trials of the first epoch fail (NaN): the epoch goes on
 * in the reduced form after PC_GN_CHOL_TRIALS of them. */
typedef struct {
    int trials, reject;
} reject_ctx;

static int reject_fn(void *c, const double *b, double *r, double *J)
{
    reject_ctx *rc = c;
    int e = exp_fn(NULL, b, r, J);
    if (!J && rc->trials++ < rc->reject) r[0] = NAN;
    return e;
}

static void test_reduced_form(void)
{
    /* After 6 rejections the 7th trial, mu = 1e-3 * 10^6 = 1e3, is solved by
     * the tridiagonal form; the same step from mu0 = 1e3 by Cholesky */
    const int nrej = PC_GN_CHOL_TRIALS + 1;
    pc_gn_param gp = {1, -1.0, 1e-3, 0.1, 10.0, 1e10, 1e-20, 0.0};
    pc_gn_workspace *ws = pc_gn_workspace_alloc(5, 2);
    pc_gn_record rec = {0};
    size_t rej[2], fail[2];
    rec.n_reject = rej, rec.n_fail = fail;
    double b[2] = {1.0, 0.5}, c[2] = {1.0, 0.5};
    reject_ctx rc = {0, nrej};
    pc_gn_train(reject_fn, &rc, 5, 2, b, &gp, 1.0, 0.0, NULL, NULL, ws, &rec);
    pc_test_ok(rec.n_reduced == 1 && rej[1] == (size_t)nrej && fail[1] == 0 && rec.n_trials == (size_t)nrej + 1,
               "gn_reduced_form_after_rejections reduced=%zu rejected=%zu trials=%zu", rec.n_reduced,
               rej[1], rec.n_trials);
    gp.mu0 = 1e3;
    pc_gn_record r2 = {0};
    pc_gn_train(exp_fn, NULL, 5, 2, c, &gp, 1.0, 0.0, NULL, NULL, ws, &r2);
    pc_test_ok(r2.n_reduced == 0 && r2.n_trials == 1, "gn_cholesky_reference_step trials=%zu", r2.n_trials);
    /* the two solves of one 2 x 2 system differ by rounding only */
    pc_test_rel(b[0], c[0], 1e-13, "gn_reduced_step_equals_cholesky_b0");
    pc_test_rel(b[1], c[1], 1e-13, "gn_reduced_step_equals_cholesky_b1");
    pc_gn_workspace_free(ws);
}

/* The review's toy: r = (w0 + w1)^2, J = 2 (w0 + w1) [1 1], so J'J has the
 * null direction (1, -1), along which no step should move. */
static int toy_fn(void *c, const double *w, double *r, double *J)
{
    (void)c;
    double s = w[0] + w[1];
    r[0] = s * s;
    if (J) J[0] = J[1] = 2.0 * s;
    return PC_OK;
}

static void test_null_direction(void)
{
    guard("gn_null_direction");
    pc_gn_param gp = {200, -1.0, 1e-3, 0.01, 10.0, 1e10, 1e-300, 0.0};
    pc_gn_workspace *ws = pc_gn_workspace_alloc(1, 2);
    pc_gn_record rec = {0};
    double w[2] = {0.7, 0.2};
    int rc = pc_gn_train(toy_fn, NULL, 1, 2, w, &gp, 1.0, 0.0, NULL, NULL, ws, &rec);
    alarm(0);
    /* w0 - w1 starts at 0.5; exact steps keep it there.  A tolerance of 1e-3
     * admits rounding divided by any mu reached here (the eigenvector step
     * moved it to 4.6e7) */
    double drift = fabs((w[0] - w[1]) - 0.5);
    pc_test_ok(rc == PC_OK && drift <= 1e-3 && fabs(w[0] + w[1]) < 0.1,
               "gn_null_direction_left_alone drift=%.3g sum=%.3g stop=%s epochs=%zu "
               "failed_factorisations=%zu", drift, w[0] + w[1], pc_gn_stop_name(rec.stop),
               rec.n_epochs, rec.n_fail_total);
    pc_test_ok(rec.n_fail_total > 0, "gn_failed_factorisations_counted got=%zu", rec.n_fail_total);
    pc_gn_workspace_free(ws);
}

/* trainbr's trace, from a hook at epoch 1. */
typedef struct {
    double beta, alpha, tr;
    int rc;
} trace_ctx;

static int trace_hook(void *hctx, const pc_gn_state *st, double *beta, double *alpha, int *stop)
{
    trace_ctx *t = hctx;
    (void)beta, (void)alpha;
    if (st->epoch == 0) t->rc = pc_gn_trace_inverse(st, t->beta, t->alpha, &t->tr);
    if (st->epoch == 1) {
        t->rc = pc_gn_trace_inverse(st, t->beta, t->alpha, &t->tr);
        *stop = 1;
    }
    return PC_OK;
}

/* r = A w - d with A = [[2^26, 2^26], [2^26, 2^26]]: J'J = 2^53 [1 1; 1 1],
 * eigenvalues 2^54 and 0; every entry and the Cholesky pivots 2^26.5... are
 * such that beta J'J + alpha I with alpha < 1 is not positive definite in
 * floating point (alpha vanishes next to 2^53). */
static int rank1_fn(void *c, const double *w, double *r, double *J)
{
    (void)c;
    const double a = 67108864.0; /* 2^26 */
    for (int k = 0; k < 2; k++) {
        r[k] = a * (w[0] + w[1]) - (k + 1.0);
        if (J) J[2 * k] = J[2 * k + 1] = a;
    }
    return PC_OK;
}

/* r = (w0 - 1, 2 w0 - 2): the second parameter does not enter, J'J = diag(5, 0). */
static int zero_col_fn(void *c, const double *w, double *r, double *J)
{
    (void)c;
    for (int k = 0; k < 2; k++) {
        r[k] = (k + 1.0) * (w[0] - 1.0);
        if (J) J[2 * k] = k + 1.0, J[2 * k + 1] = 0.0;
    }
    return PC_OK;
}

static void test_trace(void)
{
    pc_gn_param gp = {5, -1.0, 1e-3, 0.1, 10.0, 1e10, 1e-20, 0.0};
    pc_gn_workspace *ws = pc_gn_workspace_alloc(2, 2);
    double w[2] = {0.0, 0.0};
    /* alpha = 1e-4: the eigenvalue path, tr = 1/(2^54 + alpha) + 1/(lambda +
     * alpha) with the small eigenvalue lambda computed within rounding, 4 eps
     * ||J'J|| = 2, of its exact 0 (and clamped at 0): tr in [1/(2 + alpha),
     * 1/alpha + 2^-54] */
    trace_ctx t = {1.0, 1e-4, 0.0, 99};
    pc_gn_train(rank1_fn, NULL, 2, 2, w, &gp, 1.0, 0.0, trace_hook, &t, ws, NULL);
    pc_test_ok(t.rc == PC_OK, "gn_trace_eigen_path_rc rc=%d", t.rc);
    pc_test_range(t.tr, 1.0 / (2.0 + 1e-4), 1e4 * (1.0 + 1e-12), "gn_trace_eigen_path");
    /* alpha = 0 and J'J exactly singular (a zero column): no finite trace */
    trace_ctx z = {1.0, 0.0, 0.0, 99};
    w[0] = w[1] = 0.0;
    pc_gn_train(zero_col_fn, NULL, 2, 2, w, &gp, 1.0, 0.0, trace_hook, &z, ws, NULL);
    pc_test_ok(z.rc == PC_ENUMERIC, "gn_trace_singular_alpha0 rc=%d", z.rc);
    /* Cholesky path on the 5-point fit: against the 2 x 2 inverse by hand */
    pc_gn_workspace *w5 = pc_gn_workspace_alloc(5, 2);
    trace_ctx c = {2.0, 0.5, 0.0, 99};
    double b[2] = {1.0, 0.5};
    pc_gn_train(exp_fn, NULL, 5, 2, b, &gp, 1.0, 0.0, trace_hook, &c, w5, NULL);
    double b0[2] = {1.0, 0.5}, r[5], J[10], a = 0, bb = 0, d = 0;
    exp_fn(NULL, b0, r, J); /* the J'J of epoch 1's starting weights */
    for (int k = 0; k < 5; k++) a += J[2 * k] * J[2 * k], bb += J[2 * k] * J[2 * k + 1],
                                d += J[2 * k + 1] * J[2 * k + 1];
    a = 2.0 * a + 0.5, bb *= 2.0, d = 2.0 * d + 0.5;
    pc_test_ok(c.rc == PC_OK, "gn_trace_cholesky_path_rc rc=%d", c.rc);
    pc_test_rel(c.tr, (a + d) / (a * d - bb * bb), 1e-12, "gn_trace_cholesky_path");
    /* at epoch 0 there is no J'J yet */
    trace_ctx e0 = {1.0, 1.0, 0.0, 99};
    gp.epochs = 0;
    pc_gn_train(exp_fn, NULL, 5, 2, b0, &gp, 1.0, 0.0, trace_hook, &e0, w5, NULL);
    pc_test_ok(e0.rc == PC_EINVAL, "gn_trace_epoch0_refused rc=%d", e0.rc);
    pc_gn_workspace_free(w5);
    pc_gn_workspace_free(ws);
}

/* max_fail = 0 turns validation stopping off (trainlm stops at epoch 0): the
 * run is the one without validation, bit for bit, and the validation MSE is
 * still recorded. */
static int val5_fn(void *c, const double *b, double *r, double *J)
{
    int rc = exp_fn(c, b, r, J);
    for (int k = 0; k < 5; k++) r[k] += 0.3 * (k - 2.0); /* another target */
    return rc;
}

static void test_max_fail_zero(void)
{
    pc_lm_param par;
    pc_lm_param_default(&par);
    par.epochs = 20;
    par.max_fail = 0;
    pc_lm_workspace *ws = pc_lm_workspace_alloc(5, 2, 5);
    double b[2] = {1.0, 0.5}, c[2] = {1.0, 0.5}, vm[21];
    for (int e = 0; e <= 20; e++) vm[e] = -1.0;
    pc_lm_record rec = {.val_mse = vm}, r2 = {0};
    int rc = pc_lm_train(exp_fn, NULL, 5, 2, b, &par, val5_fn, NULL, 5, ws, &rec);
    pc_lm_train(exp_fn, NULL, 5, 2, c, &par, NULL, NULL, 0, ws, &r2);
    pc_test_ok(rc == PC_OK && rec.n_epochs > 0 && rec.n_epochs == r2.n_epochs && rec.stop == r2.stop &&
                   rec.stop != PC_LM_STOP_VAL_FAIL && memcmp(b, c, sizeof b) == 0 &&
                   rec.best_epoch == rec.n_epochs && vm[rec.n_epochs] >= 0.0,
               "lm_max_fail_zero_turns_validation_stopping_off epochs=%zu (without validation %zu) "
               "stop=%s best_epoch=%zu", rec.n_epochs, r2.n_epochs, pc_gn_stop_name(rec.stop),
               rec.best_epoch);
    pc_lm_workspace_free(ws);
}

int main(void)
{
    signal(SIGALRM, on_alarm);
    test_refused_parameters();
    test_trial_cap();
    test_reduced_form();
    test_null_direction();
    test_trace();
    test_max_fail_zero();
    return pc_test_summary();
}
