/* contact-force-statistics -- beyond the paper: the statistics that
 * EN 50317 / EN 50318 practice reports for a contact force, of the paper's
 * model (eqs. 1-4): mean Fm, standard deviation sigma, Fm +- 3 sigma, maximum
 * and minimum of the force low-passed at 20 Hz, and the share of samples with
 * the head off the wire, at 150, 250, 300 and 350 km/h, with two-sided
 * (the paper's) and one-sided contact, for the paper's per-sample
 * irregularity and for a track irregularity of 10 and 20 mm RMS; beside the
 * reference ranges of reference-ranges.tsv.  Five seeds per row: the mean and
 * the range over them.
 * usage: contact-force-statistics REFERENCE.tsv OUT.tsv TABLE.tex MACROS.tex
 *   (also writes OUT with -figure.tsv in place of .tsv: one row per speed) */
#define _POSIX_C_SOURCE 200809L
#include "pc_cli.h"
#include "pc_data.h"
#include "pc_err.h"
#include "pc_fft.h"
#include "pc_io.h"
#include "pc_rng.h"
#include "pc_sim.h"
#include "pc_stream.h"
#include "pc_table.h"
#include "pc_track.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Record: a warm-up, the analysis window, a tail; the 20 Hz filter runs over
 * the whole record (it is circular) and the statistics over the window only,
 * away from both ends. */
#define WARM_S 8.0
#define WINDOW_S 40.0
#define TAIL_S 2.0
#define BAND_HZ 20.0
#define STEP_S 1e-4   /* RK4 step, 0.1 ms */
#define NSEED 5
#define TRACK_RATE 1000.0
#define PERIOD_M 7000.0 /* the track's repeat length: longer than any record */

enum { NSPEED = 4, NIRR = 3, NLAW = 2, NQ = 7 };
static const double SPEEDS[NSPEED] = {150, 250, 300, 350};
static const char *const SPEED_TEX[NSPEED] = {"OneFifty", "TwoFifty", "ThreeHundred", "ThreeFifty"};
/* The irregularities: the paper's per-sample draw at its 100 Hz, and a
 * 1-60 m n^-2 track (as in irregularity-speed) at two RMS levels that bracket
 * the onset of contact loss in this model. */
static const char *const IRR[NIRR] = {"paper", "track-10mm", "track-20mm"};
static const char *const IRR_TEX[NIRR] = {"Paper", "TrackTen", "TrackTwenty"};
static const double TRACK_RMS_MM[NIRR] = {0, 10, 20};
static const char *const LAW[NLAW] = {"two-sided", "one-sided"};
static const char *const LAW_TEX[NLAW] = {"TwoSided", "OneSided"};
/* The quantities, in the reference file's names. */
static const char *const Q[NQ] = {"Fm_N", "sigma_N", "stat_max_N", "stat_min_N",
                                  "max_N", "min_N", "loss_pct"};
static const char *const Q_TEX[NQ] = {"Fm", "Sigma", "StatMax", "StatMin", "Max", "Min", "Loss"};

/* Statistics of one record: q[0..NQ-1] as Q. */
static void record_stats(const double *fc, const double *ff, size_t a, size_t b, int one,
                         double q[NQ])
{
    double s = 0, ss = 0, lo = INFINITY, hi = -INFINITY;
    size_t off = 0;
    for (size_t i = a; i < b; i++) {
        s += ff[i];
        lo = fmin(lo, ff[i]), hi = fmax(hi, ff[i]);
        off += one ? fc[i] == 0.0 : fc[i] < 0.0;
    }
    const double m = s / (double)(b - a);
    for (size_t i = a; i < b; i++) ss += (ff[i] - m) * (ff[i] - m);
    const double sd = sqrt(ss / (double)(b - a));
    q[0] = m, q[1] = sd, q[2] = m + 3 * sd, q[3] = m - 3 * sd, q[4] = hi, q[5] = lo;
    q[6] = 100.0 * (double)off / (double)(b - a);
}

int main(int argc, char **argv)
{
    pc_cli_init("contact-force-statistics");
    if (argc != 5) pc_cli_die("usage: contact-force-statistics REFERENCE.tsv OUT.tsv TABLE.tex MACROS.tex");
    /* The reference ranges (speed, quantity, low, high). */
    FILE *rf = fopen(argv[1], "r");
    if (!rf) pc_cli_die("%s: cannot open", argv[1]);
    double ref_lo[NSPEED][NQ], ref_hi[NSPEED][NQ];
    int have_ref[NSPEED][NQ] = {{0}};
    char line[512];
    size_t lineno = 0;
    while (fgets(line, sizeof line, rf)) {
        lineno++;
        if (line[0] == '#' || line[0] == '\n') continue;
        char *f[5];
        size_t nf = pc_cli_split_tabs(line, f, 5);
        double v, lo, hi;
        if (nf != 4 || pc_parse_double(f[0], &v) || pc_parse_double(f[2], &lo) ||
            pc_parse_double(f[3], &hi))
            pc_cli_die("%s: line %zu: expected speed_kmh, quantity, low, high", argv[1], lineno);
        for (int iv = 0; iv < NSPEED; iv++)
            for (int k = 0; k < NQ; k++)
                if (v == SPEEDS[iv] && strcmp(f[1], Q[k]) == 0)
                    ref_lo[iv][k] = lo, ref_hi[iv][k] = hi, have_ref[iv][k] = 1;
    }
    fclose(rf);

    pc_sim_params p0;
    pc_sim_params_default(&p0);
    const double T = WARM_S + WINDOW_S + TAIL_S;
    const size_t nmax = (size_t)(T * TRACK_RATE) + 1;
    double *u = malloc(nmax * sizeof *u), *fc = malloc(nmax * sizeof *fc),
           *ff = malloc(nmax * sizeof *ff);
    if (!u || !fc || !ff) pc_cli_die("out of memory");
    /* res[irr][law][speed][q][seed] */
    static double res[NIRR][NLAW][NSPEED][NQ][NSEED];
    for (int ir = 0; ir < NIRR; ir++) {
        const double rate = ir == 0 ? 100.0 : TRACK_RATE;
        const size_t n = (size_t)floor(T * rate + 0.5), a = (size_t)floor(WARM_S * rate + 0.5),
                     b = a + (size_t)floor(WINDOW_S * rate + 0.5);
        const unsigned sub = (unsigned)floor(1.0 / (rate * STEP_S) + 0.5);
        pc_fft *ft = pc_fft_alloc(n);
        if (!ft) pc_cli_die("out of memory");
        for (int sd = 0; sd < NSEED; sd++) {
            const uint64_t seed = (uint64_t)sd + 1;
            pc_track t = {0};
            if (ir > 0) {
                pc_track_spec ts = {1.0, 60.0, PC_TRACK_N2, 1e-3 * TRACK_RMS_MM[ir], PERIOD_M, 1.0 / 32};
                pc_rng r;
                pc_rng_seed_stream(&r, seed, PC_STREAM_TRACK);
                if (pc_track_synth(&ts, &r, 0.0, SPEEDS[NSPEED - 1] / 3.6 * T, &t, NULL))
                    pc_cli_die("track synthesis failed");
            } else {
                pc_rng r;
                pc_rng_seed_stream(&r, seed, PC_STREAM_IRREGULARITY);
                pc_data_irregularity(&r, 0.5e-3, n, u);
            }
            for (int iv = 0; iv < NSPEED; iv++) {
                pc_sim_params p = p0;
                p.v_kmh = SPEEDS[iv];
                for (int lw = 0; lw < NLAW; lw++) {
                    pc_sim_input in;
                    pc_sim_input_default(&in);
                    in.contact = lw ? PC_CONTACT_ONE_SIDED : PC_CONTACT_TWO_SIDED;
                    if (ir > 0) in.track = &t;
                    else in.u_m = u;
                    int rc = pc_sim_run_ex(&p, &in, n, rate, sub, fc, NULL, NULL);
                    if (rc) pc_cli_die("simulation failed: %s", pc_strerror(rc));
                    pc_fft_bandpass(ft, fc, rate, 0.0, BAND_HZ, ff);
                    double q[NQ];
                    record_stats(fc, ff, a, b, lw, q);
                    for (int k = 0; k < NQ; k++) res[ir][lw][iv][k][sd] = q[k];
                }
            }
            pc_track_free(&t);
        }
        pc_fft_free(ft);
    }

    /* mean and range over the seeds */
    static double mean[NIRR][NLAW][NSPEED][NQ], smin[NIRR][NLAW][NSPEED][NQ],
        smax[NIRR][NLAW][NSPEED][NQ];
    for (int ir = 0; ir < NIRR; ir++)
        for (int lw = 0; lw < NLAW; lw++)
            for (int iv = 0; iv < NSPEED; iv++)
                for (int k = 0; k < NQ; k++) {
                    double s = 0, lo = INFINITY, hi = -INFINITY;
                    for (int sd = 0; sd < NSEED; sd++) {
                        double x = res[ir][lw][iv][k][sd];
                        s += x, lo = fmin(lo, x), hi = fmax(hi, x);
                    }
                    mean[ir][lw][iv][k] = s / NSEED, smin[ir][lw][iv][k] = lo, smax[ir][lw][iv][k] = hi;
                }

    FILE *fp = pc_cli_create(argv[2]);
    pc_io_provenance(fp, "contact-force-statistics");
    fprintf(fp, "# the paper's model (Zhang et al. TRB 2013 eqs. 1-4, parameters of its section 4.1); "
                "the force low-passed at %g Hz (zero-phase brick wall over the whole record), "
                "statistics over %g s after %g s of warm-up (a %g s tail excluded); loss_pct: "
                "share of the window's samples with the head off the wire (one-sided: force 0) or "
                "pulled (two-sided: negative force), unfiltered; mean and range over seeds 1-%d\n",
            BAND_HZ, WINDOW_S, WARM_S, TAIL_S, NSEED);
    fprintf(fp, "# irregularities: paper = i.i.d. uniform on [-0.5, 0.5] mm per 10 ms sample, held, "
                "100 Hz; track-10mm, track-20mm = a 1-60 m n^-2 track of that RMS (spectral "
                "representation, repeat length %g m), 1000 Hz; RK4 at %g ms\n", PERIOD_M, 1e3 * STEP_S);
    fprintf(fp, "# irregularity\tcontact\tspeed_kmh\tquantity\tmean\tseed_min\tseed_max\n");
    for (int ir = 0; ir < NIRR; ir++)
        for (int lw = 0; lw < NLAW; lw++)
            for (int iv = 0; iv < NSPEED; iv++)
                for (int k = 0; k < NQ; k++)
                    fprintf(fp, "%s\t%s\t%g\t%s\t%.6g\t%.6g\t%.6g\n", IRR[ir], LAW[lw], SPEEDS[iv],
                            Q[k], mean[ir][lw][iv][k], smin[ir][lw][iv][k], smax[ir][lw][iv][k]);

    /* One row per speed for the figure: sigma (seed mean, min, max) of each
     * irregularity with two-sided contact, sigma one-sided, and the loss share
     * one-sided (mean, min, max). */
    char fpath[1024];
    size_t ol = strlen(argv[2]);
    if (ol < 4 || strcmp(argv[2] + ol - 4, ".tsv") != 0) pc_cli_die("%s: OUT must end in .tsv", argv[2]);
    snprintf(fpath, sizeof fpath, "%.*s-figure.tsv", (int)(ol - 4), argv[2]);
    fp = pc_cli_create(fpath);
    pc_io_provenance(fp, "contact-force-statistics");
    fprintf(fp, "# per speed: for each irregularity (paper, track-10mm, track-20mm) sigma of the "
                "0-20 Hz force, two-sided, seed mean/min/max; sigma one-sided (mean); loss share "
                "one-sided, %%, mean/min/max\n");
    fprintf(fp, "# speed_kmh");
    for (int ir = 0; ir < NIRR; ir++)
        fprintf(fp, "\t%s_sigma\t%s_sigma_min\t%s_sigma_max\t%s_sigma_one\t%s_loss\t%s_loss_min\t%s_loss_max",
                IRR[ir], IRR[ir], IRR[ir], IRR[ir], IRR[ir], IRR[ir], IRR[ir]);
    fprintf(fp, "\n");
    for (int iv = 0; iv < NSPEED; iv++) {
        fprintf(fp, "%g", SPEEDS[iv]);
        for (int ir = 0; ir < NIRR; ir++)
            fprintf(fp, "\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g", mean[ir][0][iv][1],
                    smin[ir][0][iv][1], smax[ir][0][iv][1], mean[ir][1][iv][1], mean[ir][1][iv][6],
                    smin[ir][1][iv][6], smax[ir][1][iv][6]);
        fprintf(fp, "\n");
    }

    /* The table for the report: one row per irregularity, law and speed
     * (seed means), then the reference rows. */
    fp = pc_cli_create(argv[3]);
    fprintf(fp, "%% generated by experiments/contact-force-statistics (seed means; see the .tsv for the ranges)\n");
    fprintf(fp, "\\begin{tabular}{@{}lllrrrrrrr@{}}\n\\toprule\n");
    fprintf(fp, "irregularity & contact & $v$ (km/h) & $F_m$ & $\\sigma$ & $F_m+3\\sigma$ & "
                "$F_m-3\\sigma$ & max & min & loss (\\%%)\\\\\n\\midrule\n");
    for (int ir = 0; ir < NIRR; ir++)
        for (int lw = 0; lw < NLAW; lw++)
            for (int iv = 0; iv < NSPEED; iv++) {
                const double *q = mean[ir][lw][iv];
                fprintf(fp, "%s & %s & %g & %.1f & %.1f & %.1f & %.1f & %.1f & %.1f & %.2f\\\\\n",
                        iv ? "" : (lw ? "" : IRR[ir]), iv ? "" : LAW[lw], SPEEDS[iv], q[0], q[1],
                        q[2], q[3], q[4], q[5], q[6]);
            }
    fprintf(fp, "\\midrule\n");
    for (int iv = 0; iv < NSPEED; iv++) {
        int any = 0;
        for (int k = 0; k < NQ; k++) any |= have_ref[iv][k];
        if (!any) continue;
        fprintf(fp, "EN 50318 reference & & %g", SPEEDS[iv]);
        for (int k = 0; k < NQ; k++)
            if (have_ref[iv][k] && ref_lo[iv][k] == ref_hi[iv][k]) fprintf(fp, " & %g", ref_lo[iv][k]);
            else if (have_ref[iv][k]) fprintf(fp, " & %g to %g", ref_lo[iv][k], ref_hi[iv][k]);
            else fprintf(fp, " & ");
        fprintf(fp, "\\\\\n");
    }
    fprintf(fp, "\\bottomrule\n\\end{tabular}\n");

    FILE *m = pc_cli_create(argv[4]);
    fprintf(m, "%% generated by experiments/contact-force-statistics\n");
    char name[96];
    for (int ir = 0; ir < NIRR; ir++)
        for (int lw = 0; lw < NLAW; lw++)
            for (int iv = 0; iv < NSPEED; iv++)
                for (int k = 0; k < NQ; k++) {
                    snprintf(name, sizeof name, "CFS%s%s%s%s", IRR_TEX[ir], LAW_TEX[lw], Q_TEX[k],
                             SPEED_TEX[iv]);
                    pc_io_macrof(m, name, k == 6 ? "%.2f" : "%.1f", mean[ir][lw][iv][k]);
                }
    /* The seed range of sigma for the track rows (the paper's is deterministic
     * but for its small per-sample part). */
    for (int ir = 0; ir < NIRR; ir++)
        for (int iv = 0; iv < NSPEED; iv++) {
            snprintf(name, sizeof name, "CFS%sTwoSidedSigmaLo%s", IRR_TEX[ir], SPEED_TEX[iv]);
            pc_io_macrof(m, name, "%.1f", smin[ir][0][iv][1]);
            snprintf(name, sizeof name, "CFS%sTwoSidedSigmaHi%s", IRR_TEX[ir], SPEED_TEX[iv]);
            pc_io_macrof(m, name, "%.1f", smax[ir][0][iv][1]);
            snprintf(name, sizeof name, "CFS%sOneSidedLossHi%s", IRR_TEX[ir], SPEED_TEX[iv]);
            pc_io_macrof(m, name, "%.2f", smax[ir][1][iv][6]);
        }
    /* The paper's model against the reference ranges: how many of the
     * quantities with a range (the uplift is not modelled) fall in it, for the
     * paper's irregularity with the paper's contact; and the ratio of sigma. */
    for (int iv = 0; iv < NSPEED; iv++) {
        int nref = 0, nin = 0;
        for (int k = 0; k < NQ; k++) {
            if (!have_ref[iv][k]) continue;
            nref++;
            double x = mean[0][0][iv][k];
            nin += x >= ref_lo[iv][k] && x <= ref_hi[iv][k];
            snprintf(name, sizeof name, "CFSRef%sLo%s", Q_TEX[k], SPEED_TEX[iv]);
            pc_io_macrof(m, name, "%g", ref_lo[iv][k]);
            snprintf(name, sizeof name, "CFSRef%sHi%s", Q_TEX[k], SPEED_TEX[iv]);
            pc_io_macrof(m, name, "%g", ref_hi[iv][k]);
        }
        if (!nref) continue;
        snprintf(name, sizeof name, "CFSPaperInRange%s", SPEED_TEX[iv]);
        pc_io_macrof(m, name, "%d", nin);
        snprintf(name, sizeof name, "CFSRefCount%s", SPEED_TEX[iv]);
        pc_io_macrof(m, name, "%d", nref);
        snprintf(name, sizeof name, "CFSSigmaRatio%s", SPEED_TEX[iv]);
        pc_io_macrof(m, name, "%.1f", 0.5 * (ref_lo[iv][1] + ref_hi[iv][1]) / mean[0][0][iv][1]);
    }
    pc_io_macrof(m, "CFSSeeds", "%d", NSEED);
    pc_io_macrof(m, "CFSWindowS", "%g", WINDOW_S);
    pc_cli_finish();
    free(u), free(fc), free(ff);
    return 0;
}
