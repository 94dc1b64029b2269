/* pc_elman.c -- Elman network forward pass and its two Jacobians (the paper's
 * section 4.2 baseline): the static one of MATLAB's staticderiv, and the exact
 * one by real-time recurrent learning (forward sensitivities), with
 * W_ctx S(t-1) done by cblas_dgemm. */
#include "pc_elman.h"
#include "pc_act.h"
#include "pc_err.h"
#include "pc_lapack.h"

#define PC_ELMAN_PI 3.14159265358979323846
#include "pc_nn.h"
#include "pc_size.h"
#include <cblas.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* n_hid small enough that the n_hid^2 + 2 n_hid sensitivity columns (a BLAS
 * leading dimension) and the n_hid^2 + 3 n_hid + 1 parameters fit in an int:
 * n (n + 3) + 1 <= INT_MAX. */
static int hid_fits(size_t nh) { return nh > 0 && nh <= (size_t)(INT_MAX - 1) / (nh + 3); }

struct pc_elman_workspace {
    size_t n_hid, n; /* capacities */
    double *H;       /* (n+1) x n_hid hidden states, row 0 = h0 */
    double *S0, *S1; /* n_hid x n_ph sensitivities dh/dw_hidden (previous, current) */
};

int pc_elman_shape(pc_elman *net, size_t n_hid, double lambda)
{
    if (!net || n_hid == 0 || !isfinite(lambda) || !(lambda > 0.0)) return PC_EINVAL;
    net->n_hid = n_hid;
    net->lambda = lambda;
    return PC_OK;
}

size_t pc_elman_nparam(const pc_elman *net)
{
    return net->n_hid * net->n_hid + 3 * net->n_hid + 1;
}

pc_elman_workspace *pc_elman_workspace_alloc(size_t n_hid, size_t n)
{
    if (n_hid == 0 || n == 0 || !hid_fits(n_hid) || n == SIZE_MAX) return NULL;
    const size_t nph = n_hid * n_hid + 2 * n_hid;
    const size_t bH = pc_size_prod(n + 1, n_hid, sizeof(double)), bS = pc_size_prod(n_hid, nph, sizeof(double));
    if (!bH || !bS) return NULL;
    pc_elman_workspace *ws = calloc(1, sizeof *ws);
    if (!ws) return NULL;
    ws->n_hid = n_hid;
    ws->n = n;
    ws->H = malloc(bH);
    ws->S0 = malloc(bS);
    ws->S1 = malloc(bS);
    if (!ws->H || !ws->S0 || !ws->S1) {
        pc_elman_workspace_free(ws);
        return NULL;
    }
    return ws;
}

void pc_elman_workspace_free(pc_elman_workspace *ws)
{
    if (!ws) return;
    free(ws->H);
    free(ws->S0);
    free(ws->S1);
    free(ws);
}

double pc_elman_step(const pc_elman *net, const double *w, double u,
                     const double *h_prev, double *h)
{
    const size_t nh = net->n_hid;
    const double *w_in = w, *Wc = w + nh, *b = Wc + nh * nh, *w_out = b + nh;
    double y = w_out[nh];
    for (size_t j = 0; j < nh; j++) {
        const double *row = Wc + j * nh;
        double a = w_in[j] * u + b[j];
        for (size_t l = 0; l < nh; l++) a += row[l] * h_prev[l];
        h[j] = pc_act_eval(net->lambda, a); /* eq. (5), the pc_nn_act of pc_act.h */
        y += w_out[j] * h[j];
    }
    return y;
}

static int fill_states(const pc_elman *net, const double *w, const double *u, size_t n,
                       const double *h0, pc_elman_workspace *ws, double *y)
{
    const size_t nh = net->n_hid;
    double *H = ws->H;
    if (h0) memcpy(H, h0, nh * sizeof *H);
    else memset(H, 0, nh * sizeof *H);
    for (size_t t = 0; t < n; t++) y[t] = pc_elman_step(net, w, u[t], H + t * nh, H + (t + 1) * nh);
    return PC_OK;
}

int pc_elman_forward(const pc_elman *net, const double *w, const double *u, size_t n,
                     const double *h0, pc_elman_workspace *ws, double *y,
                     double *h_last)
{
    if (!net || !w || !u || !ws || !y || n == 0) return PC_EINVAL;
    if (ws->n < n || ws->n_hid < net->n_hid) return PC_EINVAL;
    fill_states(net, w, u, n, h0, ws, y);
    if (h_last) memmove(h_last, ws->H + n * net->n_hid, net->n_hid * sizeof *h_last);
    return PC_OK;
}

int pc_elman_residual_jacobian(const pc_elman *net, const double *w, const double *u,
                               const double *d, size_t n, const double *h0, int mode,
                               pc_elman_workspace *ws, double *r, double *J)
{
    if (!net || !w || !u || !d || !ws || !r || n == 0) return PC_EINVAL;
    if (ws->n < n || ws->n_hid < net->n_hid) return PC_EINVAL;
    if (mode != PC_ELMAN_JAC_STATIC && mode != PC_ELMAN_JAC_EXACT) return PC_EINVAL;
    const size_t nh = net->n_hid, nph = nh * nh + 2 * nh, P = nph + nh + 1;
    const size_t o_ctx = nh, o_b = nh + nh * nh;
    const double half_l = 0.5 * net->lambda;
    const double *Wc = w + nh, *w_out = w + nph;
    fill_states(net, w, u, n, h0, ws, r);
    for (size_t t = 0; t < n; t++) r[t] -= d[t];
    if (!J) return PC_OK;
    const double *H = ws->H;
    double *Sp = ws->S0, *Sc = ws->S1;
    for (size_t t = 0; t < n; t++) {
        const double *hp = H + t * nh, *h = H + (t + 1) * nh;
        double *Jr = J + t * P;
        if (mode == PC_ELMAN_JAC_STATIC) {
            for (size_t j = 0; j < nh; j++) {
                double dj = w_out[j] * half_l * (1.0 - h[j] * h[j]);
                Jr[j] = dj * u[t];
                double *jc = Jr + o_ctx + j * nh;
                for (size_t l = 0; l < nh; l++) jc[l] = dj * hp[l];
                Jr[o_b + j] = dj;
            }
        } else {
            /* Sc = W_ctx Sp (zero at t = 0: h0 is a constant) */
            if (t == 0) memset(Sc, 0, nh * nph * sizeof *Sc);
            else cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)nh, (int)nph,
                             (int)nh, 1.0, Wc, (int)nh, Sp, (int)nph, 0.0, Sc, (int)nph);
            for (size_t j = 0; j < nh; j++) {
                double *row = Sc + j * nph;
                row[j] += u[t];                       /* d pre_j / d w_in[j] */
                for (size_t l = 0; l < nh; l++) row[o_ctx + j * nh + l] += hp[l];
                row[o_b + j] += 1.0;                  /* d pre_j / d b[j] */
                const double dj = half_l * (1.0 - h[j] * h[j]);
                for (size_t p = 0; p < nph; p++) row[p] *= dj;
            }
            /* dy/dw_hidden = w_out' S(t) */
            cblas_dgemv(CblasRowMajor, CblasTrans, (int)nh, (int)nph, 1.0, Sc, (int)nph,
                        w_out, 1, 0.0, Jr, 1);
            double *tmp = Sp; Sp = Sc; Sc = tmp;
        }
        for (size_t j = 0; j < nh; j++) Jr[nph + j] = h[j];
        Jr[nph + nh] = 1.0;
    }
    return PC_OK;
}

int pc_elman_init_uniform(const pc_elman *net, double *w, double a, pc_rng *rng)
{
    if (!net || !w || !rng || !isfinite(a) || a < 0.0) return PC_EINVAL;
    const size_t P = pc_elman_nparam(net);
    for (size_t p = 0; p < P; p++) w[p] = pc_rng_uniform_range(rng, -a, a);
    return PC_OK;
}

int pc_elman_init_nw(const pc_elman *net, double *w, double u_lo, double u_hi,
                     pc_rng *rng)
{
    if (!net || !w || !rng || !isfinite(u_lo) || !isfinite(u_hi) || !(u_lo < u_hi))
        return PC_EINVAL;
    if (!hid_fits(net->n_hid)) return PC_ENOMEM;
    const size_t nh = net->n_hid, ni = nh + 1, nph = nh * nh + 2 * nh;
    double *lo = malloc(ni * sizeof *lo), *hi = malloc(ni * sizeof *hi);
    double *W = malloc(nh * ni * sizeof *W); /* < n_hid^2 + 3 n_hid + 1 doubles */
    if (!lo || !hi || !W) { free(lo); free(hi); free(W); return PC_ENOMEM; }
    lo[0] = u_lo;
    hi[0] = u_hi;
    for (size_t l = 1; l < ni; l++) { lo[l] = -1.0; hi[l] = 1.0; }
    /* W row j = (w_in[j], W_ctx[j][0..h-1]) */
    int rc = pc_nn_init_nw_layer(nh, ni, net->lambda, lo, hi, 1, W, ni, w + nh + nh * nh, rng);
    if (rc == PC_OK) {
        for (size_t j = 0; j < nh; j++) {
            w[j] = W[j * ni];
            memcpy(w + nh + j * nh, W + j * ni + 1, nh * sizeof *w);
        }
        for (size_t j = 0; j <= nh; j++) w[nph + j] = pc_rng_uniform_range(rng, -1.0, 1.0);
    }
    free(lo); free(hi); free(W);
    return rc;
}

/* w_in and b uniform on [-in_scale, in_scale) (the spectral start), and w_out
 * and b_out on [-out_scale, out_scale) (both structured starts). */
static void draw_in(const pc_elman *net, double *w, double in_scale, pc_rng *rng)
{
    const size_t nh = net->n_hid;
    for (size_t j = 0; j < nh; j++) w[j] = pc_rng_uniform_range(rng, -in_scale, in_scale);
    double *b = w + nh + nh * nh;
    for (size_t j = 0; j < nh; j++) b[j] = pc_rng_uniform_range(rng, -in_scale, in_scale);
}

static void draw_out(const pc_elman *net, double *w, double out_scale, pc_rng *rng)
{
    const size_t nh = net->n_hid, nph = nh * nh + 2 * nh;
    for (size_t j = 0; j <= nh; j++) w[nph + j] = pc_rng_uniform_range(rng, -out_scale, out_scale);
}

static int scales_ok(double in_scale, double out_scale)
{
    return isfinite(in_scale) && in_scale >= 0.0 && isfinite(out_scale) && out_scale >= 0.0;
}

int pc_elman_init_oscillator(const pc_elman *net, double *w, double period, double gain,
                             double bias_scale, double out_scale, pc_rng *rng)
{
    if (!net || !w || !rng || !isfinite(period) || !(period > 2.0) || !isfinite(gain) ||
        !(gain > 0.0) || !scales_ok(bias_scale, out_scale))
        return PC_EINVAL;
    const size_t nh = net->n_hid;
    double *Wc = w + nh, *b = Wc + nh * nh;
    for (size_t j = 0; j < nh; j++) w[j] = 0.0;
    for (size_t j = 0; j < nh; j++) b[j] = pc_rng_uniform_range(rng, -bias_scale, bias_scale);
    memset(Wc, 0, nh * nh * sizeof *Wc);
    for (size_t k = 0; 2 * k + 1 < nh; k++) {
        const double th = 2.0 * PC_ELMAN_PI * (double)(k + 1) / period;
        const double c = gain * cos(th), s = gain * sin(th);
        const size_t a = 2 * k, b = 2 * k + 1;
        Wc[a * nh + a] = c;
        Wc[a * nh + b] = -s;
        Wc[b * nh + a] = s;
        Wc[b * nh + b] = c;
    }
    draw_out(net, w, out_scale, rng);
    return PC_OK;
}

int pc_elman_init_spectral(const pc_elman *net, double *w, double radius, double in_scale,
                           double out_scale, pc_rng *rng)
{
    if (!net || !w || !rng || !isfinite(radius) || !(radius > 0.0) ||
        !scales_ok(in_scale, out_scale))
        return PC_EINVAL;
    const size_t nh = net->n_hid;
    /* The scratch first, so that an allocation failure changes neither w nor
     * the generator. */
    const int n = (int)nh;
    int lwork = 4 * n, info = 0, one = 1;
    double *A = malloc(nh * nh * sizeof *A), *wr = malloc(nh * sizeof *wr),
           *wi = malloc(nh * sizeof *wi), *work = malloc((size_t)lwork * sizeof *work);
    if (!A || !wr || !wi || !work) {
        free(A), free(wr), free(wi), free(work);
        return PC_ENOMEM;
    }
    double *Wc = w + nh;
    draw_in(net, w, in_scale, rng);
    for (size_t i = 0; i < nh * nh; i++) Wc[i] = pc_rng_uniform_range(rng, -1.0, 1.0);
    draw_out(net, w, out_scale, rng);
    /* Spectral radius of W_ctx (the transpose has the same eigenvalues, so the
     * row-major copy can go to LAPACK as it is). */
    memcpy(A, Wc, nh * nh * sizeof *A);
    double dummy = 0.0;
    dgeev_("N", "N", &n, A, &n, wr, wi, &dummy, &one, &dummy, &one, work, &lwork, &info, 1, 1);
    double rho = 0.0;
    for (size_t i = 0; info == 0 && i < nh; i++) rho = fmax(rho, hypot(wr[i], wi[i]));
    int rc = PC_OK;
    if (info != 0 || !(rho > 0.0) || !isfinite(rho)) rc = PC_ENUMERIC;
    else
        for (size_t i = 0; i < nh * nh; i++) Wc[i] *= radius / rho;
    free(A), free(wr), free(wi), free(work);
    return rc;
}

int pc_elman_lm_fn(void *ctx, const double *w, double *r, double *J)
{
    const pc_elman_lm_ctx *c = ctx;
    if (!c) return PC_EINVAL;
    return pc_elman_residual_jacobian(c->net, w, c->u, c->d, c->n, c->h0, c->mode, c->ws, r, J);
}
