/* pcsim -- simulate the pantograph-catenary system of the paper's section 2.2
 * and write the paired record (irregularity u, contact force Fc, noisy Fc) of
 * its section 4.1 as a provenance-headed, tab-separated text table. */
#define _POSIX_C_SOURCE 200809L
#include "pc_cli.h"
#include "pc_data.h"
#include "pc_err.h"
#include "pc_io.h"
#include "pc_table.h"
#include "pc_protocol.h"
#include "pc_rng.h"
#include "pc_sim.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* The largest record pcsim accepts: a guard against a typo such as
 * --rate 1e9 exhausting memory (10^8 samples = 4.8 GB of output text). */
#define MAX_SAMPLES 100000000.0

typedef struct {
    pc_sim_params p;
    double duration, rate, amplitude_mm, noise;
    uint64_t substeps, seed;
    pc_noise_form form;
    const char *ufile, *out;
} config;

static void usage(FILE *fp)
{
    fprintf(fp,
            "usage: pcsim [options]\n"
            "Simulate the pantograph-catenary model (Zhang et al., TRB 2013, eqs. 1-4)\n"
            "and write t_s, u_mm, fc_N, fc_noisy_N as a tab-separated table.\n\n"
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
            "Model parameters (defaults: the paper's section 4.1):\n"
            "  --speed-kmh V              train speed, km/h (same as --v)\n");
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
}

/* The record's arrays, at file scope so that they stay reachable on every
 * exit through pc_cli_die (no leak for a leak checker to report); freed at
 * the end of main. */
static double *u_mm, *u_m, *fc, *fcn;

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
    if (c.ufile) {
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

    int rc = pc_sim_run(&c.p, u_m, n, c.rate, (unsigned)c.substeps, fc, NULL);
    if (rc != PC_OK) pc_cli_die("simulation failed: %s", pc_strerror(rc));
    pc_rng_seed_stream(&r, c.seed, PC_STREAM_NOISE);
    if (pc_data_add_noise(&r, c.noise, c.form, fc, n, fcn) != PC_OK)
        pc_cli_die("cannot add noise");
    size_t nloss = 0;
    for (size_t i = 0; i < n; i++) nloss += fc[i] < 0;

    FILE *fp = pc_cli_create(c.out ? c.out : "-");
    double kmin, kmax;
    pc_sim_stiffness_range(&c.p, &kmin, &kmax);
    pc_io_provenance(fp, "pcsim");
    fprintf(fp, "# model: Zhang et al. TRB 2013 eqs. (1)-(4), Fc = k(t)*(z1+u), RK4, u zero-order held\n");
    for (size_t i = 0; i < pc_sim_param_count; i++)
        fprintf(fp, "# param %s = %.10g %s (%s)\n", pc_sim_param_table[i].name,
                pc_sim_param_get(&c.p, i), pc_sim_param_table[i].unit,
                pc_sim_param_table[i].what);
    fprintf(fp, "# duration_s = %.10g\n# rate_hz = %.10g\n# samples = %zu\n", c.duration,
            c.rate, n);
    fprintf(fp, "# substeps = %llu (h = %.6g s)\n", (unsigned long long)c.substeps,
            1.0 / (c.rate * (double)c.substeps));
    fprintf(fp, "# seed = %llu (streams: irregularity %d, noise %d)\n",
            (unsigned long long)c.seed, PC_STREAM_IRREGULARITY, PC_STREAM_NOISE);
    if (c.ufile)
        fprintf(fp, "# irregularity = file %s (first %zu values, mm)\n", c.ufile, n);
    else
        fprintf(fp, "# irregularity = iid uniform on [-%.10g, %.10g] mm, zero-order hold\n",
                c.amplitude_mm, c.amplitude_mm);
    fprintf(fp, "# noise = %.10g, form %s\n", c.noise,
            c.form == PC_NOISE_RELATIVE ? "relative (sigma = level*|Fc(t)|)"
                                        : "mean (sigma = level*mean|Fc|)");
    fprintf(fp, "# stiffness_range_N_per_m = %.6f %.6f\n", kmin, kmax);
    fprintf(fp, "# samples_with_negative_force = %zu (the model has no contact loss)\n", nloss);
    fprintf(fp, "# t_s\tu_mm\tfc_N\tfc_noisy_N\n");
    for (size_t i = 0; i < n; i++)
        fprintf(fp, "%.6f\t%.9g\t%.10g\t%.10g\n", (double)i / c.rate, u_mm[i], fc[i], fcn[i]);
    pc_cli_finish();
    if (nloss)
        fprintf(stderr, "pcsim: warning: %zu samples have a negative contact force "
                        "(the linear model does not lose contact)\n", nloss);
    free(u_mm);
    free(u_m);
    free(fc);
    free(fcn);
    return 0;
}
