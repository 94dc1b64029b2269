/* pc_lm.c -- trainlm (the paper's section 4.2 baselines) on the damped Gauss-Newton core of pc_gn.c:
 * beta = 1, alpha = 0, and an epoch hook for trainlm's validation early
 * stopping and the per-epoch record. */
#include "pc_lm.h"
#include "pc_err.h"
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

struct pc_lm_workspace {
    size_t n_val;        /* capacity of r_val */
    pc_gn_workspace *gn; /* the core's scratch */
    double *r_val;       /* validation residuals */
    double *w_best;      /* parameters of the best validation epoch */
};

void pc_lm_param_default(pc_lm_param *p)
{
    p->epochs = 1000;
    p->goal = 0.0;
    p->mu0 = 0.001;
    p->mu_dec = 0.1;
    p->mu_inc = 10.0;
    p->mu_max = 1e10;
    p->mu_min = 1e-20;
    p->min_grad = 1e-7;
    p->max_fail = 6;
}

pc_lm_workspace *pc_lm_workspace_alloc(size_t n, size_t p, size_t n_val)
{
    if (n == 0 || p == 0) return NULL;
    if (n_val > SIZE_MAX / sizeof(double) || p > SIZE_MAX / sizeof(double)) return NULL;
    pc_lm_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) return NULL;
    ws->n_val = n_val;
    ws->gn = pc_gn_workspace_alloc(n, p);
    ws->r_val = malloc((n_val ? n_val : 1) * sizeof(double));
    ws->w_best = malloc(p * sizeof(double));
    if (!ws->gn || !ws->r_val || !ws->w_best) {
        pc_lm_workspace_free(ws);
        return NULL;
    }
    return ws;
}

void pc_lm_workspace_free(pc_lm_workspace *ws)
{
    if (!ws) return;
    pc_gn_workspace_free(ws->gn);
    free(ws->r_val);
    free(ws->w_best);
    free(ws);
}

/* State of the trainlm hook. */
typedef struct {
    pc_lm_fn val_fn;
    void *val_ctx;
    size_t n_val, max_fail, fail, best_epoch;
    double best_vperf;
    pc_lm_workspace *ws;
    pc_lm_record *rec;
} lm_hook;

static int hook(void *hctx, const pc_gn_state *st, double *beta, double *alpha, int *stop)
{
    (void)beta, (void)alpha;
    lm_hook *h = hctx;
    if (h->rec && h->rec->observe) {
        int rc = h->rec->observe(h->rec->observe_ctx, st->epoch, st->w, st->sse / (double)st->n);
        if (rc) return rc;
    }
    if (!h->val_fn) {
        h->best_epoch = st->epoch;
        return PC_OK;
    }
    int rc = h->val_fn(h->val_ctx, st->w, h->ws->r_val, NULL);
    if (rc) return rc;
    double v = 0.0;
    for (size_t k = 0; k < h->n_val; k++) v += h->ws->r_val[k] * h->ws->r_val[k];
    v /= (double)h->n_val;
    if (h->rec && h->rec->val_mse) h->rec->val_mse[st->epoch] = v;
    if (v < h->best_vperf || (st->epoch == 0 && !isnan(v))) {
        h->best_vperf = v;
        h->best_epoch = st->epoch;
        memcpy(h->ws->w_best, st->w, st->p * sizeof(double));
        h->fail = 0;
    } else if (!(v <= h->best_vperf)) { /* rose, or not a number: a failure */
        h->fail++;
    }
    *stop = h->max_fail > 0 && h->fail >= h->max_fail;
    if (h->max_fail == 0) h->best_epoch = st->epoch; /* validation stopping off */
    return PC_OK;
}

int pc_lm_train(pc_lm_fn fn, void *ctx, size_t n, size_t p, double *w,
                const pc_lm_param *par, pc_lm_fn val_fn, void *val_ctx, size_t n_val,
                pc_lm_workspace *ws, pc_lm_record *rec)
{
    if (!fn || !w || !par || !ws || n == 0 || p == 0) return PC_EINVAL;
    if (val_fn && (n_val == 0 || ws->n_val < n_val)) return PC_EINVAL;
    if (!(par->goal >= 0.0)) return PC_EINVAL;
    pc_gn_param gp = {par->epochs, par->goal, par->mu0, par->mu_dec, par->mu_inc,
                      par->mu_max, par->mu_min, par->min_grad};
    lm_hook h = {val_fn, val_ctx, n_val, par->max_fail, 0, 0, INFINITY, ws, rec};
    pc_gn_record gr = {0};
    if (rec) {
        gr.mse = rec->mse;
        gr.mu = rec->mu;
        gr.grad = rec->grad;
        gr.n_reject = rec->n_reject;
        gr.n_fail = rec->n_fail;
    }
    int rc = pc_gn_train(fn, ctx, n, p, w, &gp, 1.0, 0.0, hook, &h, ws->gn, &gr);
    if (rc == PC_EINVAL && gr.stop == 0) return rc; /* rejected before the start */
    /* The best validation weights, once the hook has seen epoch 0. */
    if (val_fn && par->max_fail > 0 && isfinite(h.best_vperf))
        memcpy(w, ws->w_best, p * sizeof *w);
    if (rec) {
        rec->n_epochs = gr.n_epochs;
        rec->best_epoch = h.best_epoch;
        rec->stop = gr.stop;
        rec->n_trials = gr.n_trials;
        rec->n_fail_total = gr.n_fail_total;
        rec->n_reduced = gr.n_reduced;
    }
    return rc;
}
