/* test_poly.c -- polynomial NARX and FROLS (pc_poly.h): the candidate set,
 * the predictor's derivatives against finite differences, and FROLS
 * recovering the terms and coefficients of systems whose terms are known:
 *   Billings (2013), the FROLS example of chapter 3 (also the example of
 *   matlab-narmaxtool): y(k) = -0.605 y(k-1) - 0.163 y(k-2)^2 + 0.588 u(k-1)
 *   - 0.240 u(k-2) + e(k), u uniform on [-1, 1];
 *   SysIdentPy's get_siso_data system ("Your first model"): y(k) = 0.2
 *   y(k-1) + 0.1 y(k-1) u(k-1) + 0.9 u(k-1) + e(k);
 *   a cubic: y(k) = 0.5 y(k-1) + 0.8 u(k-1) - 0.3 u(k-1)^3 + e(k).
 * Coefficient tolerances: 5 standard errors of least squares at the noise
 * used (sigma 0.02, N 1000: about 0.003 for these regressors), rounded up to
 * 0.015. */
#include "pc_err.h"
#include "pc_fit.h"
#include "pc_poly.h"
#include "pc_rng.h"
#include "pc_test.h"
#include <stdlib.h>
#include <string.h>

enum { N = 1000 };
static double u[N], y[N];

/* The terms of the result as names, sorted, joined by ' '. */
static void names(const pc_frols_result *r, const pc_tdl *tdl, char *out, size_t cap)
{
    char nm[16][48];
    size_t n = r->n_terms < 16 ? r->n_terms : 16;
    for (size_t i = 0; i < n; i++) pc_poly_term_name(&r->terms[i], tdl, nm[i], sizeof nm[i]);
    qsort(nm, n, sizeof nm[0], (int (*)(const void *, const void *))strcmp);
    out[0] = '\0';
    for (size_t i = 0; i < n; i++) {
        strncat(out, nm[i], cap - strlen(out) - 1);
        if (i + 1 < n) strncat(out, " ", cap - strlen(out) - 1);
    }
}

/* The coefficient of the term called `name`, or NAN. */
static double coef(const pc_frols_result *r, const pc_tdl *tdl, const char *name)
{
    char nm[48];
    for (size_t i = 0; i < r->n_terms; i++) {
        pc_poly_term_name(&r->terms[i], tdl, nm, sizeof nm);
        if (!strcmp(nm, name)) return r->theta[i];
    }
    return NAN;
}

static int frols(const pc_tdl *tdl, size_t degree, size_t max_terms, int crit, pc_frols_result *r)
{
    static pc_poly_term terms[64];
    static double err[64], c[64], theta[64];
    *r = (pc_frols_result){0, 0, 0, 0, terms, err, c, theta};
    pc_narx_segment s = {u, y, N, pc_tdl_maxdelay(tdl), N - pc_tdl_maxdelay(tdl)};
    pc_frols_param p = {degree, max_terms, crit};
    return pc_frols(tdl, &s, 1, &p, r);
}

int main(void)
{
    pc_rng rng;
    pc_rng_seed(&rng, 1986);
    pc_tdl tdl;
    pc_tdl_init(&tdl, 1, 2, 2); /* u(k-1), u(k-2), y(k-1), y(k-2) */

    /* ---- candidates ---- */
    pc_test_ok(pc_poly_ncandidates(4, 2) == 15 && pc_poly_ncandidates(4, 3) == 35 &&
                   pc_poly_ncandidates(4, 0) == 1 && pc_poly_ncandidates(4, 4) == 0,
               "poly_ncandidates");
    pc_poly_term cand[35];
    pc_poly_candidates(4, 3, cand);
    int ok = 1;
    for (size_t i = 0; i < 35; i++) {
        ok &= pc_poly_term_valid(&cand[i], 4);
        for (size_t j = 0; j < i; j++) ok &= memcmp(&cand[i], &cand[j], sizeof cand[i]) != 0;
    }
    pc_test_ok(ok && pc_poly_term_degree(&cand[0]) == 0 && pc_poly_term_degree(&cand[34]) == 3,
               "poly_candidates_distinct_valid");
    char nm[64];
    pc_poly_term t1 = {{4, 3, 0}}, t2 = {{3, 1, 0}}, t3 = {{1, 1, 1}}, t0 = {{0, 0, 0}};
    pc_poly_term_name(&t1, &tdl, nm, sizeof nm);
    pc_test_ok(!strcmp(nm, "y(k-2)y(k-1)"), "poly_name_yy got=%s", nm);
    pc_poly_term_name(&t2, &tdl, nm, sizeof nm);
    pc_test_ok(!strcmp(nm, "u(k-1)y(k-1)"), "poly_name_uy got=%s", nm);
    pc_poly_term_name(&t3, &tdl, nm, sizeof nm);
    pc_test_ok(!strcmp(nm, "u(k-1)^3"), "poly_name_power got=%s", nm);
    pc_poly_term_name(&t0, &tdl, nm, sizeof nm);
    pc_test_ok(!strcmp(nm, "1"), "poly_name_constant got=%s", nm);
    pc_poly_term bad = {{1, 2, 0}};
    pc_test_ok(!pc_poly_term_valid(&bad, 4) && !pc_poly_term_valid(&(pc_poly_term){{5, 0, 0}}, 4),
               "poly_term_invalid_refused");

    /* ---- the predictor: value and derivatives ---- */
    pc_poly poly = {4, 35, cand};
    pc_narx_predictor pred;
    pc_test_ok(pc_narx_predictor_poly(&pred, &poly) == PC_OK && pred.n_param == 35, "poly_predictor");
    double w[35], x[4] = {0.3, -0.7, 0.45, 1.2}, gw[35], gx[4], worst = 0;
    for (size_t j = 0; j < 35; j++) w[j] = pc_rng_uniform_range(&rng, -1, 1);
    double v = pred.grad(&pred, w, x, NULL, gw, gx);
    pc_test_ok(v == pred.eval(&pred, w, x), "poly_grad_value_equals_eval");
    for (size_t i = 0; i < 4; i++) {
        double xp[4], xm[4], h = 1e-6;
        memcpy(xp, x, sizeof x), memcpy(xm, x, sizeof x);
        xp[i] += h, xm[i] -= h;
        worst = fmax(worst, fabs((pred.eval(&pred, w, xp) - pred.eval(&pred, w, xm)) / (2 * h) - gx[i]));
    }
    /* central differences of a cubic: error h^2 |f'''| / 6, about 1e-11 */
    pc_test_ok(worst < 1e-8, "poly_grad_x_finite_differences maxerr=%.3g tol=1e-8", worst);
    double dw = 0;
    for (size_t j = 0; j < 35; j++) {
        pc_poly one = {4, 1, &cand[j]};
        pc_narx_predictor p1;
        pc_narx_predictor_poly(&p1, &one);
        double w1 = 1.0;
        dw = fmax(dw, fabs(p1.eval(&p1, &w1, x) - gw[j]));
    }
    pc_test_ok(dw == 0, "poly_grad_w_is_term_value");

    /* ---- Billings' example ---- */
    double e_sd = 0.02;
    for (size_t k = 0; k < N; k++) {
        u[k] = pc_rng_uniform_range(&rng, -1, 1);
        double yk = e_sd * pc_rng_gauss(&rng);
        if (k >= 1) yk += -0.605 * y[k - 1] + 0.588 * u[k - 1];
        if (k >= 2) yk += -0.163 * y[k - 2] * y[k - 2] - 0.240 * u[k - 2];
        y[k] = yk;
    }
    pc_frols_result r;
    char got[512];
    /* BIC (the default of pcfit); AIC's lighter penalty keeps a spurious
     * fifth term here (checked below) */
    int rc = frols(&tdl, 2, 10, PC_FROLS_BIC, &r);
    names(&r, &tdl, got, sizeof got);
    pc_test_ok(rc == PC_OK && !strcmp(got, "u(k-1) u(k-2) y(k-1) y(k-2)^2") && r.n_candidates == 15,
               "frols_billings_terms got='%s' n=%zu", got, r.n_terms);
    pc_test_abs(coef(&r, &tdl, "y(k-1)"), -0.605, 0.015, "frols_billings_theta_y1");
    pc_test_abs(coef(&r, &tdl, "y(k-2)^2"), -0.163, 0.015, "frols_billings_theta_y2sq");
    pc_test_abs(coef(&r, &tdl, "u(k-1)"), 0.588, 0.015, "frols_billings_theta_u1");
    pc_test_abs(coef(&r, &tdl, "u(k-2)"), -0.240, 0.015, "frols_billings_theta_u2");
    /* the ERRs explain the output's energy up to the noise's */
    double sum = 0;
    for (size_t i = 0; i < r.n_terms; i++) sum += r.err[i];
    pc_test_ok(sum > 0.99 && sum < 1, "frols_billings_err_sum got=%.6f", sum);
    /* the back-substituted coefficients are the least-squares ones */
    {
        static double X[N * 16], d[N];
        size_t n = N - 2;
        for (size_t k = 0; k < n; k++) {
            double xr[4];
            pc_tdl_row(&tdl, u, y, k + 2, xr);
            for (size_t j = 0; j < r.n_terms; j++) {
                pc_poly one = {4, 1, &r.terms[j]};
                pc_narx_predictor p1;
                pc_narx_predictor_poly(&p1, &one);
                double w1 = 1.0;
                X[k * r.n_terms + j] = p1.eval(&p1, &w1, xr);
            }
            d[k] = y[k + 2];
        }
        double beta[16];
        pc_fit_ls(X, n, r.n_terms, d, beta);
        double dmax = 0;
        for (size_t j = 0; j < r.n_terms; j++) dmax = fmax(dmax, fabs(beta[j] - r.theta[j]));
        /* the normal equations against Gram-Schmidt, cond of a few: 1e-12 */
        pc_test_ok(dmax < 1e-10, "frols_theta_is_least_squares maxdiff=%.3g tol=1e-10", dmax);
    }
    /* AIC and FPE keep the four and may add small ones; FIXED takes max_terms */
    rc = frols(&tdl, 2, 10, PC_FROLS_AIC, &r);
    double extra = 0;
    for (size_t i = 4; i < r.n_terms; i++) extra = fmax(extra, fabs(r.theta[i]));
    pc_test_ok(rc == PC_OK && r.n_terms >= 4 && r.n_terms <= 6 && extra < 0.02,
               "frols_billings_aic n=%zu largest_extra=%.3g", r.n_terms, extra);
    rc = frols(&tdl, 2, 10, PC_FROLS_FPE, &r);
    pc_test_ok(rc == PC_OK && r.n_terms >= 4, "frols_billings_fpe n=%zu", r.n_terms);
    rc = frols(&tdl, 2, 6, PC_FROLS_FIXED, &r);
    pc_test_ok(rc == PC_OK && r.n_terms == 6 && r.n_steps == 6, "frols_fixed_terms n=%zu", r.n_terms);
    /* the first four steps are the true terms */
    rc = frols(&tdl, 2, 10, PC_FROLS_FIXED, &r);
    pc_frols_result r4 = r;
    r4.n_terms = 4;
    names(&r4, &tdl, got, sizeof got);
    pc_test_ok(!strcmp(got, "u(k-1) u(k-2) y(k-1) y(k-2)^2"), "frols_true_terms_first got='%s'", got);

    /* ---- SysIdentPy's get_siso_data system ---- */
    for (size_t k = 0; k < N; k++) {
        u[k] = pc_rng_gauss(&rng);
        y[k] = e_sd * pc_rng_gauss(&rng);
        if (k >= 1) y[k] += 0.2 * y[k - 1] + 0.1 * y[k - 1] * u[k - 1] + 0.9 * u[k - 1];
    }
    rc = frols(&tdl, 2, 10, PC_FROLS_AIC, &r);
    names(&r, &tdl, got, sizeof got);
    pc_test_ok(rc == PC_OK && !strcmp(got, "u(k-1) u(k-1)y(k-1) y(k-1)"), "frols_sysidentpy_terms got='%s'", got);
    pc_test_abs(coef(&r, &tdl, "u(k-1)y(k-1)"), 0.1, 0.015, "frols_sysidentpy_theta_uy");

    /* ---- a cubic term (degree 3) ---- */
    for (size_t k = 0; k < N; k++) {
        u[k] = pc_rng_uniform_range(&rng, -1.5, 1.5);
        y[k] = e_sd * pc_rng_gauss(&rng);
        if (k >= 1) y[k] += 0.5 * y[k - 1] + 0.8 * u[k - 1] - 0.3 * u[k - 1] * u[k - 1] * u[k - 1];
    }
    rc = frols(&tdl, 3, 12, PC_FROLS_BIC, &r);
    names(&r, &tdl, got, sizeof got);
    pc_test_ok(rc == PC_OK && !strcmp(got, "u(k-1) u(k-1)^3 y(k-1)") && r.n_candidates == 35,
               "frols_cubic_terms got='%s'", got);
    pc_test_abs(coef(&r, &tdl, "u(k-1)^3"), -0.3, 0.015, "frols_cubic_theta");
    /* degree 2 cannot hold it: its best criterion is far worse */
    const double bic3 = r.crit[r.n_terms - 1];
    pc_frols_result r2;
    rc = frols(&tdl, 2, 12, PC_FROLS_BIC, &r2);
    pc_test_ok(rc == PC_OK && r2.crit[r2.n_terms - 1] > bic3 + 100,
               "frols_degree2_worse_on_cubic bic2=%.1f bic3=%.1f", r2.crit[r2.n_terms - 1], bic3);

    /* ---- an exact system: the selection stops at rounding ---- */
    for (size_t k = 0; k < N; k++) y[k] = k ? 0.5 * y[k - 1] + u[k - 1] : 0;
    rc = frols(&tdl, 2, 10, PC_FROLS_AIC, &r);
    names(&r, &tdl, got, sizeof got);
    pc_test_ok(rc == PC_OK && !strcmp(got, "u(k-1) y(k-1)") && r.n_steps == 2, "frols_exact_stops got='%s' steps=%zu", got, r.n_steps);

    /* ---- errors ---- */
    pc_frols_param p = {0, 5, PC_FROLS_AIC};
    pc_narx_segment s = {u, y, N, 2, N - 2};
    pc_test_ok(pc_frols(&tdl, &s, 1, &p, &r) == PC_EINVAL, "frols_err_degree0");
    p.degree = 4;
    pc_test_ok(pc_frols(&tdl, &s, 1, &p, &r) == PC_EINVAL, "frols_err_degree4");
    p.degree = 2, p.max_terms = 0;
    pc_test_ok(pc_frols(&tdl, &s, 1, &p, &r) == PC_EINVAL, "frols_err_no_terms");
    p.max_terms = 5;
    pc_narx_segment s2 = {u, y, N, 1, 10};
    pc_test_ok(pc_frols(&tdl, &s2, 1, &p, &r) == PC_ESHORT, "frols_err_delay_lines");
    pc_narx_segment s3 = {u, y, N, 2, 4};
    pc_test_ok(pc_frols(&tdl, &s3, 1, &p, &r) == PC_ESHORT, "frols_err_too_few_rows");
    return pc_test_summary();
}
