/* test_resid.c -- the residual correlation tests (pc_resid.h): each
 * correlation against a direct sum written out here, records never paired
 * across their boundary, white residuals inside their bands, and each test
 * flagging the term it is made to catch (a missed input lag: ue; a missed
 * even nonlinearity: u2e, not ue; a missed e*u cross term: eeu, not ee); and
 * MATLAB's cross-correlation band widening for coloured series. */
#include "pc_err.h"
#include "pc_resid.h"
#include "pc_rng.h"
#include "pc_test.h"
#include <stdlib.h>
#include <string.h>

enum { N = 4000, M = 10 };

/* corr(a(t-k), b(t)) over one record, means removed: the definition. */
static double direct(const double *a, const double *b, size_t n, long k)
{
    double ma = 0, mb = 0, saa = 0, sbb = 0, sab = 0;
    for (size_t t = 0; t < n; t++) ma += a[t], mb += b[t];
    ma /= (double)n, mb /= (double)n;
    for (size_t t = 0; t < n; t++) saa += (a[t] - ma) * (a[t] - ma), sbb += (b[t] - mb) * (b[t] - mb);
    for (size_t t = 0; t < n; t++) {
        long s = (long)t - k;
        if (s >= 0 && s < (long)n) sab += (a[s] - ma) * (b[t] - mb);
    }
    return sab / sqrt(saa * sbb);
}

static double u[N], e[N], w[N], sq[N], ue[N];

static void run(const double *uu, const double *ee, size_t n, pc_resid_result *r, double **curves)
{
    pc_resid_series s = {uu, ee, n};
    int rc = pc_resid_compute(&s, 1, M, r, curves);
    if (rc) printf("FAIL resid_compute rc=%d\n", rc);
}

int main(void)
{
    pc_rng rng;
    pc_rng_seed(&rng, 2013);
    for (size_t t = 0; t < N; t++) u[t] = pc_rng_gauss(&rng), w[t] = pc_rng_gauss(&rng);

    /* ---- every curve against the definition ---- */
    double mu = 0;
    for (size_t t = 0; t < N; t++) mu += u[t];
    mu /= N;
    for (size_t t = 0; t < N; t++) {
        e[t] = w[t] + 0.3 * (t ? w[t - 1] : 0);
        double c = u[t] - mu;
        sq[t] = c * c;
    }
    double me = 0;
    for (size_t t = 0; t < N; t++) me += e[t];
    me /= N;
    double e2[N];
    for (size_t t = 0; t < N; t++) e2[t] = (e[t] - me) * (e[t] - me), ue[t] = (e[t] - me) * (u[t] - mu);
    double *curves[PC_RESID_NTESTS], store[PC_RESID_NTESTS][2 * M + 1];
    for (int k = 0; k < PC_RESID_NTESTS; k++) curves[k] = store[k];
    pc_resid_result r;
    run(u, e, N, &r, curves);
    double worst = 0;
    for (long k = 1; k <= M; k++) worst = fmax(worst, fabs(store[PC_RESID_EE][k - 1] - direct(e, e, N, k)));
    for (long k = -M; k <= M; k++) {
        worst = fmax(worst, fabs(store[PC_RESID_UE][k + M] - direct(u, e, N, k)));
        worst = fmax(worst, fabs(store[PC_RESID_U2E][k + M] - direct(sq, e, N, k)));
        worst = fmax(worst, fabs(store[PC_RESID_U2E2][k + M] - direct(sq, e2, N, k)));
        worst = fmax(worst, fabs(store[PC_RESID_CCF][k + M] - direct(u, e, N, k)));
    }
    for (long k = 0; k <= M; k++) worst = fmax(worst, fabs(store[PC_RESID_EEU][k] - direct(ue, e, N, k + 1)));
    /* the same sums in another order: a few units in the last place */
    pc_test_ok(worst < 1e-12, "resid_curves_equal_definition maxdiff=%.3g tol=1e-12", worst);
    pc_test_ok(r.n == N && r.lags == M && r.test[PC_RESID_EE].lag_lo == 1 &&
                   r.test[PC_RESID_UE].lag_lo == -M && r.test[PC_RESID_EEU].lag_lo == 0 &&
                   pc_resid_nlags(PC_RESID_UE, M) == 2 * M + 1 && pc_resid_nlags(PC_RESID_EE, M) == M,
               "resid_lag_ranges");
    pc_test_abs(r.test[PC_RESID_EE].band, 1.96 / sqrt(N), 1e-15, "resid_band_white");
    /* e is MA(1), u white: rho_u(j) = 0 for j != 0 in expectation, so P is
     * about 1 and the ccf band about the white one */
    pc_test_rel(r.test[PC_RESID_CCF].band, 1.96 / sqrt(N), 0.1, "resid_ccf_band_white_input");
    /* ... and ee flags the MA(1) term at lag 1 (0.3 / 1.09 = 0.275) */
    pc_test_ok(r.test[PC_RESID_EE].max_lag == 1 && fabs(r.test[PC_RESID_EE].max - 0.275) < 0.05,
               "resid_ee_flags_ma1 max=%.4g lag=%ld want=0.275 tol=0.05", r.test[PC_RESID_EE].max,
               r.test[PC_RESID_EE].max_lag);

    /* ---- white residuals, independent of u: inside the bands ---- */
    run(u, w, N, &r, NULL);
    size_t out = 0, lags = 0;
    for (int k = 0; k < PC_RESID_NTESTS; k++) out += r.test[k].outside, lags += pc_resid_nlags(k, M);
    /* 5 % of the 105 lags by chance is 5; more than 14 has probability
     * about 0.1 % (binomial), and the seed is fixed */
    pc_test_ok(out <= 14, "resid_white_mostly_in_band outside=%zu of %zu bound=14", out, lags);

    /* ---- each test flags what it is for ---- */
    /* a missed linear input lag: e = w + 0.5 u(t-2) */
    for (size_t t = 0; t < N; t++) e[t] = w[t] + (t >= 2 ? 0.5 * u[t - 2] : 0);
    run(u, e, N, &r, NULL);
    pc_test_ok(r.test[PC_RESID_UE].max_lag == 2 && r.test[PC_RESID_UE].max > 0.4 &&
                   r.test[PC_RESID_UE].max > 5 * r.test[PC_RESID_UE].band,
               "resid_ue_flags_missed_input_lag max=%.3g lag=%ld", r.test[PC_RESID_UE].max,
               r.test[PC_RESID_UE].max_lag);
    /* a missed even nonlinearity: e = w + 0.5 (u(t-1)^2 - 1); symmetric u:
     * no linear correlation, so ue cannot see it */
    for (size_t t = 0; t < N; t++) e[t] = w[t] + (t >= 1 ? 0.5 * (u[t - 1] * u[t - 1] - 1) : 0);
    run(u, e, N, &r, NULL);
    pc_test_ok(r.test[PC_RESID_U2E].max_lag == 1 && r.test[PC_RESID_U2E].max > 5 * r.test[PC_RESID_U2E].band,
               "resid_u2e_flags_missed_square max=%.3g lag=%ld", r.test[PC_RESID_U2E].max,
               r.test[PC_RESID_U2E].max_lag);
    pc_test_ok(r.test[PC_RESID_UE].max < 2 * r.test[PC_RESID_UE].band,
               "resid_ue_blind_to_square max=%.3g band=%.3g", r.test[PC_RESID_UE].max,
               r.test[PC_RESID_UE].band);
    /* a missed cross term of noise and input: e = w + 0.8 w(t-1) u(t-1);
     * e is white (E[w(t-1)^2 u(t-1)] = 0), so only eeu sees it */
    for (size_t t = 0; t < N; t++) e[t] = w[t] + (t >= 1 ? 0.8 * w[t - 1] * u[t - 1] : 0);
    run(u, e, N, &r, NULL);
    pc_test_ok(r.test[PC_RESID_EEU].max_lag == 0 && r.test[PC_RESID_EEU].max > 5 * r.test[PC_RESID_EEU].band,
               "resid_eeu_flags_cross_term max=%.3g lag=%ld", r.test[PC_RESID_EEU].max,
               r.test[PC_RESID_EEU].max_lag);
    pc_test_ok(r.test[PC_RESID_EE].max < 2 * r.test[PC_RESID_EE].band,
               "resid_ee_blind_to_cross_term max=%.3g band=%.3g", r.test[PC_RESID_EE].max,
               r.test[PC_RESID_EE].band);

    /* ---- MATLAB's band widens for coloured input and residual ---- */
    static double uc[N], ec[N];
    for (size_t t = 0; t < N; t++) {
        uc[t] = (t ? 0.9 * uc[t - 1] : 0) + u[t];
        ec[t] = (t ? 0.9 * ec[t - 1] : 0) + w[t];
    }
    run(uc, ec, N, &r, NULL);
    /* P = 1 + 2 sum_j 0.81^j over j <= 10, about 8.1: the band about 2.8 times */
    double ratio = r.test[PC_RESID_CCF].band / r.test[PC_RESID_UE].band;
    pc_test_ok(ratio > 2.0 && ratio < 3.5, "resid_ccf_band_coloured ratio=%.3g want=2.8 tol=(2,3.5)", ratio);

    /* ---- two records: no pair crosses the boundary ---- */
    pc_resid_series two[2] = {{u, e, N / 2}, {u + N / 2, e + N / 2, N / 2}};
    double c2[2 * M + 1];
    double *cv[PC_RESID_NTESTS] = {NULL, c2, NULL, NULL, NULL, NULL};
    pc_resid_compute(two, 2, M, &r, cv);
    /* lag 3 by hand: the pairs of each half, pooled means */
    double mu2 = 0, me2 = 0, suu = 0, see = 0, sue = 0;
    for (size_t t = 0; t < N; t++) mu2 += u[t], me2 += e[t];
    mu2 /= N, me2 /= N;
    for (size_t t = 0; t < N; t++) suu += (u[t] - mu2) * (u[t] - mu2), see += (e[t] - me2) * (e[t] - me2);
    for (size_t h = 0; h < 2; h++)
        for (size_t t = 3; t < N / 2; t++) sue += (u[h * N / 2 + t - 3] - mu2) * (e[h * N / 2 + t] - me2);
    pc_test_abs(c2[M + 3], sue / sqrt(suu * see), 1e-12, "resid_records_not_paired_across");

    /* ---- errors ---- */
    pc_resid_series s1 = {u, w, N};
    pc_test_ok(pc_resid_compute(&s1, 1, 0, &r, NULL) == PC_EINVAL, "resid_err_zero_lags");
    pc_resid_series s2 = {u, w, M + 1};
    pc_test_ok(pc_resid_compute(&s2, 1, M, &r, NULL) == PC_ESHORT, "resid_err_too_short");
    pc_resid_series s3 = {NULL, w, N};
    pc_test_ok(pc_resid_compute(&s3, 1, M, &r, NULL) == PC_EINVAL, "resid_err_null");
    static double zero[N];
    run(u, zero, N, &r, NULL);
    pc_test_ok(isnan(r.test[PC_RESID_EE].max) && r.test[PC_RESID_EE].outside == 0,
               "resid_constant_residual_undefined");
    pc_test_ok(pc_resid_name(PC_RESID_U2E2) && !strcmp(pc_resid_name(PC_RESID_U2E2), "u2e2") &&
                   !pc_resid_name(PC_RESID_NTESTS), "resid_names");
    return pc_test_summary();
}
