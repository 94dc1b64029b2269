/* pc_narx.c -- one-step, k-step and free-run prediction of eq. (5) over a
 * tapped delay line, and the free run's Jacobian by forward sensitivities
 * (see pc_narx.h). */
#include "pc_narx.h"
#include "pc_err.h"
#include <string.h>

/* ---- the two predictors ---- */

static double nn_eval(const pc_narx_predictor *p, const double *w, const double *x)
{
    return pc_nn_forward(p->model, w, x, NULL);
}

/* dy/dx_i = sum_j w2_j f'(a_j) W1[j][i]; the factor w2_j f'(a_j) is the
 * Jacobian entry of the hidden bias b1[j]. */
static double nn_grad(const pc_narx_predictor *p, const double *w, const double *x,
                      double *scratch, double *gw, double *gx)
{
    const pc_nn *net = p->model;
    const size_t ni = net->n_in, nh = net->n_hid;
    double y;
    if (!gw) { /* gx only: the hidden outputs are all that is needed */
        y = pc_nn_forward(net, w, x, scratch);
        if (gx) {
            const double half_l = 0.5 * net->lambda, *w2 = w + pc_nn_off_w2(net);
            memset(gx, 0, ni * sizeof *gx);
            for (size_t j = 0; j < nh; j++) {
                const double dj = w2[j] * half_l * (1.0 - scratch[j] * scratch[j]);
                const double *W = w + j * ni;
                for (size_t i = 0; i < ni; i++) gx[i] += dj * W[i];
            }
        }
        return y;
    }
    y = pc_nn_jacobian_row(net, w, x, scratch, gw);
    if (gx) {
        const double *jb1 = gw + pc_nn_off_b1(net);
        memset(gx, 0, ni * sizeof *gx);
        for (size_t j = 0; j < nh; j++) {
            const double dj = jb1[j], *W = w + j * ni;
            for (size_t i = 0; i < ni; i++) gx[i] += dj * W[i];
        }
    }
    return y;
}

int pc_narx_predictor_nn(pc_narx_predictor *p, const pc_nn *net)
{
    if (!p || !net) return PC_EINVAL;
    p->n_in = net->n_in;
    p->n_param = pc_nn_nparam(net);
    p->n_scratch = net->n_hid;
    p->eval = nn_eval;
    p->grad = nn_grad;
    p->model = net;
    return PC_OK;
}

static double arx_eval(const pc_narx_predictor *p, const double *w, const double *x)
{
    const size_t nc = p->n_in;
    double s = w[nc];
    for (size_t j = 0; j < nc; j++) s += w[j] * x[j];
    return s;
}

static double arx_grad(const pc_narx_predictor *p, const double *w, const double *x,
                       double *scratch, double *gw, double *gx)
{
    (void)scratch;
    const size_t nc = p->n_in;
    if (gw) {
        memcpy(gw, x, nc * sizeof *gw);
        gw[nc] = 1.0;
    }
    if (gx) memcpy(gx, w, nc * sizeof *gx);
    return arx_eval(p, w, x);
}

int pc_narx_predictor_arx(pc_narx_predictor *p, const pc_tdl *tdl)
{
    if (!p || !tdl) return PC_EINVAL;
    p->n_in = pc_tdl_ncols(tdl);
    p->n_param = p->n_in + 1;
    p->n_scratch = 0;
    p->eval = arx_eval;
    p->grad = arx_grad;
    p->model = NULL;
    return PC_OK;
}

/* ---- running them ---- */

static int check(const pc_narx_predictor *p, const double *w, const pc_tdl *tdl,
                 const double *u, const double *y, size_t n_series, size_t t0, size_t n,
                 const double *work, const double *out)
{
    if (!p || !w || !tdl || !u || !work || !out || n == 0) return PC_EINVAL;
    if (tdl->fb_last > 0 && !y) return PC_EINVAL;
    if (p->n_in != pc_tdl_ncols(tdl)) return PC_EINVAL;
    if (t0 < pc_tdl_maxdelay(tdl) || t0 > n_series || n > n_series - t0) return PC_ESHORT;
    return PC_OK;
}

size_t pc_narx_sim_worklen(const pc_narx_predictor *p, size_t horizon, size_t n)
{
    return p->n_in + (horizon > 1 && horizon < n ? horizon : 0);
}

int pc_narx_simulate(const pc_narx_predictor *p, const double *w, const pc_tdl *tdl,
                     const double *u, const double *y, size_t n_series, size_t t0,
                     size_t n, size_t horizon, double *work, double *out)
{
    int rc = check(p, w, tdl, u, y, n_series, t0, n, work, out);
    if (rc) return rc;
    double *row = work;
    if (horizon == 1) {
        for (size_t k = 0; k < n; k++) {
            pc_tdl_row(tdl, u, y, t0 + k, row);
            out[k] = p->eval(p, w, row);
        }
    } else if (horizon == PC_NARX_FREERUN || horizon >= n) {
        for (size_t k = 0; k < n; k++) {
            pc_tdl_row_fed(tdl, u, y, out, t0, t0 + k, row);
            out[k] = p->eval(p, w, row);
        }
    } else {
        /* Target t: the chain s = max(t0, t-K+1) .. t of own predictions. */
        double *chain = work + p->n_in;
        for (size_t k = 0; k < n; k++) {
            const size_t t = t0 + k, s = k + 1 >= horizon ? t + 1 - horizon : t0;
            for (size_t i = s; i <= t; i++) {
                pc_tdl_row_fed(tdl, u, y, chain, s, i, row);
                chain[i - s] = p->eval(p, w, row);
            }
            out[k] = chain[t - s];
        }
    }
    return PC_OK;
}

size_t pc_narx_jac_worklen(const pc_narx_predictor *p)
{
    return 2 * p->n_in + p->n_scratch;
}

int pc_narx_freerun_jacobian(const pc_narx_predictor *p, const double *w,
                             const pc_tdl *tdl, const double *u, const double *y,
                             size_t n_series, size_t t0, size_t n, double *work,
                             double *out, double *J)
{
    int rc = check(p, w, tdl, u, y, n_series, t0, n, work, out);
    if (rc) return rc;
    if (!J) return PC_EINVAL;
    const size_t P = p->n_param, Q = tdl->fb_last;
    const size_t nu = tdl->in_last - tdl->in_first + 1;
    double *row = work, *gx = work + p->n_in, *scratch = gx + p->n_in;
    for (size_t k = 0; k < n; k++) {
        double *Jk = J + k * P;
        pc_tdl_row_fed(tdl, u, y, out, t0, t0 + k, row);
        out[k] = p->grad(p, w, row, scratch, Jk, gx);
        /* The fed-back outputs yhat(t-q), q <= k, carry their own sensitivity. */
        const size_t qmax = k < Q ? k : Q;
        for (size_t q = 1; q <= qmax; q++) {
            const double c = gx[nu + q - 1];
            const double *Jq = J + (k - q) * P;
            if (c != 0.0)
                for (size_t j = 0; j < P; j++) Jk[j] += c * Jq[j];
        }
    }
    return PC_OK;
}

int pc_narx_freerun_lm_fn(void *ctx, const double *w, double *r, double *J)
{
    const pc_narx_freerun_ctx *c = ctx;
    if (!c || !c->pred || !c->tdl || !c->seg || !c->work || !c->out || !w || !r)
        return PC_EINVAL;
    const size_t P = c->pred->n_param;
    size_t off = 0;
    for (size_t s = 0; s < c->n_seg; s++) {
        const pc_narx_segment *g = &c->seg[s];
        int rc = J ? pc_narx_freerun_jacobian(c->pred, w, c->tdl, g->u, g->y, g->n_series,
                                              g->t0, g->n, c->work, c->out, J + off * P)
                   : pc_narx_simulate(c->pred, w, c->tdl, g->u, g->y, g->n_series, g->t0,
                                      g->n, PC_NARX_FREERUN, c->work, c->out);
        if (rc) return rc;
        for (size_t k = 0; k < g->n; k++) r[off + k] = c->out[k] - g->y[g->t0 + k];
        off += g->n;
    }
    return PC_OK;
}

/* ---- the network-only forms the experiments call ---- */

int pc_narx_predict(const pc_nn *net, const double *w, const pc_tdl *tdl,
                    const double *u, const double *y, size_t n_series, size_t t0,
                    size_t n, double *row, double *out)
{
    pc_narx_predictor p;
    if (pc_narx_predictor_nn(&p, net)) return PC_EINVAL;
    return pc_narx_simulate(&p, w, tdl, u, y, n_series, t0, n, 1, row, out);
}

int pc_narx_freerun(const pc_nn *net, const double *w, const pc_tdl *tdl,
                    const double *u, const double *y_init, size_t n_series,
                    size_t t0, size_t n, double *row, double *out)
{
    pc_narx_predictor p;
    if (pc_narx_predictor_nn(&p, net)) return PC_EINVAL;
    return pc_narx_simulate(&p, w, tdl, u, y_init, n_series, t0, n, PC_NARX_FREERUN, row, out);
}
