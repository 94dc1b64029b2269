/* pcsim -- simulate the pantograph-catenary system of the paper's section 2.2
 * and write the paired record (irregularity u, contact force Fc, noisy Fc) of
 * its section 4.1 as a provenance-headed, tab-separated text table; or the
 * simulator's ground truth of the response to the irregularity: the
 * time-varying kernel, its average over the span phases and the closed form
 * on the mean spring (impulse and frequency responses, modes). */
#define _POSIX_C_SOURCE 200809L
#include "pc_cli.h"
#include "pc_data.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_kernel.h"
#include "pc_lti.h"
#include "pc_table.h"
#include "pc_protocol.h"
#include "pc_rng.h"
#include "pc_sim.h"
#include "pc_track.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* The largest record pcsim accepts: a guard against a typo such as
 * --rate 1e9 exhausting memory (10^8 samples = 4.8 GB of output text). */
#define MAX_SAMPLES 100000000.0

/* What pcsim writes. */
typedef enum {
    MODE_RECORD = 0,   /* the record t, u, Fc, noisy Fc (default) */
    MODE_IMPULSE,      /* h-bar per lag with its spread and the closed form */
    MODE_FREQUENCY,    /* |H| and phase of h-bar, the discrete and continuous closed form */
    MODE_KERNEL        /* the kernel at every phase, long format */
} mode;

typedef struct {
    pc_sim_params p;
    double duration, rate, amplitude_mm, noise;
    uint64_t substeps, seed;
    pc_noise_form form;
    const char *ufile, *out;
    /* beyond the paper (defaults give the paper's record) */
    double t0;                 /* --start-time */
    pc_sim_contact contact;    /* --contact */
    int track;                 /* 1: irregularity along the track */
    const char *track_file;    /* --track-file, or NULL for the synthesis */
    pc_track_spec ts;          /* --track-lmin/-lmax/-slope/-rms/-period/-dx (m) */
    int period_set, dx_set, amp_set; /* given on the command line */
    double track_x0;           /* --track-x0 (m) */
    mode md;                   /* what to write */
    uint64_t lags, phases;     /* --impulse-response/--kernel/--lags, --phases */
    int lags_set;
    double fmax, fstep;        /* --f-max, --f-step (Hz) */
} config;

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: pcsim [options]\n"
            "Simulate the pantograph-catenary model (Zhang et al., TRB 2013, eqs. 1-4)\n"
            "and write t_s, u_mm, fc_N, fc_noisy_N as a tab-separated table, or the\n"
            "ground truth of the response to the irregularity (below).\n\n"
            "Record:\n"
            "  --duration S               simulated time, s (default 20)\n"
            "  --rate HZ                  output sampling rate, Hz (default 100)\n"
            "  --substeps N               RK4 steps per output sample (default 100)\n"
            "  --seed N                   master seed, unsigned integer (default 1)\n"
            "  --irregularity-amplitude MM  half-range of the uniform irregularity, mm (0.5)\n"
            "  --irregularity-file FILE   read u in mm, one value per sample and line,\n"
            "                             '#' lines ignored, instead of drawing it\n"
            "  --noise LEVEL              force-noise level, fraction (default 0.05; 0 = off)\n"
            "  --noise-form FORM          'relative' (sigma = LEVEL*|Fc(t)|, default) or\n"
            "                             'mean' (sigma = LEVEL*mean|Fc|)\n"
            "  -o FILE                    write FILE atomically (default: standard output)\n"
            "  --params FILE              read 'name = value' lines (names as below)\n"
            "  --help                     print this help\n"
            "  --version                  print the version, the commit it was built from and\n"
            "                             the OpenBLAS version and core type in use\n\n"
            "Beyond the paper (the defaults are the paper's model and record):\n"
            "  --start-time S             time of the first sample, s (default 0): sets\n"
            "                             the span phase; k(t) and x = x0 + v t use it\n"
            "  --contact LAW              'two-sided' (Fc = k(t)(z1+u) of any sign, the\n"
            "                             paper's, default) or 'one-sided' (Fc = max(0, .):\n"
            "                             the head leaves the wire and flies free until it\n"
            "                             meets it again)\n"
            "  Irregularity along the track, sampled at x = x0 + v t at every RK4 stage\n"
            "  (cubic spline), instead of the per-sample draw:\n"
            "  --track-rms MM             a band-limited Gaussian process of this RMS, mm,\n"
            "                             by the spectral representation (Shinozuka & Jan\n"
            "                             1972): cosines on n = k/P, deterministic\n"
            "                             amplitudes, phases from the seed\n"
            "  --track-lmin M             shortest wavelength, m (default 1)\n"
            "  --track-lmax M             longest wavelength, m (default 60)\n"
            "  --track-slope S            spectrum in n = 1/wavelength: 'flat' (default)\n"
            "                             or 'n-2' (proportional to n^-2)\n"
            "  --track-period M           repeat length P, m (default: the record's length\n"
            "                             v x duration, at least lmax): the RMS is exact\n"
            "                             over one P\n"
            "  --track-dx M               spline grid, m (default lmin/32; at most lmin/4)\n"
            "  --track-file FILE          read the track instead: two columns x_m, u_mm\n"
            "                             (x strictly increasing, covering the record)\n"
            "  --track-x0 M               track position at t = 0, m (default 0)\n\n"
            "Ground truth (two-sided contact, noise-free; instead of the record):\n"
            "  --impulse-response LAGS    h-bar, the kernel averaged over the span phases:\n"
            "                             columns lag_s, h_N_per_mm, sd, min and max over\n"
            "                             the phases, h_closed_N_per_mm (the pantograph on\n"
            "                             the mean spring, exact zero-order-hold\n"
            "                             discretisation); the header adds the closed form's\n"
            "                             error, the modes and the share of the force\n"
            "                             increment h-bar explains on this record\n"
            "  --frequency-response       |H| (N/mm) and phase (deg) over 0..--f-max of\n"
            "                             h-bar (DTFT), of the closed form's discrete and\n"
            "                             continuous responses; modes in the header\n"
            "  --kernel LAGS              the kernel at every phase: phase, t0_s, lag_s,\n"
            "                             h_N_per_mm (one row per phase and lag)\n"
            "  --lags N                   lags of --frequency-response (default 5 s)\n"
            "  --phases N                 a uniform grid of N phases over one stiffness\n"
            "                             period (default: the sample grid's distinct\n"
            "                             phases, 864 for the paper; a uniform grid of\n"
            "                             ceil(period x rate) when there are over %d)\n"
            "  --f-max HZ                 highest frequency (default 20)\n"
            "  --f-step HZ                frequency step (default 0.05)\n\n"
            "Model parameters (defaults: the paper's section 4.1):\n"
            "  --speed-kmh V              train speed, km/h (same as --v)\n",
            PC_KERNEL_MAX_PHASES);
    pc_sim_params d;
    pc_sim_params_default(&d);
    for (size_t i = 0; i < pc_sim_param_count; i++) {
        const pc_sim_param_info *e = &pc_sim_param_table[i];
        fprintf(fp, "  --%-24s %s, %s (default %g)\n", e->name, e->what, e->unit,
                pc_sim_param_get(&d, i));
    }
}


/* Apply a `name = value` parameter file (pc_sim_params_read), or die. */
static void read_params(config *c, const char *path)
{
    char err[512];
    if (pc_sim_params_read(path, &c->p, err, sizeof err) != PC_OK) pc_cli_die("%s", err);
}

static void parse(config *c, int argc, char **argv)
{
    pc_sim_params_default(&c->p);
    c->duration = 20.0;
    c->rate = 100.0;
    c->substeps = 100;
    c->seed = 1;
    c->amplitude_mm = 0.5;
    c->noise = 0.05;
    c->form = PC_NOISE_RELATIVE;
    c->ufile = c->out = NULL;
    c->t0 = 0.0;
    c->contact = PC_CONTACT_TWO_SIDED;
    c->track = 0;
    c->track_file = NULL;
    c->ts.lmin_m = 1.0, c->ts.lmax_m = 60.0, c->ts.slope = PC_TRACK_FLAT, c->ts.rms_m = 0.0;
    c->ts.period_m = 0.0, c->ts.dx_m = 0.0;
    c->period_set = c->dx_set = c->amp_set = 0;
    c->track_x0 = 0.0;
    c->md = MODE_RECORD;
    c->lags = c->phases = 0;
    c->lags_set = 0;
    c->fmax = 20.0, c->fstep = 0.05;
    /* Parameter files first, so command-line values override them whatever
     * the order of the options. */
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "--params") == 0) {
            if (i + 1 >= argc) pc_cli_die("--params needs a value");
            read_params(c, argv[++i]);
        }
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            exit(0);
        } else if (strcmp(a, "--version") == 0) {
            pc_io_version(stdout, "pcsim");
            exit(0);
        } else if (strcmp(a, "--params") == 0) {
            i++;
        } else if (strcmp(a, "--duration") == 0) {
            c->duration = pc_cli_double(a, v), i++;
        } else if (strcmp(a, "--rate") == 0) {
            c->rate = pc_cli_double(a, v), i++;
        } else if (strcmp(a, "--substeps") == 0) {
            c->substeps = pc_cli_u64(a, v), i++;
        } else if (strcmp(a, "--seed") == 0) {
            c->seed = pc_cli_u64(a, v), i++;
        } else if (strcmp(a, "--irregularity-amplitude") == 0) {
            c->amplitude_mm = pc_cli_double(a, v), i++;
            c->amp_set = 1;
        } else if (strcmp(a, "--start-time") == 0) {
            c->t0 = pc_cli_double(a, v), i++;
        } else if (strcmp(a, "--contact") == 0) {
            if (!v) pc_cli_die("%s needs a value", a);
            if (strcmp(v, "two-sided") == 0) c->contact = PC_CONTACT_TWO_SIDED;
            else if (strcmp(v, "one-sided") == 0) c->contact = PC_CONTACT_ONE_SIDED;
            else pc_cli_die("%s: '%s' is neither 'two-sided' nor 'one-sided'", a, v);
            i++;
        } else if (strcmp(a, "--track-rms") == 0) {
            c->ts.rms_m = 1e-3 * pc_cli_double(a, v), i++;
            if (!(c->ts.rms_m >= 0)) pc_cli_die("%s: must not be negative, got %s", a, v);
            c->track = 1;
        } else if (strcmp(a, "--track-lmin") == 0) {
            c->ts.lmin_m = pc_cli_double(a, v), i++;
        } else if (strcmp(a, "--track-lmax") == 0) {
            c->ts.lmax_m = pc_cli_double(a, v), i++;
        } else if (strcmp(a, "--track-slope") == 0) {
            if (!v) pc_cli_die("%s needs a value", a);
            if (strcmp(v, "flat") == 0) c->ts.slope = PC_TRACK_FLAT;
            else if (strcmp(v, "n-2") == 0) c->ts.slope = PC_TRACK_N2;
            else pc_cli_die("%s: '%s' is neither 'flat' nor 'n-2'", a, v);
            i++;
        } else if (strcmp(a, "--track-period") == 0) {
            c->ts.period_m = pc_cli_double(a, v), i++;
            c->period_set = 1;
        } else if (strcmp(a, "--track-dx") == 0) {
            c->ts.dx_m = pc_cli_double(a, v), i++;
            c->dx_set = 1;
        } else if (strcmp(a, "--track-file") == 0) {
            if (!v) pc_cli_die("%s needs a value", a);
            c->track_file = v, i++;
            c->track = 1;
        } else if (strcmp(a, "--track-x0") == 0) {
            c->track_x0 = pc_cli_double(a, v), i++;
        } else if (strcmp(a, "--impulse-response") == 0 || strcmp(a, "--kernel") == 0) {
            mode m = a[2] == 'i' ? MODE_IMPULSE : MODE_KERNEL;
            if (c->md != MODE_RECORD && c->md != m)
                pc_cli_die("%s: choose one of --impulse-response, --frequency-response, --kernel", a);
            c->md = m;
            c->lags = pc_cli_u64(a, v), i++;
            c->lags_set = 1;
        } else if (strcmp(a, "--frequency-response") == 0) {
            if (c->md != MODE_RECORD && c->md != MODE_FREQUENCY)
                pc_cli_die("%s: choose one of --impulse-response, --frequency-response, --kernel", a);
            c->md = MODE_FREQUENCY;
        } else if (strcmp(a, "--lags") == 0) {
            c->lags = pc_cli_u64(a, v), i++;
            c->lags_set = 1;
        } else if (strcmp(a, "--phases") == 0) {
            c->phases = pc_cli_u64(a, v), i++;
            if (c->phases == 0) pc_cli_die("--phases: must be positive, got 0");
        } else if (strcmp(a, "--f-max") == 0) {
            c->fmax = pc_cli_double(a, v), i++;
        } else if (strcmp(a, "--f-step") == 0) {
            c->fstep = pc_cli_double(a, v), i++;
        } else if (strcmp(a, "--irregularity-file") == 0) {
            if (!v) pc_cli_die("%s needs a value", a);
            c->ufile = v, i++;
        } else if (strcmp(a, "--noise") == 0) {
            c->noise = pc_cli_double(a, v), i++;
        } else if (strcmp(a, "--noise-form") == 0) {
            if (!v) pc_cli_die("%s needs a value", a);
            if (strcmp(v, "relative") == 0) c->form = PC_NOISE_RELATIVE;
            else if (strcmp(v, "mean") == 0) c->form = PC_NOISE_MEAN;
            else pc_cli_die("%s: '%s' is neither 'relative' nor 'mean'", a, v);
            i++;
        } else if (strcmp(a, "-o") == 0) {
            if (!v) pc_cli_die("%s needs a value", a);
            c->out = v, i++;
        } else if (strcmp(a, "--speed-kmh") == 0) {
            c->p.v_kmh = pc_cli_double(a, v), i++;
        } else if (strncmp(a, "--", 2) == 0 &&
                   pc_sim_param_set(&c->p, a + 2, 0.0) == PC_OK) {
            pc_sim_param_set(&c->p, a + 2, pc_cli_double(a, v)), i++;
        } else {
            pc_cli_die("unknown option '%s' (see pcsim --help)", a);
        }
    }
    if (!(c->duration > 0)) pc_cli_die("--duration: must be positive, got %g", c->duration);
    if (!(c->rate > 0)) pc_cli_die("--rate: must be positive, got %g", c->rate);
    if (c->substeps == 0 || c->substeps > 1000000)
        pc_cli_die("--substeps: must be between 1 and 1000000, got %llu",
            (unsigned long long)c->substeps);
    if (!(c->amplitude_mm >= 0))
        pc_cli_die("--irregularity-amplitude: must not be negative, got %g", c->amplitude_mm);
    if (!(c->noise >= 0)) pc_cli_die("--noise: must not be negative, got %g", c->noise);
    const char *why;
    if (pc_sim_params_check(&c->p, &why) != PC_OK) pc_cli_die("invalid model parameter: %s", why);
    double ns = floor(c->duration * c->rate + 0.5);
    if (ns < 1) pc_cli_die("--duration x --rate gives no sample");
    if (ns > MAX_SAMPLES) pc_cli_die("--duration x --rate gives %.0f samples, more than %.0f", ns, MAX_SAMPLES);
    if (c->track) {
        if (c->ufile) pc_cli_die("--irregularity-file and --track-*: choose one irregularity");
        if (c->amp_set) pc_cli_die("--irregularity-amplitude and --track-*: choose one irregularity");
        if (c->track_file && c->ts.rms_m > 0)
            pc_cli_die("--track-file and --track-rms: choose one track");
        if (!c->track_file) {
            const double v = c->p.v_kmh / 3.6;
            if (!c->period_set) c->ts.period_m = fmax(v * c->duration, c->ts.lmax_m);
            if (!c->dx_set) c->ts.dx_m = c->ts.lmin_m / 32.0;
            const char *w;
            if (pc_track_spec_check(&c->ts, &w) != PC_OK) pc_cli_die("--track-*: %s", w);
        }
    }
    if (c->md == MODE_RECORD && (c->phases || c->lags_set || c->fmax != 20.0 || c->fstep != 0.05))
        pc_cli_die("--lags, --phases, --f-max and --f-step apply to --impulse-response, "
                   "--frequency-response and --kernel");
    if (c->md != MODE_RECORD) {
        if (c->contact != PC_CONTACT_TWO_SIDED)
            pc_cli_die("--contact one-sided: the kernel exists only for two-sided contact "
                       "(the model is linear in u only then)");
        if (c->md != MODE_FREQUENCY && c->lags == 0) pc_cli_die("the number of lags must be positive");
        if (c->md == MODE_FREQUENCY && !c->lags_set) c->lags = (uint64_t)ceil(5.0 * c->rate);
        if (c->lags == 0 || c->lags > 1000000) pc_cli_die("--lags: must be between 1 and 1000000");
        if (!(c->fmax >= 0)) pc_cli_die("--f-max: must not be negative, got %g", c->fmax);
        if (!(c->fstep > 0)) pc_cli_die("--f-step: must be positive, got %g", c->fstep);
        if (c->fmax / c->fstep > 1e6) pc_cli_die("--f-max / --f-step: more than 10^6 frequencies");
        if (c->phases > 10000000) pc_cli_die("--phases: at most 10000000, got %llu",
                                             (unsigned long long)c->phases);
    }
}

/* The record's arrays, at file scope so that they stay reachable on every
 * exit through pc_cli_die (no leak for a leak checker to report); freed at
 * the end of main.  The same for the track and the ground truth. */
static double *u_mm, *u_m, *fc, *fcn, *gt_buf;
static pc_track track;
static pc_track_comps comps;
static pc_kernel kern;
static pc_table tfile;

static void free_all(void)
{
    free(u_mm), free(u_m), free(fc), free(fcn), free(gt_buf);
    u_mm = u_m = fc = fcn = gt_buf = NULL;
    pc_track_free(&track);
    pc_track_comps_free(&comps);
    pc_kernel_free(&kern);
    pc_table_free(&tfile);
}

/* Track position of sample time t. */
static double track_x(const config *c, double t) { return c->track_x0 + c->p.v_kmh / 3.6 * t; }

/* Build the track irregularity the record needs (file or synthesis), or die. */
static void build_track(config *c, size_t n)
{
    const double xa = track_x(c, c->t0), xb = track_x(c, c->t0 + (double)(n - 1) / c->rate);
    char err[512];
    if (c->track_file) {
        if (pc_table_read(c->track_file, &tfile, err, sizeof err) != PC_OK) pc_cli_die("%s", err);
        if (tfile.ncol != 2)
            pc_cli_die("%s: expected two columns x_m and u_mm, found %zu", c->track_file, tfile.ncol);
        size_t m = tfile.nrow;
        double *x = malloc((m ? m : 1) * sizeof *x), *u = malloc((m ? m : 1) * sizeof *u);
        if (!x || !u) {
            free(x), free(u);
            pc_cli_die("out of memory for %zu track points", m);
        }
        for (size_t i = 0; i < m; i++) x[i] = tfile.data[2 * i], u[i] = 1e-3 * tfile.data[2 * i + 1];
        for (size_t i = 1; i < m; i++)
            if (!(x[i] > x[i - 1])) {
                double a = x[i], b = x[i - 1];
                free(x), free(u);
                pc_cli_die("%s: line %zu: x is not strictly increasing (x = %.10g after %.10g)",
                           c->track_file, tfile.line[i], a, b);
            }
        int rc = pc_track_from_points(x, u, m, &track, err, sizeof err);
        free(x), free(u);
        if (rc != PC_OK) pc_cli_die("%s: %s", c->track_file, err);
        if (!pc_track_covers(&track, xa, xb))
            pc_cli_die("%s: covers x = %.10g..%.10g m, the record needs %.10g..%.10g m "
                       "(x0 + v t over the record)",
                       c->track_file, track.x[0], track.x[track.n - 1], xa, xb);
    } else {
        pc_rng r;
        pc_rng_seed_stream(&r, c->seed, PC_STREAM_TRACK);
        int rc = pc_track_synth(&c->ts, &r, xa, xb, &track, &comps);
        if (rc == PC_ENOMEM) pc_cli_die("out of memory for the track");
        if (rc != PC_OK) pc_cli_die("cannot synthesise the track: %s", pc_strerror(rc));
    }
}

/* The model line of the headers. */
static void model_line(FILE *fp, const config *c)
{
    fprintf(fp, "# model: Zhang et al. TRB 2013 eqs. (1)-(4), %s, RK4, %s\n",
            c->contact == PC_CONTACT_ONE_SIDED ? "Fc = max(0, k(t)*(z1+u)) (one-sided contact)"
                                               : "Fc = k(t)*(z1+u)",
            c->track ? "u along the track at x = x0 + v t, evaluated at every RK4 stage "
                       "(natural cubic spline)"
                     : "u zero-order held");
}

/* Parameters, rate, substeps: the lines every output shares. */
static void common_lines(FILE *fp, const config *c, size_t n)
{
    for (size_t i = 0; i < pc_sim_param_count; i++)
        fprintf(fp, "# param %s = %.10g %s (%s)\n", pc_sim_param_table[i].name,
                pc_sim_param_get(&c->p, i), pc_sim_param_table[i].unit,
                pc_sim_param_table[i].what);
    fprintf(fp, "# duration_s = %.10g\n# rate_hz = %.10g\n# samples = %zu\n", c->duration,
            c->rate, n);
    fprintf(fp, "# substeps = %llu (h = %.6g s)\n", (unsigned long long)c->substeps,
            1.0 / (c->rate * (double)c->substeps));
}

/* The irregularity and seed lines. */
static void irregularity_lines(FILE *fp, const config *c, size_t n)
{
    if (c->track) {
        fprintf(fp, "# seed = %llu (streams: track %d, noise %d)\n", (unsigned long long)c->seed,
                PC_STREAM_TRACK, PC_STREAM_NOISE);
        if (c->track_file)
            fprintf(fp, "# irregularity = track file %s (%zu points, x = %.10g..%.10g m, u in mm), "
                        "natural cubic spline\n",
                    c->track_file, track.n, track.x[0], track.x[track.n - 1]);
        else
            fprintf(fp, "# irregularity = track, band-limited Gaussian by the spectral representation "
                        "(Shinozuka & Jan 1972): wavelengths %.10g..%.10g m, spectrum %s in n = 1/lambda, "
                        "rms %.10g mm over the repeat length %.10g m; %zu cosines on n = k/P "
                        "(k = %.0f..%.0f), deterministic amplitudes, phases uniform from the seed; "
                        "grid %.10g m, natural cubic spline\n",
                    c->ts.lmin_m, c->ts.lmax_m, c->ts.slope == PC_TRACK_N2 ? "n^-2" : "flat",
                    1e3 * c->ts.rms_m, c->ts.period_m, comps.n,
                    comps.n ? comps.freq[0] * c->ts.period_m : 0.0,
                    comps.n ? comps.freq[comps.n - 1] * c->ts.period_m : 0.0, track.dx);
        fprintf(fp, "# track_x0_m = %.10g (x = x0 + v t; u_mm is u at the sample times)\n",
                c->track_x0);
    } else {
        fprintf(fp, "# seed = %llu (streams: irregularity %d, noise %d)\n",
                (unsigned long long)c->seed, PC_STREAM_IRREGULARITY, PC_STREAM_NOISE);
        if (c->ufile)
            fprintf(fp, "# irregularity = file %s (first %zu values, mm)\n", c->ufile, n);
        else
            fprintf(fp, "# irregularity = iid uniform on [-%.10g, %.10g] mm, zero-order hold\n",
                    c->amplitude_mm, c->amplitude_mm);
    }
    if (c->t0 != 0.0) fprintf(fp, "# start_time_s = %.10g (sample i at t0 + i/rate)\n", c->t0);
}

static double deg(double re, double im) { return atan2(im, re) * 180.0 / 3.14159265358979323846; }

/* --impulse-response, --frequency-response, --kernel. */
static void ground_truth(const config *c, size_t n)
{
    pc_kernel_phases ph;
    if (pc_kernel_plan(&c->p, c->rate, c->phases, PC_KERNEL_MAX_PHASES, &ph) != PC_OK)
        pc_cli_die("k(t) has no period: L/L1 = %.10g is not a ratio of integers up to %d",
                   c->p.L / c->p.L1, PC_SIM_RATIO_MAX);
    const size_t L = (size_t)c->lags;
    int rc = pc_kernel_compute(&c->p, &ph, c->rate, (unsigned)c->substeps, L,
                               c->md == MODE_KERNEL, &kern);
    if (rc == PC_ENOMEM) pc_cli_die("out of memory for %zu phases x %zu lags", ph.n, L);
    if (rc != PC_OK) pc_cli_die("kernel failed: %s", pc_strerror(rc));
    const double kbar = pc_sim_mean_stiffness(&c->p);
    pc_lti s;
    pc_lti_disc d;
    pc_lti_model(&c->p, kbar, &s);
    if (pc_lti_discretise(&s, c->rate, &d) != PC_OK) pc_cli_die("closed form failed");
    size_t nm = 0;
    double fm[3], zm[3];
    if (pc_lti_modes(&s, &nm, fm, zm, NULL, NULL) != PC_OK) pc_cli_die("eigenvalues failed");
    gt_buf = malloc((L + 3 * n) * sizeof *gt_buf);
    if (!gt_buf) pc_cli_die("out of memory for %zu lags", L);
    double *hc = gt_buf, *dF = gt_buf + L, *sc = dF + n;
    pc_lti_disc_impulse(&d, L, hc);
    double e2 = 0, n2 = 0, sum = 0, me = 0, mn = 0;
    for (size_t l = 0; l < L; l++)
        e2 += pow(kern.mean[l] - hc[l], 2), n2 += hc[l] * hc[l], sum += kern.mean[l];
    for (int i = 0; i <= 400; i++) {
        double f = 0.05 * i, r1, i1, r2, i2;
        if (f > c->rate / 2) break;
        pc_kernel_dtft(kern.mean, L, c->rate, f, &r1, &i1);
        pc_lti_disc_freq(&d, f, &r2, &i2);
        me += pow(hypot(r1, i1) - hypot(r2, i2), 2), mn += pow(hypot(r2, i2), 2);
    }
    double l0min = INFINITY, l0max = -INFINITY;
    for (size_t j = 0; j < ph.n; j++) {
        double k0 = pc_sim_stiffness(&c->p, kern.t0[j]) / 1000;
        l0min = fmin(l0min, k0), l0max = fmax(l0max, k0);
    }
    /* The share of the record's force increment that h-bar explains: the
     * increment from rest under this record's irregularity (u at the sample
     * times for a track). */
    if (c->track) {
        pc_sim_params q = c->p;
        q.F = 0;
        double x0[PC_SIM_NSTATE] = {0};
        pc_sim_input in;
        pc_sim_input_default(&in);
        in.t0 = c->t0, in.track = &track, in.x0_m = c->track_x0, in.x_init = x0;
        rc = pc_sim_run_ex(&q, &in, n, c->rate, (unsigned)c->substeps, dF, NULL, NULL);
    } else {
        rc = pc_sim_deviation(&c->p, c->t0, u_m, n, c->rate, (unsigned)c->substeps, dF);
    }
    if (rc != PC_OK) pc_cli_die("simulation failed: %s", pc_strerror(rc));
    double share = NAN;
    int have_share = pc_kernel_explained(kern.mean, L, u_mm, dF, n, 0, sc, &share) == PC_OK;

    FILE *fp = pc_cli_create(c->out ? c->out : "-");
    pc_io_provenance(fp, "pcsim");
    model_line(fp, c);
    fprintf(fp, "# ground truth: the response of the contact force to a 1 mm one-sample "
                "(zero-order-held) pulse of u, by superposition on the noise-free model "
                "(the deviation system from rest); h in N per mm per lag\n");
    common_lines(fp, c, n);
    fprintf(fp, "# stiffness_period_s = %.10g (lcm(L, L1)/v)\n", ph.period_s);
    if (ph.on_grid)
        fprintf(fp, "# phases = %zu, the sample grid's distinct phases t0 = j/rate "
                    "(the grid repeats after %zu samples = %zu stiffness periods)\n",
                ph.n, ph.n, ph.n_periods);
    else
        fprintf(fp, "# phases = %zu, a uniform grid t0 = j T/%zu over one stiffness period T%s\n",
                ph.n, ph.n, c->phases ? " (--phases)" : " (the sample grid's phases are not "
                                                         "commensurate or too many)");
    fprintf(fp, "# lags = %zu (%.10g s)\n", L, (double)L / c->rate);
    fprintf(fp, "# mean_stiffness_N_per_m = %.10g (k0 (1 + (a3 + a4 + a5)/2)); "
                "lag 0 = k(t0)/1000 ranges %.6f..%.6f N/mm over the phases\n",
            kbar, l0min, l0max);
    fprintf(fp, "# closed form: the pantograph on a constant spring k = %.10g N/m, "
                "exact zero-order-hold discretisation at %.10g Hz\n", kbar, c->rate);
    fprintf(fp, "# hbar_vs_closed_form_L2_rel = %.6g (over the lags)\n", sqrt(e2 / n2));
    fprintf(fp, "# hbar_vs_closed_form_mag_0_20Hz_L2_rel = %.6g\n", mn > 0 ? sqrt(me / mn) : NAN);
    fprintf(fp, "# hbar_sum_N_per_mm = %.6g (static gain; 0 in the limit: no spring to ground)\n", sum);
    for (size_t i = 0; i < nm; i++)
        fprintf(fp, "# mode %zu: natural frequency %.6f Hz, damping ratio %.6f\n", i + 1, fm[i], zm[i]);
    irregularity_lines(fp, c, n);
    if (have_share)
        fprintf(fp, "# explained_share_pct = %.6f (1 - |dF - hbar*u|^2/|dF|^2 on this record's "
                    "noise-free force increment from rest%s)\n",
                100 * share, c->track ? "; u held at the sample times" : "");
    else
        fprintf(fp, "# explained_share_pct = NA (the record's irregularity is zero)\n");
    if (c->md == MODE_IMPULSE) {
        fprintf(fp, "# lag_s\th_N_per_mm\th_sd_N_per_mm\th_min_N_per_mm\th_max_N_per_mm\t"
                    "h_closed_N_per_mm\n");
        for (size_t l = 0; l < L; l++)
            fprintf(fp, "%.6f\t%.10g\t%.10g\t%.10g\t%.10g\t%.10g\n", (double)l / c->rate,
                    kern.mean[l], kern.sd[l], kern.min[l], kern.max[l], hc[l]);
    } else if (c->md == MODE_FREQUENCY) {
        fprintf(fp, "# f_Hz\thbar_mag_N_per_mm\thbar_phase_deg\tclosed_mag_N_per_mm\t"
                    "closed_phase_deg\tcontinuous_mag_N_per_mm\tcontinuous_phase_deg\n");
        size_t nf = (size_t)floor(c->fmax / c->fstep + 1e-9) + 1;
        for (size_t i = 0; i < nf; i++) {
            double f = (double)i * c->fstep, r1, i1, r2, i2, r3, i3;
            pc_kernel_dtft(kern.mean, L, c->rate, f, &r1, &i1);
            if (pc_lti_disc_freq(&d, f, &r2, &i2) != PC_OK) r2 = i2 = NAN;
            if (pc_lti_freq(&s, f, &r3, &i3) != PC_OK) r3 = i3 = NAN;
            fprintf(fp, "%.6f\t%.10g\t%.6f\t%.10g\t%.6f\t%.10g\t%.6f\n", f, hypot(r1, i1),
                    deg(r1, i1), hypot(r2, i2), deg(r2, i2), hypot(r3, i3), deg(r3, i3));
        }
    } else {
        fprintf(fp, "# phase\tt0_s\tlag_s\th_N_per_mm\n");
        for (size_t j = 0; j < ph.n; j++)
            for (size_t l = 0; l < L; l++)
                fprintf(fp, "%zu\t%.10g\t%.6f\t%.10g\n", j, kern.t0[j], (double)l / c->rate,
                        kern.full[j * L + l]);
    }
    pc_cli_finish();
}

int main(int argc, char **argv)
{
    pc_cli_init("pcsim");
    config c;
    parse(&c, argc, argv);
    size_t n = (size_t)floor(c.duration * c.rate + 0.5);
    u_mm = malloc(n * sizeof *u_mm), u_m = malloc(n * sizeof *u_m);
    fc = malloc(n * sizeof *fc), fcn = malloc(n * sizeof *fcn);
    if (!u_mm || !u_m || !fc || !fcn) pc_cli_die("out of memory for %zu samples", n);

    pc_rng r;
    if (c.track) {
        build_track(&c, n);
        size_t hint = 0;
        for (size_t i = 0; i < n; i++)
            u_mm[i] = 1e3 * pc_track_eval(&track, track_x(&c, c.t0 + (double)i / c.rate), &hint);
    } else if (c.ufile) {
        pc_table t;
        char err[512];
        if (pc_table_read(c.ufile, &t, err, sizeof err) != PC_OK) pc_cli_die("%s", err);
        size_t ncol = t.ncol, nrow = t.nrow;
        if (ncol == 1 && nrow >= n) memcpy(u_mm, t.data, n * sizeof *u_mm);
        pc_table_free(&t);
        if (ncol != 1)
            pc_cli_die("%s: expected one value per line, found %zu columns", c.ufile, ncol);
        if (nrow < n)
            pc_cli_die("%s: has %zu values, the record needs %zu (duration x rate)", c.ufile,
                nrow, n);
    } else {
        pc_rng_seed_stream(&r, c.seed, PC_STREAM_IRREGULARITY);
        pc_data_irregularity(&r, c.amplitude_mm, n, u_mm);
    }
    for (size_t i = 0; i < n; i++) u_m[i] = 1e-3 * u_mm[i];

    if (c.md != MODE_RECORD) {
        ground_truth(&c, n);
        free_all();
        return 0;
    }
    int rc;
    size_t nloss = 0;
    if (!c.track && c.contact == PC_CONTACT_TWO_SIDED && c.t0 == 0.0) {
        rc = pc_sim_run(&c.p, u_m, n, c.rate, (unsigned)c.substeps, fc, NULL);
    } else {
        pc_sim_input in;
        pc_sim_input_default(&in);
        in.t0 = c.t0;
        in.contact = c.contact;
        in.u_m = c.track ? NULL : u_m;
        in.track = c.track ? &track : NULL;
        in.x0_m = c.track_x0;
        pc_sim_info info;
        rc = pc_sim_run_ex(&c.p, &in, n, c.rate, (unsigned)c.substeps, fc, NULL, &info);
        nloss = info.n_loss;
    }
    if (rc != PC_OK) pc_cli_die("simulation failed: %s", pc_strerror(rc));
    pc_rng_seed_stream(&r, c.seed, PC_STREAM_NOISE);
    if (pc_data_add_noise(&r, c.noise, c.form, fc, n, fcn) != PC_OK)
        pc_cli_die("cannot add noise");
    if (c.contact == PC_CONTACT_TWO_SIDED) {
        nloss = 0;
        for (size_t i = 0; i < n; i++) nloss += fc[i] < 0;
    }

    FILE *fp = pc_cli_create(c.out ? c.out : "-");
    double kmin, kmax;
    pc_sim_stiffness_range(&c.p, &kmin, &kmax);
    pc_io_provenance(fp, "pcsim");
    model_line(fp, &c);
    common_lines(fp, &c, n);
    irregularity_lines(fp, &c, n);
    fprintf(fp, "# noise = %.10g, form %s\n", c.noise,
            c.form == PC_NOISE_RELATIVE ? "relative (sigma = level*|Fc(t)|)"
                                        : "mean (sigma = level*mean|Fc|)");
    fprintf(fp, "# stiffness_range_N_per_m = %.6f %.6f\n", kmin, kmax);
    if (c.contact == PC_CONTACT_TWO_SIDED)
        fprintf(fp, "# samples_with_negative_force = %zu (the model has no contact loss)\n", nloss);
    else
        fprintf(fp, "# contact_loss_samples = %zu (%.6g %% of the samples: the head is off the "
                    "wire and the force is 0)\n", nloss, 100.0 * (double)nloss / (double)n);
    fprintf(fp, "# t_s\tu_mm\tfc_N\tfc_noisy_N\n");
    for (size_t i = 0; i < n; i++)
        fprintf(fp, "%.6f\t%.9g\t%.10g\t%.10g\n", c.t0 + (double)i / c.rate, u_mm[i], fc[i], fcn[i]);
    pc_cli_finish();
    if (nloss && c.contact == PC_CONTACT_TWO_SIDED)
        fprintf(stderr, "pcsim: warning: %zu samples have a negative contact force "
                        "(the linear model does not lose contact; see --contact one-sided)\n", nloss);
    free_all();
    return 0;
}
