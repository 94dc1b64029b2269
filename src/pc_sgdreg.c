/* pc_sgdreg.c -- per-sample regularised gradient descent, eqs. (6)-(12) of the
 * paper.  The update is written as w <- decay*w + step, with
 * decay = 1 - eta*2*gamma/N_w and step = eta*(1-gamma)*(data gradient), which is
 * eqs. (11)-(12) rearranged, so the hot loop is one multiply-add per weight,
 * and the next sample's forward pass is fused into the same sweep. */
#include "pc_sgdreg.h"
#include "pc_err.h"
#include <math.h>
#include <stdlib.h>

struct pc_sgdreg_workspace {
    size_t n_hid_max; /* capacity of hid */
    size_t n_max;     /* capacity of order */
    double *hid;      /* hidden outputs x_H of the current sample */
    size_t *order;    /* sample order of the current epoch */
};

void pc_sgdreg_param_default(pc_sgdreg_param *p)
{
    p->gamma = 0.1;
    p->eta = 0.01;
    p->epochs = 500;
    p->shuffle = 0;
}

pc_sgdreg_workspace *pc_sgdreg_workspace_alloc(size_t n_hid, size_t n)
{
    if (n_hid == 0 || n == 0) return NULL;
    pc_sgdreg_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) return NULL;
    ws->hid = malloc(n_hid * sizeof *ws->hid);
    ws->order = malloc(n * sizeof *ws->order);
    if (!ws->hid || !ws->order) {
        pc_sgdreg_workspace_free(ws);
        return NULL;
    }
    ws->n_hid_max = n_hid;
    ws->n_max = n;
    return ws;
}

void pc_sgdreg_workspace_free(pc_sgdreg_workspace *ws)
{
    if (!ws) return;
    free(ws->hid);
    free(ws->order);
    free(ws);
}

/* The activation of eq. (5) exactly as the paper writes it (the same
 * expression as pc_nn.c, so results agree bit for bit); one exp per node. */
static inline double act(double lambda, double a)
{
    return 2.0 / (1.0 + exp(-lambda * a)) - 1.0;
}

/* Hidden outputs hid[] and output of row x: the same four-accumulator dot
 * product and summation order as pc_nn_forward, hence identical numbers. */
static double forward(size_t ni, size_t nh, double lambda, const double *restrict w,
                      const double *restrict x, double *restrict hid)
{
    const double *b1 = w + nh * ni, *w2 = b1 + nh;
    for (size_t j = 0; j < nh; j++) {
        const double *row = w + j * ni;
        double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
        size_t i = 0;
        for (; i + 4 <= ni; i += 4) {
            s0 += row[i] * x[i];
            s1 += row[i + 1] * x[i + 1];
            s2 += row[i + 2] * x[i + 2];
            s3 += row[i + 3] * x[i + 3];
        }
        for (; i < ni; i++) s0 += row[i] * x[i];
        hid[j] = act(lambda, ((s0 + s1) + (s2 + s3)) + b1[j]);
    }
    double y = w2[nh];
    for (size_t j = 0; j < nh; j++) y += w2[j] * hid[j];
    return y;
}

/* One sample of eqs. (9)-(12) for row x with target d, given its forward pass
 * (output y, hidden outputs in hid).  If xn is not NULL the forward pass of the
 * next row xn through the *updated* weights is fused into the same sweep over
 * the weights (each weight is loaded and stored once per sample): hid then holds
 * its hidden outputs and the return value is its output, with the arithmetic of
 * forward() above, so fusing changes no digit. */
static inline double update(size_t ni, size_t nh, double lambda, double *restrict w,
                            const double *restrict x, double d, double y,
                            double *restrict hid, const double *restrict xn,
                            double c_data, double decay)
{
    double *restrict b1 = w + nh * ni, *restrict w2 = b1 + nh;
    const double half_l = 0.5 * lambda;
    const double c = c_data * (d - y); /* eta (1-gamma) (d - y) */
    for (size_t j = 0; j < nh; j++) {
        const double h = hid[j];
        const double g = c * half_l * w2[j] * (1.0 - h * h); /* uses the old w_jk */
        double *restrict row = w + j * ni;
        b1[j] += g;
        w2[j] = decay * w2[j] + c * h;
        if (!xn) {
            for (size_t i = 0; i < ni; i++) row[i] = decay * row[i] + g * x[i];
            continue;
        }
        double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
        size_t i = 0;
        for (; i + 4 <= ni; i += 4) {
            const double r0 = decay * row[i] + g * x[i];
            const double r1 = decay * row[i + 1] + g * x[i + 1];
            const double r2 = decay * row[i + 2] + g * x[i + 2];
            const double r3 = decay * row[i + 3] + g * x[i + 3];
            row[i] = r0;
            row[i + 1] = r1;
            row[i + 2] = r2;
            row[i + 3] = r3;
            s0 += r0 * xn[i];
            s1 += r1 * xn[i + 1];
            s2 += r2 * xn[i + 2];
            s3 += r3 * xn[i + 3];
        }
        for (; i < ni; i++) {
            row[i] = decay * row[i] + g * x[i];
            s0 += row[i] * xn[i];
        }
        hid[j] = act(lambda, ((s0 + s1) + (s2 + s3)) + b1[j]);
    }
    w2[nh] += c;
    if (!xn) return 0.0;
    double yn = w2[nh];
    for (size_t j = 0; j < nh; j++) yn += w2[j] * hid[j];
    return yn;
}

/* The training loop is compiled twice, for AVX2 and for baseline x86-64, and
 * the variant is picked when the library loads (the Makefile builds this file
 * at -O3, whose vectoriser handles the loops below).  Neither variant contracts
 * to FMA (-ffp-contract=off) or reassociates: the vector code performs the same
 * roundings in the same order as the scalar code, so the choice changes the
 * speed, never a digit (tests/test_nn.c pins the trained weights). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__gnu_linux__)
__attribute__((target_clones("avx2", "default")))
#endif
int pc_sgdreg_train(const pc_nn *net, double *w, const double *X, const double *d,
                    size_t n, const pc_sgdreg_param *p, pc_rng *rng,
                    pc_sgdreg_workspace *ws, double *rmse_epoch)
{
    if (!net || !w || !X || !d || !p || !ws || n == 0) return PC_EINVAL;
    if (!(p->gamma >= 0.0 && p->gamma <= 1.0)) return PC_EINVAL;
    if (!isfinite(p->eta) || !(p->eta > 0.0)) return PC_EINVAL;
    if (p->shuffle && !rng) return PC_EINVAL;
    if (ws->n_hid_max < net->n_hid || ws->n_max < n) return PC_EINVAL;
    const size_t ni = net->n_in, nh = net->n_hid;
    const double lambda = net->lambda;
    const double n_w = (double)pc_nn_nweight(net);
    const double decay = 1.0 - p->eta * 2.0 * p->gamma / n_w;
    const double c_data = p->eta * (1.0 - p->gamma);
    size_t *order = ws->order;
    for (size_t k = 0; k < n; k++) order[k] = k;
    for (size_t ep = 0; ep < p->epochs; ep++) {
        if (p->shuffle) { /* Fisher-Yates from the caller's stream */
            for (size_t k = n - 1; k > 0; k--) {
                size_t m = (size_t)(pc_rng_uniform(rng) * (double)(k + 1));
                size_t tmp = order[k];
                order[k] = order[m];
                order[m] = tmp;
            }
        }
        double y = forward(ni, nh, lambda, w, X + order[0] * ni, ws->hid);
        for (size_t k = 0; k < n; k++) {
            const size_t s = order[k];
            const double *xn = k + 1 < n ? X + order[k + 1] * ni : NULL;
            y = update(ni, nh, lambda, w, X + s * ni, d[s], y, ws->hid, xn, c_data, decay);
        }
        if (rmse_epoch) {
            double s2 = 0.0;
            for (size_t k = 0; k < n; k++) {
                double e = d[k] - pc_nn_forward(net, w, X + k * ni, NULL);
                s2 += e * e;
            }
            rmse_epoch[ep] = sqrt(s2 / (double)n);
            if (!isfinite(rmse_epoch[ep])) return PC_ENUMERIC;
        }
    }
    const size_t P = pc_nn_nparam(net);
    for (size_t q = 0; q < P; q++)
        if (!isfinite(w[q])) return PC_ENUMERIC;
    return PC_OK;
}
