/* irregularity-speed -- beyond the paper: an irregularity defined along the
 * track against the paper's per-sample draw.  A band-limited Gaussian track
 * (1-60 m, spectral representation, src/sim/pc_track.h) is run over at 150, 250
 * and 350 km/h; the standard deviation of the 0-20 Hz force increment it
 * causes is compared with the prediction from the time-invariant response and
 * the spectrum, sum_k (a_k^2/2) |H(v n_k)|^2 over the components below 20 Hz
 * (the Riemann sum of int |H(v n)|^2 S(n) dn on the track's frequency grid),
 * at output rates of 100-2000 Hz.  The paper's per-sample irregularity is run
 * at the same rates.  Two-sided contact, noise-free; the increment is the
 * deviation system from rest (pc_sim_run_ex with F = 0), Fc(u) - Fc(0) exactly.
 * usage: irregularity-speed OUTPREFIX MACROS.tex
 *   writes OUTPREFIX.tsv (track), OUTPREFIX-sample.tsv (per sample),
 *   OUTPREFIX-spectrum.tsv (the predicted variance density for the figure) */
#include "pc_cli.h"
#include "pc_data.h"
#include "pc_err.h"
#include "pc_fft.h"
#include "pc_io.h"
#include "pc_lti.h"
#include "pc_rng.h"
#include "pc_sim.h"
#include "pc_stream.h"
#include "pc_track.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The track: 1-60 m, RMS 1 mm (the model is linear, so sigma scales with it),
 * repeat length 3500 m: the analysis window of each speed is exactly one repeat
 * length, P/v = 84, 50.4 and 36 s, an integer number of samples at every rate
 * used, so the components fall on the window's DFT bins and the window's
 * variance of a time-invariant response is the prediction exactly; the
 * comparison then measures only what the time-varying model adds (and any
 * numerical error).  A warm-up of 6 s precedes the window (the slowest mode
 * decays as exp(-2.05 t): 5e-6 left). */
#define LMIN 1.0
#define LMAX 60.0
#define RMS_M 1e-3
#define PERIOD_M 3500.0
#define WARM_S 6.0
#define BAND_HZ 20.0
#define STEP_S 1e-4      /* RK4 step at every rate: 0.1 ms, as the paper's default */
#define SEED 1
#define SAMPLE_AMP_MM 0.5 /* the paper's per-sample irregularity */

static const double SPEEDS[3] = {150, 250, 350};
static const double RATES[4] = {100, 500, 1000, 2000};
static const char *const SLOPE_NAME[2] = {"n-2", "flat"};
static const pc_track_slope SLOPES[2] = {PC_TRACK_N2, PC_TRACK_FLAT};

static double sdev(const double *x, size_t n)
{
    double s = 0, q = 0;
    for (size_t i = 0; i < n; i++) s += x[i];
    s /= (double)n;
    for (size_t i = 0; i < n; i++) q += (x[i] - s) * (x[i] - s);
    return sqrt(q / (double)n);
}

/* sigma of the 0-20 Hz part of the last nw samples of x (n samples at rate). */
static double band_sigma(const double *x, size_t n, size_t nw, double rate, double *buf)
{
    pc_fft *f = pc_fft_alloc(nw);
    if (!f) pc_cli_die("out of memory for a %zu-point transform", nw);
    pc_fft_bandpass(f, x + (n - nw), rate, 0.0, BAND_HZ, buf);
    pc_fft_free(f);
    return sdev(buf, nw);
}

/* The force increment of the track irregularity at speed v_kmh and rate:
 * sigma over the window, 0-20 Hz. */
static double track_sigma(const pc_sim_params *p0, const pc_track *t, double rate, double *fc,
                          double *buf)
{
    pc_sim_params p = *p0;
    p.F = 0.0; /* the deviation system: the response to u alone */
    const double v = p.v_kmh / 3.6, tw = PERIOD_M / v;
    const size_t nw = (size_t)floor(tw * rate + 0.5), n = nw + (size_t)floor(WARM_S * rate + 0.5);
    double x0[PC_SIM_NSTATE] = {0};
    pc_sim_input in;
    pc_sim_input_default(&in);
    in.track = t;
    in.x0_m = -v * WARM_S; /* the window starts at x = 0 */
    in.x_init = x0;
    int rc = pc_sim_run_ex(&p, &in, n, rate, (unsigned)floor(1.0 / (rate * STEP_S) + 0.5), fc,
                           NULL, NULL);
    if (rc) pc_cli_die("simulation failed: %s", pc_strerror(rc));
    return band_sigma(fc, n, nw, rate, buf);
}

int main(int argc, char **argv)
{
    pc_cli_init("irregularity-speed");
    if (argc != 3) pc_cli_die("usage: irregularity-speed OUTPREFIX MACROS.tex");
    const char *pre = argv[1];
    char path[1024];
    pc_sim_params p0;
    pc_sim_params_default(&p0);
    const double kbar = pc_sim_mean_stiffness(&p0);
    pc_lti s;
    pc_lti_model(&p0, kbar, &s);
    const double vmin = SPEEDS[0] / 3.6, rmax = RATES[3];
    const size_t nmax = (size_t)((PERIOD_M / vmin + WARM_S) * rmax) + 2;
    double *fc = malloc(nmax * sizeof *fc), *buf = malloc(nmax * sizeof *buf),
           *u = malloc(nmax * sizeof *u);
    if (!fc || !buf || !u) pc_cli_die("out of memory");

    /* ---- the track irregularity ---- */
    double pred[2][3], sig[2][3][4], share_long[2][3], interp_rel = 0, u_interp_rel = 0;
    size_t ncomp[2];
    snprintf(path, sizeof path, "%s.tsv", pre);
    FILE *fp = pc_cli_create(path);
    pc_io_provenance(fp, "irregularity-speed");
    fprintf(fp, "# track: band %g-%g m, RMS %g mm over the repeat length %g m, spectral "
                "representation (Shinozuka & Jan 1972) with phases from seed %d stream %d, "
                "grid <= lmin/32 with a natural cubic spline; the same track at every speed\n",
            LMIN, LMAX, 1e3 * RMS_M, PERIOD_M, SEED, PC_STREAM_TRACK);
    fprintf(fp, "# sigma of the 0-20 Hz force increment over one repeat length (window P/v "
                "after %g s of warm-up), two-sided contact, RK4 at %g ms; prediction "
                "sum_k (a_k^2/2)|H(v n_k)|^2 over v n_k <= %g Hz with H the continuous closed "
                "form on the mean spring %.10g N/m\n", WARM_S, 1e3 * STEP_S, BAND_HZ, kbar);
    fprintf(fp, "# slope\tspeed_kmh\trate_hz\tsigma_sim_N\tsigma_pred_N\trel_err\t"
                "share_of_pred_from_30_60m\tcomponents_above_nyquist\n");
    for (int sl = 0; sl < 2; sl++) {
        pc_track_spec ts = {LMIN, LMAX, SLOPES[sl], RMS_M, PERIOD_M, LMIN / 32};
        pc_rng r;
        pc_rng_seed_stream(&r, SEED, PC_STREAM_TRACK);
        pc_track t;
        pc_track_comps c;
        /* The windows of every speed start at x = 0 after a warm-up from
         * -v WARM_S: one track covers them all. */
        if (pc_track_synth(&ts, &r, -SPEEDS[2] / 3.6 * WARM_S - 1, PERIOD_M + 1, &t, &c))
            pc_cli_die("track synthesis failed");
        ncomp[sl] = c.n;
        for (int iv = 0; iv < 3; iv++) {
            pc_sim_params p = p0;
            p.v_kmh = SPEEDS[iv];
            const double v = p.v_kmh / 3.6;
            double var = 0, vlong = 0;
            for (size_t k = 0; k < c.n; k++) {
                double f = v * c.freq[k], re, im;
                if (f > BAND_HZ * (1 + 1e-12)) continue;
                pc_lti_freq(&s, f, &re, &im);
                double h2 = (re * re + im * im) * 1e6; /* N/mm -> N/m */
                var += 0.5 * c.amp[k] * c.amp[k] * h2;
                if (c.freq[k] <= 1.0 / 30.0) vlong += 0.5 * c.amp[k] * c.amp[k] * h2;
            }
            pred[sl][iv] = sqrt(var);
            share_long[sl][iv] = vlong / var;
            for (int ir = 0; ir < 4; ir++) {
                sig[sl][iv][ir] = track_sigma(&p, &t, RATES[ir], fc, buf);
                size_t above = 0;
                for (size_t k = 0; k < c.n; k++) above += v * c.freq[k] > RATES[ir] / 2;
                fprintf(fp, "%s\t%g\t%g\t%.6f\t%.6f\t%.6f\t%.4f\t%zu\n", SLOPE_NAME[sl], SPEEDS[iv],
                        RATES[ir], sig[sl][iv][ir], pred[sl][iv],
                        sig[sl][iv][ir] / pred[sl][iv] - 1, share_long[sl][iv], above);
            }
        }
        if (sl == 1) {
            /* The interpolation: u itself against the component sum over one
             * window, and sigma with a grid twice as fine (flat spectrum, the
             * 1 m wavelength as strong as the 60 m one: the hard case). */
            double e = 0;
            for (int i = 0; i < 5000; i++) {
                double x = PERIOD_M * (i + 0.5) / 5000.0;
                e = fmax(e, fabs(pc_track_eval(&t, x, NULL) - pc_track_comps_eval(&c, x)));
            }
            u_interp_rel = e / RMS_M;
            ts.dx_m = LMIN / 64;
            pc_track t2;
            pc_rng_seed_stream(&r, SEED, PC_STREAM_TRACK);
            if (pc_track_synth(&ts, &r, -SPEEDS[2] / 3.6 * WARM_S - 1, PERIOD_M + 1, &t2, NULL))
                pc_cli_die("track synthesis failed");
            pc_sim_params p = p0;
            p.v_kmh = SPEEDS[2];
            double fine = track_sigma(&p, &t2, RATES[2], fc, buf);
            interp_rel = fabs(sig[sl][2][2] / fine - 1);
            pc_track_free(&t2);
        }
        pc_track_free(&t);
        pc_track_comps_free(&c);
    }

    /* ---- the paper's per-sample irregularity at the same rates ---- */
    double ssig[3][4], spred[3][4];
    snprintf(path, sizeof path, "%s-sample.tsv", pre);
    fp = pc_cli_create(path);
    pc_io_provenance(fp, "irregularity-speed");
    fprintf(fp, "# the paper's irregularity: i.i.d. uniform on [-%g, %g] mm per output sample, "
                "held (seed %d stream %d), the same windows; prediction sigma_u^2 (1/N) sum over "
                "the window's 0-20 Hz bins of |H_d(f)|^2, H_d the closed form held at the rate\n",
            SAMPLE_AMP_MM, SAMPLE_AMP_MM, SEED, PC_STREAM_IRREGULARITY);
    fprintf(fp, "# speed_kmh\trate_hz\tsigma_sim_N\tsigma_pred_N\trel_err\tsigma_sqrt_rate\n");
    for (int iv = 0; iv < 3; iv++) {
        pc_sim_params p = p0;
        p.v_kmh = SPEEDS[iv];
        const double v = p.v_kmh / 3.6, tw = PERIOD_M / v;
        for (int ir = 0; ir < 4; ir++) {
            const double rate = RATES[ir];
            const size_t nw = (size_t)floor(tw * rate + 0.5),
                         n = nw + (size_t)floor(WARM_S * rate + 0.5);
            pc_rng r;
            pc_rng_seed_stream(&r, SEED, PC_STREAM_IRREGULARITY);
            pc_data_irregularity(&r, SAMPLE_AMP_MM * 1e-3, n, u);
            int rc = pc_sim_deviation(&p, 0.0, u, n, rate,
                                      (unsigned)floor(1.0 / (rate * STEP_S) + 0.5), fc);
            if (rc) pc_cli_die("simulation failed: %s", pc_strerror(rc));
            ssig[iv][ir] = band_sigma(fc, n, nw, rate, buf);
            pc_lti_disc d;
            pc_lti_discretise(&s, rate, &d);
            double su2 = pow(SAMPLE_AMP_MM * 1e-3, 2) / 3.0, acc = 0;
            for (size_t k = 0; k < nw; k++) {
                double f = (double)(k <= nw - k ? k : nw - k) * rate / (double)nw, re, im;
                if (f > BAND_HZ || k == 0) continue;
                pc_lti_disc_freq(&d, f, &re, &im);
                acc += (re * re + im * im) * 1e6;
            }
            spred[iv][ir] = sqrt(su2 * acc / (double)nw);
            fprintf(fp, "%g\t%g\t%.6f\t%.6f\t%.6f\t%.6f\n", SPEEDS[iv], rate, ssig[iv][ir],
                    spred[iv][ir], ssig[iv][ir] / spred[iv][ir] - 1, ssig[iv][ir] * sqrt(rate));
        }
    }

    /* ---- the predicted variance density for the figure ---- */
    snprintf(path, sizeof path, "%s-spectrum.tsv", pre);
    fp = pc_cli_create(path);
    pc_io_provenance(fp, "irregularity-speed");
    fprintf(fp, "# density of the predicted force-increment variance over frequency, "
                "|H(f)|^2 S(f/v)/v (N^2/Hz) for the n^-2 track of RMS %g mm, per speed; "
                "S(n) = c n^-2 on [1/%g, 1/%g] 1/m with int S dn = RMS^2\n",
            1e3 * RMS_M, LMAX, LMIN);
    fprintf(fp, "# f_Hz\tdensity_150\tdensity_250\tdensity_350\n");
    const double cS = RMS_M * RMS_M / (LMAX - LMIN); /* int_{1/lmax}^{1/lmin} n^-2 dn = lmax - lmin */
    for (int i = 1; i <= 800; i++) {
        double f = 0.025 * i, re, im;
        pc_lti_freq(&s, f, &re, &im);
        double h2 = (re * re + im * im) * 1e6;
        fprintf(fp, "%.3f", f);
        for (int iv = 0; iv < 3; iv++) {
            double v = SPEEDS[iv] / 3.6, n = f / v;
            double S = (n >= 1.0 / LMAX && n <= 1.0 / LMIN) ? cS / (n * n) : 0.0;
            fprintf(fp, "\t%.6g", h2 * S / v);
        }
        fprintf(fp, "\n");
    }

    /* ---- macros ---- */
    FILE *m = pc_cli_create(argv[2]);
    fprintf(m, "%% generated by experiments/irregularity-speed\n");
    static const char *const sp[3] = {"OneFifty", "TwoFifty", "ThreeFifty"};
    static const char *const sl[2] = {"NTwo", "Flat"};
    char name[80];
    double worst_pred = 0, worst_rate = 0;
    for (int a = 0; a < 2; a++)
        for (int iv = 0; iv < 3; iv++) {
            /* the prediction against the finest rate (no aliasing, converged) */
            double e = sig[a][iv][3] / pred[a][iv] - 1;
            worst_pred = fmax(worst_pred, fabs(e));
            snprintf(name, sizeof name, "IRSPredErr%s%sPct", sl[a], sp[iv]);
            pc_io_macrof(m, name, "%+.2f", 100 * e);
            snprintf(name, sizeof name, "IRSSigma%s%s", sl[a], sp[iv]);
            pc_io_macrof(m, name, "%.3f", sig[a][iv][3]);
            snprintf(name, sizeof name, "IRSPred%s%s", sl[a], sp[iv]);
            pc_io_macrof(m, name, "%.3f", pred[a][iv]);
            /* 500 -> 2000 Hz */
            double dr = fabs(sig[a][iv][3] / sig[a][iv][1] - 1);
            worst_rate = fmax(worst_rate, dr);
            snprintf(name, sizeof name, "IRSRateChange%s%sPct", sl[a], sp[iv]);
            pc_io_macrof(m, name, "%.3f", 100 * dr);
            /* 100 Hz against 2000 Hz: aliasing */
            snprintf(name, sizeof name, "IRSAlias%s%sPct", sl[a], sp[iv]);
            pc_io_macrof(m, name, "%+.1f", 100 * (sig[a][iv][0] / sig[a][iv][3] - 1));
            snprintf(name, sizeof name, "IRSLongShare%s%sPct", sl[a], sp[iv]);
            pc_io_macrof(m, name, "%.0f", 100 * share_long[a][iv]);
        }
    pc_io_macrof(m, "IRSPredErrWorstPct", "%.2f", 100 * worst_pred);
    pc_io_macrof(m, "IRSRateChangeWorstPct", "%.1g", 100 * worst_rate);
    pc_io_macrof(m, "IRSComponentsNTwo", "%zu", ncomp[0]);
    pc_io_macrof(m, "IRSRmsMm", "%g", 1e3 * RMS_M);
    pc_io_macrof(m, "IRSPeriodM", "%g", PERIOD_M);
    pc_io_macrof(m, "IRSInterpSigmaPct", "%.1e", 100 * interp_rel);
    pc_io_macrof(m, "IRSInterpUPct", "%.1e", 100 * u_interp_rel);
    pc_io_macrof(m, "IRSOneMetreHzThreeFifty", "%.0f", SPEEDS[2] / 3.6 / LMIN);
    /* Per-sample: the exponent of sigma against the rate (least squares over
     * the four rates, each speed), and the spread of sigma over speeds at 100 Hz. */
    double worst_exp = 0, expo[3];
    for (int iv = 0; iv < 3; iv++) {
        double mx = 0, my = 0, sxy = 0, sxx = 0;
        for (int ir = 0; ir < 4; ir++) mx += log(RATES[ir]) / 4, my += log(ssig[iv][ir]) / 4;
        for (int ir = 0; ir < 4; ir++)
            sxy += (log(RATES[ir]) - mx) * (log(ssig[iv][ir]) - my),
                sxx += (log(RATES[ir]) - mx) * (log(RATES[ir]) - mx);
        expo[iv] = sxy / sxx;
        worst_exp = fmax(worst_exp, fabs(expo[iv] + 0.5));
        snprintf(name, sizeof name, "IRSSampleExponent%s", sp[iv]);
        pc_io_macrof(m, name, "%.3f", expo[iv]);
        snprintf(name, sizeof name, "IRSSampleSigmaHundred%s", sp[iv]);
        pc_io_macrof(m, name, "%.3f", ssig[iv][0]);
        snprintf(name, sizeof name, "IRSSampleSigmaTwoThousand%s", sp[iv]);
        pc_io_macrof(m, name, "%.3f", ssig[iv][3]);
    }
    double worst_sp = 0;
    for (int iv = 0; iv < 3; iv++)
        for (int ir = 0; ir < 4; ir++) worst_sp = fmax(worst_sp, fabs(ssig[iv][ir] / spred[iv][ir] - 1));
    pc_io_macrof(m, "IRSSamplePredErrWorstPct", "%.1f", 100 * worst_sp);
    pc_cli_finish();
    free(fc), free(buf), free(u);
    return 0;
}
