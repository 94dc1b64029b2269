/* pc_nn.c -- the feed-forward network of pc_nn.h: hidden layer with the
 * activation of eq. (5), linear output, back-propagation (the chain rule behind
 * eqs. 9-10) and MATLAB-style initialisation. */
#include "pc_nn.h"
#include "pc_act.h"
#include "pc_err.h"
#include <math.h>
#include <stdint.h>

int pc_nn_shape(pc_nn *net, size_t n_in, size_t n_hid, double lambda)
{
    if (!net || n_in == 0 || n_hid == 0 || !isfinite(lambda) || !(lambda > 0.0))
        return PC_EINVAL;
    /* P = n_hid (n_in + 2) + 1 parameters must be countable and addressable. */
    if (n_in > SIZE_MAX / sizeof(double) / n_hid - 3) return PC_EINVAL;
    net->n_in = n_in;
    net->n_hid = n_hid;
    net->lambda = lambda;
    return PC_OK;
}

size_t pc_nn_nparam(const pc_nn *net) { return net->n_hid * net->n_in + 2 * net->n_hid + 1; }
size_t pc_nn_nweight(const pc_nn *net) { return net->n_hid * net->n_in + net->n_hid; }
size_t pc_nn_off_b1(const pc_nn *net) { return net->n_hid * net->n_in; }
size_t pc_nn_off_w2(const pc_nn *net) { return net->n_hid * net->n_in + net->n_hid; }
size_t pc_nn_off_b2(const pc_nn *net) { return net->n_hid * net->n_in + 2 * net->n_hid; }

/* Eq. (5) in its accurate expm1 form, shared with pc_elman and pc_sgdreg
 * (pc_act.h), so every module gets the same bits for the same net input. */
static inline double act(double lambda, double x)
{
    return pc_act_eval(lambda, x);
}

double pc_nn_act(double lambda, double x) { return act(lambda, x); }

/* Dot product with four independent partial sums: breaks the add-latency chain
 * so the loop runs at throughput without -ffast-math; the summation order is
 * fixed, so results stay bit-reproducible. */
static double dot4(const double *a, const double *b, size_t n)
{
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        s0 += a[i] * b[i];
        s1 += a[i + 1] * b[i + 1];
        s2 += a[i + 2] * b[i + 2];
        s3 += a[i + 3] * b[i + 3];
    }
    for (; i < n; i++) s0 += a[i] * b[i];
    return (s0 + s1) + (s2 + s3);
}

double pc_nn_forward(const pc_nn *net, const double *w, const double *x, double *hid)
{
    const size_t ni = net->n_in, nh = net->n_hid;
    const double lambda = net->lambda;
    const double *b1 = w + nh * ni, *w2 = b1 + nh;
    double y = w2[nh];
    for (size_t j = 0; j < nh; j++) {
        double h = act(lambda, dot4(w + j * ni, x, ni) + b1[j]);
        if (hid) hid[j] = h;
        y += w2[j] * h;
    }
    return y;
}

int pc_nn_forward_rows(const pc_nn *net, const double *w, const double *X, size_t n,
                       double *y)
{
    if (!net || !w || !y || (n > 0 && !X)) return PC_EINVAL;
    for (size_t k = 0; k < n; k++) y[k] = pc_nn_forward(net, w, X + k * net->n_in, NULL);
    return PC_OK;
}

double pc_nn_jacobian_row(const pc_nn *net, const double *w, const double *x,
                          double *hid, double *jrow)
{
    const size_t ni = net->n_in, nh = net->n_hid;
    const double half_l = 0.5 * net->lambda;
    const double *w2 = w + nh * ni + nh;
    double y = pc_nn_forward(net, w, x, hid);
    double *jW1 = jrow, *jb1 = jrow + nh * ni, *jw2 = jb1 + nh;
    for (size_t j = 0; j < nh; j++) {
        /* f'(a) = (lambda/2) (1 - f(a)^2) */
        double dj = w2[j] * half_l * (1.0 - hid[j] * hid[j]);
        double *row = jW1 + j * ni;
        for (size_t i = 0; i < ni; i++) row[i] = dj * x[i];
        jb1[j] = dj;
        jw2[j] = hid[j];
    }
    jw2[nh] = 1.0;
    return y;
}

int pc_nn_residual_jacobian(const pc_nn *net, const double *w, const double *X,
                            const double *d, size_t n, double *hid, double *r,
                            double *J)
{
    if (!net || !w || !X || !d || !hid || !r || n == 0) return PC_EINVAL;
    const size_t P = pc_nn_nparam(net);
    for (size_t k = 0; k < n; k++) {
        const double *x = X + k * net->n_in;
        double y = J ? pc_nn_jacobian_row(net, w, x, hid, J + k * P)
                     : pc_nn_forward(net, w, x, NULL);
        r[k] = y - d[k];
    }
    return PC_OK;
}

int pc_nn_grad(const pc_nn *net, const double *w, const double *X, const double *d,
               size_t n, double *hid, double *grad, double *sse_half)
{
    if (!net || !w || !X || !d || !hid || !grad || n == 0) return PC_EINVAL;
    const size_t ni = net->n_in, nh = net->n_hid, P = pc_nn_nparam(net);
    const double half_l = 0.5 * net->lambda;
    const double *w2 = w + nh * ni + nh;
    double *gW1 = grad, *gb1 = grad + nh * ni, *gw2 = gb1 + nh;
    double e_half = 0.0;
    for (size_t p = 0; p < P; p++) grad[p] = 0.0;
    for (size_t k = 0; k < n; k++) {
        const double *x = X + k * ni;
        double e = pc_nn_forward(net, w, x, hid) - d[k]; /* dE/dy = y - d */
        e_half += 0.5 * e * e;
        for (size_t j = 0; j < nh; j++) {
            double dj = e * w2[j] * half_l * (1.0 - hid[j] * hid[j]);
            double *g = gW1 + j * ni;
            for (size_t i = 0; i < ni; i++) g[i] += dj * x[i];
            gb1[j] += dj;
            gw2[j] += e * hid[j];
        }
        gw2[nh] += e;
    }
    if (sse_half) *sse_half = e_half;
    return PC_OK;
}

int pc_nn_init_uniform(const pc_nn *net, double *w, double a, pc_rng *rng)
{
    if (!net || !w || !rng || !isfinite(a) || a < 0.0) return PC_EINVAL;
    const size_t P = pc_nn_nparam(net);
    for (size_t p = 0; p < P; p++) w[p] = pc_rng_uniform_range(rng, -a, a);
    return PC_OK;
}

int pc_nn_init_nw_layer(size_t n_hid, size_t n_in, double lambda, const double *in_lo,
                        const double *in_hi, size_t stride, double *W, size_t ldw,
                        double *b, pc_rng *rng)
{
    if (!in_lo || !in_hi || !W || !b || !rng || n_hid == 0 || n_in == 0 || ldw < n_in ||
        !isfinite(lambda) || !(lambda > 0.0))
        return PC_EINVAL;
    size_t n_act = 0; /* inputs with a non-empty range */
    for (size_t i = 0; i < n_in; i++) {
        double lo = in_lo[i * stride], hi = in_hi[i * stride];
        if (!isfinite(lo) || !isfinite(hi) || lo > hi) return PC_EINVAL;
        if (lo < hi) n_act++;
    }
    if (n_act == 0) { /* nothing informative: zero weights and biases */
        for (size_t j = 0; j < n_hid; j++) {
            for (size_t i = 0; i < n_in; i++) W[j * ldw + i] = 0.0;
            b[j] = 0.0;
        }
        return PC_OK;
    }
    const double mag = 0.7 * pow((double)n_hid, 1.0 / (double)n_act);
    /* Active net-input range of f: tanh(lambda a/2) is active for |a| <= 4/lambda
     * (MATLAB's tansig active range [-2, 2] at lambda = 2). */
    const double act_half = 4.0 / lambda;
    for (size_t j = 0; j < n_hid; j++) {
        double *row = W + j * ldw, nrm = 0.0;
        for (size_t i = 0; i < n_in; i++) {
            if (in_lo[i * stride] < in_hi[i * stride]) {
                row[i] = pc_rng_uniform_range(rng, -1.0, 1.0);
                nrm += row[i] * row[i];
            } else {
                row[i] = 0.0;
            }
        }
        nrm = sqrt(nrm);
        if (nrm == 0.0) nrm = 1.0; /* probability ~0: keep the zero row */
        double first = 0.0;        /* sign source: the first active weight */
        for (size_t i = 0; i < n_in; i++) {
            row[i] *= mag / nrm;
            if (first == 0.0) first = row[i];
        }
        double bj = 0.0;
        if (n_hid > 1) {
            double lin = -1.0 + 2.0 * (double)j / (double)(n_hid - 1);
            bj = mag * lin * (first > 0.0 ? 1.0 : (first < 0.0 ? -1.0 : 0.0));
        }
        /* [-1,1] net input to the active range, then inputs [lo,hi] -> [-1,1]:
         * x' = sx x + sy, so b' = W sy + b and W' = W sx, as initnw composes them. */
        double s = 0.0;
        for (size_t i = 0; i < n_in; i++) {
            double lo = in_lo[i * stride], hi = in_hi[i * stride];
            if (!(lo < hi)) continue;
            double sx = 2.0 / (hi - lo), sy = 1.0 - hi * sx;
            row[i] *= act_half;
            s += row[i] * sy;
            row[i] *= sx;
        }
        b[j] = act_half * bj + s;
    }
    return PC_OK;
}

int pc_nn_init_nw(const pc_nn *net, double *w, double in_lo, double in_hi,
                  pc_rng *rng)
{
    if (!net || !w || !rng || !isfinite(in_lo) || !isfinite(in_hi) || !(in_lo < in_hi))
        return PC_EINVAL;
    const size_t ni = net->n_in, nh = net->n_hid;
    double *W1 = w, *b1 = w + nh * ni, *w2 = b1 + nh;
    int rc = pc_nn_init_nw_layer(nh, ni, net->lambda, &in_lo, &in_hi, 0, W1, ni, b1, rng);
    if (rc) return rc;
    for (size_t j = 0; j <= nh; j++) w2[j] = pc_rng_uniform_range(rng, -1.0, 1.0);
    return PC_OK;
}

int pc_nn_lm_fn(void *ctx, const double *w, double *r, double *J)
{
    const pc_nn_lm_ctx *c = ctx;
    if (!c) return PC_EINVAL;
    return pc_nn_residual_jacobian(c->net, w, c->X, c->d, c->n, c->hid, r, J);
}
