/* pc_trainbr.c -- Bayesian-regularised Levenberg-Marquardt (trainbr; Foresee &
 * Hagan 1997) on the damped Gauss-Newton core: the step on beta*E_D + alpha*E_W
 * is pc_gn's, and its epoch hook does the MacKay update of alpha and beta from
 * the effective number of parameters, the trace taken by pc_gn_trace_inverse
 * (a Cholesky factor, or eigenvalues without eigenvectors). */
#include "pc_trainbr.h"
#include "pc_err.h"
#include <math.h>
#include <stdlib.h>

struct pc_trainbr_workspace {
    pc_gn_workspace *gn; /* the core's scratch */
};

void pc_trainbr_param_default(pc_trainbr_param *p)
{
    p->epochs = 1000;
    p->mu0 = 0.005;
    p->mu_dec = 0.1;
    p->mu_inc = 10.0;
    p->mu_max = 1e10;
    p->mu_min = 1e-20;
    p->min_grad = 1e-7;
}

pc_trainbr_workspace *pc_trainbr_workspace_alloc(size_t n, size_t p)
{
    if (n == 0 || p == 0) return NULL;
    pc_trainbr_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) return NULL;
    ws->gn = pc_gn_workspace_alloc(n, p);
    if (!ws->gn) {
        free(ws);
        return NULL;
    }
    return ws;
}

void pc_trainbr_workspace_free(pc_trainbr_workspace *ws)
{
    if (!ws) return;
    pc_gn_workspace_free(ws->gn);
    free(ws);
}

/* State of the MacKay hook. */
typedef struct {
    double gam;             /* effective number of parameters */
    pc_trainbr_record *rec;
} br_hook;

/* beta = (N - gamma)/(2 E_D), replaced by 1 where that is not a positive number. */
static double beta_of(double n, double gam, double sse)
{
    double b = (n - gam) / (2.0 * sse);
    return (b > 0.0 && isfinite(b)) ? b : 1.0;
}

static int hook(void *hctx, const pc_gn_state *st, double *beta, double *alpha, int *stop)
{
    (void)stop;
    br_hook *h = hctx;
    const double n = (double)st->n, p = (double)st->p;
    if (st->epoch == 0) { /* trainbr's start */
        h->gam = p;
        *alpha = st->ssw == 0.0 ? 1.0 : p / (2.0 * st->ssw);
        *beta = beta_of(n, p, st->sse);
    } else if (st->accepted) {
        /* gamma_eff from the Gauss-Newton Hessian at the epoch's starting
         * weights (the eigenvalues the step was computed with), as trainbr. */
        double tr = 0.0;
        int rc = pc_gn_trace_inverse(st, *beta, *alpha, &tr);
        if (rc) return rc;
        h->gam = p - *alpha * tr;
        *alpha = st->ssw == 0.0 ? 1.0 : h->gam / (2.0 * st->ssw);
        *beta = beta_of(n, h->gam, st->sse);
    }
    pc_trainbr_record *rec = h->rec;
    if (rec) {
        size_t e = st->epoch;
        if (rec->sse) rec->sse[e] = st->sse;
        if (rec->ssw) rec->ssw[e] = st->ssw;
        if (rec->gamma_eff) rec->gamma_eff[e] = h->gam;
        if (rec->alpha) rec->alpha[e] = *alpha;
        if (rec->beta) rec->beta[e] = *beta;
    }
    return PC_OK;
}

int pc_trainbr_train(pc_lm_fn fn, void *ctx, size_t n, size_t p, double *w,
                     const pc_trainbr_param *par, pc_trainbr_workspace *ws,
                     pc_trainbr_record *rec)
{
    if (!fn || !w || !par || !ws || n == 0 || p == 0) return PC_EINVAL;
    /* No goal test (-1): trainbr stops on epochs, min_grad and mu_max. */
    pc_gn_param gp = {par->epochs, -1.0, par->mu0, par->mu_dec, par->mu_inc,
                      par->mu_max, par->mu_min, par->min_grad};
    br_hook h = {(double)p, rec};
    pc_gn_record gr = {0};
    if (rec) gr.mu = rec->mu;
    int rc = pc_gn_train(fn, ctx, n, p, w, &gp, 1.0, 0.0, hook, &h, ws->gn, &gr);
    if (rec) {
        rec->n_epochs = gr.n_epochs;
        rec->stop = gr.stop;
    }
    return rc;
}
