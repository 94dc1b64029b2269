/* pc_poly.c -- polynomial NARX terms, their predictor, and FROLS term
 * selection (Billings 2013, section 3.2; see pc_poly.h).  The orthogonal
 * projection is modified Gram-Schmidt on the candidate columns: after each
 * choice every remaining candidate loses its component along the chosen
 * (orthogonalised) one, so the ERR of a candidate is read off its remaining
 * part, and the coefficients of the projections form the unit upper
 * triangle that back substitution turns into the model's coefficients. */
#include "pc_poly.h"
#include "pc_err.h"
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

size_t pc_poly_term_degree(const pc_poly_term *t)
{
    size_t d = 0;
    while (d < PC_POLY_MAX_DEGREE && t->f[d]) d++;
    return d;
}

int pc_poly_term_valid(const pc_poly_term *t, size_t n_in)
{
    for (size_t i = 0; i < PC_POLY_MAX_DEGREE; i++) {
        if (t->f[i] > n_in) return 0;
        if (i > 0 && t->f[i] > t->f[i - 1]) return 0;      /* non-increasing */
        if (i > 0 && t->f[i] && !t->f[i - 1]) return 0;    /* zeros last */
    }
    return 1;
}

size_t pc_poly_ncandidates(size_t n_in, size_t degree)
{
    if (degree > PC_POLY_MAX_DEGREE) return 0;
    /* C(n + d, d), one factor at a time (each partial product is an integer) */
    size_t c = 1;
    for (size_t k = 1; k <= degree; k++) {
        if (c > SIZE_MAX / (n_in + k)) return 0;
        c = c * (n_in + k) / k;
    }
    return c;
}

int pc_poly_candidates(size_t n_in, size_t degree, pc_poly_term *out)
{
    if (!out || degree > PC_POLY_MAX_DEGREE || n_in > 65535) return PC_EINVAL;
    size_t k = 0;
    memset(&out[k++], 0, sizeof *out);
    for (unsigned a = 1; degree >= 1 && a <= n_in; a++) out[k++] = (pc_poly_term){{a, 0, 0}};
    for (unsigned a = 1; degree >= 2 && a <= n_in; a++)
        for (unsigned b = 1; b <= a; b++) out[k++] = (pc_poly_term){{a, b, 0}};
    for (unsigned a = 1; degree >= 3 && a <= n_in; a++)
        for (unsigned b = 1; b <= a; b++)
            for (unsigned c = 1; c <= b; c++) out[k++] = (pc_poly_term){{a, b, c}};
    return PC_OK;
}

/* The value of a term at regressor x (the same product order everywhere). */
static double term_value(const pc_poly_term *t, const double *x)
{
    double v = 1.0;
    for (size_t i = 0; i < PC_POLY_MAX_DEGREE && t->f[i]; i++) v *= x[t->f[i] - 1];
    return v;
}

void pc_poly_term_name(const pc_poly_term *t, const pc_tdl *tdl, char *buf, size_t cap)
{
    const size_t nu = tdl->in_last - tdl->in_first + 1, d = pc_poly_term_degree(t);
    if (cap == 0) return;
    buf[0] = '\0';
    if (d == 0) {
        snprintf(buf, cap, "1");
        return;
    }
    /* SysIdentPy's order: input factors first, then output factors, each
     * from the largest delay; a repeated factor as a power. */
    size_t k = 0;
    for (int pass = 0; pass < 2; pass++) {
        for (size_t i = 0; i < d;) {
            const unsigned f = t->f[pass == 0 ? d - 1 - i : i];
            size_t p = 1;
            while (i + p < d && t->f[pass == 0 ? d - 1 - i - p : i + p] == f) p++;
            const size_t col = f - 1;
            const int is_u = col < nu;
            if (is_u == (pass == 0)) {
                const size_t lag = is_u ? tdl->in_first + col : col - nu + 1;
                int w = p > 1 ? snprintf(buf + k, cap - k, "%s(k-%zu)^%zu", is_u ? "u" : "y", lag, p)
                              : snprintf(buf + k, cap - k, "%s(k-%zu)", is_u ? "u" : "y", lag);
                if (w < 0 || (size_t)w >= cap - k) return;
                k += (size_t)w;
            }
            i += p;
        }
    }
}

/* ---- the predictor ---- */

static double poly_eval(const pc_narx_predictor *p, const double *w, const double *x)
{
    const pc_poly *m = p->model;
    double s = 0.0;
    for (size_t j = 0; j < m->n_terms; j++) s += w[j] * term_value(&m->terms[j], x);
    return s;
}

static double poly_grad(const pc_narx_predictor *p, const double *w, const double *x,
                        double *scratch, double *gw, double *gx)
{
    (void)scratch;
    const pc_poly *m = p->model;
    if (gx) memset(gx, 0, m->n_in * sizeof *gx);
    double s = 0.0;
    for (size_t j = 0; j < m->n_terms; j++) {
        const pc_poly_term *t = &m->terms[j];
        const double v = term_value(t, x);
        s += w[j] * v;
        if (gw) gw[j] = v;
        if (!gx) continue;
        /* d/dx of the product: for each factor, the product of the others */
        const size_t d = pc_poly_term_degree(t);
        for (size_t a = 0; a < d; a++) {
            double o = 1.0;
            for (size_t b = 0; b < d; b++)
                if (b != a) o *= x[t->f[b] - 1];
            gx[t->f[a] - 1] += w[j] * o;
        }
    }
    return s;
}

int pc_narx_predictor_poly(pc_narx_predictor *p, const pc_poly *poly)
{
    if (!p || !poly || !poly->terms || poly->n_terms == 0) return PC_EINVAL;
    for (size_t j = 0; j < poly->n_terms; j++)
        if (!pc_poly_term_valid(&poly->terms[j], poly->n_in)) return PC_EINVAL;
    p->n_in = poly->n_in;
    p->n_param = poly->n_terms;
    p->n_scratch = 0;
    p->eval = poly_eval;
    p->grad = poly_grad;
    p->model = poly;
    return PC_OK;
}

/* ---- FROLS ---- */

/* The criterion of a model of n terms with residual energy rss on N rows. */
static double criterion(int which, double rss, size_t N, size_t n)
{
    const double Nd = (double)N, fit = Nd * log(rss / Nd);
    switch (which) {
    case PC_FROLS_BIC: return fit + (double)n * log(Nd);
    case PC_FROLS_FPE: return n < N ? fit + Nd * log((Nd + (double)n) / (Nd - (double)n)) : INFINITY;
    default: return fit + 2.0 * (double)n;
    }
}

int pc_frols(const pc_tdl *tdl, const pc_narx_segment *seg, size_t n_seg, const pc_frols_param *p,
             pc_frols_result *r)
{
    if (!tdl || !seg || n_seg == 0 || !p || !r || !r->terms || !r->err || !r->crit || !r->theta)
        return PC_EINVAL;
    if (p->degree == 0 || p->degree > PC_POLY_MAX_DEGREE || p->max_terms == 0) return PC_EINVAL;
    size_t N = 0;
    for (size_t s = 0; s < n_seg; s++) {
        if (seg[s].n == 0 || !seg[s].u || !seg[s].y) return PC_EINVAL;
        if (seg[s].n > SIZE_MAX - N) return PC_ENOMEM;
        N += seg[s].n;
    }
    if (N < p->max_terms + 1) return PC_ESHORT;
    const size_t nc = pc_tdl_ncols(tdl), M = pc_poly_ncandidates(nc, p->degree);
    /* the candidate matrix, column-major, must fit comfortably (2 GiB) */
    if (M == 0 || nc > 65535 || M > ((size_t)1 << 28) / N) return PC_ENOMEM;
    pc_poly_term *cand = malloc(M * sizeof *cand);
    double *W = malloc(M * N * sizeof *W), *d = malloc(N * sizeof *d), *x = malloc(nc * sizeof *x);
    double *ww = malloc(M * sizeof *ww), *ww0 = malloc(M * sizeof *ww0);
    double *A = calloc(p->max_terms * p->max_terms, sizeof *A), *g = malloc(p->max_terms * sizeof *g);
    size_t *pick = malloc(p->max_terms * sizeof *pick);
    char *used = calloc(M, 1);
    /* alpha[s * M + m]: the projection coefficient of candidate m on step s */
    double *alpha = malloc(p->max_terms * M * sizeof *alpha);
    int rc = (!cand || !W || !d || !x || !ww || !ww0 || !A || !g || !pick || !used || !alpha)
                 ? PC_ENOMEM : PC_OK;
    if (rc == PC_OK) rc = pc_poly_candidates(nc, p->degree, cand);
    /* the rows: candidate values and targets, segment by segment */
    size_t row = 0;
    for (size_t s = 0; s < n_seg && rc == PC_OK; s++) {
        const pc_narx_segment *g0 = &seg[s];
        if (g0->t0 < pc_tdl_maxdelay(tdl) || g0->t0 > g0->n_series || g0->n > g0->n_series - g0->t0) {
            rc = PC_ESHORT;
            break;
        }
        for (size_t k = 0; k < g0->n; k++, row++) {
            pc_tdl_row(tdl, g0->u, g0->y, g0->t0 + k, x);
            for (size_t m = 0; m < M; m++) W[m * N + row] = term_value(&cand[m], x);
            d[row] = g0->y[g0->t0 + k];
        }
    }
    double dd = 0.0;
    if (rc == PC_OK) {
        for (size_t i = 0; i < N; i++) dd += d[i] * d[i];
        for (size_t m = 0; m < M; m++) {
            double s2 = 0.0;
            for (size_t i = 0; i < N; i++) s2 += W[m * N + i] * W[m * N + i];
            ww[m] = ww0[m] = s2;
        }
        if (!(dd > 0)) rc = PC_ENUMERIC; /* all-zero targets: nothing to explain */
    }
    size_t steps = 0;
    double rss = dd;
    while (rc == PC_OK && steps < p->max_terms) {
        /* the candidate of largest ERR; a remaining part below 1e-12 of the
         * column's energy lies in the span already chosen */
        size_t best = M;
        double best_err = -1.0, best_g = 0.0;
        for (size_t m = 0; m < M; m++) {
            if (used[m] || !(ww[m] > 1e-12 * ww0[m])) continue;
            const double *wm = W + m * N;
            double wd = 0.0;
            for (size_t i = 0; i < N; i++) wd += wm[i] * d[i];
            const double gm = wd / ww[m], err = gm * wd / dd;
            if (err > best_err) best_err = err, best = m, best_g = gm;
        }
        if (best == M) break;
        used[best] = 1;
        pick[steps] = best;
        g[steps] = best_g;
        r->err[steps] = best_err;
        rss -= best_g * best_g * ww[best];
        /* orthogonalise the others against the chosen one */
        const double *q = W + best * N;
        for (size_t m = 0; m < M; m++) {
            if (used[m]) continue;
            double *wm = W + m * N, qw = 0.0;
            for (size_t i = 0; i < N; i++) qw += q[i] * wm[i];
            const double a = qw / ww[best];
            alpha[steps * M + m] = a;
            double s2 = 0.0;
            for (size_t i = 0; i < N; i++) wm[i] -= a * q[i], s2 += wm[i] * wm[i];
            ww[m] = s2;
        }
        steps++;
        /* the rest is rounding: further terms would fit it */
        if (!(rss > 1e-13 * dd)) break;
    }
    if (rc == PC_OK && steps == 0) rc = PC_ENUMERIC;
    if (rc == PC_OK) {
        /* the criterion over the steps, recomputed from the start (the
         * running rss above is the same sum) */
        double res = dd, best_c = INFINITY;
        size_t n_best = 1;
        for (size_t k = 0; k < steps; k++) {
            res -= g[k] * g[k] * ww[pick[k]];
            const double floor_ = 1e-300 > res ? 1e-300 : res;
            r->crit[k] = criterion(p->criterion == PC_FROLS_FIXED ? PC_FROLS_AIC : p->criterion,
                                   floor_, N, k + 1);
            if (p->criterion != PC_FROLS_FIXED && r->crit[k] < best_c) best_c = r->crit[k], n_best = k + 1;
        }
        if (p->criterion == PC_FROLS_FIXED) n_best = steps;
        /* back substitution: A theta = g, A unit upper triangular with
         * A[i][j] = alpha of the j-th pick on step i (i < j) */
        for (size_t i = 0; i < n_best; i++)
            for (size_t j = i + 1; j < n_best; j++) A[i * p->max_terms + j] = alpha[i * M + pick[j]];
        for (size_t i = n_best; i-- > 0;) {
            double t = g[i];
            for (size_t j = i + 1; j < n_best; j++) t -= A[i * p->max_terms + j] * r->theta[j];
            r->theta[i] = t;
        }
        for (size_t k = 0; k < steps; k++) r->terms[k] = cand[pick[k]];
        r->n_rows = N;
        r->n_candidates = M;
        r->n_steps = steps;
        r->n_terms = n_best;
    }
    free(cand), free(W), free(d), free(x), free(ww), free(ww0), free(A), free(g), free(pick);
    free(used), free(alpha);
    return rc;
}
