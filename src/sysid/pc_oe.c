/* pc_oe.c -- output-error model B(q)/F(q) on the FIR statistics: rational
 * start from an FIR estimate, Levenberg-Marquardt with stability enforced,
 * orders by BIC (see pc_oe.h). */
#include "pc_oe.h"
#include "pc_err.h"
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

#define MAXP (2 * PC_OE_MAX_ORDER)

int pc_oe_stable(const double *f, size_t nf)
{
    /* Step-down (Schur-Cohn / Jury) recursion on a_0 = 1, a_i = f_i: the
     * polynomial is stable iff every reflection coefficient k_m = a_m has
     * |k_m| < 1. */
    double a[PC_OE_MAX_ORDER + 1], t[PC_OE_MAX_ORDER + 1];
    if (nf > PC_OE_MAX_ORDER) return 0;
    a[0] = 1.0;
    for (size_t i = 1; i <= nf; i++) {
        if (!isfinite(f[i])) return 0;
        a[i] = f[i];
    }
    for (size_t m = nf; m >= 1; m--) {
        const double k = a[m];
        if (!(fabs(k) < 1.0)) return 0;
        const double d = 1.0 - k * k;
        for (size_t i = 0; i < m; i++) t[i] = (a[i] - k * a[m - i]) / d;
        for (size_t i = 0; i < m; i++) a[i] = t[i];
    }
    return 1;
}

/* theta -> (b, f) of a model with orders m->nb, m->nf. */
static void unpack(pc_oe_model *m, const double *th)
{
    const size_t nbf = m->zero_gain ? m->nb - 1 : m->nb;
    double s = 0;
    for (size_t i = 0; i < nbf; i++) m->b[i] = th[i], s += th[i];
    if (m->zero_gain) m->b[m->nb - 1] = -s;
    m->f[0] = 1.0;
    for (size_t j = 1; j <= m->nf; j++) m->f[j] = th[nbf + j - 1];
}

static void pack(const pc_oe_model *m, double *th)
{
    const size_t nbf = m->zero_gain ? m->nb - 1 : m->nb;
    for (size_t i = 0; i < nbf; i++) th[i] = m->b[i];
    for (size_t j = 1; j <= m->nf; j++) th[nbf + j - 1] = m->f[j];
}

/* y = x filtered by 1/F (n samples, zero initial state). */
static void filt_invF(const double *f, size_t nf, const double *x, size_t n, double *y)
{
    for (size_t k = 0; k < n; k++) {
        double v = x[k];
        for (size_t j = 1; j <= nf && j <= k; j++) v -= f[j] * y[k - j];
        y[k] = v;
    }
}

void pc_oe_impulse(const pc_oe_model *m, size_t n, double *g)
{
    for (size_t k = 0; k < n; k++) {
        double v = k < m->nb ? m->b[k] : 0.0;
        for (size_t j = 1; j <= m->nf && j <= k; j++) v -= m->f[j] * g[k - j];
        g[k] = v;
    }
}

void pc_oe_freqresp(const pc_oe_model *m, double nu, double *re, double *im)
{
    double br = 0, bi = 0, fr = 0, fi = 0;
    for (size_t k = 0; k < m->nb; k++) {
        double a = 2 * M_PI * fmod(nu * (double)k, 1.0);
        br += m->b[k] * cos(a), bi -= m->b[k] * sin(a);
    }
    for (size_t k = 0; k <= m->nf; k++) {
        double a = 2 * M_PI * fmod(nu * (double)k, 1.0);
        fr += m->f[k] * cos(a), fi -= m->f[k] * sin(a);
    }
    double d = fr * fr + fi * fi;
    *re = (br * fr + bi * fi) / d;
    *im = (bi * fr - br * fi) / d;
}

/* Scratch of a fit over q lags, and the whitened statistics: A_q = R'R
 * (R upper, row-major), c = R^{-T} b, so that V = v_ls + ||R g - c||^2 with
 * v_ls = yy - c'c, the least-squares FIR's residual. */
typedef struct {
    size_t q, np;
    const pc_fir_stats *st;
    const double *R, *cw;
    double v_ls;
    double *g, *e, *c, *J, *AJ, *Ag;
} oe_ws;

/* The whitening of the statistics' first q lags into R (q x q) and cw (q).
 * Returns 0, or PC_ENUMERIC when A_q is not positive definite (the input does
 * not excite the window's lags). */
static int whiten(const pc_fir_stats *st, size_t q, double *R, double *cw, double *v_ls)
{
    const size_t p = st->p;
    for (size_t i = 0; i < q; i++) {
        for (size_t j = 0; j < q; j++) R[i * q + j] = st->A[i * p + j];
        cw[i] = st->b[i];
    }
    int iq = (int)q, info = 0;
    dpotrf_("L", &iq, R, &iq, &info, 1); /* column-major L = row-major upper R */
    if (info != 0) return PC_ENUMERIC;
    cblas_dtrsv(CblasRowMajor, CblasUpper, CblasTrans, CblasNonUnit, (int)q, R, (int)q, cw, 1);
    double cc = 0;
    for (size_t i = 0; i < q; i++) cc += cw[i] * cw[i];
    *v_ls = st->yy - cc;
    return PC_OK;
}

/* g, and J (q x np, row-major) when want_J, at the model's (b, f). */
static void impulse_jac(const pc_oe_model *m, oe_ws *w, int want_J)
{
    const size_t q = w->q, nbf = m->zero_gain ? m->nb - 1 : m->nb, np = m->n_par;
    pc_oe_impulse(m, q, w->g);
    if (!want_J) return;
    for (size_t k = 0; k < q; k++) w->e[k] = k == 0;
    filt_invF(m->f, m->nf, w->e, q, w->e);
    filt_invF(m->f, m->nf, w->g, q, w->c);
    for (size_t k = 0; k < q; k++) {
        double *Jk = w->J + k * np;
        const double elast = m->zero_gain && k >= m->nb - 1 ? w->e[k - (m->nb - 1)] : 0.0;
        for (size_t i = 0; i < nbf; i++) Jk[i] = (k >= i ? w->e[k - i] : 0.0) - elast;
        for (size_t j = 1; j <= m->nf; j++) Jk[nbf + j - 1] = k >= j ? -w->c[k - j] : 0.0;
    }
}

/* V = yy - 2 b'g + g'Ag = v_ls + ||R g - c||^2 for w->g; leaves the
 * whitened residual R g - c in w->Ag. */
static double criterion(oe_ws *w)
{
    const size_t q = w->q;
    memcpy(w->Ag, w->g, q * sizeof *w->Ag);
    cblas_dtrmv(CblasRowMajor, CblasUpper, CblasNoTrans, CblasNonUnit, (int)q, w->R, (int)q, w->Ag, 1);
    double v = 0;
    for (size_t k = 0; k < q; k++) w->Ag[k] -= w->cw[k], v += w->Ag[k] * w->Ag[k];
    return w->v_ls + v;
}

/* Solve the small symmetric positive definite system H x = r (n x n,
 * row-major, destroyed).  Returns 0 or PC_ENUMERIC. */
static int spd_solve(double *H, size_t n, double *x)
{
    int in = (int)n, one = 1, info = 0;
    dposv_("L", &in, &one, H, &in, x, &in, &info, 1);
    return info == 0 ? PC_OK : PC_ENUMERIC;
}

/* Reflect the roots of F outside the unit circle into it and rebuild F
 * (MATLAB's polystab); roots on the circle are pulled in by 1e-6.  Returns 0
 * or an error of the root finder. */
static int stabilise(pc_oe_model *m)
{
    if (m->nf == 0 || pc_oe_stable(m->f, m->nf)) return PC_OK;
    double re[PC_OE_MAX_ORDER], im[PC_OE_MAX_ORDER];
    int rc = pc_oe_poles(m, re, im);
    if (rc) return rc;
    double pr[PC_OE_MAX_ORDER + 1] = {1.0}, pi[PC_OE_MAX_ORDER + 1] = {0.0};
    for (size_t i = 0; i < m->nf; i++) {
        double r2 = re[i] * re[i] + im[i] * im[i];
        if (r2 > 1.0) re[i] /= r2, im[i] /= r2; /* 1 / conj(z) */
        r2 = re[i] * re[i] + im[i] * im[i];
        if (r2 >= 1.0 - 1e-12) re[i] *= 1 - 1e-6, im[i] *= 1 - 1e-6;
        /* multiply the polynomial by (z - z_i) */
        for (size_t k = i + 1; k >= 1; k--) {
            double ar = pr[k] - (re[i] * pr[k - 1] - im[i] * pi[k - 1]);
            double ai = pi[k] - (re[i] * pi[k - 1] + im[i] * pr[k - 1]);
            pr[k] = ar, pi[k] = ai;
        }
    }
    for (size_t k = 1; k <= m->nf; k++) m->f[k] = pr[k];
    return pc_oe_stable(m->f, m->nf) ? PC_OK : PC_ENUMERIC;
}

int pc_oe_poles(const pc_oe_model *m, double *re, double *im)
{
    const size_t n = m->nf;
    if (n == 0) return PC_OK;
    double C[PC_OE_MAX_ORDER * PC_OE_MAX_ORDER] = {0}, work[8 * PC_OE_MAX_ORDER];
    for (size_t j = 0; j < n; j++) C[0 + j * n] = -m->f[j + 1];
    for (size_t i = 1; i < n; i++) C[i + (i - 1) * n] = 1.0;
    int in = (int)n, one = 1, lw = 8 * PC_OE_MAX_ORDER, info = 0;
    double dummy;
    dgeev_("N", "N", &in, C, &in, re, im, &dummy, &one, &dummy, &one, work, &lw, &info, 1, 1);
    return info == 0 ? PC_OK : PC_ENUMERIC;
}

/* Least squares of the rows (x_k, d_k), k < n, np unknowns: th = argmin. */
static int small_ls(const double *X, const double *d, size_t n, size_t np, double *th)
{
    double H[MAXP * MAXP] = {0};
    for (size_t i = 0; i < np; i++) th[i] = 0;
    for (size_t k = 0; k < n; k++) {
        const double *x = X + k * np;
        for (size_t i = 0; i < np; i++) {
            th[i] += x[i] * d[k];
            for (size_t j = 0; j <= i; j++) H[i * np + j] += x[i] * x[j];
        }
    }
    double tr = 0;
    for (size_t i = 0; i < np; i++) tr += H[i * np + i];
    for (size_t i = 0; i < np; i++) {
        for (size_t j = 0; j < i; j++) H[j * np + i] = H[i * np + j];
        H[i * np + i] += 1e-12 * tr / (double)np; /* a collinear column (a zero start) */
    }
    return spd_solve(H, np, th);
}

/* The rational start: Prony's linear least squares for F on the tail of g0,
 * B from the first nb values; then Steiglitz-McBride iterations on the fit to
 * g0, keeping the iterate closest to g0.  m holds the orders. */
static int start(pc_oe_model *m, const double *g0, oe_ws *w, double *X, double *d)
{
    const size_t q = w->q, nb = m->nb, nf = m->nf, nbf = m->zero_gain ? nb - 1 : nb;
    const size_t np = m->n_par;
    double th[MAXP];
    if (nf > 0) {
        size_t n = 0;
        for (size_t k = nb; k < q; k++, n++) {
            for (size_t j = 1; j <= nf; j++) X[n * nf + j - 1] = k >= j ? g0[k - j] : 0.0;
            d[n] = -g0[k];
        }
        if (small_ls(X, d, n, nf, th)) return PC_ENUMERIC;
        m->f[0] = 1.0;
        for (size_t j = 1; j <= nf; j++) m->f[j] = th[j - 1];
    }
    for (size_t k = 0; k < nb; k++) {
        double v = g0[k];
        for (size_t j = 1; j <= nf && j <= k; j++) v += m->f[j] * g0[k - j];
        m->b[k] = v;
    }
    if (m->zero_gain) {
        double s = 0;
        for (size_t i = 0; i + 1 < nb; i++) s += m->b[i];
        m->b[nb - 1] = -s;
    }
    int rc = stabilise(m);
    if (rc) return rc;
    /* Steiglitz-McBride: with F_prev fixed, F g0 - B delta filtered by
     * 1/F_prev is linear in (b, f). */
    pc_oe_model best = *m;
    double best_err = INFINITY;
    for (int it = 0; it < 6; it++) {
        pc_oe_impulse(m, q, w->g);
        double err = 0;
        for (size_t k = 0; k < q; k++) err += (w->g[k] - g0[k]) * (w->g[k] - g0[k]);
        if (err < best_err) best_err = err, best = *m;
        if (nf == 0 || it == 5) break;
        filt_invF(m->f, nf, g0, q, w->c);              /* g0 / F_prev */
        for (size_t k = 0; k < q; k++) w->e[k] = k == 0;
        filt_invF(m->f, nf, w->e, q, w->e);            /* delta / F_prev */
        for (size_t k = 0; k < q; k++) {
            double *x = X + k * np;
            const double elast = m->zero_gain && k >= nb - 1 ? w->e[k - (nb - 1)] : 0.0;
            for (size_t i = 0; i < nbf; i++) x[i] = (k >= i ? w->e[k - i] : 0.0) - elast;
            for (size_t j = 1; j <= nf; j++) x[nbf + j - 1] = k >= j ? -w->c[k - j] : 0.0;
            d[k] = w->c[k];
        }
        if (small_ls(X, d, q, np, th)) break;
        unpack(m, th);
        if (stabilise(m)) break;
    }
    *m = best;
    return isfinite(best_err) ? PC_OK : PC_ENUMERIC;
}

/* Levenberg-Marquardt on V from the model in m. */
static int lm(pc_oe_model *m, oe_ws *w)
{
    const size_t q = w->q, np = m->n_par;
    double th[MAXP], tn[MAXP], grad[MAXP], H[MAXP * MAXP], Hd[MAXP * MAXP], dx[MAXP];
    pack(m, th);
    impulse_jac(m, w, 1);
    double V = criterion(w);
    if (!isfinite(V)) return PC_ENUMERIC;
    double mu = 1e-3;
    size_t it;
    for (it = 0; it < 100; it++) {
        /* RJ, grad = (RJ)'(Rg - c) = J'(Ag - b), H = (RJ)'(RJ) = J'AJ */
        memcpy(w->AJ, w->J, q * np * sizeof *w->AJ);
        cblas_dtrmm(CblasRowMajor, CblasLeft, CblasUpper, CblasNoTrans, CblasNonUnit, (int)q, (int)np,
                    1.0, w->R, (int)q, w->AJ, (int)np);
        cblas_dgemv(CblasRowMajor, CblasTrans, (int)q, (int)np, 1.0, w->AJ, (int)np, w->Ag, 1, 0.0,
                    grad, 1);
        cblas_dsyrk(CblasRowMajor, CblasUpper, CblasTrans, (int)np, (int)q, 1.0, w->AJ, (int)np, 0.0,
                    H, (int)np);
        for (size_t i = 0; i < np; i++)
            for (size_t j = 0; j < i; j++) H[i * np + j] = H[j * np + i];
        double dmax = 0;
        for (size_t i = 0; i < np; i++) dmax = fmax(dmax, H[i * np + i]);
        int accepted = 0;
        double Vn = V;
        while (mu <= 1e12) {
            memcpy(Hd, H, np * np * sizeof *H);
            for (size_t i = 0; i < np; i++) {
                Hd[i * np + i] += mu * (H[i * np + i] + 1e-12 * dmax);
                dx[i] = -grad[i];
            }
            if (spd_solve(Hd, np, dx) == PC_OK) {
                for (size_t i = 0; i < np; i++) tn[i] = th[i] + dx[i];
                pc_oe_model t = *m;
                unpack(&t, tn);
                if (pc_oe_stable(t.f, t.nf)) {
                    impulse_jac(&t, w, 0);
                    Vn = criterion(w);
                    if (isfinite(Vn) && Vn < V) {
                        *m = t;
                        accepted = 1;
                        break;
                    }
                }
            }
            mu *= 10;
        }
        if (!accepted) break;
        memcpy(th, tn, np * sizeof *th);
        const double dec = V - Vn;
        V = Vn;
        mu = fmax(mu * 0.1, 1e-12);
        impulse_jac(m, w, 1);
        V = criterion(w);
        if (dec <= 1e-9 * fabs(V)) {
            it++;
            break;
        }
    }
    m->V = V;
    m->iterations = it;
    return PC_OK;
}

static int ws_alloc(oe_ws *w, const pc_fir_stats *st, size_t q, size_t np)
{
    w->q = q, w->np = np, w->st = st;
    w->g = malloc(q * sizeof *w->g), w->e = malloc(q * sizeof *w->e), w->c = malloc(q * sizeof *w->c);
    w->J = malloc(q * np * sizeof *w->J), w->AJ = malloc(q * np * sizeof *w->AJ);
    w->Ag = malloc(q * sizeof *w->Ag);
    return w->g && w->e && w->c && w->J && w->AJ && w->Ag ? PC_OK : PC_ENOMEM;
}

static void ws_free(oe_ws *w)
{
    free(w->g), free(w->e), free(w->c), free(w->J), free(w->AJ), free(w->Ag);
}

static int check(const pc_fir_stats *st, size_t q, const double *g0, size_t nb, size_t nf,
                 int zero_gain)
{
    if (!st || !st->A || !g0 || nb == 0 || nb > PC_OE_MAX_ORDER || nf > PC_OE_MAX_ORDER) return PC_EINVAL;
    if (zero_gain && nb < 2) return PC_EINVAL;
    if (q == 0 || q > st->p || q <= nb + nf) return PC_EINVAL;
    if (q > (size_t)INT_MAX) return PC_ENOMEM;
    const size_t np = nb + nf - (zero_gain ? 1 : 0);
    if (st->n_eff <= np) return PC_ESHORT;
    for (size_t k = 0; k < q; k++)
        if (!isfinite(g0[k])) return PC_EINVAL;
    return PC_OK;
}

/* pc_oe_fit with the whitening (R, cw, v_ls) of the statistics given. */
static int fit_whitened(const pc_fir_stats *st, size_t q, const double *g0, size_t nb, size_t nf,
                        int zero_gain, const double *R, const double *cw, double v_ls,
                        pc_oe_model *m)
{
    int rc = check(st, q, g0, nb, nf, zero_gain);
    if (rc) return rc;
    pc_oe_model t;
    memset(&t, 0, sizeof t);
    t.nb = nb, t.nf = nf, t.zero_gain = zero_gain, t.n_par = nb + nf - (zero_gain ? 1 : 0);
    oe_ws w;
    memset(&w, 0, sizeof w);
    double *X = malloc(q * t.n_par * sizeof *X), *d = malloc(q * sizeof *d);
    rc = ws_alloc(&w, st, q, t.n_par);
    w.R = R, w.cw = cw, w.v_ls = v_ls;
    if (rc == PC_OK && (!X || !d)) rc = PC_ENOMEM;
    if (rc == PC_OK) rc = start(&t, g0, &w, X, d);
    if (rc == PC_OK) rc = lm(&t, &w);
    if (rc == PC_OK) {
        const double ne = (double)st->n_eff;
        t.stable = t.nf == 0 || pc_oe_stable(t.f, t.nf);
        t.sigma2 = t.V / (ne - (double)t.n_par);
        t.bic = ne * log(t.V / ne) + (double)t.n_par * log(ne);
        /* The energy beyond the window, up to 50 windows or until it has died. */
        double e_in = 0, e_out = 0, prev[PC_OE_MAX_ORDER + 1] = {0};
        const size_t n_long = 50 * q;
        for (size_t k = 0; k < n_long; k++) {
            double v = k < t.nb ? t.b[k] : 0.0;
            for (size_t j = 1; j <= t.nf; j++) v -= t.f[j] * prev[j - 1];
            for (size_t j = t.nf; j > 1; j--) prev[j - 1] = prev[j - 2];
            if (t.nf) prev[0] = v;
            if (k < q) e_in += v * v; else e_out += v * v;
            if (k >= q && fabs(v) < 1e-300) break;
        }
        t.tail = e_out / (e_in + e_out);
        if (!isfinite(t.bic)) rc = PC_ENUMERIC;
    }
    if (rc == PC_OK) *m = t;
    ws_free(&w);
    free(X), free(d);
    return rc;
}

/* Allocate and compute the whitening of the first q lags. */
static int whitening(const pc_fir_stats *st, size_t q, double **R, double **cw, double *v_ls)
{
    *R = malloc(q * q * sizeof **R), *cw = malloc(q * sizeof **cw);
    if (!*R || !*cw) return PC_ENOMEM;
    return whiten(st, q, *R, *cw, v_ls);
}

int pc_oe_fit(const pc_fir_stats *st, size_t q, const double *g0, size_t nb, size_t nf,
              int zero_gain, pc_oe_model *m)
{
    if (!m) return PC_EINVAL;
    int rc = check(st, q, g0, nb, nf, zero_gain);
    if (rc) return rc;
    double *R = NULL, *cw = NULL, v_ls = 0;
    rc = whitening(st, q, &R, &cw, &v_ls);
    if (rc == PC_OK) rc = fit_whitened(st, q, g0, nb, nf, zero_gain, R, cw, v_ls, m);
    free(R), free(cw);
    return rc;
}

int pc_oe_select(const pc_fir_stats *st, size_t q, const double *g0, size_t max_nf,
                 int zero_gain, pc_oe_model *best, double *bic)
{
    if (!best || max_nf == 0 || max_nf + 1 > PC_OE_MAX_ORDER) return PC_EINVAL;
    int rc = check(st, q, g0, max_nf + 1, max_nf, zero_gain);
    if (rc) return rc;
    double *R = NULL, *cw = NULL, v_ls = 0;
    rc = whitening(st, q, &R, &cw, &v_ls);
    if (rc) {
        free(R), free(cw);
        return rc;
    }
    int first_rc = 0, have = 0;
    for (size_t nf = 1; nf <= max_nf; nf++)
        for (size_t extra = 0; extra < 2; extra++) {
            const size_t nb = nf + extra;
            pc_oe_model m;
            int rc = fit_whitened(st, q, g0, nb, nf, zero_gain, R, cw, v_ls, &m);
            if (bic) bic[2 * (nf - 1) + extra] = rc ? NAN : m.bic;
            if (rc == PC_ENOMEM) {
                free(R), free(cw);
                return rc;
            }
            if (rc) {
                if (!first_rc && !have) first_rc = rc;
                continue;
            }
            if (!have || m.bic < best->bic) *best = m;
            have = 1;
        }
    free(R), free(cw);
    return have ? PC_OK : first_rc;
}

int pc_oe_factor(const pc_oe_model *m, const pc_fir_stats *st, size_t q, double *W)
{
    if (!m || !st || !W || q == 0 || q > st->p || m->n_par == 0) return PC_EINVAL;
    const size_t np = m->n_par, p = st->p;
    oe_ws w;
    memset(&w, 0, sizeof w);
    int rc = ws_alloc(&w, st, q, np);
    if (rc == PC_OK) {
        impulse_jac(m, &w, 1);
        double H[MAXP * MAXP];
        cblas_dsymm(CblasRowMajor, CblasLeft, CblasUpper, (int)q, (int)np, 1.0, st->A, (int)p,
                    w.J, (int)np, 0.0, w.AJ, (int)np);
        cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, (int)np, (int)np, (int)q, 1.0, w.J,
                    (int)np, w.AJ, (int)np, 0.0, H, (int)np);
        int in = (int)np, info = 0;
        dpotrf_("L", &in, H, &in, &info, 1);
        if (info == 0) dtrtri_("L", "N", &in, H, &in, &info, 1, 1);
        if (info != 0) rc = PC_ENUMERIC;
        else {
            /* cov(theta) = s2 (LL')^{-1} = K K', K = sqrt(s2) L^{-T}: the
             * column-major L^{-1} read row-major, upper part. */
            const double sg = sqrt(m->sigma2);
            for (size_t i = 0; i < np; i++)
                for (size_t j = 0; j < np; j++) H[i * np + j] = j >= i ? sg * H[i * np + j] : 0.0;
            cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)q, (int)np, (int)np, 1.0,
                        w.J, (int)np, H, (int)np, 0.0, W, (int)np);
        }
    }
    ws_free(&w);
    return rc;
}
