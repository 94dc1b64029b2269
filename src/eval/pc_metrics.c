/* pc_metrics.c -- RMSE (eq. 14), R (eq. 15), the regression line of the
 * paper's Figs. 8-9 and the fit percentage, with two-pass (mean first) sums
 * for accuracy. */
#include "pc_metrics.h"
#include "pc_err.h"
#include <math.h>

int pc_metrics_rmse(const double *t, const double *y, size_t n, double *rmse)
{
    if (!t || !y || !rmse || n == 0) return PC_EINVAL;
    double s = 0.0;
    for (size_t l = 0; l < n; l++) {
        double e = t[l] - y[l];
        s += e * e;
    }
    *rmse = sqrt(s / (double)n);
    return PC_OK;
}

/* Centred second moments of t and y. */
static void moments(const double *t, const double *y, size_t n, double *mt, double *my,
                    double *stt, double *syy, double *sty)
{
    double a = 0.0, b = 0.0;
    for (size_t l = 0; l < n; l++) { a += t[l]; b += y[l]; }
    a /= (double)n;
    b /= (double)n;
    double tt = 0.0, yy = 0.0, ty = 0.0;
    for (size_t l = 0; l < n; l++) {
        double dt = t[l] - a, dy = y[l] - b;
        tt += dt * dt;
        yy += dy * dy;
        ty += dt * dy;
    }
    *mt = a; *my = b; *stt = tt; *syy = yy; *sty = ty;
}

int pc_metrics_r(const double *t, const double *y, size_t n, double *r)
{
    if (!t || !y || !r || n < 2) return PC_EINVAL;
    double mt, my, stt, syy, sty;
    moments(t, y, n, &mt, &my, &stt, &syy, &sty);
    if (!(stt > 0.0) || !(syy > 0.0)) return PC_ENUMERIC;
    *r = sty / sqrt(stt * syy);
    return PC_OK;
}

int pc_metrics_linfit(const double *t, const double *y, size_t n, double *a, double *b)
{
    if (!t || !y || !a || !b || n < 2) return PC_EINVAL;
    double mt, my, stt, syy, sty;
    moments(t, y, n, &mt, &my, &stt, &syy, &sty);
    if (!(stt > 0.0)) return PC_ENUMERIC;
    *a = sty / stt;
    *b = my - *a * mt;
    return PC_OK;
}

int pc_metrics_fit_pct(const double *t, const double *y, size_t n, double *fit)
{
    if (!t || !y || !fit || n == 0) return PC_EINVAL;
    double m = 0.0;
    for (size_t l = 0; l < n; l++) m += t[l];
    m /= (double)n;
    double se = 0.0, st = 0.0;
    for (size_t l = 0; l < n; l++) {
        double e = t[l] - y[l], d = t[l] - m;
        se += e * e;
        st += d * d;
    }
    if (!(st > 0.0)) return PC_ENUMERIC;
    *fit = 100.0 * (1.0 - sqrt(se) / sqrt(st));
    return PC_OK;
}

int pc_metrics_summarise(const double *t, const double *y, size_t n, double range,
                         pc_metrics_summary *s)
{
    if (!t || !y || !s || n == 0) return PC_EINVAL;
    s->n = n;
    pc_metrics_rmse(t, y, n, &s->nrmse);
    s->rmse = s->nrmse * range;
    if (n < 2 || pc_metrics_r(t, y, n, &s->r) != PC_OK) s->r = NAN;
    if (pc_metrics_fit_pct(t, y, n, &s->fit_pct) != PC_OK) s->fit_pct = NAN;
    return PC_OK;
}
