/* test_sim_general.c -- the general run of the simulator (pc_sim_run_ex):
 * the paper's path unchanged bit for bit, any start time, the irregularity
 * along the track sampled at every RK4 stage (against an adaptive
 * Dormand-Prince solve of the exact component sum), one-sided contact
 * (against Dormand-Prince with event location written here, and its
 * convergence order), the deviation system and one-sample maps, linearity of
 * the two-sided model at 0.5-50 mm, the stiffness period and mean, and the
 * error paths. */
#include "pc_data.h"
#include "pc_err.h"
#include "pc_rng.h"
#include "pc_sim.h"
#include "pc_test.h"
#include "pc_track.h"
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

/* ---- an independent reference: eqs. (1)-(4) written out again ---------------- */

/* The irregularity the reference sees: a per-sample value plus, if set, a sum
 * of cosines along the track evaluated exactly at x = x0 + v t. */
typedef struct {
    double u_hold;                  /* held value (m) */
    const pc_track_comps *comps;    /* track components, or NULL */
    double x0, v;                   /* track position x0 + v t */
    int one_sided;                  /* 1: no force while the head is off */
    int in_contact;                 /* the mode (one-sided only) */
} ref_input;

static double ref_u(const ref_input *in, double t)
{
    return in->u_hold + (in->comps ? pc_track_comps_eval(in->comps, in->x0 + in->v * t) : 0.0);
}

static double ref_k(double t)
{
    const double v = 250 / 3.6, L = 60, L1 = 8;
    double f1 = cos(2 * PI * v * t / L), f2 = cos(2 * PI * v * t / L1),
           f3 = cos(PI * v * t / L), f4 = cos(PI * v * t / L1);
    return 1925 * (1 + 0.0755 * f1 - 0.0735 * f2 - 0.1459 * f1 * f1 - 0.0575 * f3 * f3 +
                   0.0699 * f4 * f4);
}

/* The gap function: positive while the spring is compressed. */
static double ref_g(const ref_input *in, double t, const double *x)
{
    return ref_k(t) * (x[0] + ref_u(in, t));
}

static void ref_rhs(const ref_input *in, double t, const double *x, double *dx)
{
    double fc = ref_g(in, t, x);
    if (in->one_sided && !in->in_contact) fc = 0.0;
    dx[0] = x[3], dx[1] = x[4], dx[2] = x[5];
    dx[3] = (-2650 * (x[0] - x[1]) - 100 * (x[3] - x[4]) - fc) / 6.21;
    dx[4] = (-2650 * (x[1] - x[0]) - 10000 * (x[1] - x[2]) - 100 * (x[4] - x[3]) -
             100 * (x[4] - x[5])) / 7.0;
    dx[5] = (-10000 * (x[2] - x[1]) - 100 * (x[5] - x[4]) - 70 * x[5] + 90) / 12.0;
}

/* One Dormand-Prince 5(4) step of length h from (t, x): the fifth-order
 * solution into y, the error estimate's scaled norm returned. */
static double dp_step(const ref_input *in, double t, const double *x, double h, double tol,
                      double *y)
{
    static const double c[7] = {0, 1. / 5, 3. / 10, 4. / 5, 8. / 9, 1, 1};
    static const double a[7][6] = {
        {0},
        {1. / 5},
        {3. / 40, 9. / 40},
        {44. / 45, -56. / 15, 32. / 9},
        {19372. / 6561, -25360. / 2187, 64448. / 6561, -212. / 729},
        {9017. / 3168, -355. / 33, 46732. / 5247, 49. / 176, -5103. / 18656},
        {35. / 384, 0, 500. / 1113, 125. / 192, -2187. / 6784, 11. / 84}};
    static const double e[7] = {71. / 57600, 0, -71. / 16695, 71. / 1920,
                                -17253. / 339200, 22. / 525, -1. / 40};
    double k[7][6], s[6];
    for (int st = 0; st < 7; st++) {
        for (int j = 0; j < 6; j++) {
            s[j] = x[j];
            for (int q = 0; q < st; q++) s[j] += h * a[st][q] * k[q][j];
        }
        ref_rhs(in, t + c[st] * h, s, k[st]);
    }
    double err = 0;
    for (int j = 0; j < 6; j++) {
        y[j] = s[j]; /* stage 7's input is the fifth-order solution */
        double ej = 0;
        for (int st = 0; st < 7; st++) ej += h * e[st] * k[st][j];
        err = fmax(err, fabs(ej) / (tol * (1e-3 + fabs(x[j]))));
    }
    return err;
}

/* Integrate [t0, t1] adaptively; with one-sided contact, every change of
 * sign of the gap ends a step at the switch, located by bisection on the
 * step length (to 1e-15 s), and flips the mode, so that no step straddles a
 * kink of the right-hand side.  Returns the number of switches. */
static int dp_integrate(ref_input *in, double t0, double t1, double *x, double tol)
{
    double t = t0, h = (t1 - t0) / 10, y[6];
    int switches = 0;
    while (t1 - t > 1e-15) {
        if (t + h > t1) h = t1 - t;
        double err = dp_step(in, t, x, h, tol, y);
        if (err <= 1.0) {
            if (in->one_sided) {
                double g = ref_g(in, t + h, y);
                int crossed = in->in_contact ? g < 0 : g > 0;
                if (crossed) {
                    double lo = 0, hi = h;
                    for (int it = 0; it < 200 && hi - lo > 1e-15; it++) {
                        double mid = 0.5 * (lo + hi);
                        dp_step(in, t, x, mid, tol, y);
                        double gm = ref_g(in, t + mid, y);
                        if (in->in_contact ? gm < 0 : gm > 0) hi = mid;
                        else lo = mid;
                    }
                    dp_step(in, t, x, hi, tol, y);
                    t += hi;
                    memcpy(x, y, sizeof y);
                    in->in_contact = !in->in_contact;
                    switches++;
                    h = fmax(h * 0.1, 1e-9);
                    continue;
                }
            }
            t += h;
            memcpy(x, y, sizeof y);
        }
        h *= fmin(5.0, fmax(0.2, 0.9 * pow(err > 0 ? err : 1e-10, -0.2)));
    }
    return switches;
}

/* The reference record: n samples at 100 Hz from the static equilibrium, u
 * held per sample (u_m) plus the track components; returns the force at each
 * sample time (0 while off the wire) and counts the samples off the wire. */
static int ref_record(const double *u_m, const pc_track_comps *comps, double x0, int one_sided,
                      size_t n, double *fc, size_t *n_off)
{
    ref_input in = {0, comps, x0, 250 / 3.6, one_sided, 1};
    double x[6];
    in.u_hold = u_m ? u_m[0] : 0;
    pc_sim_params p;
    pc_sim_params_default(&p);
    pc_sim_equilibrium(&p, ref_k(0), ref_u(&in, 0), x);
    int switches = 0;
    *n_off = 0;
    for (size_t i = 0; i < n; i++) {
        double t = i / 100.0;
        in.u_hold = u_m ? u_m[i] : 0;
        double g = ref_g(&in, t, x);
        /* A held value that jumps at the sample time can open or close the
         * contact there. */
        if (one_sided) in.in_contact = g >= 0;
        fc[i] = one_sided && g < 0 ? 0.0 : g;
        *n_off += g < 0;
        if (i + 1 < n) switches += dp_integrate(&in, t, (i + 1) / 100.0, x, 1e-12);
    }
    return switches;
}

/* ---- the paper's path and the general loop --------------------------------------- */
static void test_paper_path(void)
{
    pc_sim_params p;
    pc_sim_params_default(&p);
    const size_t n = 500;
    pc_rng r;
    pc_rng_seed(&r, 2385);
    double *u = malloc(n * sizeof *u), *a = malloc(n * sizeof *a), *b = malloc(n * sizeof *b),
           *sa = malloc(6 * n * sizeof *sa), *sb = malloc(6 * n * sizeof *sb);
    pc_data_irregularity(&r, 5e-4, n, u);
    pc_sim_run(&p, u, n, 100, 100, a, sa);
    pc_sim_input in;
    pc_sim_input_default(&in);
    in.u_m = u;
    pc_sim_info info = {99};
    int rc = pc_sim_run_ex(&p, &in, n, 100, 100, b, sb, &info);
    pc_test_ok(rc == PC_OK && memcmp(a, b, n * sizeof *a) == 0 &&
                   memcmp(sa, sb, 6 * n * sizeof *sa) == 0 && info.n_loss == 0,
               "sim_run_ex_default_is_pc_sim_run_bit_for_bit");
    /* The general loop (forced by a track of zeros) computes the same
     * operations: bit for bit as well. */
    double zx[2] = {-10, 1e4}, zu[2] = {0, 0};
    pc_track zero;
    char err[128];
    pc_track_from_points(zx, zu, 2, &zero, err, sizeof err);
    in.track = &zero;
    rc = pc_sim_run_ex(&p, &in, n, 100, 100, b, sb, NULL);
    pc_test_ok(rc == PC_OK && memcmp(a, b, n * sizeof *a) == 0, "sim_general_loop_zero_track_bit_for_bit");
    /* One-sided with no loss of contact changes nothing. */
    in.track = NULL;
    in.contact = PC_CONTACT_ONE_SIDED;
    rc = pc_sim_run_ex(&p, &in, n, 100, 100, b, NULL, &info);
    pc_test_ok(rc == PC_OK && memcmp(a, b, n * sizeof *a) == 0 && info.n_loss == 0,
               "sim_one_sided_without_loss_equals_two_sided");
    /* A start at t0 = 2.385 s from the long run's state there continues it. */
    size_t j = 238;
    pc_sim_input_default(&in);
    in.t0 = j / 100.0;
    in.u_m = u + j;
    in.x_init = sa + 6 * j;
    rc = pc_sim_run_ex(&p, &in, n - j, 100, 100, b, NULL, NULL);
    double e = 0;
    for (size_t i = 0; i < n - j; i++) e = fmax(e, fabs(b[i] - a[j + i]));
    /* t0 + i/rate and (j+i)/rate round differently (~1e-16 s): ~1e-12 N. */
    pc_test_abs(e, 0.0, 1e-9, "sim_start_time_continues_run_max_N");
    pc_track_free(&zero);
    free(u), free(a), free(b), free(sa), free(sb);
}

/* ---- the deviation system and one-sample maps ------------------------------------ */
static void test_deviation(void)
{
    pc_sim_params p;
    pc_sim_params_default(&p);
    const size_t n = 400;
    pc_rng r;
    pc_rng_seed(&r, 19);
    double *u = malloc(n * sizeof *u), *z = calloc(n, sizeof *z), *a = malloc(n * sizeof *a),
           *b = malloc(n * sizeof *b), *d = malloc(n * sizeof *d);
    pc_data_irregularity(&r, 5e-3, n, u);
    /* Fc(u) - Fc(0) from the same start (the equilibrium at u = 0). */
    double x0[6];
    pc_sim_equilibrium(&p, pc_sim_stiffness(&p, 0.7), 0.0, x0);
    pc_sim_input in;
    pc_sim_input_default(&in);
    in.t0 = 0.7;
    in.x_init = x0;
    in.u_m = u;
    pc_sim_run_ex(&p, &in, n, 100, 100, a, NULL, NULL);
    in.u_m = z;
    pc_sim_run_ex(&p, &in, n, 100, 100, b, NULL, NULL);
    int rc = pc_sim_deviation(&p, 0.7, u, n, 100, 100, d);
    double e = 0, m = 0;
    for (size_t i = 0; i < n; i++) e = fmax(e, fabs((a[i] - b[i]) - d[i])), m = fmax(m, fabs(d[i]));
    /* The difference of two ~90 N forces carries ~1e-14 N of rounding. */
    pc_test_ok(rc == PC_OK && e / m < 1e-10, "sim_deviation_equals_difference_of_runs rel=%.3g tol=1e-10", e / m);

    /* One-sample map: Phi x + Gamma u is one step of the deviation run. */
    double Phi[36], Gam[6], st[12], fc[2], xs[6] = {1e-3, -2e-3, 5e-4, 0.01, -0.02, 0.003};
    rc = pc_sim_sample_map(&p, 1.37, 100, 100, Phi, Gam);
    pc_sim_params q = p;
    q.F = 0;
    double uu[2] = {2.385e-3, 0};
    pc_sim_input_default(&in);
    in.t0 = 1.37;
    in.u_m = uu;
    in.x_init = xs;
    pc_sim_run_ex(&q, &in, 2, 100, 100, fc, st, NULL);
    e = 0;
    for (int i = 0; i < 6; i++) {
        double y = Gam[i] * uu[0];
        for (int k = 0; k < 6; k++) y += Phi[i * 6 + k] * xs[k];
        e = fmax(e, fabs(y - st[6 + i]) / (1e-3 + fabs(st[6 + i])));
    }
    pc_test_ok(rc == PC_OK && e < 1e-12, "sim_sample_map_is_one_step rel=%.3g tol=1e-12", e);
    pc_test_ok(pc_sim_sample_map(&p, NAN, 100, 100, Phi, Gam) == PC_EINVAL &&
                   pc_sim_deviation(&p, 0, u, 0, 100, 100, d) == PC_EINVAL &&
                   pc_sim_deviation(&p, 0, u, 5, 100, 0, d) == PC_EINVAL,
               "sim_deviation_bad_arguments_rejected");
    free(u), free(z), free(a), free(b), free(d);
}

/* ---- linearity of the paper's model ---------------------------------------------- */
static void test_linearity(void)
{
    /* Fc(u) - Fc(0) is linear in u (two-sided contact; the equilibrium start
     * is affine in u[0]): homogeneity against the 0.5 mm response and
     * additivity of two independent draws, at 0.5, 5, 20 and 50 mm.  The
     * bound 1e-6 is the package's stated one; rounding gives ~1e-13. */
    pc_sim_params p;
    pc_sim_params_default(&p);
    const size_t n = 2000;
    pc_rng r;
    pc_rng_seed(&r, 31);
    double *w1 = malloc(n * sizeof *w1), *w2 = malloc(n * sizeof *w2), *u = malloc(n * sizeof *u),
           *f0 = malloc(n * sizeof *f0), *fr = malloc(n * sizeof *fr), *fa = malloc(n * sizeof *fa),
           *fb = malloc(n * sizeof *fb), *fs = malloc(n * sizeof *fs), *z = calloc(n, sizeof *z);
    pc_data_irregularity(&r, 1.0, n, w1);
    pc_data_irregularity(&r, 1.0, n, w2);
    pc_sim_run(&p, z, n, 100, 100, f0, NULL);
    for (size_t i = 0; i < n; i++) u[i] = 0.5e-3 * w1[i];
    pc_sim_run(&p, u, n, 100, 100, fr, NULL);
    for (size_t i = 0; i < n; i++) fr[i] -= f0[i];
    static const double amps[4] = {0.5, 5, 20, 50};
    for (int k = 0; k < 4; k++) {
        double a = amps[k] * 1e-3;
        for (size_t i = 0; i < n; i++) u[i] = a * w1[i];
        pc_sim_run(&p, u, n, 100, 100, fa, NULL);
        for (size_t i = 0; i < n; i++) u[i] = a * w2[i];
        pc_sim_run(&p, u, n, 100, 100, fb, NULL);
        for (size_t i = 0; i < n; i++) u[i] = a * (w1[i] + w2[i]);
        pc_sim_run(&p, u, n, 100, 100, fs, NULL);
        double eh = 0, nh = 0, ea = 0, na = 0;
        for (size_t i = 0; i < n; i++) {
            double da = fa[i] - f0[i], db = fb[i] - f0[i], ds = fs[i] - f0[i];
            eh += pow(da - amps[k] / 0.5 * fr[i], 2), nh += da * da;
            ea += pow(ds - da - db, 2), na += ds * ds;
        }
        pc_test_ok(sqrt(eh / nh) <= 1e-6, "sim_linearity_homogeneity_%gmm rel=%.3g tol=1e-6", amps[k],
                   sqrt(eh / nh));
        pc_test_ok(sqrt(ea / na) <= 1e-6, "sim_linearity_additivity_%gmm rel=%.3g tol=1e-6", amps[k],
                   sqrt(ea / na));
    }
    free(w1), free(w2), free(u), free(f0), free(fr), free(fa), free(fb), free(fs), free(z);
}

/* ---- the irregularity along the track -------------------------------------------- */
static void test_track_two_sided(void)
{
    /* A flat 1-60 m track of 5 mm RMS at 250 km/h (1 m is 69 Hz), grid lmin/32,
     * against Dormand-Prince on the exact component sum: the force error is
     * the spline's (4e-6 of the RMS, tests/test_track.c) times k ~ 2 N/mm,
     * ~4e-5 N, plus RK4's at h = 0.1 ms. */
    pc_sim_params p;
    pc_sim_params_default(&p);
    pc_track_spec s = {1.0, 60.0, PC_TRACK_FLAT, 5e-3, 300.0, 1.0 / 32};
    pc_rng r;
    pc_rng_seed(&r, 5);
    pc_track t;
    pc_track_comps c;
    const size_t n = 200;
    const double x0 = 123.4, v = 250 / 3.6;
    int rc = pc_track_synth(&s, &r, x0, x0 + v * n / 100.0, &t, &c);
    double *fc = malloc(n * sizeof *fc), *fr = malloc(n * sizeof *fr);
    pc_sim_input in;
    pc_sim_input_default(&in);
    in.track = &t;
    in.x0_m = x0;
    rc |= pc_sim_run_ex(&p, &in, n, 100, 100, fc, NULL, NULL);
    size_t off;
    ref_record(NULL, &c, x0, 0, n, fr, &off);
    double e = 0, sd = 0;
    for (size_t i = 0; i < n; i++) e = fmax(e, fabs(fc[i] - fr[i])), sd += pow(fr[i] - 90, 2);
    pc_test_ok(rc == PC_OK && e < 1e-3,
               "sim_track_vs_dopri_exact_sum max_N=%.3g tol=1e-3 (force sd %.3g N)", e, sqrt(sd / n));
    /* The track must cover the record. */
    in.x0_m = x0 + 1000;
    pc_test_ok(pc_sim_run_ex(&p, &in, n, 100, 100, fc, NULL, NULL) == PC_ESHORT,
               "sim_track_too_short_rejected");
    pc_track_free(&t);
    pc_track_comps_free(&c);
    free(fc), free(fr);
}

/* Least-squares slope of log(RMS error against ref) on log(h) over sub-step
 * counts subs[0..n-1]: the observed convergence order of the run *in. */
static double observed_order(const pc_sim_params *p, const pc_sim_input *in, size_t n,
                             const double *ref, const unsigned *subs, int ns, double *errs)
{
    double lx[8], ly[8], mx = 0, my = 0, sxy = 0, sxx = 0;
    double *fc = malloc(n * sizeof *fc);
    for (int k = 0; k < ns; k++) {
        pc_sim_run_ex(p, in, n, 100, subs[k], fc, NULL, NULL);
        double m = 0;
        for (size_t i = 0; i < n; i++) m += (fc[i] - ref[i]) * (fc[i] - ref[i]);
        errs[k] = sqrt(m / n);
        lx[k] = log(1.0 / subs[k]);
        ly[k] = log(errs[k]);
        mx += lx[k] / ns, my += ly[k] / ns;
    }
    for (int k = 0; k < ns; k++) sxy += (lx[k] - mx) * (ly[k] - my), sxx += (lx[k] - mx) * (lx[k] - mx);
    free(fc);
    return sxy / sxx;
}

/* ---- one-sided contact ----------------------------------------------------------- */
static void test_one_sided(void)
{
    /* A held irregularity of +-60 mm per sample: the head hardly moves within
     * a sample, so the force follows h[0] u ~ 1.8 N/mm x 60 mm = 108 N > F and
     * the head leaves the wire often. */
    pc_sim_params p;
    pc_sim_params_default(&p);
    const size_t n = 150;
    pc_rng r;
    pc_rng_seed(&r, 2385);
    double *u = malloc(n * sizeof *u), *fr = malloc(n * sizeof *fr), *fc = malloc(n * sizeof *fc),
           *f2 = malloc(n * sizeof *f2);
    pc_data_irregularity(&r, 60e-3, n, u);
    size_t off;
    int switches = ref_record(u, NULL, 0, 1, n, fr, &off);
    pc_sim_input in;
    pc_sim_input_default(&in);
    in.u_m = u;
    in.contact = PC_CONTACT_ONE_SIDED;
    pc_sim_info info;
    int rc = pc_sim_run_ex(&p, &in, n, 100, 100, fc, NULL, &info);
    double e = 0;
    for (size_t i = 0; i < n; i++) e = fmax(e, fabs(fc[i] - fr[i]));
    pc_test_ok(rc == PC_OK && info.n_loss == off && off > 10,
               "sim_one_sided_contact_loss_share got=%zu/%zu (%.1f %%) reference=%zu, %d switches inside samples in the reference",
               info.n_loss, n, 100.0 * info.n_loss / n, off, switches);
    /* RK4 at h = 0.1 ms against the event-located solve: second order at the
     * kinks (below), ~5e-7 N here; 1e-5 N is 1e-7 of the force range. */
    pc_test_ok(e < 1e-5, "sim_one_sided_vs_dopri_events max_N=%.3g tol=1e-5", e);
    /* Two-sided on the same input goes negative where one-sided is zero. */
    in.contact = PC_CONTACT_TWO_SIDED;
    pc_sim_run_ex(&p, &in, n, 100, 100, f2, NULL, &info);
    size_t neg = 0;
    for (size_t i = 0; i < n; i++) neg += f2[i] < 0;
    pc_test_ok(neg > 0 && info.n_loss == neg, "sim_two_sided_reports_negative_force n=%zu", neg);

    /* Convergence order: the right-hand side is only Lipschitz at the switch
     * (the force is continuous there, its derivative jumps), so the step that
     * straddles a switch makes an O(h^2) error whose constant depends on where
     * in the step the switch falls; RK4 is then second order, not fourth.
     * RMS error over the record (averaging over the switches) at 25..800
     * sub-steps; the reference agrees with RK4 at 3200 sub-steps to ~3e-10 N,
     * below the smallest error used.  Here most switches happen at the jumps
     * of the held u (sample boundaries, where RK4 steps begin); the smooth
     * case below has them all inside steps. */
    static const unsigned subs[6] = {25, 50, 100, 200, 400, 800};
    double errs[6];
    in.contact = PC_CONTACT_ONE_SIDED;
    double order = observed_order(&p, &in, n, fr, subs, 6, errs);
    pc_test_range(order, 1.7, 2.7, "sim_one_sided_convergence_order_held_u");
    printf("# one-sided, held u: RMS error N at 25..800 substeps: %.3g %.3g %.3g %.3g %.3g %.3g\n",
           errs[0], errs[1], errs[2], errs[3], errs[4], errs[5]);

    /* A smooth case: a single 8 m wavelength at 60 mm along the track (8.7 Hz,
     * near the dropper frequency) loses contact near its crests, every switch
     * inside an RK4 step.  The grid is lmin/512 so that the spline's error
     * (~1e-8 N) stays below RK4's. */
    pc_track_spec s = {7.99, 8.01, PC_TRACK_FLAT, 60e-3 / sqrt(2.0), 8.0 * 400, 7.99 / 512};
    pc_track t;
    pc_track_comps c;
    pc_rng_seed(&r, 1);
    const size_t m = 200;
    double *g = malloc(m * sizeof *g), *gr = malloc(m * sizeof *gr);
    pc_track_synth(&s, &r, 0, 250 / 3.6 * m / 100.0, &t, &c);
    switches = ref_record(NULL, &c, 0, 1, m, gr, &off);
    pc_sim_input_default(&in);
    in.track = &t;
    in.contact = PC_CONTACT_ONE_SIDED;
    rc = pc_sim_run_ex(&p, &in, m, 100, 100, g, NULL, &info);
    e = 0;
    for (size_t i = 0; i < m; i++) e = fmax(e, fabs(g[i] - gr[i]));
    pc_test_ok(rc == PC_OK && c.n == 1 && info.n_loss > 10 && info.n_loss == off && e < 1e-4,
               "sim_one_sided_track_vs_dopri_events max_N=%.3g tol=1e-4 loss=%zu/%zu (%.1f %%) "
               "reference=%zu switches=%d",
               e, info.n_loss, m, 100.0 * info.n_loss / m, off, switches);
    order = observed_order(&p, &in, m, gr, subs, 6, errs);
    pc_test_range(order, 1.7, 2.7, "sim_one_sided_convergence_order_track");
    printf("# one-sided, track: RMS error N at 25..800 substeps: %.3g %.3g %.3g %.3g %.3g %.3g\n",
           errs[0], errs[1], errs[2], errs[3], errs[4], errs[5]);
    pc_track_free(&t);
    pc_track_comps_free(&c);
    free(u), free(fr), free(fc), free(f2), free(g), free(gr);
}

/* ---- the stiffness period and mean, and the error paths --------------------------- */
static void test_period_and_errors(void)
{
    pc_sim_params p;
    pc_sim_params_default(&p);
    double T = 0;
    int rc = pc_sim_stiffness_period(&p, &T);
    pc_test_ok(rc == PC_OK && fabs(T - 1.728) < 1e-12, "sim_stiffness_period_paper got=%.15g want=1.728", T);
    /* k(t + T) = k(t) and no shorter period among T/q. */
    double e = 0;
    for (int i = 0; i < 100; i++) e = fmax(e, fabs(pc_sim_stiffness(&p, 0.0137 * i + T) - pc_sim_stiffness(&p, 0.0137 * i)));
    pc_test_abs(e, 0.0, 1e-9, "sim_stiffness_periodic");
    /* Mean over a period, numerically (midpoint rule on a trigonometric
     * polynomial: exact with enough points). */
    double s = 0;
    const int N = 4000;
    for (int i = 0; i < N; i++) s += pc_sim_stiffness(&p, (i + 0.5) * T / N);
    pc_test_rel(pc_sim_mean_stiffness(&p), s / N, 1e-12, "sim_mean_stiffness");
    pc_sim_params q = p;
    q.L1 = 8 * sqrt(2.0);
    pc_test_ok(pc_sim_stiffness_period(&q, &T) == PC_EINVAL, "sim_stiffness_period_irrational_rejected");
    q = p;
    q.L = 63, q.L1 = 9; /* 7:1, lcm 63 m */
    pc_test_ok(pc_sim_stiffness_period(&q, &T) == PC_OK && fabs(T - 63 / (250 / 3.6)) < 1e-12,
               "sim_stiffness_period_integer_ratio");
    unsigned long a, b;
    pc_test_ok(pc_sim_rational(172.8, 1e-9, 100000, &a, &b) == PC_OK && a == 864 && b == 5,
               "sim_rational_172.8");
    pc_test_ok(pc_sim_rational(-1, 1e-9, 100, &a, &b) == PC_EINVAL, "sim_rational_negative_rejected");

    double u[3] = {0, 0, 0}, fc[3];
    pc_sim_input in;
    pc_sim_input_default(&in);
    in.u_m = u;
    in.t0 = NAN;
    pc_test_ok(pc_sim_run_ex(&p, &in, 3, 100, 10, fc, NULL, NULL) == PC_EINVAL, "sim_run_ex_nan_t0_rejected");
    in.t0 = 0;
    in.contact = (pc_sim_contact)5;
    pc_test_ok(pc_sim_run_ex(&p, &in, 3, 100, 10, fc, NULL, NULL) == PC_EINVAL, "sim_run_ex_bad_contact_rejected");
    in.contact = PC_CONTACT_TWO_SIDED;
    pc_test_ok(pc_sim_run_ex(&p, &in, 0, 100, 10, fc, NULL, NULL) == PC_EINVAL, "sim_run_ex_zero_samples_rejected");
    q = p;
    q.m1 = -1;
    pc_test_ok(pc_sim_run_ex(&q, &in, 3, 100, 10, fc, NULL, NULL) == PC_EINVAL, "sim_run_ex_bad_params_rejected");
    double bad[6] = {0, 0, NAN, 0, 0, 0};
    in.x_init = bad;
    pc_test_ok(pc_sim_run_ex(&p, &in, 3, 100, 10, fc, NULL, NULL) == PC_ENUMERIC, "sim_run_ex_nan_state_is_numeric");
}

int main(void)
{
    test_paper_path();
    test_deviation();
    test_linearity();
    test_track_two_sided();
    test_one_sided();
    test_period_and_errors();
    return pc_test_summary();
}
