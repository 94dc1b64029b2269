/* response-ground-truth -- beyond the paper: the simulator's true response of
 * the contact force to the irregularity.  With the paper's two-sided contact,
 * eqs. (1)-(4) are linear in u with the span-periodic stiffness k(t): the
 * kernel at each of the 864 distinct span phases of the 100 Hz grid
 * (src/sim/pc_kernel.c), its phase average h-bar against the closed form of the
 * pantograph on the mean spring (src/sim/pc_lti.c), both frequency responses and
 * the modes, lag 0 along the span against k(t)/1000, linearity at 0.5-50 mm,
 * the share of the paper's force increment h-bar explains, and what one-sided
 * contact changes.  Nothing is fitted.
 * usage: response-ground-truth OUTPREFIX MACROS.tex
 *   writes OUTPREFIX-impulse.tsv, -frequency.tsv, -span.tsv, -modes.tsv,
 *   -speeds.tsv, -linearity.tsv, -contact.tsv */
#include "pc_cli.h"
#include "pc_data.h"
#include "pc_err.h"
#include "pc_fft.h"
#include "pc_io.h"
#include "pc_kernel.h"
#include "pc_lti.h"
#include "pc_rng.h"
#include "pc_sim.h"
#include "pc_stream.h"
#include "pc_track.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    RATE = 100,          /* the paper's sampling rate (Hz) */
    SUBSTEPS = 100,      /* pcsim's default RK4 sub-steps per sample */
    NLAGS = 500,         /* 5 s: the slowest mode has decayed to 3e-5 */
    NREC = 2000,         /* the paper's record, 20 s */
    SEED = 1             /* the canonical seed's irregularity stream */
};
static const double PI = 3.14159265358979323846;
static const double SPEEDS[3] = {150, 250, 350};
static const double LIN_AMPS[4] = {0.5, 5, 20, 50};       /* mm */
static const double CONTACT_AMPS[6] = {0.5, 5, 20, 30, 40, 60}; /* mm, per sample */

static double deg(double re, double im) { return atan2(im, re) * 180.0 / PI; }

/* L2 of a - b relative to b. */
static double l2rel(const double *a, const double *b, size_t n)
{
    double e = 0, m = 0;
    for (size_t i = 0; i < n; i++) e += (a[i] - b[i]) * (a[i] - b[i]), m += b[i] * b[i];
    return sqrt(e / m);
}

/* h-bar against the closed form at parameters p: L2 over the lags and the
 * L2 of |H| over 0-20 Hz (0.05 Hz steps); the phase count to *nph. */
static void closed_form_errors(const pc_sim_params *p, double *el2, double *emag, size_t *nph,
                               int *on_grid)
{
    pc_kernel_phases ph;
    pc_kernel k;
    if (pc_kernel_plan(p, RATE, 0, PC_KERNEL_MAX_PHASES, &ph) ||
        pc_kernel_compute(p, &ph, RATE, SUBSTEPS, NLAGS, 0, &k))
        pc_cli_die("kernel failed at %g km/h", p->v_kmh);
    pc_lti s;
    pc_lti_disc d;
    pc_lti_model(p, pc_sim_mean_stiffness(p), &s);
    pc_lti_discretise(&s, RATE, &d);
    double hc[NLAGS];
    pc_lti_disc_impulse(&d, NLAGS, hc);
    *el2 = l2rel(k.mean, hc, NLAGS);
    double e = 0, m = 0;
    for (int i = 0; i <= 400; i++) {
        double f = 0.05 * i, r1, i1, r2, i2;
        pc_kernel_dtft(k.mean, NLAGS, RATE, f, &r1, &i1);
        pc_lti_disc_freq(&d, f, &r2, &i2);
        e += pow(hypot(r1, i1) - hypot(r2, i2), 2), m += pow(hypot(r2, i2), 2);
    }
    *emag = sqrt(e / m);
    *nph = ph.n;
    *on_grid = ph.on_grid;
    pc_kernel_free(&k);
}

/* Standard deviation of x[0..n-1]. */
static double sdev(const double *x, size_t n)
{
    double s = 0, q = 0;
    for (size_t i = 0; i < n; i++) s += x[i];
    s /= n;
    for (size_t i = 0; i < n; i++) q += (x[i] - s) * (x[i] - s);
    return sqrt(q / n);
}

/* Observed convergence order of one-sided RK4: least-squares slope of the
 * log RMS difference to a run at 3200 sub-steps, over 25..400 sub-steps. */
static double one_sided_order(const pc_sim_params *p, const pc_sim_input *in, size_t n)
{
    static const unsigned subs[5] = {25, 50, 100, 200, 400};
    double *ref = malloc(n * sizeof *ref), *f = malloc(n * sizeof *f);
    if (!ref || !f) pc_cli_die("out of memory");
    if (pc_sim_run_ex(p, in, n, RATE, 3200, ref, NULL, NULL)) pc_cli_die("simulation failed");
    double lx[5], ly[5], mx = 0, my = 0, sxy = 0, sxx = 0;
    for (int k = 0; k < 5; k++) {
        pc_sim_run_ex(p, in, n, RATE, subs[k], f, NULL, NULL);
        double e = 0;
        for (size_t i = 0; i < n; i++) e += (f[i] - ref[i]) * (f[i] - ref[i]);
        lx[k] = log(1.0 / subs[k]), ly[k] = log(sqrt(e / n));
        mx += lx[k] / 5, my += ly[k] / 5;
    }
    for (int k = 0; k < 5; k++) sxy += (lx[k] - mx) * (ly[k] - my), sxx += (lx[k] - mx) * (lx[k] - mx);
    free(ref), free(f);
    return sxy / sxx;
}

int main(int argc, char **argv)
{
    pc_cli_init("response-ground-truth");
    if (argc != 3) pc_cli_die("usage: response-ground-truth OUTPREFIX MACROS.tex");
    const char *pre = argv[1];
    char path[1024];
    pc_sim_params p;
    pc_sim_params_default(&p);
    const double v = p.v_kmh / 3.6, kbar = pc_sim_mean_stiffness(&p);

    /* ---- the kernel at the paper's parameters ---- */
    pc_kernel_phases ph;
    pc_kernel k;
    if (pc_kernel_plan(&p, RATE, 0, PC_KERNEL_MAX_PHASES, &ph) != PC_OK)
        pc_cli_die("no stiffness period");
    if (pc_kernel_compute(&p, &ph, RATE, SUBSTEPS, NLAGS, 1, &k) != PC_OK)
        pc_cli_die("kernel failed");
    pc_lti s;
    pc_lti_disc d;
    pc_lti_model(&p, kbar, &s);
    if (pc_lti_discretise(&s, RATE, &d) != PC_OK) pc_cli_die("closed form failed");
    double hc[NLAGS];
    pc_lti_disc_impulse(&d, NLAGS, hc);
    size_t nm;
    double fm[3], zm[3];
    if (pc_lti_modes(&s, &nm, fm, zm, NULL, NULL) != PC_OK || nm != 3)
        pc_cli_die("expected three oscillating modes");
    size_t lmin = 0;
    double sum = 0;
    for (size_t l = 0; l < NLAGS; l++) {
        if (k.mean[l] < k.mean[lmin]) lmin = l;
        sum += k.mean[l];
    }
    double l0lo = INFINITY, l0hi = -INFINITY;
    for (size_t j = 0; j < k.n_phases; j++)
        l0lo = fmin(l0lo, k.full[j * NLAGS]), l0hi = fmax(l0hi, k.full[j * NLAGS]);
    /* RMS over the phases of each phase's kernel against h-bar, relative. */
    double dev = 0, nrm = 0;
    for (size_t j = 0; j < k.n_phases; j++)
        for (size_t l = 0; l < NLAGS; l++)
            dev += pow(k.full[j * NLAGS + l] - k.mean[l], 2), nrm += k.mean[l] * k.mean[l];
    const double kernel_spread = sqrt(dev / nrm);

    snprintf(path, sizeof path, "%s-impulse.tsv", pre);
    FILE *fp = pc_cli_create(path);
    pc_io_provenance(fp, "response-ground-truth");
    fprintf(fp, "# the paper's parameters, %d Hz, %d RK4 sub-steps; h-bar over the %zu distinct "
                "span phases of the sample grid (%zu stiffness periods of %.6g s); closed form: "
                "the pantograph on the mean spring %.10g N/m, exact zero-order hold\n",
            RATE, SUBSTEPS, ph.n, ph.n_periods, ph.period_s, kbar);
    fprintf(fp, "# lag_s\th_N_per_mm\th_sd_N_per_mm\th_min_N_per_mm\th_max_N_per_mm\th_closed_N_per_mm\n");
    for (size_t l = 0; l < NLAGS; l++)
        fprintf(fp, "%.4f\t%.10g\t%.10g\t%.10g\t%.10g\t%.10g\n", (double)l / RATE, k.mean[l],
                k.sd[l], k.min[l], k.max[l], hc[l]);

    snprintf(path, sizeof path, "%s-frequency.tsv", pre);
    fp = pc_cli_create(path);
    pc_io_provenance(fp, "response-ground-truth");
    fprintf(fp, "# |H| (N/mm) and phase (deg): the DTFT of h-bar, the closed form's discrete "
                "(zero-order hold, %d Hz) and continuous responses\n", RATE);
    fprintf(fp, "# f_Hz\thbar_mag\thbar_phase_deg\tclosed_mag\tclosed_phase_deg\t"
                "continuous_mag\tcontinuous_phase_deg\n");
    for (int i = 0; i <= 400; i++) {
        double f = 0.05 * i, r1, i1, r2, i2, r3, i3;
        pc_kernel_dtft(k.mean, NLAGS, RATE, f, &r1, &i1);
        pc_lti_disc_freq(&d, f, &r2, &i2);
        pc_lti_freq(&s, f, &r3, &i3);
        fprintf(fp, "%.2f\t%.8g\t%.4f\t%.8g\t%.4f\t%.8g\t%.4f\n", f, hypot(r1, i1), deg(r1, i1),
                hypot(r2, i2), deg(r2, i2), hypot(r3, i3), deg(r3, i3));
    }

    snprintf(path, sizeof path, "%s-modes.tsv", pre);
    fp = pc_cli_create(path);
    pc_io_provenance(fp, "response-ground-truth");
    fprintf(fp, "# eigenvalues of the 6 x 6 state matrix at k = %.10g N/m (dgeev)\n", kbar);
    fprintf(fp, "# mode\tf_Hz\tdamping_ratio\n");
    for (size_t i = 0; i < nm; i++) fprintf(fp, "%zu\t%.6f\t%.6f\n", i + 1, fm[i], zm[i]);

    /* Along the span: lag 0 is k(t0)/1000; the lobe's lag along the span too. */
    snprintf(path, sizeof path, "%s-span.tsv", pre);
    fp = pc_cli_create(path);
    pc_io_provenance(fp, "response-ground-truth");
    fprintf(fp, "# the kernel along the span: each of the %zu phases, its position x = v t0 "
                "modulo lcm(L, L1) = %.6g m, k(t0)/1000, lag 0 and lag %zu (the lobe's minimum "
                "of h-bar)\n", ph.n, v * ph.period_s, lmin);
    fprintf(fp, "# phase\tt0_s\tx_m\tk_over_1000_N_per_mm\th0_N_per_mm\th_lobe_N_per_mm\n");
    for (size_t j = 0; j < k.n_phases; j++)
        fprintf(fp, "%zu\t%.4f\t%.6f\t%.10g\t%.10g\t%.10g\n", j, k.t0[j],
                fmod(v * k.t0[j], v * ph.period_s), pc_sim_stiffness(&p, k.t0[j]) / 1000,
                k.full[j * NLAGS], k.full[j * NLAGS + lmin]);

    /* ---- h-bar against the closed form at three speeds ---- */
    double el2[3], emag[3];
    size_t nphs[3];
    int grid[3];
    snprintf(path, sizeof path, "%s-speeds.tsv", pre);
    fp = pc_cli_create(path);
    pc_io_provenance(fp, "response-ground-truth");
    fprintf(fp, "# h-bar against the closed form, relative L2 over %d lags and of |H| over 0-20 Hz\n", NLAGS);
    fprintf(fp, "# speed_kmh\tphases\ton_grid\tL2_rel\tmag_0_20Hz_rel\n");
    for (int i = 0; i < 3; i++) {
        pc_sim_params q = p;
        q.v_kmh = SPEEDS[i];
        closed_form_errors(&q, &el2[i], &emag[i], &nphs[i], &grid[i]);
        fprintf(fp, "%g\t%zu\t%d\t%.6g\t%.6g\n", SPEEDS[i], nphs[i], grid[i], el2[i], emag[i]);
    }

    /* ---- the share h-bar explains of the paper's record, and linearity ---- */
    double *w1 = malloc(NREC * sizeof *w1), *w2 = malloc(NREC * sizeof *w2),
           *u = malloc(NREC * sizeof *u), *um = malloc(NREC * sizeof *um),
           *f0 = malloc(NREC * sizeof *f0), *fr = malloc(NREC * sizeof *fr),
           *fa = malloc(NREC * sizeof *fa), *fb = malloc(NREC * sizeof *fb),
           *fs = malloc(NREC * sizeof *fs), *z = calloc(NREC, sizeof *z),
           *sc = malloc(NREC * sizeof *sc), *g1 = malloc(NREC * sizeof *g1),
           *g2 = malloc(NREC * sizeof *g2);
    if (!w1 || !w2 || !u || !um || !f0 || !fr || !fa || !fb || !fs || !z || !sc || !g1 || !g2)
        pc_cli_die("out of memory");
    pc_rng r;
    pc_rng_seed_stream(&r, SEED, PC_STREAM_IRREGULARITY);
    pc_data_irregularity(&r, 0.5, NREC, u); /* the canonical record's u, mm */
    for (size_t i = 0; i < NREC; i++) um[i] = 1e-3 * u[i];
    pc_sim_deviation(&p, 0.0, um, NREC, RATE, SUBSTEPS, fa);
    double share;
    if (pc_kernel_explained(k.mean, NLAGS, u, fa, NREC, 0, sc, &share) != PC_OK)
        pc_cli_die("explained share failed");
    /* Linearity: w1, w2 uniform on [-1, 1], the paper's model (pc_sim_run,
     * equilibrium start), Fc(u) - Fc(0). */
    pc_rng_seed(&r, 31);
    pc_data_irregularity(&r, 1.0, NREC, w1);
    pc_data_irregularity(&r, 1.0, NREC, w2);
    pc_sim_run(&p, z, NREC, RATE, SUBSTEPS, f0, NULL);
    for (size_t i = 0; i < NREC; i++) um[i] = 0.5e-3 * w1[i];
    pc_sim_run(&p, um, NREC, RATE, SUBSTEPS, fr, NULL);
    double hom[4], add[4], hmax = 0, amax = 0;
    snprintf(path, sizeof path, "%s-linearity.tsv", pre);
    fp = pc_cli_create(path);
    pc_io_provenance(fp, "response-ground-truth");
    fprintf(fp, "# dF(u) = Fc(u) - Fc(0), the paper's model, 20 s at 100 Hz; homogeneity "
                "|dF(a w1) - (a/0.5) dF(0.5 w1)| / |dF(a w1)|, additivity "
                "|dF(a (w1 + w2)) - dF(a w1) - dF(a w2)| / |dF(a (w1 + w2))|, w uniform on [-1, 1]\n");
    fprintf(fp, "# amplitude_mm\thomogeneity_rel\tadditivity_rel\n");
    for (int a = 0; a < 4; a++) {
        double A = LIN_AMPS[a] * 1e-3;
        for (size_t i = 0; i < NREC; i++) um[i] = A * w1[i];
        pc_sim_run(&p, um, NREC, RATE, SUBSTEPS, fa, NULL);
        for (size_t i = 0; i < NREC; i++) um[i] = A * w2[i];
        pc_sim_run(&p, um, NREC, RATE, SUBSTEPS, fb, NULL);
        for (size_t i = 0; i < NREC; i++) um[i] = A * (w1[i] + w2[i]);
        pc_sim_run(&p, um, NREC, RATE, SUBSTEPS, fs, NULL);
        double eh = 0, nh = 0, ea = 0, na = 0;
        for (size_t i = 0; i < NREC; i++) {
            double da = fa[i] - f0[i], db = fb[i] - f0[i], ds = fs[i] - f0[i];
            eh += pow(da - LIN_AMPS[a] / 0.5 * (fr[i] - f0[i]), 2), nh += da * da;
            ea += pow(ds - da - db, 2), na += ds * ds;
        }
        hom[a] = sqrt(eh / nh), add[a] = sqrt(ea / na);
        hmax = fmax(hmax, hom[a]), amax = fmax(amax, add[a]);
        fprintf(fp, "%g\t%.3g\t%.3g\n", LIN_AMPS[a], hom[a], add[a]);
    }

    /* ---- one-sided contact: the per-sample irregularity at growing amplitude ---- */
    snprintf(path, sizeof path, "%s-contact.tsv", pre);
    fp = pc_cli_create(path);
    pc_io_provenance(fp, "response-ground-truth");
    fprintf(fp, "# the paper's record form (u i.i.d. uniform on [-A, A] per 10 ms sample, the "
                "canonical seed's stream, 20 s) at amplitude A, both contact laws: the share of "
                "samples off the wire (one-sided: force 0) or pulled (two-sided: negative force), "
                "the standard deviation of the 0-20 Hz force, and the RMS difference of the two "
                "laws' forces\n");
    fprintf(fp, "# amplitude_mm\tloss_share_one_sided\tnegative_share_two_sided\tsd_0_20Hz_two_sided_N\t"
                "sd_0_20Hz_one_sided_N\trms_difference_N\tmin_force_two_sided_N\n");
    pc_fft *ft = pc_fft_alloc(NREC);
    if (!ft) pc_cli_die("out of memory");
    double loss[6], negs[6];
    pc_sim_input in;
    for (int a = 0; a < 6; a++) {
        pc_rng_seed_stream(&r, SEED, PC_STREAM_IRREGULARITY);
        pc_data_irregularity(&r, CONTACT_AMPS[a] * 1e-3, NREC, um);
        pc_sim_input_default(&in);
        in.u_m = um;
        pc_sim_info i1, i2;
        pc_sim_run_ex(&p, &in, NREC, RATE, SUBSTEPS, fa, NULL, &i2);
        in.contact = PC_CONTACT_ONE_SIDED;
        pc_sim_run_ex(&p, &in, NREC, RATE, SUBSTEPS, fb, NULL, &i1);
        pc_fft_bandpass(ft, fa, RATE, 0, 20, g1);
        pc_fft_bandpass(ft, fb, RATE, 0, 20, g2);
        double dd = 0, mn = INFINITY;
        for (size_t i = 0; i < NREC; i++) dd += pow(fa[i] - fb[i], 2), mn = fmin(mn, fa[i]);
        loss[a] = (double)i1.n_loss / NREC, negs[a] = (double)i2.n_loss / NREC;
        fprintf(fp, "%g\t%.6f\t%.6f\t%.4f\t%.4f\t%.4f\t%.3f\n", CONTACT_AMPS[a], loss[a], negs[a],
                sdev(g1, NREC), sdev(g2, NREC), sqrt(dd / NREC), mn);
    }
    pc_fft_free(ft);
    /* Convergence of one-sided RK4 where contact is lost: the held u at
     * 60 mm, and a single 8 m wavelength along the track at 60 mm. */
    pc_rng_seed_stream(&r, SEED, PC_STREAM_IRREGULARITY);
    pc_data_irregularity(&r, 60e-3, 300, um);
    pc_sim_input_default(&in);
    in.u_m = um;
    in.contact = PC_CONTACT_ONE_SIDED;
    const double order_held = one_sided_order(&p, &in, 300);
    pc_track_spec ts = {7.99, 8.01, PC_TRACK_FLAT, 60e-3 / sqrt(2.0), 8.0 * 400, 7.99 / 64};
    pc_track tr;
    pc_rng_seed(&r, 1);
    if (pc_track_synth(&ts, &r, 0, v * 3.0, &tr, NULL) != PC_OK) pc_cli_die("track failed");
    pc_sim_input_default(&in);
    in.track = &tr;
    in.contact = PC_CONTACT_ONE_SIDED;
    const double order_track = one_sided_order(&p, &in, 300);
    pc_sim_info it;
    pc_sim_run_ex(&p, &in, 300, RATE, SUBSTEPS, fa, NULL, &it);
    fprintf(fp, "# one-sided RK4 convergence order (RMS against 3200 sub-steps, 25..400): "
                "held u at 60 mm %.3f; an 8 m wavelength along the track at 60 mm amplitude %.3f "
                "(contact lost at %.1f %% of its samples)\n",
            order_held, order_track, 100.0 * it.n_loss / 300);
    pc_track_free(&tr);

    /* ---- macros ---- */
    FILE *m = pc_cli_create(argv[2]);
    fprintf(m, "%% generated by experiments/response-ground-truth\n");
    pc_io_macrof(m, "RGTPhases", "%zu", ph.n);
    pc_io_macrof(m, "RGTPhasePeriods", "%zu", ph.n_periods);
    pc_io_macrof(m, "RGTPeriodS", "%.3f", ph.period_s);
    pc_io_macrof(m, "RGTPeriodSamples", "%.1f", ph.period_s * RATE);
    pc_io_macrof(m, "RGTLags", "%d", NLAGS);
    pc_io_macrof(m, "RGTLagsS", "%g", (double)NLAGS / RATE);
    pc_io_macrof(m, "RGTKbar", "%.1f", kbar);
    pc_io_macrof(m, "RGTHZero", "%.3f", k.mean[0]);
    pc_io_macrof(m, "RGTLobeMin", "%.3f", k.mean[lmin]);
    pc_io_macrof(m, "RGTLobeMs", "%.0f", 1e3 * lmin / RATE);
    pc_io_macrof(m, "RGTLagSum", "%.1e", sum);
    pc_io_macrof(m, "RGTLagZeroMin", "%.2f", l0lo);
    pc_io_macrof(m, "RGTLagZeroMax", "%.2f", l0hi);
    pc_io_macrof(m, "RGTLagZeroSdPct", "%.1f", 100 * k.sd[0] / k.mean[0]);
    pc_io_macrof(m, "RGTKernelSpreadPct", "%.1f", 100 * kernel_spread);
    /* |H-bar(f)| over 0-20 Hz: its peak (on a 0.001 Hz grid), at 0 and
     * 20 Hz, and at the span-passing frequency v / L */
    {
        double peak = -1, fpk = 0, r, im, prev2 = 0, prev = 0;
        /* and the first local maximum and the minimum after it: |H| is not
         * monotone below its peak */
        double first = -1, ffirst = 0, dip = -1, fdip = 0;
        for (int i = 0; i <= 20000; i++) {
            const double f = 0.001 * i;
            pc_kernel_dtft(k.mean, NLAGS, RATE, f, &r, &im);
            const double a = hypot(r, im);
            if (a > peak) peak = a, fpk = f;
            if (i >= 2 && first < 0 && prev > prev2 && prev >= a) first = prev, ffirst = f - 0.001;
            else if (i >= 2 && first >= 0 && dip < 0 && prev < prev2 && prev <= a) dip = prev, fdip = f - 0.001;
            prev2 = prev, prev = a;
        }
        pc_io_macrof(m, "RGTHPeak", "%.2f", peak);
        pc_io_macrof(m, "RGTHPeakHz", "%.2f", fpk);
        pc_io_macrof(m, "RGTHFirstPeak", "%.2f", first);
        pc_io_macrof(m, "RGTHFirstPeakHz", "%.2f", ffirst);
        pc_io_macrof(m, "RGTHDip", "%.2f", dip);
        pc_io_macrof(m, "RGTHDipHz", "%.2f", fdip);
        pc_kernel_dtft(k.mean, NLAGS, RATE, 0.0, &r, &im);
        pc_io_macrof(m, "RGTHZeroHz", "%.1e", hypot(r, im));
        pc_kernel_dtft(k.mean, NLAGS, RATE, 20.0, &r, &im);
        pc_io_macrof(m, "RGTHTwentyHz", "%.2f", hypot(r, im));
        const double fspan = v / p.L;
        pc_kernel_dtft(k.mean, NLAGS, RATE, fspan, &r, &im);
        pc_io_macrof(m, "RGTSpanHz", "%.3f", fspan);
        pc_io_macrof(m, "RGTHSpan", "%.3f", hypot(r, im));
    }
    static const char *const sp[3] = {"OneFifty", "TwoFifty", "ThreeFifty"};
    static const char *const num[3] = {"One", "Two", "Three"};
    char name[64];
    double worst = 0;
    for (int i = 0; i < 3; i++) {
        snprintf(name, sizeof name, "RGTClosedLtwo%sPct", sp[i]);
        pc_io_macrof(m, name, "%.3f", 100 * el2[i]);
        snprintf(name, sizeof name, "RGTClosedMag%sPct", sp[i]);
        pc_io_macrof(m, name, "%.3f", 100 * emag[i]);
        snprintf(name, sizeof name, "RGTPhases%s", sp[i]);
        pc_io_macrof(m, name, "%zu", nphs[i]);
        worst = fmax(worst, fmax(el2[i], emag[i]));
        snprintf(name, sizeof name, "RGTMode%sHz", num[i]);
        pc_io_macrof(m, name, "%.2f", fm[i]);
        snprintf(name, sizeof name, "RGTMode%sZeta", num[i]);
        pc_io_macrof(m, name, "%.2f", zm[i]);
    }
    pc_io_macrof(m, "RGTClosedWorstPct", "%.2f", 100 * worst);
    pc_io_macrof(m, "RGTExplainedPct", "%.2f", 100 * share);
    pc_io_macrof(m, "RGTLinHomMax", "%.0e", hmax);
    pc_io_macrof(m, "RGTLinAddMax", "%.0e", amax);
    static const char *const ca[6] = {"Half", "Five", "Twenty", "Thirty", "Forty", "Sixty"};
    for (int a = 0; a < 6; a++) {
        snprintf(name, sizeof name, "RGTLoss%sPct", ca[a]);
        pc_io_macrof(m, name, "%.2f", 100 * loss[a]);
        snprintf(name, sizeof name, "RGTNeg%sPct", ca[a]);
        pc_io_macrof(m, name, "%.2f", 100 * negs[a]);
    }
    pc_io_macrof(m, "RGTOneSidedOrderHeld", "%.1f", order_held);
    pc_io_macrof(m, "RGTOneSidedOrderTrack", "%.1f", order_track);
    pc_cli_finish();
    pc_kernel_free(&k);
    free(w1), free(w2), free(u), free(um), free(f0), free(fr), free(fa), free(fb), free(fs), free(z);
    free(sc), free(g1), free(g2);
    return 0;
}
