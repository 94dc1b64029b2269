/* test_gn_fail.c -- the early exits of the damped Gauss-Newton core and of the
 * two trainers on it, as pc_gn.h, pc_lm.h and pc_trainbr.h promise them: a
 * callback error at the start, at a trial step and at the Jacobian after an
 * accepted step, a hook (validation, observer) error, and non-finite values
 * at the start, in the Jacobian and in every trial.  Each must leave the
 * record filled with its own stop reason and the weights unchanged or at the
 * last accepted point, bit for bit that of an undisturbed run stopped there.
 * The model is linear least squares, r = X w - d, J = X. */
#include "pc_err.h"
#include "pc_gn.h"
#include "pc_lm.h"
#include "pc_test.h"
#include "pc_trainbr.h"
#include <string.h>

enum { N = 24, P = 3, E = 5 };

/* A model whose calls can be made to fail or to return non-finite values. */
typedef struct {
    double X[N * P], d[N];
    int j_calls, trial_calls;   /* calls with and without J so far */
    int fail_j_at, fail_trial_at; /* fail the k-th such call (0: never) */
    int nan_j_at;               /* the k-th Jacobian call returns NaN in J */
    int nan_trials;             /* every trial returns NaN residuals */
    int nan_start;              /* the first call returns a NaN residual */
} model;

static void model_init(model *m)
{
    memset(m, 0, sizeof *m);
    for (int k = 0; k < N; k++) {
        double t = 0.137 * k;
        m->X[k * P] = 1.0;
        m->X[k * P + 1] = t;
        m->X[k * P + 2] = t * t - 0.5;
        m->d[k] = 2.385 - 1.25 * t + 0.375 * t * t + 0.01 * ((k * 7) % 5 - 2);
    }
}

static int fn(void *ctx, const double *w, double *r, double *J)
{
    model *m = ctx;
    int first = m->j_calls == 0 && m->trial_calls == 0;
    if (J) {
        m->j_calls++;
        if (m->j_calls == m->fail_j_at) return PC_EIO;
    } else {
        m->trial_calls++;
        if (m->trial_calls == m->fail_trial_at) return PC_EIO;
    }
    for (int k = 0; k < N; k++) {
        double y = 0.0;
        for (int p = 0; p < P; p++) y += m->X[k * P + p] * w[p];
        r[k] = y - m->d[k];
    }
    if (J) memcpy(J, m->X, sizeof m->X);
    if (J && m->j_calls == m->nan_j_at) J[4] = NAN;
    if (!J && m->nan_trials) r[3] = NAN;
    if (first && m->nan_start) r[0] = NAN;
    return PC_OK;
}

static const double W0[P] = {0.25, -0.5, 0.125};

static void gn_param(pc_gn_param *gp, size_t epochs)
{
    gp->epochs = epochs;
    gp->goal = -1.0;
    gp->mu0 = 1e-3;
    gp->mu_dec = 0.1;
    gp->mu_inc = 10.0;
    gp->mu_max = 1e10;
    gp->mu_min = 1e-20;
    gp->min_grad = 0.0;
}

/* Records for epochs+1 entries, NaN-filled so that an unset entry shows. */
typedef struct {
    double mse[E + 1], mu[E + 1], grad[E + 1];
    size_t nrej[E + 1];
    pc_gn_record r;
} rec_store;

static void rec_init(rec_store *s)
{
    for (int e = 0; e <= E; e++) s->mse[e] = s->mu[e] = s->grad[e] = -1.0, s->nrej[e] = 99;
    memset(&s->r, 0, sizeof s->r);
    s->r.mse = s->mse, s->r.mu = s->mu, s->r.grad = s->grad, s->r.n_reject = s->nrej;
    s->r.stop = -1;
    s->r.n_epochs = 99;
}

/* The weights of an undisturbed run of `epochs` epochs. */
static void reference(size_t epochs, double *w)
{
    model m;
    model_init(&m);
    pc_gn_workspace *ws = pc_gn_workspace_alloc(N, P);
    pc_gn_param gp;
    gn_param(&gp, epochs);
    memcpy(w, W0, sizeof W0);
    pc_gn_train(fn, &m, N, P, w, &gp, 1.0, 0.0, NULL, NULL, ws, NULL);
    pc_gn_workspace_free(ws);
}

static int same(const double *a, const double *b) { return memcmp(a, b, P * sizeof *a) == 0; }

/* Run pc_gn_train on a model set up by the caller. */
static int gn_run(model *m, pc_gn_hook hook, void *hctx, double *w, rec_store *rs)
{
    pc_gn_workspace *ws = pc_gn_workspace_alloc(N, P);
    pc_gn_param gp;
    gn_param(&gp, E);
    memcpy(w, W0, sizeof W0);
    rec_init(rs);
    int rc = pc_gn_train(fn, m, N, P, w, &gp, 1.0, 0.0, hook, hctx, ws, &rs->r);
    pc_gn_workspace_free(ws);
    return rc;
}

typedef struct {
    size_t fail_at_epoch;
} hook_ctx;

static int failing_hook(void *hctx, const pc_gn_state *st, double *beta, double *alpha, int *stop)
{
    (void)beta, (void)alpha, (void)stop;
    const hook_ctx *h = hctx;
    return st->epoch == h->fail_at_epoch ? PC_ENUMERIC : PC_OK;
}

static void test_gn(void)
{
    model m;
    rec_store rs;
    double w[P], ref1[P], ref2[P];
    reference(1, ref1);
    reference(2, ref2);
    pc_test_ok(!same(ref1, W0) && !same(ref2, ref1), "gn_reference_runs_move_the_weights");

    model_init(&m);
    m.fail_j_at = 1;
    int rc = gn_run(&m, NULL, NULL, w, &rs);
    pc_test_ok(rc == PC_EIO && rs.r.stop == PC_GN_STOP_ERROR && rs.r.n_epochs == 0 && same(w, W0),
               "gn_callback_error_at_start rc=%d stop=%d epochs=%zu w_unchanged=%d", rc, rs.r.stop,
               rs.r.n_epochs, same(w, W0));

    model_init(&m);
    m.fail_trial_at = 1;
    rc = gn_run(&m, NULL, NULL, w, &rs);
    pc_test_ok(rc == PC_EIO && rs.r.stop == PC_GN_STOP_ERROR && rs.r.n_epochs == 0 && same(w, W0) &&
                   rs.mse[0] > 0 && isfinite(rs.grad[0]),
               "gn_callback_error_at_first_trial rc=%d stop=%d epochs=%zu w_unchanged=%d mse0=%g",
               rc, rs.r.stop, rs.r.n_epochs, same(w, W0), rs.mse[0]);

    model_init(&m);
    m.fail_j_at = 2; /* the Jacobian at the point accepted in epoch 1 */
    rc = gn_run(&m, NULL, NULL, w, &rs);
    pc_test_ok(rc == PC_EIO && rs.r.stop == PC_GN_STOP_ERROR && rs.r.n_epochs == 1 && same(w, ref1) &&
                   rs.mse[1] > 0 && rs.mse[1] < rs.mse[0] && isnan(rs.grad[1]) && rs.mu[1] > 0,
               "gn_callback_error_at_jacobian_after_step rc=%d stop=%d epochs=%zu w_is_accepted=%d "
               "mse1=%g grad1=%g", rc, rs.r.stop, rs.r.n_epochs, same(w, ref1), rs.mse[1], rs.grad[1]);

    hook_ctx h = {0};
    model_init(&m);
    rc = gn_run(&m, failing_hook, &h, w, &rs);
    pc_test_ok(rc == PC_ENUMERIC && rs.r.stop == PC_GN_STOP_ERROR && rs.r.n_epochs == 0 && same(w, W0) &&
                   rs.mse[0] > 0 && isnan(rs.grad[0]),
               "gn_hook_error_at_start rc=%d stop=%d epochs=%zu w_unchanged=%d", rc, rs.r.stop,
               rs.r.n_epochs, same(w, W0));
    h.fail_at_epoch = 2;
    model_init(&m);
    rc = gn_run(&m, failing_hook, &h, w, &rs);
    pc_test_ok(rc == PC_ENUMERIC && rs.r.stop == PC_GN_STOP_ERROR && rs.r.n_epochs == 2 && same(w, ref2) &&
                   rs.mse[2] <= rs.mse[1] && isnan(rs.grad[2]),
               "gn_hook_error_after_two_steps rc=%d stop=%d epochs=%zu w_is_accepted=%d", rc,
               rs.r.stop, rs.r.n_epochs, same(w, ref2));

    model_init(&m);
    m.nan_start = 1;
    rc = gn_run(&m, NULL, NULL, w, &rs);
    pc_test_ok(rc == PC_ENUMERIC && rs.r.stop == PC_GN_STOP_NONFINITE && rs.r.n_epochs == 0 && same(w, W0),
               "gn_nonfinite_start rc=%d stop=%d w_unchanged=%d", rc, rs.r.stop, same(w, W0));

    model_init(&m);
    m.nan_j_at = 2;
    rc = gn_run(&m, NULL, NULL, w, &rs);
    pc_test_ok(rc == PC_OK && rs.r.stop == PC_GN_STOP_NONFINITE && rs.r.n_epochs == 1 && same(w, ref1),
               "gn_nonfinite_jacobian_after_step rc=%d stop=%d epochs=%zu w_is_accepted=%d", rc,
               rs.r.stop, rs.r.n_epochs, same(w, ref1));

    /* Every trial non-finite: never accepted, so mu climbs to mu_max. */
    model_init(&m);
    m.nan_trials = 1;
    rc = gn_run(&m, NULL, NULL, w, &rs);
    pc_test_ok(rc == PC_OK && rs.r.stop == PC_GN_STOP_MU_MAX && same(w, W0) && rs.nrej[1] > 0,
               "gn_nonfinite_trials_rejected rc=%d stop=%d epochs=%zu rejected=%zu w_unchanged=%d", rc,
               rs.r.stop, rs.r.n_epochs, rs.nrej[1], same(w, W0));

    double wbad[P] = {0.25, NAN, 0.125};
    model_init(&m);
    pc_gn_workspace *ws = pc_gn_workspace_alloc(N, P);
    pc_gn_param gp;
    gn_param(&gp, E);
    rec_init(&rs);
    rc = pc_gn_train(fn, &m, N, P, wbad, &gp, 1.0, 0.0, NULL, NULL, ws, &rs.r);
    pc_test_ok(rc == PC_ENUMERIC && rs.r.stop == PC_GN_STOP_NONFINITE && wbad[0] == 0.25 && isnan(wbad[1]),
               "gn_nonfinite_start_weights rc=%d stop=%d", rc, rs.r.stop);
    /* Invalid parameters: nothing changed, the record included. */
    gp.mu_inc = 0.5;
    rec_init(&rs);
    memcpy(w, W0, sizeof W0);
    rc = pc_gn_train(fn, &m, N, P, w, &gp, 1.0, 0.0, NULL, NULL, ws, &rs.r);
    pc_test_ok(rc == PC_EINVAL && rs.r.stop == -1 && rs.r.n_epochs == 99 && same(w, W0),
               "gn_invalid_parameters_change_nothing rc=%d", rc);
    pc_gn_workspace_free(ws);
}

/* ---- pc_lm_train ---------------------------------------------------------------- */
typedef struct {
    model *m;
    int calls, fail_at;
} val_ctx;

/* Validation residuals: the model's own (J = NULL), failing at call fail_at. */
static int val_fn(void *ctx, const double *w, double *r, double *J)
{
    val_ctx *v = ctx;
    (void)J;
    if (++v->calls == v->fail_at) return PC_EIO;
    for (int k = 0; k < N; k++) {
        double y = 0.0;
        for (int p = 0; p < P; p++) y += v->m->X[k * P + p] * w[p];
        r[k] = y - v->m->d[k] + 0.05; /* a shifted target: validation differs */
    }
    return PC_OK;
}

static int failing_observer(void *ctx, size_t epoch, const double *w, double mse)
{
    (void)w, (void)mse;
    return epoch == *(const size_t *)ctx ? PC_EIO : PC_OK;
}

static int lm_run(model *m, val_ctx *v, pc_lm_record *rec, double *w, size_t epochs)
{
    pc_lm_workspace *ws = pc_lm_workspace_alloc(N, P, N);
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    lp.epochs = epochs;
    lp.min_grad = 0.0;
    lp.max_fail = 100;
    memcpy(w, W0, sizeof W0);
    int rc = pc_lm_train(fn, m, N, P, w, &lp, v ? val_fn : NULL, v, v ? N : 0, ws, rec);
    pc_lm_workspace_free(ws);
    return rc;
}

static void test_lm(void)
{
    model m;
    double w[P], ref[P];
    pc_lm_record rec;
    double mse[E + 1], vmse[E + 1];

    model_init(&m);
    memset(&rec, 0, sizeof rec);
    lm_run(&m, NULL, &rec, ref, 2);

    model_init(&m);
    m.fail_trial_at = 1;
    memset(&rec, 0, sizeof rec);
    rec.stop = -1;
    int rc = lm_run(&m, NULL, &rec, w, E);
    pc_test_ok(rc == PC_EIO && rec.stop == PC_LM_STOP_ERROR && rec.n_epochs == 0 && same(w, W0),
               "lm_callback_error_at_trial rc=%d stop=%d w_unchanged=%d", rc, rec.stop, same(w, W0));

    model_init(&m);
    m.fail_j_at = 3;
    memset(&rec, 0, sizeof rec);
    rec.mse = mse;
    rc = lm_run(&m, NULL, &rec, w, E);
    pc_test_ok(rc == PC_EIO && rec.stop == PC_LM_STOP_ERROR && rec.n_epochs == 2 && same(w, ref),
               "lm_callback_error_at_jacobian_after_steps rc=%d stop=%d epochs=%zu w_is_accepted=%d",
               rc, rec.stop, rec.n_epochs, same(w, ref));

    model_init(&m);
    m.nan_start = 1;
    memset(&rec, 0, sizeof rec);
    rc = lm_run(&m, NULL, &rec, w, E);
    pc_test_ok(rc == PC_ENUMERIC && rec.stop == PC_LM_STOP_NONFINITE && same(w, W0),
               "lm_nonfinite_start rc=%d stop=%d", rc, rec.stop);

    /* Validation error at epoch 0: w unchanged; at epoch 3: the weights of
     * the best validation epoch so far, as an undisturbed run of 2 epochs
     * returns them. */
    val_ctx v = {&m, 0, 1};
    model_init(&m);
    memset(&rec, 0, sizeof rec);
    rc = lm_run(&m, &v, &rec, w, E);
    pc_test_ok(rc == PC_EIO && rec.stop == PC_LM_STOP_ERROR && rec.n_epochs == 0 && same(w, W0),
               "lm_validation_error_at_start rc=%d stop=%d w_unchanged=%d", rc, rec.stop, same(w, W0));
    double wv[P];
    val_ctx v2 = {&m, 0, 0};
    model_init(&m);
    memset(&rec, 0, sizeof rec);
    rec.val_mse = vmse;
    lm_run(&m, &v2, &rec, wv, 2);
    size_t best2 = rec.best_epoch;
    val_ctx v3 = {&m, 0, 4};
    model_init(&m);
    memset(&rec, 0, sizeof rec);
    rc = lm_run(&m, &v3, &rec, w, E);
    pc_test_ok(rc == PC_EIO && rec.stop == PC_LM_STOP_ERROR && rec.n_epochs == 3 && same(w, wv) &&
                   rec.best_epoch == best2,
               "lm_validation_error_later_keeps_best rc=%d stop=%d epochs=%zu best=%zu w_is_best=%d", rc,
               rec.stop, rec.n_epochs, rec.best_epoch, same(w, wv));

    size_t at = 1;
    model_init(&m);
    memset(&rec, 0, sizeof rec);
    rec.observe = failing_observer;
    rec.observe_ctx = &at;
    double ref1[P];
    reference(1, ref1);
    rc = lm_run(&m, NULL, &rec, w, E);
    pc_test_ok(rc == PC_EIO && rec.stop == PC_LM_STOP_ERROR && rec.n_epochs == 1 && same(w, ref1),
               "lm_observer_error rc=%d stop=%d epochs=%zu w_is_accepted=%d", rc, rec.stop,
               rec.n_epochs, same(w, ref1));
}

/* ---- pc_trainbr_train -------------------------------------------------------------- */
static int br_run(model *m, pc_trainbr_record *rec, double *w, size_t epochs)
{
    pc_trainbr_workspace *ws = pc_trainbr_workspace_alloc(N, P);
    pc_trainbr_param bp;
    pc_trainbr_param_default(&bp);
    bp.epochs = epochs;
    bp.min_grad = 0.0;
    memcpy(w, W0, sizeof W0);
    int rc = pc_trainbr_train(fn, m, N, P, w, &bp, ws, rec);
    pc_trainbr_workspace_free(ws);
    return rc;
}

static void test_trainbr(void)
{
    model m;
    double w[P], ref[P];
    pc_trainbr_record rec;
    model_init(&m);
    memset(&rec, 0, sizeof rec);
    br_run(&m, &rec, ref, 1);
    pc_test_ok(!same(ref, W0), "trainbr_reference_moves");

    model_init(&m);
    m.fail_j_at = 1;
    memset(&rec, 0, sizeof rec);
    rec.stop = -1;
    int rc = br_run(&m, &rec, w, E);
    pc_test_ok(rc == PC_EIO && rec.stop == PC_GN_STOP_ERROR && rec.n_epochs == 0 && same(w, W0),
               "trainbr_callback_error_at_start rc=%d stop=%d w_unchanged=%d", rc, rec.stop, same(w, W0));

    model_init(&m);
    m.fail_j_at = 2;
    memset(&rec, 0, sizeof rec);
    rc = br_run(&m, &rec, w, E);
    pc_test_ok(rc == PC_EIO && rec.stop == PC_GN_STOP_ERROR && rec.n_epochs == 1 && same(w, ref),
               "trainbr_callback_error_at_jacobian_after_step rc=%d stop=%d epochs=%zu w_is_accepted=%d",
               rc, rec.stop, rec.n_epochs, same(w, ref));

    model_init(&m);
    m.nan_start = 1;
    memset(&rec, 0, sizeof rec);
    rc = br_run(&m, &rec, w, E);
    pc_test_ok(rc == PC_ENUMERIC && rec.stop == PC_GN_STOP_NONFINITE && same(w, W0),
               "trainbr_nonfinite_start rc=%d stop=%d", rc, rec.stop);

    model_init(&m);
    m.nan_j_at = 2;
    memset(&rec, 0, sizeof rec);
    rc = br_run(&m, &rec, w, E);
    pc_test_ok(rc == PC_OK && rec.stop == PC_GN_STOP_NONFINITE && rec.n_epochs == 1 && same(w, ref),
               "trainbr_nonfinite_jacobian_after_step rc=%d stop=%d epochs=%zu w_is_accepted=%d", rc,
               rec.stop, rec.n_epochs, same(w, ref));
}

int main(void)
{
    test_gn();
    test_lm();
    test_trainbr();
    return pc_test_summary();
}
