/* pc_resid.c -- the residual correlation tests of pc_resid.h (Billings and
 * Voon 1986; MATLAB resid).  The derived series (centred input, its square,
 * the residual's square, e*u) are built once, concatenated over the records;
 * each correlation is then a sum over the pairs within each record. */
#include "pc_resid.h"
#include "pc_err.h"
#include <math.h>
#include <stdlib.h>

static const char *const NAMES[PC_RESID_NTESTS] = {"ee", "ue", "u2e", "u2e2", "eeu", "ccf"};

const char *pc_resid_name(int test)
{
    return test >= 0 && test < PC_RESID_NTESTS ? NAMES[test] : NULL;
}

/* Lags of each test: ee 1..M, ue/u2e/u2e2/ccf -M..M, eeu 0..M. */
static void lag_range(int test, size_t lags, long *lo, long *hi)
{
    *hi = (long)lags;
    *lo = test == PC_RESID_EE ? 1 : test == PC_RESID_EEU ? 0 : -(long)lags;
}

size_t pc_resid_nlags(int test, size_t lags)
{
    if (test < 0 || test >= PC_RESID_NTESTS) return 0;
    long lo, hi;
    lag_range(test, lags, &lo, &hi);
    return (size_t)(hi - lo + 1);
}

/* The concatenated records: series x (N values) with record k at off[k],
 * n[k] samples. */
typedef struct {
    size_t n_rec;
    const size_t *off, *n;
} layout;

static void centre(double *x, size_t N)
{
    double m = 0.0;
    for (size_t i = 0; i < N; i++) m += x[i];
    m /= (double)N;
    for (size_t i = 0; i < N; i++) x[i] -= m;
}

static double sumsq(const double *x, size_t N)
{
    double s = 0.0;
    for (size_t i = 0; i < N; i++) s += x[i] * x[i];
    return s;
}

/* sum over the records of a(t - s) b(t), t and t - s within the record. */
static double lagged(const layout *L, const double *a, const double *b, long s)
{
    double sum = 0.0;
    for (size_t k = 0; k < L->n_rec; k++) {
        const double *ak = a + L->off[k], *bk = b + L->off[k];
        const size_t n = L->n[k], m = (size_t)labs(s);
        if (m >= n) continue;
        if (s >= 0)
            for (size_t t = m; t < n; t++) sum += ak[t - m] * bk[t];
        else
            for (size_t t = 0; t + m < n; t++) sum += ak[t + m] * bk[t];
    }
    return sum;
}

int pc_resid_compute(const pc_resid_series *s, size_t n_s, size_t lags, pc_resid_result *r,
                     double *const *curves)
{
    if (!s || !r || lags == 0) return PC_EINVAL;
    size_t N = 0, n_rec = 0;
    for (size_t k = 0; k < n_s; k++) {
        if (!s[k].u || !s[k].e) return PC_EINVAL;
        if (s[k].n > lags + 1) N += s[k].n, n_rec++;
    }
    if (n_rec == 0) return PC_ESHORT;
    size_t *off = malloc(n_rec * sizeof *off), *nn = malloc(n_rec * sizeof *nn);
    /* u', e', u2' = (u')^2 centred, e2 = (e')^2 centred, eu = e'u' centred */
    double *buf = malloc(5 * N * sizeof *buf);
    if (!off || !nn || !buf) {
        free(off), free(nn), free(buf);
        return PC_ENOMEM;
    }
    double *u = buf, *e = buf + N, *u2 = buf + 2 * N, *e2 = buf + 3 * N, *eu = buf + 4 * N;
    size_t pos = 0, j = 0;
    for (size_t k = 0; k < n_s; k++) {
        if (s[k].n <= lags + 1) continue;
        off[j] = pos, nn[j] = s[k].n, j++;
        for (size_t t = 0; t < s[k].n; t++) u[pos + t] = s[k].u[t], e[pos + t] = s[k].e[t];
        pos += s[k].n;
    }
    centre(u, N);
    centre(e, N);
    for (size_t i = 0; i < N; i++) u2[i] = u[i] * u[i], e2[i] = e[i] * e[i], eu[i] = e[i] * u[i];
    centre(u2, N);
    centre(e2, N);
    centre(eu, N);
    const layout L = {n_rec, off, nn};
    const double suu = sumsq(u, N), see = sumsq(e, N), su2 = sumsq(u2, N), se2 = sumsq(e2, N),
                 seu = sumsq(eu, N);
    /* Each test: the lagged series a, the other b, their norms, and the
     * extra shift (eeu pairs e(t) with (eu)(t-1-k)). */
    const struct { const double *a, *b; double na, nb; long shift; } T[PC_RESID_NTESTS] = {
        {e, e, see, see, 0}, {u, e, suu, see, 0}, {u2, e, su2, see, 0},
        {u2, e2, su2, se2, 0}, {eu, e, seu, see, 1}, {u, e, suu, see, 0},
    };
    /* MATLAB's cross-correlation band: P = sum_j rho_u(j) rho_e(j), j = -M..M. */
    double P = 1.0;
    if (suu > 0 && see > 0)
        for (size_t q = 1; q <= lags; q++)
            P += 2.0 * (lagged(&L, u, u, (long)q) / suu) * (lagged(&L, e, e, (long)q) / see);
    const double white = 1.96 / sqrt((double)N);
    r->n = N;
    r->lags = lags;
    for (int t = 0; t < PC_RESID_NTESTS; t++) {
        pc_resid_test *x = &r->test[t];
        lag_range(t, lags, &x->lag_lo, &x->lag_hi);
        x->band = t == PC_RESID_CCF ? 1.96 * sqrt(P > 0 ? P : 1.0) / sqrt((double)N) : white;
        x->max = NAN;
        x->max_lag = x->lag_lo;
        x->outside = 0;
        const double norm = sqrt(T[t].na * T[t].nb);
        double *curve = curves ? curves[t] : NULL;
        for (long k = x->lag_lo; k <= x->lag_hi; k++) {
            double c = norm > 0 ? lagged(&L, T[t].a, T[t].b, k + T[t].shift) / norm : NAN;
            if (curve) curve[k - x->lag_lo] = c;
            if (!isfinite(c)) continue;
            if (!(fabs(c) <= x->max)) x->max = fabs(c), x->max_lag = k; /* NAN max: first */
            if (fabs(c) > x->band) x->outside++;
        }
    }
    free(off), free(nn), free(buf);
    return PC_OK;
}
