/* pc_tc.c -- TC-kernel regularised FIR by maximum marginal likelihood (see
 * pc_tc.h for the model and the computation). */
#include "pc_tc.h"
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

/* The search box in the optimiser's coordinates x = (log gamma - log gamma_ref,
 * log tau, log eta), gamma = c / sigma^2, lambda = exp(-tau). */
#define LG_LO (-25.0)
#define LG_HI 30.0
#define LT_LO (-9.210340371976182) /* log 1e-4: lambda = 0.9999 */
#define LT_HI 1.6094379124341003   /* log 5: lambda = 0.0067 */
#define LE_LO (-25.0)
#define LE_HI 25.0

/* Everything an evaluation needs, computed once per fit. */
typedef struct {
    size_t q;
    int kernel, zero_gain;
    double yy, n_eff, lg_ref;
    double *C;   /* q x q: U'AU (or U_f'AU_f for FREE0) */
    double *Ub;  /* q: U'b */
    double *U1;  /* q: U'1 */
    /* scratch of an evaluation at the point `at` (valid when have_at) */
    double *s, *M, *beta, *v, *Bv, *x, *bu, *Bx, *dv, *t1, *dmi;
    double at[3], gamma, lambda, eta, r, logdet, vBv;
    int have_at;
    int nomem;  /* an allocation inside the search failed */
    size_t n_eval;
} tc_ctx;

static void ctx_free(tc_ctx *c)
{
    free(c->C), free(c->Ub), free(c->U1), free(c->s), free(c->M), free(c->beta), free(c->v),
        free(c->Bv), free(c->x), free(c->bu), free(c->Bx), free(c->dv), free(c->t1), free(c->dmi);
}

/* C = U'AU for the leading q x q block of the p x p matrix A, with U the
 * kernel's matrix of ones: upper triangular (TC), or its lag-0 row and column
 * cut to the unit vector (FREE0: h_0 = w_0 alone, h_i = sum_{1 <= l, l >= i}
 * w_l), by two-dimensional prefix sums P(l, m) = sum_{i<=l, j<=m} A_ij. */
static void prefix2(const double *A, size_t p, size_t q, int kernel, double *C)
{
    double *P = C;
    for (size_t l = 0; l < q; l++) {
        double row = 0;
        for (size_t m = 0; m < q; m++) {
            row += A[l * p + m];
            P[l * q + m] = row + (l ? P[(l - 1) * q + m] : 0.0);
        }
    }
    if (kernel == PC_TC_KERNEL_FREE0) {
        /* sums from lag 1 on, except the row and column of w_0 (lag 0 alone) */
        const double p00 = P[0];
        for (size_t l = 1; l < q; l++)
            for (size_t m = 1; m < q; m++) P[l * q + m] += p00 - P[m] - P[l * q];
        for (size_t m = 1; m < q; m++) {
            P[m] -= p00;
            P[m * q] = P[m];
        }
    }
}

static int ctx_init(tc_ctx *c, const pc_fir_stats *st, size_t q, int kernel, int zero_gain)
{
    memset(c, 0, sizeof *c);
    c->q = q, c->kernel = kernel, c->zero_gain = zero_gain;
    c->yy = st->yy, c->n_eff = (double)st->n_eff;
    const size_t p = st->p;
    c->C = malloc(q * q * sizeof *c->C), c->M = malloc(q * q * sizeof *c->M);
    c->Ub = malloc(q * sizeof *c->Ub), c->U1 = malloc(q * sizeof *c->U1);
    c->s = malloc(q * sizeof *c->s), c->beta = malloc(q * sizeof *c->beta);
    c->v = malloc(q * sizeof *c->v), c->Bv = malloc(q * sizeof *c->Bv), c->x = malloc(q * sizeof *c->x);
    c->bu = malloc(q * sizeof *c->bu);
    c->Bx = malloc(q * sizeof *c->Bx), c->dv = malloc(q * sizeof *c->dv), c->t1 = malloc(q * sizeof *c->t1);
    c->dmi = malloc(q * sizeof *c->dmi);
    if (!c->C || !c->M || !c->Ub || !c->U1 || !c->s || !c->beta || !c->v || !c->Bv || !c->x ||
        !c->bu || !c->Bx || !c->dv || !c->t1 || !c->dmi) {
        ctx_free(c);
        return PC_ENOMEM;
    }
    prefix2(st->A, p, q, kernel, c->C);
    double bs = 0;
    for (size_t l = 0; l < q; l++) bs += st->b[l], c->Ub[l] = bs, c->U1[l] = (double)(l + 1);
    if (kernel == PC_TC_KERNEL_FREE0)
        for (size_t l = 1; l < q; l++) c->Ub[l] -= st->b[0], c->U1[l] -= 1.0;
    /* The scale of gamma at which the prior and the data weigh alike. */
    double tr = 0;
    for (size_t l = 0; l < q; l++) tr += st->A[l * p + l];
    c->lg_ref = tr > 0 ? -log(tr / (double)q) : 0.0;
    return PC_OK;
}

/* Prior standard deviations s_l = sqrt(d_l) of the independent increments. */
static void prior_sd(const tc_ctx *c, double lambda, double eta, double *s)
{
    const size_t q = c->q;
    const double ll = log(lambda), l1 = log1p(-lambda);
    for (size_t l = 0; l < q; l++) {
        double lg = (double)l * ll + (l + 1 < q ? l1 : 0.0);
        s[l] = exp(0.5 * lg);
    }
    if (c->kernel == PC_TC_KERNEL_FREE0) s[0] = sqrt(eta);
}

/* Form B = S C S (full, unprojected), beta = S U'b, the unit vector v along
 * S U'1 (zero gain), then M = I + gamma Pi B Pi (lower triangle,
 * column-major) and beta~ = Pi beta (Pi = I - v v'; Pi = I without the
 * constraint), and factor M = L L'.  Returns 0 or PC_ENUMERIC. */
static int form_factor(tc_ctx *c, double gamma, double lambda, double eta)
{
    const size_t q = c->q;
    double *s = c->s, *M = c->M, *beta = c->beta, *v = c->v, *Bv = c->Bv;
    c->have_at = 0;
    prior_sd(c, lambda, eta, s);
    for (size_t l = 0; l < q; l++) {
        c->bu[l] = beta[l] = s[l] * c->Ub[l];
        v[l] = s[l] * c->U1[l];
    }
    double vBv = 0;
    if (c->zero_gain) {
        /* B v = S C (S v), B = S C S never formed */
        double vv = 0;
        for (size_t l = 0; l < q; l++) vv += v[l] * v[l];
        const double vn = sqrt(vv);
        double vb = 0;
        for (size_t l = 0; l < q; l++) v[l] /= vn, c->dv[l] = s[l] * v[l], vb += v[l] * beta[l];
        cblas_dsymv(CblasRowMajor, CblasUpper, (int)q, 1.0, c->C, (int)q, c->dv, 1, 0.0, Bv, 1);
        for (size_t l = 0; l < q; l++) Bv[l] *= s[l], vBv += v[l] * Bv[l];
        for (size_t l = 0; l < q; l++) beta[l] -= vb * v[l];
        c->vBv = vBv;
    }
    /* Row-major upper triangle of M = I + gamma Pi B Pi (LAPACK's column-major
     * lower one); Pi B Pi = B - v (Bv)' - (Bv) v' + (v'Bv) v v'. */
    for (size_t l = 0; l < q; l++) {
        const double *Cl = c->C + l * q;
        double *Ml = M + l * q;
        const double gs = gamma * s[l];
        if (c->zero_gain) {
            const double gv = gamma * v[l], gb = gamma * Bv[l], gvv = gamma * vBv * v[l];
            for (size_t m = l; m < q; m++)
                Ml[m] = gs * Cl[m] * s[m] - gv * Bv[m] - gb * v[m] + gvv * v[m];
        } else
            for (size_t m = l; m < q; m++) Ml[m] = gs * Cl[m] * s[m];
        Ml[l] += 1.0;
    }
    int iq = (int)q, info = 0;
    dpotrf_("L", &iq, M, &iq, &info, 1);
    return info == 0 ? PC_OK : PC_ENUMERIC;
}

/* log det M and r = yy - gamma beta~' M^{-1} beta~ from the factor; x = M^{-1} beta~. */
static void quad_logdet(tc_ctx *c, double gamma, double *logdet, double *r)
{
    const size_t q = c->q;
    double ld = 0;
    for (size_t l = 0; l < q; l++) ld += log(c->M[l * q + l]);
    *logdet = 2 * ld;
    memcpy(c->x, c->beta, q * sizeof *c->x);
    int iq = (int)q, one = 1, info = 0;
    dpotrs_("L", &iq, &one, c->M, &iq, c->x, &iq, &info, 1);
    double bx = 0;
    for (size_t l = 0; l < q; l++) bx += c->beta[l] * c->x[l];
    *r = c->yy - gamma * bx;
}

static void hyper(const tc_ctx *c, const double *x, double *gamma, double *lambda, double *eta)
{
    *gamma = exp(c->lg_ref + x[0]);
    *lambda = exp(-exp(x[1]));
    *eta = c->kernel == PC_TC_KERNEL_FREE0 ? exp(x[2]) : 1.0;
}

/* The profiled criterion n_eff log(r / n_eff) + log det M at x; +inf where it
 * is undefined (r <= 0 from rounding, a failed factorisation).  The factor
 * stays in c for gradient() at the same point. */
static double objective(tc_ctx *c, const double *x)
{
    c->n_eval++;
    double gamma, lambda, eta;
    hyper(c, x, &gamma, &lambda, &eta);
    if (!(lambda > 0 && lambda < 1) || form_factor(c, gamma, lambda, eta)) return INFINITY;
    double ld, r;
    quad_logdet(c, gamma, &ld, &r);
    if (!(r > 0) || !isfinite(r) || !isfinite(ld)) return INFINITY;
    memcpy(c->at, x, sizeof c->at);
    c->gamma = gamma, c->lambda = lambda, c->eta = eta, c->r = r, c->logdet = ld;
    c->have_at = 1;
    return c->n_eff * log(r / c->n_eff) + ld;
}

/* Gradient of the criterion at x, analytic.  For a parameter that scales the
 * prior sd's, d S = Delta S (Delta diagonal, entries delta_l), and with
 * M^{-1} v = v and x ⊥ v (M = I + gamma Pi B Pi leaves v alone):
 *   d r = -2 gamma [(Delta beta)'x - (beta'v)(dv'x)] + gamma^2 [2 (Delta x)'Bx - 2 (x'dv)(v'Bx)],
 *   d log det M = 2 sum_l delta_l [1 - (M^{-1})_ll + gamma (v_l w_l - v'Bv v_l^2)] - 2 gamma w'dv,
 * where dv = Pi Delta v, w = M^{-1} B v (the terms in v vanish without the
 * constraint), and gamma (B M^{-1})_ll came from gamma B = M - I plus the
 * rank-two difference between B and Pi B Pi.  For log gamma:
 *   d f = -n_eff gamma x'x / r + q - tr M^{-1}.
 * diag(M^{-1}) is the column norms of L^{-1} (dtrtri).  Destroys the factor.
 * Returns 0, or PC_ENUMERIC where the criterion is undefined. */
static int gradient(tc_ctx *c, const double *x, size_t dim, double *g)
{
    int same = c->have_at;
    for (size_t i = 0; i < dim && same; i++) same = c->at[i] == x[i];
    if (!same && !isfinite(objective(c, x))) return PC_ENUMERIC;
    c->have_at = 0;
    const size_t q = c->q;
    const double gamma = c->gamma, lambda = c->lambda, r = c->r, n = c->n_eff;
    double *L = c->M, *xx = c->x, *Bx = c->Bx, *v = c->v, *Bv = c->Bv, *dv = c->dv, *w = c->t1;
    int iq = (int)q, one = 1, info = 0;
    double xtx = 0, trMi = 0;
    /* B x = S C (S x) */
    for (size_t l = 0; l < q; l++) w[l] = c->s[l] * xx[l];
    cblas_dsymv(CblasRowMajor, CblasUpper, (int)q, 1.0, c->C, (int)q, w, 1, 0.0, Bx, 1);
    if (c->zero_gain) {
        memcpy(w, Bv, q * sizeof *w);
        dpotrs_("L", &iq, &one, L, &iq, w, &iq, &info, 1);
        if (info != 0) return PC_ENUMERIC;
    }
    dtrtri_("L", "N", &iq, L, &iq, &info, 1, 1);
    if (info != 0) return PC_ENUMERIC;
    for (size_t l = 0; l < q; l++) {
        const double *Li = L + l * q;
        double d = 0;
        for (size_t k = l; k < q; k++) d += Li[k] * Li[k];
        Bx[l] *= c->s[l];
        c->dmi[l] = d;
        xtx += xx[l] * xx[l];
        trMi += d;
    }
    g[0] = -n * gamma * xtx / r + (double)q - trMi;
    const double tau = -log(lambda), lr = 1.0 / expm1(tau);
    const size_t first = c->kernel == PC_TC_KERNEL_FREE0 ? 1 : 0;
    double bv = 0, vBx = 0;
    if (c->zero_gain)
        for (size_t l = 0; l < q; l++) bv += c->bu[l] * v[l], vBx += v[l] * Bx[l];
    for (size_t k = 1; k < dim; k++) {
#define DELTA(l) (k == 1 ? ((l) < first ? 0.0 : -0.5 * tau * ((l) + 1 < q ? (double)(l) - lr : (double)(q - 1))) \
                         : ((l) == 0 ? 0.5 : 0.0))
        double vdv = 0;
        if (c->zero_gain) {
            for (size_t l = 0; l < q; l++) vdv += v[l] * DELTA(l) * v[l];
            for (size_t l = 0; l < q; l++) dv[l] = DELTA(l) * v[l] - v[l] * vdv;
        }
        double dbx = 0, xdBx = 0, ld = 0, xdv = 0, wdv = 0;
        for (size_t l = 0; l < q; l++) {
            const double d = DELTA(l);
            dbx += d * c->bu[l] * xx[l];
            xdBx += 2 * d * xx[l] * Bx[l];
            double t = 1 - c->dmi[l];
            if (c->zero_gain) t += gamma * (v[l] * w[l] - c->vBv * v[l] * v[l]);
            ld += 2 * d * t;
            if (c->zero_gain) xdv += xx[l] * dv[l], wdv += w[l] * dv[l];
        }
#undef DELTA
        if (c->zero_gain) {
            dbx -= bv * xdv;
            xdBx -= 2 * xdv * vBx;
            ld -= 2 * gamma * wdv;
        }
        const double dr = -2 * gamma * dbx + gamma * gamma * xdBx;
        g[k] = n * dr / r + ld;
    }
    for (size_t k = 0; k < dim; k++)
        if (!isfinite(g[k])) return PC_ENUMERIC;
    return PC_OK;
}

static const double BOX_LO[3] = {LG_LO, LT_LO, LE_LO}, BOX_HI[3] = {LG_HI, LT_HI, LE_HI};

static void clip(double *x, size_t dim)
{
    for (size_t i = 0; i < dim; i++)
        x[i] = x[i] < BOX_LO[i] ? BOX_LO[i] : x[i] > BOX_HI[i] ? BOX_HI[i] : x[i];
}

static int on_bound(const double *x, size_t dim)
{
    for (size_t i = 0; i < dim; i++)
        if (x[i] <= BOX_LO[i] + 1e-6 || x[i] >= BOX_HI[i] - 1e-6) return 1;
    return 0;
}

/* Box-bounded BFGS from x (dim 2 or 3); returns the final value, x updated. */
static double bfgs(tc_ctx *c, double *x, size_t dim, double fx)
{
    double H[9] = {0}, g[3], gn[3], d[3], xn[3], sstep[3], ystep[3];
    for (size_t i = 0; i < dim; i++) H[i * dim + i] = 1.0;
    if (gradient(c, x, dim, g)) return fx;
    for (int it = 0; it < 100; it++) {
        for (size_t i = 0; i < dim; i++) {
            d[i] = 0;
            for (size_t j = 0; j < dim; j++) d[i] -= H[i * dim + j] * g[j];
        }
        double slope = 0;
        for (size_t i = 0; i < dim; i++) slope += d[i] * g[i];
        if (!(slope < 0)) { /* not a descent direction: restart from steepest descent */
            for (size_t i = 0; i < dim * dim; i++) H[i] = (i % (dim + 1)) == 0;
            for (size_t i = 0; i < dim; i++) d[i] = -g[i];
            slope = 0;
            for (size_t i = 0; i < dim; i++) slope += d[i] * g[i];
            if (!(slope < 0)) break;
        }
        /* Keep steps within a few units of the log-parameters. */
        double dn = 0;
        for (size_t i = 0; i < dim; i++) dn += d[i] * d[i];
        dn = sqrt(dn);
        double alpha = dn > 4 ? 4 / dn : 1.0, fn = INFINITY;
        int ok = 0;
        for (int ls = 0; ls < 30; ls++) {
            for (size_t i = 0; i < dim; i++) xn[i] = x[i] + alpha * d[i];
            clip(xn, dim);
            double dec = 0;
            for (size_t i = 0; i < dim; i++) dec += g[i] * (xn[i] - x[i]);
            fn = objective(c, xn);
            if (fn <= fx + 1e-4 * dec) {
                ok = 1;
                break;
            }
            alpha *= 0.5;
        }
        if (!ok) break;
        double df = fx - fn, sn = 0;
        for (size_t i = 0; i < dim; i++) sstep[i] = xn[i] - x[i], sn += sstep[i] * sstep[i];
        memcpy(x, xn, dim * sizeof *x);
        fx = fn;
        if (df < 1e-9 * (1 + fabs(fx)) && sqrt(sn) < 1e-4) break;
        if (gradient(c, x, dim, gn)) break;
        double sy = 0;
        for (size_t i = 0; i < dim; i++) ystep[i] = gn[i] - g[i], sy += sstep[i] * ystep[i];
        memcpy(g, gn, dim * sizeof *g);
        if (sy > 1e-12) {
            /* H+ = (I - rho s y') H (I - rho y s') + rho s s' */
            double rho = 1 / sy, Hy[3], yHy = 0;
            for (size_t i = 0; i < dim; i++) {
                Hy[i] = 0;
                for (size_t j = 0; j < dim; j++) Hy[i] += H[i * dim + j] * ystep[j];
                yHy += ystep[i] * Hy[i];
            }
            for (size_t i = 0; i < dim; i++)
                for (size_t j = 0; j < dim; j++)
                    H[i * dim + j] += -rho * (Hy[i] * sstep[j] + sstep[i] * Hy[j]) +
                                      (rho * rho * yHy + rho) * sstep[i] * sstep[j];
        }
        /* A component pinned at a bound with the gradient pushing out of the
         * box is converged there. */
        double gproj = 0;
        for (size_t i = 0; i < dim; i++) {
            int pinned = (x[i] <= BOX_LO[i] && g[i] > 0) || (x[i] >= BOX_HI[i] && g[i] < 0);
            if (!pinned) gproj += g[i] * g[i];
        }
        if (sqrt(gproj) < 1e-6 * (1 + fabs(fx))) break;
    }
    return fx;
}

/* Lags of the coarse grid's criterion: the grid only picks the basin the
 * quasi-Newton search starts in, and the leading GRID_LAGS lags of the
 * statistics are an FIR problem of their own with the same hyper-parameters,
 * at (GRID_LAGS / q)^3 of the cost. */
#define GRID_LAGS 50

/* Optimise one kernel: a coarse grid (on the leading GRID_LAGS lags) or the
 * given start, then BFGS on all q lags. */
static double optimise(tc_ctx *c, const pc_fir_stats *st, double *x, int have_start)
{
    const size_t dim = c->kernel == PC_TC_KERNEL_FREE0 ? 3 : 2;
    double fbest = INFINITY;
    if (!have_start) {
        tc_ctx g;
        const size_t qg = c->q < GRID_LAGS ? c->q : GRID_LAGS;
        tc_ctx *gc = c;
        if (qg < c->q) {
            if (ctx_init(&g, st, qg, c->kernel, c->zero_gain) != PC_OK) {
                c->nomem = 1;
                return INFINITY;
            }
            g.lg_ref = c->lg_ref; /* the same coordinates */
            gc = &g;
        }
        /* The signal-to-noise ratio times the decay: 6 x 5 points. */
        static const double lg[6] = {-6, -1, 4, 9, 14, 19};
        static const double lt[5] = {-6.5, -4.8, -3.2, -1.6, 0.2};
        double fg = INFINITY;
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 5; j++) {
                double xt[3] = {lg[i], lt[j], 0};
                double f = objective(gc, xt);
                if (f < fg) fg = f, memcpy(x, xt, sizeof xt);
            }
        if (gc != c) {
            c->n_eval += g.n_eval;
            ctx_free(&g);
        }
        if (isfinite(fg)) fbest = objective(c, x);
        if (!isfinite(fbest)) { /* the grid's best fails on all lags: search the grid there */
            for (int i = 0; i < 6; i++)
                for (int j = 0; j < 5; j++) {
                    double xt[3] = {lg[i], lt[j], 0};
                    double f = objective(c, xt);
                    if (f < fbest) fbest = f, memcpy(x, xt, sizeof xt);
                }
        }
    } else {
        fbest = objective(c, x);
        if (c->kernel == PC_TC_KERNEL_FREE0) {
            /* the lag-0 variance from the TC optimum: a few ratios */
            static const double le[4] = {-3, 0, 3, 6};
            double x0[3];
            memcpy(x0, x, sizeof x0);
            for (int k = 0; k < 4; k++) {
                double xt[3] = {x0[0], x0[1], le[k]};
                double f = objective(c, xt);
                if (f < fbest) fbest = f, memcpy(x, xt, sizeof xt);
            }
        }
    }
    if (!isfinite(fbest)) return INFINITY;
    return bfgs(c, x, dim, fbest);
}

/* Posterior mean, sd, factor W, df and sigma2 at x (M refactored there). */
static int posterior(tc_ctx *c, const pc_fir_stats *st, const double *x, pc_tc_result *res,
                     double *h, double *sd, double *W)
{
    const size_t q = c->q;
    const double gamma = exp(c->lg_ref + x[0]), lambda = exp(-exp(x[1]));
    const double eta = c->kernel == PC_TC_KERNEL_FREE0 ? exp(x[2]) : 1.0;
    if (form_factor(c, gamma, lambda, eta)) return PC_ENUMERIC;
    double ld, r;
    quad_logdet(c, gamma, &ld, &r);
    if (!(r > 0)) return PC_ENUMERIC;
    const double sigma2 = r / c->n_eff;
    /* h = U S Pi (gamma x) */
    double *w = c->Bv;
    double vx = 0;
    if (c->zero_gain)
        for (size_t l = 0; l < q; l++) vx += c->v[l] * c->x[l];
    for (size_t l = 0; l < q; l++) w[l] = gamma * c->s[l] * (c->x[l] - (c->zero_gain ? vx * c->v[l] : 0.0));
    const size_t first = c->kernel == PC_TC_KERNEL_FREE0 ? 1 : 0;
    double acc = 0;
    for (size_t i = q; i-- > first;) acc += w[i], h[i] = acc;
    if (first) h[0] = w[0];
    /* W = sqrt(sigma2 gamma) U S Pi L^{-T} (M = L L'); df = q - ||L^{-1}||_F^2. */
    int iq = (int)q, info = 0;
    dtrtri_("L", "N", &iq, c->M, &iq, &info, 1, 1);
    if (info != 0) return PC_ENUMERIC;
    double trMinv = 0;
    double *T = c->M; /* row-major read: T[i*q+j] = (L^{-1})_{ji} = (L^{-T})_{ij}, j >= i */
    for (size_t i = 0; i < q; i++)
        for (size_t j = 0; j < q; j++) {
            if (j < i) T[i * q + j] = 0.0;
            trMinv += T[i * q + j] * T[i * q + j];
        }
    res->df = (double)q - trMinv;
    if (W || sd) {
        double *Y = W ? W : malloc(q * q * sizeof *Y);
        if (!Y) return PC_ENOMEM;
        memcpy(Y, T, q * q * sizeof *Y);
        if (c->zero_gain) { /* Pi Y = Y - v (v'Y) */
            double *vy = c->beta;
            for (size_t j = 0; j < q; j++) vy[j] = 0;
            for (size_t i = 0; i < q; i++)
                for (size_t j = 0; j < q; j++) vy[j] += c->v[i] * Y[i * q + j];
            for (size_t i = 0; i < q; i++)
                for (size_t j = 0; j < q; j++) Y[i * q + j] -= c->v[i] * vy[j];
        }
        const double sg = sqrt(sigma2 * gamma);
        for (size_t i = 0; i < q; i++)
            for (size_t j = 0; j < q; j++) Y[i * q + j] *= sg * c->s[i];
        /* U from the left: row i = sum of rows l >= i (lag 0 alone for FREE0) */
        for (size_t i = q - 1; i-- > first;)
            for (size_t j = 0; j < q; j++) Y[i * q + j] += Y[(i + 1) * q + j];
        if (sd)
            for (size_t i = 0; i < q; i++) {
                double ss = 0;
                for (size_t j = 0; j < q; j++) ss += Y[i * q + j] * Y[i * q + j];
                sd[i] = sqrt(ss);
            }
        if (!W) free(Y);
    }
    res->kernel = c->kernel;
    res->c = gamma * sigma2, res->lambda = lambda, res->eta = eta, res->sigma2 = sigma2;
    res->neg2ll = c->n_eff * log(r / c->n_eff) + ld + c->n_eff * (1 + log(2 * M_PI));
    res->rss = pc_fir_rss(st, q, h);
    return PC_OK;
}

static int check(const pc_fir_stats *st, size_t q, int kernel, int zero_gain)
{
    if (!st || !st->A || !st->b || q == 0 || q > st->p) return PC_EINVAL;
    if (kernel != PC_TC_KERNEL_TC && kernel != PC_TC_KERNEL_FREE0 && kernel != PC_TC_KERNEL_AUTO)
        return PC_EINVAL;
    if (zero_gain && q < 2) return PC_EINVAL;
    if (q > (size_t)INT_MAX || q > SIZE_MAX / sizeof(double) / q) return PC_ENOMEM;
    if (st->n_eff < 1) return PC_ESHORT;
    const size_t p = st->p;
    if (!isfinite(st->yy)) return PC_ENUMERIC;
    for (size_t i = 0; i < q; i++) {
        if (!isfinite(st->b[i])) return PC_ENUMERIC;
        for (size_t j = 0; j < q; j++)
            if (!isfinite(st->A[i * p + j])) return PC_ENUMERIC;
    }
    return PC_OK;
}

int pc_tc_fit(const pc_fir_stats *st, size_t q, const pc_tc_options *opt, pc_tc_result *res,
              double *h, double *sd, double *W)
{
    if (!opt || !res || !h) return PC_EINVAL;
    int rc = check(st, q, opt->kernel, opt->zero_gain);
    if (rc) return rc;
    if (!(st->yy > 0)) return PC_ENUMERIC;
    memset(res, 0, sizeof *res);
    res->neg2ll_tc = res->neg2ll_free0 = NAN;
    tc_ctx c;
    rc = ctx_init(&c, st, q, PC_TC_KERNEL_TC, opt->zero_gain);
    if (rc) return rc;
    double x[3] = {0, 0, 0};
    double f_tc = INFINITY, f_f0 = INFINITY, x_f0[3];
    size_t n_eval = 0;
    f_tc = optimise(&c, st, x, 0);
    n_eval += c.n_eval;
    if (c.nomem) {
        ctx_free(&c);
        return PC_ENOMEM;
    }
    const double cst = c.n_eff * (1 + log(2 * M_PI));
    if (isfinite(f_tc)) res->neg2ll_tc = f_tc + cst;
    int best = PC_TC_KERNEL_TC;
    if (opt->kernel != PC_TC_KERNEL_TC && q >= 2) {
        tc_ctx c0;
        rc = ctx_init(&c0, st, q, PC_TC_KERNEL_FREE0, opt->zero_gain);
        if (rc) {
            ctx_free(&c);
            return rc;
        }
        memcpy(x_f0, x, sizeof x_f0);
        if (!isfinite(f_tc)) x_f0[0] = 0, x_f0[1] = -3;
        f_f0 = optimise(&c0, st, x_f0, 1);
        n_eval += c0.n_eval;
        if (isfinite(f_f0)) res->neg2ll_free0 = f_f0 + cst;
        if (opt->kernel == PC_TC_KERNEL_FREE0 || f_f0 < f_tc) {
            best = PC_TC_KERNEL_FREE0;
            ctx_free(&c);
            c = c0;
            memcpy(x, x_f0, sizeof x_f0);
        } else
            ctx_free(&c0);
    }
    if (!isfinite(best == PC_TC_KERNEL_TC ? f_tc : f_f0)) {
        ctx_free(&c);
        return PC_ENUMERIC;
    }
    res->at_bound = on_bound(x, best == PC_TC_KERNEL_FREE0 ? 3 : 2);
    rc = posterior(&c, st, x, res, h, sd, W);
    res->n_eval = n_eval;
    ctx_free(&c);
    return rc;
}

int pc_tc_posterior(const pc_fir_stats *st, size_t q, int kernel, int zero_gain, double gamma,
                    double lambda, double eta, pc_tc_result *res, double *h, double *sd, double *W)
{
    if (!res || !h || kernel == PC_TC_KERNEL_AUTO) return PC_EINVAL;
    int rc = check(st, q, kernel, zero_gain);
    if (rc) return rc;
    if (!(gamma > 0 && isfinite(gamma)) || !(lambda > 0 && lambda < 1) ||
        (kernel == PC_TC_KERNEL_FREE0 && !(eta > 0 && isfinite(eta))))
        return PC_EINVAL;
    memset(res, 0, sizeof *res);
    res->neg2ll_tc = res->neg2ll_free0 = NAN;
    tc_ctx c;
    rc = ctx_init(&c, st, q, kernel, zero_gain);
    if (rc) return rc;
    double x[3] = {log(gamma) - c.lg_ref, log(-log(lambda)), kernel == PC_TC_KERNEL_FREE0 ? log(eta) : 0.0};
    rc = posterior(&c, st, x, res, h, sd, W);
    ctx_free(&c);
    return rc;
}

int pc_tc_neg2ll(const pc_fir_stats *st, size_t q, int kernel, int zero_gain, double c,
                 double lambda, double eta, double sigma2, double *value)
{
    if (!value || kernel == PC_TC_KERNEL_AUTO) return PC_EINVAL;
    int rc = check(st, q, kernel, zero_gain);
    if (rc) return rc;
    if (!(c > 0) || !(lambda > 0 && lambda < 1) || !(sigma2 > 0) || !isfinite(c) || !isfinite(sigma2) ||
        (kernel == PC_TC_KERNEL_FREE0 && !(eta > 0 && isfinite(eta))))
        return PC_EINVAL;
    tc_ctx t;
    rc = ctx_init(&t, st, q, kernel, zero_gain);
    if (rc) return rc;
    const double gamma = c / sigma2;
    rc = form_factor(&t, gamma, lambda, eta);
    if (rc == PC_OK) {
        double ld, r;
        quad_logdet(&t, gamma, &ld, &r);
        *value = t.n_eff * log(2 * M_PI * sigma2) + ld + r / sigma2;
    }
    ctx_free(&t);
    return rc;
}

int pc_tc_profile(const pc_fir_stats *st, size_t q, int kernel, int zero_gain, const double *x,
                  double *f, double *g)
{
    if (!x || !f || !g || kernel == PC_TC_KERNEL_AUTO) return PC_EINVAL;
    int rc = check(st, q, kernel, zero_gain);
    if (rc) return rc;
    tc_ctx c;
    rc = ctx_init(&c, st, q, kernel, zero_gain);
    if (rc) return rc;
    *f = objective(&c, x);
    rc = isfinite(*f) ? gradient(&c, x, kernel == PC_TC_KERNEL_FREE0 ? 3 : 2, g) : PC_ENUMERIC;
    ctx_free(&c);
    return rc;
}

int pc_tc_share_form(const pc_fir_stats *st, size_t q, int zero_gain, const pc_tc_result *res,
                     const double *h, double *X, double *a)
{
    if (!res || !h || !X || !a || !st || !st->S) return PC_EINVAL;
    const int kernel = res->kernel;
    if (kernel == PC_TC_KERNEL_AUTO) return PC_EINVAL;
    int rc = check(st, q, kernel, zero_gain);
    if (rc) return rc;
    if (!(res->c > 0 && res->sigma2 > 0 && res->lambda > 0 && res->lambda < 1)) return PC_EINVAL;
    tc_ctx c;
    rc = ctx_init(&c, st, q, kernel, zero_gain);
    if (rc) return rc;
    const double gamma = res->c / res->sigma2, sg = sqrt(res->c);
    rc = form_factor(&c, gamma, res->lambda, res->eta);
    if (rc == PC_OK) {
        const size_t p = st->p;
        const double *s = c.s, *v = c.v;
        /* K = Pi S_p (U'SU) S_p Pi into X, with U'SU by prefix sums (in c.B) */
        double *CS = malloc(q * q * sizeof *CS);
        if (!CS) {
            ctx_free(&c);
            return PC_ENOMEM;
        }
        prefix2(st->S, p, q, kernel, CS);
        for (size_t l = 0; l < q; l++)
            for (size_t m = 0; m < q; m++) X[l * q + m] = s[l] * CS[l * q + m] * s[m];
        free(CS);
        /* a: U'(S h), scaled, projected */
        double *w = c.Bx;
        cblas_dsymv(CblasRowMajor, CblasUpper, (int)q, 1.0, st->S, (int)p, h, 1, 0.0, w, 1);
        for (size_t l = 1; l < q; l++) w[l] += w[l - 1];
        if (kernel == PC_TC_KERNEL_FREE0)
            for (size_t l = 1; l < q; l++) w[l] -= w[0];
        for (size_t l = 0; l < q; l++) a[l] = s[l] * w[l];
        if (zero_gain) {
            double *Kv = c.dv, vKv = 0, va = 0;
            for (size_t l = 0; l < q; l++) {
                double t = 0;
                for (size_t m = 0; m < q; m++) t += X[l * q + m] * v[m];
                Kv[l] = t;
            }
            for (size_t l = 0; l < q; l++) vKv += v[l] * Kv[l], va += v[l] * a[l];
            for (size_t l = 0; l < q; l++) {
                for (size_t m = 0; m < q; m++)
                    X[l * q + m] += -v[l] * Kv[m] - Kv[l] * v[m] + vKv * v[l] * v[m];
                a[l] -= va * v[l];
            }
        }
        /* X = c L^{-1} K L^{-T}, a = sqrt(c) L^{-1} a (the factor of M in c.M, column-major) */
        cblas_dtrsm(CblasColMajor, CblasLeft, CblasLower, CblasNoTrans, CblasNonUnit, (int)q, (int)q,
                    1.0, c.M, (int)q, X, (int)q);
        cblas_dtrsm(CblasColMajor, CblasRight, CblasLower, CblasTrans, CblasNonUnit, (int)q, (int)q,
                    res->c, c.M, (int)q, X, (int)q);
        cblas_dtrsv(CblasColMajor, CblasLower, CblasNoTrans, CblasNonUnit, (int)q, c.M, (int)q, a, 1);
        for (size_t l = 0; l < q; l++) a[l] *= sg;
        for (size_t l = 0; l < q; l++) /* symmetrise the rounding */
            for (size_t m = 0; m < l; m++) {
                double t = 0.5 * (X[l * q + m] + X[m * q + l]);
                X[l * q + m] = X[m * q + l] = t;
            }
    }
    ctx_free(&c);
    return rc;
}

/* ---- the hyper-parameters' uncertainty: a Laplace approximation and draws ---- */

/* Below this curvature of -log p(x | y) (posterior sd above 10 in the log
 * coordinates, a factor e^10 = 22000 in the hyper-parameter), or where it is
 * negative (an optimum on the search box, where the gradient does not vanish),
 * the data do not pin a direction near the optimum, and a Gaussian there
 * would be no approximation of anything: such a direction is held at the
 * optimum. */
#define LAPLACE_MIN_CURV 0.01

/* Central-difference step of the analytic gradient in the log coordinates. */
#define LAPLACE_STEP 1e-3

/* Symmetric eigendecomposition of the small matrix H (n <= 3, row-major) by
 * cyclic Jacobi rotations: H = V diag(mu) V', V's columns the eigenvectors. */
static void jacobi3(const double *Hin, size_t n, double *mu, double *V)
{
    double H[9];
    memcpy(H, Hin, n * n * sizeof *H);
    for (size_t i = 0; i < n; i++)
        for (size_t j = 0; j < n; j++) V[i * n + j] = i == j;
    for (int sweep = 0; sweep < 50; sweep++) {
        double off = 0;
        for (size_t i = 0; i < n; i++)
            for (size_t j = i + 1; j < n; j++) off += H[i * n + j] * H[i * n + j];
        if (off < 1e-30) break;
        for (size_t p = 0; p < n; p++)
            for (size_t r = p + 1; r < n; r++) {
                const double hpr = H[p * n + r];
                if (fabs(hpr) < 1e-300) continue;
                const double th = 0.5 * (H[r * n + r] - H[p * n + p]) / hpr;
                const double t = (th >= 0 ? 1.0 : -1.0) / (fabs(th) + sqrt(th * th + 1));
                const double cs = 1 / sqrt(t * t + 1), sn = t * cs;
                for (size_t k = 0; k < n; k++) { /* H <- H G (columns p, r) */
                    const double a = H[k * n + p], b = H[k * n + r];
                    H[k * n + p] = cs * a - sn * b, H[k * n + r] = sn * a + cs * b;
                }
                for (size_t k = 0; k < n; k++) { /* H <- G' H (rows p, r) */
                    const double a = H[p * n + k], b = H[r * n + k];
                    H[p * n + k] = cs * a - sn * b, H[r * n + k] = sn * a + cs * b;
                }
                for (size_t k = 0; k < n; k++) {
                    const double a = V[k * n + p], b = V[k * n + r];
                    V[k * n + p] = cs * a - sn * b, V[k * n + r] = sn * a + cs * b;
                }
            }
    }
    for (size_t i = 0; i < n; i++) mu[i] = H[i * n + i];
}

/* The optimiser's coordinates of the hyper-parameters in res (ctx c of the
 * same kernel). */
static void coords(const tc_ctx *c, const pc_tc_result *res, double *x)
{
    x[0] = log(res->c / res->sigma2) - c->lg_ref;
    x[1] = log(-log(res->lambda));
    x[2] = res->kernel == PC_TC_KERNEL_FREE0 ? log(res->eta) : 0.0;
}

static int check_res(const pc_tc_result *res)
{
    if (!res || (res->kernel != PC_TC_KERNEL_TC && res->kernel != PC_TC_KERNEL_FREE0)) return PC_EINVAL;
    if (!(res->c > 0 && res->sigma2 > 0 && res->lambda > 0 && res->lambda < 1) || !isfinite(res->c) ||
        !isfinite(res->sigma2) || (res->kernel == PC_TC_KERNEL_FREE0 && !(res->eta > 0 && isfinite(res->eta))))
        return PC_EINVAL;
    return PC_OK;
}

int pc_tc_laplace(const pc_fir_stats *st, size_t q, int zero_gain, const pc_tc_result *res,
                  pc_tc_laplace_t *lp)
{
    if (!lp) return PC_EINVAL;
    int rc = check_res(res);
    if (rc) return rc;
    rc = check(st, q, res->kernel, zero_gain);
    if (rc) return rc;
    memset(lp, 0, sizeof *lp);
    const size_t dim = res->kernel == PC_TC_KERNEL_FREE0 ? 3 : 2;
    tc_ctx c;
    rc = ctx_init(&c, st, q, res->kernel, zero_gain);
    if (rc) return rc;
    double x[3], H[9] = {0};
    coords(&c, res, x);
    for (size_t i = 0; i < 2 && rc == PC_OK; i++) {
        double xp[3], xm[3], gp[3], gm[3];
        memcpy(xp, x, sizeof xp), memcpy(xm, x, sizeof xm);
        xp[i] += LAPLACE_STEP, xm[i] -= LAPLACE_STEP;
        if (gradient(&c, xp, dim, gp) || gradient(&c, xm, dim, gm)) rc = PC_ENUMERIC;
        /* f = -2 log p(y | x) + const: the Hessian of -log p is half of f's */
        for (size_t j = 0; j < 2 && rc == PC_OK; j++) H[i * dim + j] = 0.25 * (gp[j] - gm[j]) / LAPLACE_STEP;
    }
    ctx_free(&c);
    if (rc) return rc;
    H[dim] = H[1] = 0.5 * (H[1] + H[dim]);
    /* (log gamma, log tau) given log eta: the leading 2 x 2 block of the
     * precision (FREE0's log eta is held, see pc_tc.h) */
    double H2[4] = {H[0], H[1], H[dim], H[dim + 1]}, mu[2], V[4];
    jacobi3(H2, 2, mu, V);
    lp->dim = dim;
    memcpy(lp->x, x, sizeof lp->x);
    lp->n_held = dim - 2;
    /* x = x_hat + sum_j v_j z_j / sqrt(mu_j) over the identified directions */
    for (size_t j = 0; j < 2; j++) {
        const int keep = mu[j] >= LAPLACE_MIN_CURV && isfinite(mu[j]);
        lp->n_held += !keep;
        for (size_t i = 0; i < 2; i++) lp->L[i * dim + j] = keep ? V[i * 2 + j] / sqrt(mu[j]) : 0.0;
    }
    for (size_t i = 0; i < dim; i++) {
        double s = 0;
        for (size_t j = 0; j < dim; j++) s += lp->L[i * dim + j] * lp->L[i * dim + j];
        lp->sd[i] = sqrt(s);
    }
    return PC_OK;
}

/* A chi-square deviate with n > 0 degrees of freedom: the Wilson-Hilferty
 * cube of a normal for n > 100 (relative error of its quantiles below 1e-4
 * there), the sum of squares below. */
static double chi2(pc_rng *rng, double n)
{
    if (n > 100) {
        const double a = 2 / (9 * n), z = pc_rng_gauss(rng), t = 1 - a + z * sqrt(a);
        return n * t * t * t;
    }
    double s = 0;
    for (size_t k = 0; k < (size_t)n; k++) {
        const double z = pc_rng_gauss(rng);
        s += z * z;
    }
    return s;
}

/* Draws of the response at the hyper-parameters x: n columns of H (q x n,
 * column-major, each draw contiguous) from N(mean, sigma2 gamma U S Pi M^{-1}
 * Pi S U'), with sigma2 = r / chi2(n_eff) (draw_sigma) or r / n_eff. */
static int draws_at(tc_ctx *c, const double *x, int draw_sigma, size_t n, pc_rng *rng, double *H)
{
    const size_t q = c->q;
    double gamma, lambda, eta;
    hyper(c, x, &gamma, &lambda, &eta);
    if (!(lambda > 0 && lambda < 1) || form_factor(c, gamma, lambda, eta)) return PC_ENUMERIC;
    double ld, r;
    quad_logdet(c, gamma, &ld, &r);
    if (!(r > 0) || !isfinite(r)) return PC_ENUMERIC;
    const double sigma2 = r / (draw_sigma ? chi2(rng, c->n_eff) : c->n_eff);
    const double sg = sqrt(sigma2 * gamma);
    for (size_t j = 0; j < n * q; j++) H[j] = pc_rng_gauss(rng);
    /* L' Y = Z (M = L L', column-major lower in c->M) */
    cblas_dtrsm(CblasColMajor, CblasLeft, CblasLower, CblasTrans, CblasNonUnit, (int)q, (int)n, 1.0,
                c->M, (int)q, H, (int)q);
    const size_t first = c->kernel == PC_TC_KERNEL_FREE0 ? 1 : 0;
    for (size_t j = 0; j < n; j++) {
        double *w = H + j * q;
        for (size_t l = 0; l < q; l++) w[l] = gamma * c->x[l] + sg * w[l];
        if (c->zero_gain) { /* Pi w */
            double vw = 0;
            for (size_t l = 0; l < q; l++) vw += c->v[l] * w[l];
            for (size_t l = 0; l < q; l++) w[l] -= vw * c->v[l];
        }
        for (size_t l = 0; l < q; l++) w[l] *= c->s[l];
        /* h = U w: suffix sums (lag 0 alone for FREE0) */
        double acc = 0;
        for (size_t i = q; i-- > first;) acc += w[i], w[i] = acc;
    }
    return PC_OK;
}

int pc_tc_sample(const pc_fir_stats *st, size_t q, int zero_gain, const pc_tc_result *res,
                 const pc_tc_laplace_t *lp, size_t n_hyper, size_t n_draw, pc_rng *rng,
                 pc_tc_sink sink, void *arg)
{
    if (!rng || !sink || n_draw == 0) return PC_EINVAL;
    int rc = check_res(res);
    if (rc) return rc;
    rc = check(st, q, res->kernel, zero_gain);
    if (rc) return rc;
    const size_t dim = res->kernel == PC_TC_KERNEL_FREE0 ? 3 : 2;
    if (lp && lp->dim != dim) return PC_EINVAL;
    const size_t nh = !lp || n_hyper == 0 ? 1 : n_hyper < n_draw ? n_hyper : n_draw;
    const size_t block = n_draw / nh + (n_draw % nh != 0);
    if (block > SIZE_MAX / sizeof(double) / q) return PC_ENOMEM;
    double *H = malloc(block * q * sizeof *H);
    if (!H) return PC_ENOMEM;
    tc_ctx c;
    rc = ctx_init(&c, st, q, res->kernel, zero_gain);
    if (rc) {
        free(H);
        return rc;
    }
    double xh[3];
    coords(&c, res, xh);
    for (size_t k = 0; k < nh && rc == PC_OK; k++) {
        const size_t nk = n_draw / nh + (k < n_draw % nh);
        double x[3] = {xh[0], xh[1], xh[2]};
        if (lp && n_hyper) {
            double z[3];
            for (size_t i = 0; i < dim; i++) z[i] = pc_rng_gauss(rng);
            for (size_t i = 0; i < dim; i++) {
                x[i] = lp->x[i];
                for (size_t j = 0; j < dim; j++) x[i] += lp->L[i * dim + j] * z[j];
            }
            clip(x, dim); /* the optimiser's box: beyond it the arithmetic, not the model, fails */
        }
        rc = draws_at(&c, x, lp && n_hyper, nk, rng, H);
        if (rc == PC_OK) sink(arg, H, nk);
    }
    ctx_free(&c);
    free(H);
    return rc;
}
