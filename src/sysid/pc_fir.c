/* pc_fir.c -- sufficient statistics of the FIR regression with a periodic
 * part (structured O(N (p + m)) sums and the dense reference) and the
 * least-squares FIR on them; see pc_fir.h. */
#include "pc_fir.h"
#include "pc_err.h"
#include "pc_harmonic.h"
#include "pc_lapack.h"
#include <cblas.h>
#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Samples between two exact evaluations of the rotating cosines and sines:
 * the rotation recurrence loses about one rounding per step, so the values
 * stay within ~1e-14 of cos/sin over a block. */
#define ROT_BLOCK 128

int pc_fir_stats_init(pc_fir_stats *st, size_t p)
{
    if (!st) return PC_EINVAL;
    memset(st, 0, sizeof *st);
    if (p == 0) return PC_EINVAL;
    if (p > (size_t)INT_MAX || p > SIZE_MAX / sizeof(double) / p) return PC_ENOMEM;
    st->A = calloc(p * p, sizeof *st->A);
    st->S = calloc(p * p, sizeof *st->S);
    st->b = calloc(p, sizeof *st->b);
    if (!st->A || !st->S || !st->b) {
        pc_fir_stats_free(st);
        return PC_ENOMEM;
    }
    st->p = p;
    return PC_OK;
}

void pc_fir_stats_free(pc_fir_stats *st)
{
    if (!st) return;
    free(st->A), free(st->S), free(st->b);
    memset(st, 0, sizeof *st);
}

int pc_fir_stats_add(pc_fir_stats *dst, const pc_fir_stats *src)
{
    if (!dst || !src || !dst->A || !src->A || dst->p != src->p) return PC_EINVAL;
    if (dst->n_rec && (dst->mode != src->mode || dst->m != src->m)) return PC_EINVAL;
    const size_t p = dst->p;
    for (size_t i = 0; i < p * p; i++) dst->A[i] += src->A[i], dst->S[i] += src->S[i];
    for (size_t i = 0; i < p; i++) dst->b[i] += src->b[i];
    dst->yy += src->yy, dst->syy += src->syy;
    dst->n += src->n, dst->n_eff += src->n_eff, dst->n_rec += src->n_rec;
    dst->m = src->m, dst->mode = src->mode;
    return PC_OK;
}

/* Angle 2 pi nu t reduced to one cycle, as pc_harmonic_eval forms it. */
static void cos_sin(double nu, size_t t, double *c, double *s)
{
    double cyc = fmod(nu * (double)t, 1.0);
    *c = cos(2 * M_PI * cyc);
    *s = sin(2 * M_PI * cyc);
}

/* sum_{t=a}^{b} exp(i 2 pi nu t) in closed form (a Dirichlet kernel):
 * exp(i pi nu (a + b)) sin(pi nu K) / sin(pi nu), K = b - a + 1, with nu
 * first reduced to [-1/2, 1/2) (t is an integer). */
static void geo_sum(double nu, size_t a, size_t b, double *re, double *im)
{
    const double K = (double)(b - a + 1);
    double r = nu - floor(nu + 0.5);
    double D = fabs(r) < 1e-15 ? K : sin(M_PI * r * K) / sin(M_PI * r);
    double cyc = fmod(r * 0.5 * ((double)a + (double)b), 1.0);
    *re = D * cos(2 * M_PI * cyc);
    *im = D * sin(2 * M_PI * cyc);
}

/* Z'Z of the constant and the cosines and sines of frequencies nu (cycles
 * per sample) over t = a .. b, in closed form from the product-to-sum
 * identities; G is m x m, column-major = row-major (symmetric). */
static void gram_periodic(const double *nu, size_t n_f, size_t a, size_t b, double *G)
{
    const size_t m = 1 + 2 * n_f;
    const double K = (double)(b - a + 1);
    double re, im, re2, im2;
    G[0] = K;
    for (size_t i = 0; i < n_f; i++) {
        geo_sum(nu[i], a, b, &re, &im);
        G[1 + 2 * i] = G[(1 + 2 * i) * m] = re;
        G[2 + 2 * i] = G[(2 + 2 * i) * m] = im;
        for (size_t j = 0; j <= i; j++) {
            double dre = K, dim = 0; /* the difference frequency; zero on the diagonal */
            if (j != i) geo_sum(nu[i] - nu[j], a, b, &dre, &dim);
            geo_sum(nu[i] + nu[j], a, b, &re2, &im2);
            const size_t ci = 1 + 2 * i, si = 2 + 2 * i, cj = 1 + 2 * j, sj = 2 + 2 * j;
            double cc = 0.5 * (dre + re2), ss = 0.5 * (dre - re2);
            /* cos(wi t) sin(wj t) = [sin((wi+wj) t) - sin((wi-wj) t)] / 2 */
            double cis = 0.5 * (im2 - dim), sic = 0.5 * (im2 + dim);
            G[ci + cj * m] = G[cj + ci * m] = cc;
            G[si + sj * m] = G[sj + si * m] = ss;
            G[ci + sj * m] = G[sj + ci * m] = cis;
            G[si + cj * m] = G[cj + si * m] = sic;
        }
    }
}

/* Common argument checks; sets *N, *m and the first sample used *s0. */
static int check_args(const double *u, const double *y, size_t n_series, size_t t0,
                      const double *f_hz, size_t n_f, double rate_hz, int mode,
                      const pc_fir_stats *st, size_t *N, size_t *m, size_t *s0)
{
    if (!u || !y || !st || !st->A || (n_f && !f_hz)) return PC_EINVAL;
    if (mode != PC_FIR_JOINT && mode != PC_FIR_SEQUENTIAL) return PC_EINVAL;
    if (n_f && !(isfinite(rate_hz) && rate_hz > 0)) return PC_EINVAL;
    for (size_t i = 0; i < n_f; i++)
        if (!isfinite(f_hz[i])) return PC_EINVAL;
    const size_t p = st->p;
    if (t0 + 1 < p || n_series <= t0) return PC_ESHORT;
    *N = n_series - t0;
    *m = pc_harmonic_nreg(n_f);
    if (*N <= *m) return PC_ESHORT;
    if (n_f > (size_t)INT_MAX / 2 || *N > (size_t)INT_MAX) return PC_ENOMEM;
    *s0 = t0 + 1 - p;
    for (size_t t = *s0; t < n_series; t++)
        if (!isfinite(u[t])) return PC_ENUMERIC;
    for (size_t t = t0; t < n_series; t++)
        if (!isfinite(y[t])) return PC_ENUMERIC;
    return PC_OK;
}

/* The Frisch-Waugh-Lovell step shared by both computations.  In: S = X'X,
 * V = Z'X (column-major m x p: the m entries of lag k at V + k m), G = Z'Z,
 * zy = Z'y, xy = X'y, syy = y'y.  Out: st->A, b, yy.  G and V are destroyed. */
static int fwl(pc_fir_stats *st, const double *S, double *V, double *G, const double *zy,
               const double *xy, double syy, size_t m, int mode)
{
    const size_t p = st->p;
    double *B = malloc(m * (p + 1) * sizeof *B);
    if (!B) return PC_ENOMEM;
    memcpy(B, V, m * p * sizeof *B);
    memcpy(B + m * p, zy, m * sizeof *B);
    /* Factor Z'Z and refuse it when a pivot has lost all but 1e-10 of its
     * diagonal: a regressor (nearly) in the span of the others, which the
     * rounding would otherwise pass as positive definite. */
    double *gd = malloc(m * sizeof *gd);
    if (!gd) {
        free(B);
        return PC_ENOMEM;
    }
    for (size_t j = 0; j < m; j++) gd[j] = G[j * m + j];
    int im = (int)m, nrhs = (int)(p + 1), info = 0;
    dpotrf_("L", &im, G, &im, &info, 1);
    for (size_t j = 0; j < m && info == 0; j++)
        if (!(G[j * m + j] * G[j * m + j] > 1e-10 * gd[j])) info = 1;
    free(gd);
    if (info == 0) dpotrs_("L", &im, &nrhs, G, &im, B, &im, &info, 1);
    if (info != 0) {
        free(B);
        return PC_ENUMERIC;
    }
    const double *theta = B + m * p;
    double yz = 0;
    for (size_t j = 0; j < m; j++) yz += theta[j] * zy[j];
    st->yy = syy - yz;
    for (size_t k = 0; k < p; k++) {
        double s = 0;
        for (size_t j = 0; j < m; j++) s += V[k * m + j] * theta[j];
        st->b[k] = xy[k] - s;
    }
    memcpy(st->S, S, p * p * sizeof *S);
    memcpy(st->A, S, p * p * sizeof *S);
    if (mode == PC_FIR_JOINT) {
        /* A = S - V' G^{-1} V, symmetrised (the two triangles of the product
         * differ in the last bit). */
        cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, (int)p, (int)p, (int)m, -1.0, V,
                    (int)m, B, (int)m, 1.0, st->A, (int)p);
        for (size_t i = 0; i < p; i++)
            for (size_t j = 0; j < i; j++) {
                double a = 0.5 * (st->A[i * p + j] + st->A[j * p + i]);
                st->A[i * p + j] = st->A[j * p + i] = a;
            }
    }
    free(B);
    if (!isfinite(st->yy)) return PC_ENUMERIC;
    return PC_OK;
}

int pc_fir_stats_compute(const double *u, const double *y, size_t n_series, size_t t0,
                         const double *f_hz, size_t n_f, double rate_hz, int mode,
                         pc_fir_stats *st)
{
    size_t N, m, s0;
    int rc = check_args(u, y, n_series, t0, f_hz, n_f, rate_hz, mode, st, &N, &m, &s0);
    if (rc) return rc;
    const size_t p = st->p, n = n_series, nu_len = n - s0;
    if (m > SIZE_MAX / sizeof(double) / (p + m)) return PC_ENOMEM;
    double *uc = malloc(nu_len * sizeof *uc), *yc = malloc(N * sizeof *yc);
    double *racc = calloc(p, sizeof *racc), *bacc = calloc(p, sizeof *bacc);
    double *S = malloc(p * p * sizeof *S), *V = malloc(m * p * sizeof *V);
    double *G = malloc(m * m * sizeof *G), *zy = calloc(m, sizeof *zy);
    double *fw = malloc((6 * n_f + 1) * sizeof *fw);
    rc = (!uc || !yc || !racc || !bacc || !S || !V || !G || !zy || !fw) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) {
        /* Centre: the FIR then needs no constant of its own, and the sums
         * below lose no digits to the input's or the force's mean. */
        double su = 0, sy = 0;
        for (size_t t = s0; t < n; t++) su += u[t];
        for (size_t t = t0; t < n; t++) sy += y[t];
        const double ubar = su / (double)nu_len, ybar = sy / (double)N;
        for (size_t t = s0; t < n; t++) uc[t - s0] = u[t] - ubar;
        for (size_t t = t0; t < n; t++) yc[t - t0] = y[t] - ybar;
#define UC(s) uc[(s) - s0]
        /* Lag products in one pass, vectorisable across the lags:
         * racc[e] = sum_t u_t u_{t-(p-1-e)}, bacc[e] = sum_t y_t u_{t-(p-1-e)}. */
        double syy = 0;
        for (size_t t = t0; t < n; t++) {
            const double ut = UC(t), yt = yc[t - t0];
            const double *base = &UC(t + 1 - p);
            for (size_t e = 0; e < p; e++) {
                racc[e] += ut * base[e];
                bacc[e] += yt * base[e];
            }
            syy += yt * yt;
        }
        /* X'X by diagonals: S[j][j+d] = sum_{s=t0-j}^{n-1-j} u_s u_{s-d},
         * each window one sample earlier than the last. */
        for (size_t d = 0; d < p; d++) {
            double w = racc[p - 1 - d];
            S[d] = S[d * p] = w;
            for (size_t j = 1; j + d < p; j++) {
                w += UC(t0 - j) * UC(t0 - j - d) - UC(n - j) * UC(n - j - d);
                S[j * p + j + d] = S[(j + d) * p + j] = w;
            }
        }
        /* Periodic sums: Z'y and, per frequency, sum cos(w s) u_s and
         * sum sin(w s) u_s over s = t0 .. n-1, by a rotation recurrence
         * across the frequencies, restarted from cos/sin every ROT_BLOCK. */
        double *nu = fw, *cw = fw + n_f, *sw = fw + 2 * n_f, *c = fw + 3 * n_f, *s = fw + 4 * n_f,
               *tmp = fw + 5 * n_f;
        double *acu = calloc(2 * n_f + 1, sizeof *acu); /* cos-u then sin-u sums */
        if (!acu) rc = PC_ENOMEM;
        if (rc == PC_OK) {
            for (size_t i = 0; i < n_f; i++) {
                nu[i] = f_hz[i] / rate_hz;
                cos_sin(nu[i], 1, &cw[i], &sw[i]);
            }
            double s_u = 0;
            for (size_t t = t0; t < n; t++) {
                if ((t - t0) % ROT_BLOCK == 0)
                    for (size_t i = 0; i < n_f; i++) cos_sin(nu[i], t, &c[i], &s[i]);
                const double yt = yc[t - t0], ut = UC(t);
                zy[0] += yt;
                s_u += ut;
                for (size_t i = 0; i < n_f; i++) {
                    zy[1 + 2 * i] += c[i] * yt;
                    zy[2 + 2 * i] += s[i] * yt;
                    acu[i] += c[i] * ut;
                    acu[n_f + i] += s[i] * ut;
                    tmp[i] = c[i] * cw[i] - s[i] * sw[i];
                    s[i] = s[i] * cw[i] + c[i] * sw[i];
                    c[i] = tmp[i];
                }
            }
            /* V = Z'X by lag: the windows slide one sample back per lag;
             * cos(w (s + k)) = cos(w s) cos(w k) - sin(w s) sin(w k). */
            double w0 = s_u;
            V[0] = w0;
            for (size_t k = 1; k < p; k++) {
                w0 += UC(t0 - k) - UC(n - k);
                V[k * m] = w0;
            }
            for (size_t i = 0; i < n_f; i++) {
                /* the angles at t0 - k and n - k step back by w, the angle
                 * at k forward, each restarted exactly every ROT_BLOCK lags */
                double wc = acu[i], ws = acu[n_f + i], ca = 0, sa = 0, cb = 0, sb = 0, ck = 1, sk = 0, t;
                for (size_t k = 0; k < p; k++) {
                    if (k % ROT_BLOCK == 0) {
                        cos_sin(nu[i], t0 - k, &ca, &sa);
                        cos_sin(nu[i], n - k, &cb, &sb);
                        cos_sin(nu[i], k, &ck, &sk);
                    }
                    if (k) {
                        wc += ca * UC(t0 - k) - cb * UC(n - k);
                        ws += sa * UC(t0 - k) - sb * UC(n - k);
                    }
                    V[k * m + 1 + 2 * i] = ck * wc - sk * ws;
                    V[k * m + 2 + 2 * i] = sk * wc + ck * ws;
                    t = ca * cw[i] + sa * sw[i], sa = sa * cw[i] - ca * sw[i], ca = t;
                    t = cb * cw[i] + sb * sw[i], sb = sb * cw[i] - cb * sw[i], cb = t;
                    t = ck * cw[i] - sk * sw[i], sk = sk * cw[i] + ck * sw[i], ck = t;
                }
            }
            gram_periodic(nu, n_f, t0, n - 1, G);
            double *xy = bacc; /* reversed: xy[k] = bacc[p-1-k] */
            for (size_t k = 0; k < p / 2; k++) {
                double tsw = xy[k];
                xy[k] = xy[p - 1 - k];
                xy[p - 1 - k] = tsw;
            }
            rc = fwl(st, S, V, G, zy, xy, syy, m, mode);
        }
        free(acu);
#undef UC
    }
    if (rc == PC_OK) {
        st->m = m, st->n = N, st->n_eff = N - m, st->n_rec = 1, st->mode = mode;
        st->syy = 0;
        for (size_t t = 0; t < N; t++) st->syy += yc[t] * yc[t];
    }
    free(uc), free(yc), free(racc), free(bacc), free(S), free(V), free(G), free(zy), free(fw);
    return rc;
}

int pc_fir_stats_dense(const double *u, const double *y, size_t n_series, size_t t0,
                       const double *f_hz, size_t n_f, double rate_hz, int mode,
                       pc_fir_stats *st)
{
    size_t N, m, s0;
    int rc = check_args(u, y, n_series, t0, f_hz, n_f, rate_hz, mode, st, &N, &m, &s0);
    if (rc) return rc;
    const size_t p = st->p, q = p + m + 1;
    if (q > (size_t)INT_MAX || N > SIZE_MAX / sizeof(double) / q || q > SIZE_MAX / sizeof(double) / q)
        return PC_ENOMEM;
    /* Rows [u_t .. u_{t-p+1}, z_t, y_t] of the centred data; one dsyrk gives
     * every block of the Gram matrix. */
    double *R = malloc(N * q * sizeof *R), *Gm = malloc(q * q * sizeof *Gm);
    double *S = malloc(p * p * sizeof *S), *V = malloc(m * p * sizeof *V);
    double *G = malloc(m * m * sizeof *G), *zy = malloc(m * sizeof *zy), *xy = malloc(p * sizeof *xy);
    rc = (!R || !Gm || !S || !V || !G || !zy || !xy) ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) {
        double su = 0, sy = 0;
        for (size_t t = s0; t < n_series; t++) su += u[t];
        for (size_t t = t0; t < n_series; t++) sy += y[t];
        const double ubar = su / (double)(n_series - s0), ybar = sy / (double)N;
        for (size_t t = t0; t < n_series; t++) {
            double *row = R + (t - t0) * q;
            for (size_t k = 0; k < p; k++) row[k] = u[t - k] - ubar;
            pc_harmonic_eval(f_hz, n_f, rate_hz, t, row + p);
            row[p + m] = y[t] - ybar;
        }
        cblas_dsyrk(CblasRowMajor, CblasUpper, CblasTrans, (int)q, (int)N, 1.0, R, (int)q, 0.0,
                    Gm, (int)q);
#define GM(i, j) ((i) <= (j) ? Gm[(i) * q + (j)] : Gm[(j) * q + (i)])
        for (size_t i = 0; i < p; i++) {
            for (size_t j = 0; j < p; j++) S[i * p + j] = GM(i, j);
            for (size_t j = 0; j < m; j++) V[i * m + j] = GM(i, p + j);
            xy[i] = GM(i, p + m);
        }
        for (size_t i = 0; i < m; i++) {
            for (size_t j = 0; j < m; j++) G[i + j * m] = GM(p + i, p + j);
            zy[i] = GM(p + i, p + m);
        }
        double syy = GM(p + m, p + m);
#undef GM
        rc = fwl(st, S, V, G, zy, xy, syy, m, mode);
        if (rc == PC_OK) {
            st->m = m, st->n = N, st->n_eff = N - m, st->n_rec = 1, st->mode = mode;
            st->syy = syy;
        }
    }
    free(R), free(Gm), free(S), free(V), free(G), free(zy), free(xy);
    return rc;
}

double pc_fir_rss(const pc_fir_stats *st, size_t q, const double *h)
{
    const size_t p = st->p;
    double r = st->yy;
    for (size_t i = 0; i < q; i++) {
        double ah = 0;
        for (size_t j = 0; j < q; j++) ah += st->A[i * p + j] * h[j];
        r += h[i] * (ah - 2 * st->b[i]);
    }
    return r;
}

int pc_fir_ls(const pc_fir_stats *st, size_t q, double *h, double *sigma2, double *W,
              double *sd)
{
    if (!st || !st->A || !h || q == 0 || q > st->p) return PC_EINVAL;
    if (st->n_eff <= q) return PC_ESHORT;
    const size_t p = st->p;
    double *L = malloc(q * q * sizeof *L);
    if (!L) return PC_ENOMEM;
    for (size_t i = 0; i < q; i++) {
        for (size_t j = 0; j < q; j++) L[i * q + j] = st->A[i * p + j];
        h[i] = st->b[i];
    }
    int iq = (int)q, one = 1, info = 0;
    dposv_("L", &iq, &one, L, &iq, h, &iq, &info, 1);
    if (info != 0) {
        free(L);
        return PC_ENUMERIC;
    }
    double rss = st->yy;
    for (size_t i = 0; i < q; i++) rss -= st->b[i] * h[i];
    if (rss < 0) rss = 0; /* rounding of a perfect fit */
    const double s2 = rss / (double)(st->n_eff - q);
    if (sigma2) *sigma2 = s2;
    if (W || sd) {
        /* A = L L' (column-major L), so cov = s2 L^{-T} L^{-1}: W = sqrt(s2)
         * L^{-T}, which is the column-major L^{-1} read row-major. */
        dtrtri_("L", "N", &iq, L, &iq, &info, 1, 1);
        if (info != 0) {
            free(L);
            return PC_ENUMERIC;
        }
        const double sg = sqrt(s2);
        for (size_t i = 0; i < q; i++) {
            double ss = 0;
            for (size_t j = 0; j < q; j++) {
                /* row i of W = column i of L^{-1}: entries j >= i */
                double w = j >= i ? sg * L[i * q + j] : 0.0;
                if (W) W[i * q + j] = w;
                ss += w * w;
            }
            if (sd) sd[i] = sqrt(ss);
        }
    }
    free(L);
    return PC_OK;
}
