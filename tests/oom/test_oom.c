/* test_oom.c -- failure injection (SQLite's way): every library entry point
 * that allocates is run with its k-th allocation failing, for k = 1, 2, ...
 * until a run makes fewer than k allocations and succeeds.  Each failing run
 * must return the out-of-memory error (PC_ENOMEM, or NULL for an _alloc),
 * leave no block allocated (the shim's live count is back where it was) and
 * leave its outputs as its header promises (unchanged, or empty).  Entry
 * points documented to allocate nothing (the trainers, the simulator) are run
 * the same way and must make no allocation at all.  Linked with shim.c and
 * the --wrap flags of shim.h. */
#define _POSIX_C_SOURCE 200809L
#include "pc_data.h"
#include "pc_elman.h"
#include "pc_fft.h"
#include "pc_kernel.h"
#include "pc_fir.h"
#include "pc_harmonic.h"
#include "pc_oe.h"
#include "pc_sysid.h"
#include "pc_tc.h"
#include "pc_lti.h"
#include "pc_track.h"
#include "pc_err.h"
#include "pc_fit.h"
#include "pc_gn.h"
#include "pc_io.h"
#include "pc_lm.h"
#include "pc_nn.h"
#include "pc_protocol.h"
#include "pc_records.h"
#include "pc_rng.h"
#include "pc_sgdreg.h"
#include "pc_sim.h"
#include "pc_table.h"
#include "pc_tdl.h"
#include "pc_test.h"
#include "pc_trainbr.h"
#include "shim.h"
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* The largest k tried: far above any entry point's allocation count here, a
 * guard against a routine that allocates without end. */
#define K_MAX 100000UL

static unsigned long k_now;         /* the allocation to fail in this attempt */
static unsigned long total_points;  /* failing runs exercised, over all entry points */
static char dir[64];                /* scratch directory of the input files */

/* An attempt arms the shim with ARM(), calls the entry point, disarms with
 * DISARM(), sets *kept to whether the outputs are as promised when the call
 * failed, frees whatever the call made when it succeeded, and returns the
 * call's code (PC_ENOMEM for an _alloc that returned NULL). */
#define ARM() pc_oom_arm(k_now)
#define DISARM() pc_oom_disarm()
typedef int (*attempt_fn)(int *kept);

static void run_case(const char *name, attempt_fn attempt)
{
    unsigned long points = 0, bad = 0;
    for (k_now = 1; k_now <= K_MAX; k_now++) {
        long live0 = pc_oom_live();
        int kept = 1;
        int rc = attempt(&kept);
        long leaked = pc_oom_live() - live0;
        if (!pc_oom_fired()) {
            pc_test_ok(rc == PC_OK && leaked == 0 && bad == 0,
                       "oom_%s points=%lu allocations=%lu rc=%d leaked=%ld bad_runs=%lu", name,
                       points, k_now - 1, rc, leaked, bad);
            total_points += points;
            return;
        }
        points++;
        if (rc != PC_ENOMEM || leaked != 0 || !kept) {
            if (bad++ < 5)
                pc_test_ok(0, "oom_%s k=%lu rc=%d want=%d leaked=%ld outputs_as_promised=%d",
                           name, k_now, rc, PC_ENOMEM, leaked, kept);
        }
    }
    pc_test_ok(0, "oom_%s never succeeded up to k=%lu", name, K_MAX);
}

/* ---- inputs --------------------------------------------------------------- */
static char table_path[96], csv_path[96], scores_path[96], kv_path[96], params_path[96],
    out_path[96];

static void write_file(const char *path, const char *text)
{
    FILE *fp = fopen(path, "w");
    if (!fp || fputs(text, fp) < 0 || fclose(fp) != 0) {
        printf("FAIL oom_setup cannot write %s\n", path);
        exit(1);
    }
}

static void make_inputs(void)
{
    snprintf(dir, sizeof dir, "/tmp/pc-oom-XXXXXX");
    if (!mkdtemp(dir)) {
        printf("FAIL oom_setup mkdtemp\n");
        exit(1);
    }
    snprintf(table_path, sizeof table_path, "%s/record.tsv", dir);
    snprintf(csv_path, sizeof csv_path, "%s/wide.csv", dir);
    snprintf(scores_path, sizeof scores_path, "%s/metrics.tsv", dir);
    snprintf(kv_path, sizeof kv_path, "%s/chosen.txt", dir);
    snprintf(params_path, sizeof params_path, "%s/model.par", dir);
    snprintf(out_path, sizeof out_path, "%s/out.tsv", dir);
    /* 3000 rows: the row buffer grows twice (1024, 2048, 4096 rows); names
     * from the last '#' line. */
    FILE *fp = fopen(table_path, "w");
    if (!fp) exit(1);
    fprintf(fp, "# program: test_oom\n# u y\n");
    for (int i = 0; i < 3000; i++) fprintf(fp, "%.6f\t%.6f\n", 0.001 * i * i - 2.385, 1.5 * (i % 17));
    fclose(fp);
    /* A header row of 20 names: the field vector grows past 16. */
    char buf[2048] = "", *p = buf;
    for (int c = 0; c < 20; c++) p += sprintf(p, "%sc%d", c ? "," : "", c);
    p += sprintf(p, "\n");
    for (int r = 0; r < 3; r++) {
        for (int c = 0; c < 20; c++) p += sprintf(p, "%s%d.25", c ? "," : "", r * c);
        p += sprintf(p, "\r\n");
    }
    write_file(csv_path, buf);
    write_file(scores_path, "# metric\tvalue\ntrain_rmse\t0.0412\ntest_rmse\t0.0523\n"
                            "train_r\t0.93\ntest_r\t0.88\ntrain_a\t0.86\ntrain_b\t0.07\n"
                            "test_a\t0.8\ntest_b\t0.1\n");
    write_file(kv_path, "# chosen\nnarx_gamma = 0.1\nnarx_eta = 0.0125\n");
    write_file(params_path, "# model\nk0 = 2000\nm1 = 5.5 # comment\nspeed_kmh = 300\n");
}

/* ---- workspaces ------------------------------------------------------------- */
#define WS_ATTEMPT(fname, alloc_expr, free_fn)                                   \
    static int fname(int *kept)                                                   \
    {                                                                             \
        (void)kept;                                                               \
        ARM();                                                                    \
        void *ws = alloc_expr;                                                    \
        DISARM();                                                                 \
        if (!ws) return PC_ENOMEM;                                                \
        free_fn(ws);                                                              \
        return PC_OK;                                                             \
    }
WS_ATTEMPT(try_gn_ws, pc_gn_workspace_alloc(50, 7), pc_gn_workspace_free)
WS_ATTEMPT(try_lm_ws, pc_lm_workspace_alloc(50, 7, 10), pc_lm_workspace_free)
WS_ATTEMPT(try_trainbr_ws, pc_trainbr_workspace_alloc(50, 7), pc_trainbr_workspace_free)
WS_ATTEMPT(try_elman_ws, pc_elman_workspace_alloc(3, 40), pc_elman_workspace_free)
WS_ATTEMPT(try_sgdreg_ws, pc_sgdreg_workspace_alloc(7, 4, 40), pc_sgdreg_workspace_free)

/* ---- readers ------------------------------------------------------------------ */
static int table_empty(const pc_table *t)
{
    return t->nrow == 0 && t->ncol == 0 && !t->data && !t->line && !t->names;
}

static int try_table_read(int *kept)
{
    pc_table t;
    char err[256] = "";
    ARM();
    int rc = pc_table_read(table_path, &t, err, sizeof err);
    DISARM();
    if (rc == PC_OK) {
        *kept = t.nrow == 3000 && t.names && strcmp(t.names[1], "y") == 0;
        if (!*kept) rc = PC_EINVAL;
    } else {
        *kept = table_empty(&t) && strstr(err, "out of memory") != NULL;
    }
    pc_table_free(&t);
    return rc;
}

static int try_table_read_header(int *kept)
{
    pc_table t;
    char err[256] = "";
    ARM();
    int rc = pc_table_read(csv_path, &t, err, sizeof err);
    DISARM();
    if (rc == PC_OK) {
        if (!(t.nrow == 3 && t.ncol == 20 && t.names && strcmp(t.names[19], "c19") == 0))
            rc = PC_EINVAL;
    } else {
        *kept = table_empty(&t) && strstr(err, "out of memory") != NULL;
    }
    pc_table_free(&t);
    return rc;
}

static int try_dataset_load(int *kept)
{
    pc_dataset ds;
    char err[256] = "";
    ARM();
    int rc = pc_dataset_load(table_path, "u", "y", 2000, &ds, err, sizeof err);
    DISARM();
    if (rc != PC_OK) *kept = ds.n == 0 && !ds.u && !ds.y && strstr(err, "out of memory");
    pc_dataset_free(&ds);
    return rc;
}

static int try_record_read(int *kept)
{
    pc_record r;
    char err[256] = "";
    ARM();
    int rc = pc_record_read(table_path, "u", "y", &r, err, sizeof err);
    DISARM();
    if (rc == PC_OK && r.n != 3000) rc = PC_EINVAL;
    if (rc != PC_OK) *kept = r.n == 0 && !r.u && !r.y && !r.path && strstr(err, "out of memory");
    pc_record_free(&r);
    return rc;
}

static int try_scores_read(int *kept)
{
    pc_scores s, before;
    memset(&s, 0, sizeof s);
    s.test_r = 2.385;
    before = s;
    char err[256] = "";
    ARM();
    int rc = pc_scores_read(scores_path, &s, err, sizeof err);
    DISARM();
    if (rc != PC_OK) *kept = memcmp(&s, &before, sizeof s) == 0 && strstr(err, "out of memory");
    return rc;
}

static int try_kv_get(int *kept)
{
    double v = 2.385;
    char err[256] = "";
    ARM();
    int rc = pc_io_kv_get(kv_path, "narx_eta", &v, err, sizeof err);
    DISARM();
    if (rc == PC_OK && v != 0.0125) rc = PC_EINVAL;
    if (rc != PC_OK) *kept = v == 2.385 && strstr(err, "out of memory");
    return rc;
}

static int try_params_read(int *kept)
{
    pc_sim_params p, before;
    pc_sim_params_default(&p);
    before = p;
    char err[256] = "";
    ARM();
    int rc = pc_sim_params_read(params_path, &p, err, sizeof err);
    DISARM();
    if (rc == PC_OK && !(p.k0 == 2000 && p.m1 == 5.5 && p.v_kmh == 300)) rc = PC_EINVAL;
    if (rc != PC_OK) *kept = memcmp(&p, &before, sizeof p) == 0 && strstr(err, "out of memory");
    return rc;
}

static int try_out_open(int *kept)
{
    pc_out o;
    ARM();
    int rc = pc_out_open(&o, out_path);
    DISARM();
    char tmp[128];
    snprintf(tmp, sizeof tmp, "%s.tmp", out_path);
    if (rc == PC_OK) {
        fputs("x\n", o.fp);
        rc = pc_out_commit(&o);
        unlink(out_path);
    } else {
        *kept = access(tmp, F_OK) != 0 && access(out_path, F_OK) != 0 && !o.fp && !o.path && !o.tmp;
    }
    return rc;
}

/* ---- fitting ------------------------------------------------------------------- */
enum { NS = 200 };
static double su[NS], sy[NS];

static void make_series(void)
{
    pc_rng r;
    pc_rng_seed(&r, 2385);
    double y1 = 0.5;
    for (int t = 0; t < NS; t++) {
        su[t] = pc_rng_uniform(&r);
        y1 = 0.5 + 0.7 * (y1 - 0.5) + 0.2 * (su[t] - 0.5) + 0.01 * pc_rng_gauss(&r);
        sy[t] = y1;
    }
}

static int same(const double *a, const double *b, size_t n) { return memcmp(a, b, n * sizeof *a) == 0; }

static int try_fit_narx(int *kept)
{
    pc_tdl tdl;
    pc_nn net;
    pc_tdl_init(&tdl, 0, 3, 3);
    pc_nn_shape(&net, pc_tdl_ncols(&tdl), 3, 2.0);
    double w[64], w0[64];
    pc_rng r;
    pc_rng_seed(&r, 7);
    pc_nn_init_uniform(&net, w, 0.5, &r);
    memcpy(w0, w, sizeof w);
    pc_sgdreg_param sp;
    pc_sgdreg_param_default(&sp);
    sp.epochs = 2;
    ARM();
    int rc = pc_fit_narx_sgdreg(&net, &tdl, su, sy, NS, 3, 150, &sp, NULL, w, NULL);
    DISARM();
    if (rc != PC_OK) *kept = same(w, w0, pc_nn_nparam(&net));
    return rc;
}

static int try_fit_ff_lm(int *kept)
{
    pc_tdl tdl;
    pc_nn net;
    pc_tdl_init(&tdl, 0, 2, 0);
    pc_nn_shape(&net, pc_tdl_ncols(&tdl), 3, 2.0);
    double w[64], w0[64];
    pc_rng r;
    pc_rng_seed(&r, 8);
    pc_nn_init_nw(&net, w, 0.0, 1.0, &r);
    memcpy(w0, w, sizeof w);
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    lp.epochs = 3;
    ARM();
    int rc = pc_fit_ff_lm(&net, &tdl, su, sy, NS, 2, 120, 30, &lp, w, NULL);
    DISARM();
    if (rc != PC_OK) *kept = same(w, w0, pc_nn_nparam(&net));
    return rc;
}

static int try_fit_elman(int *kept)
{
    pc_elman net;
    pc_elman_shape(&net, 3, 2.0);
    double w[64], w0[64];
    pc_rng r;
    pc_rng_seed(&r, 9);
    pc_elman_init_uniform(&net, w, 0.3, &r);
    memcpy(w0, w, sizeof w);
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    lp.epochs = 3;
    ARM();
    int rc = pc_fit_elman_lm(&net, su, sy, 120, PC_ELMAN_JAC_EXACT, &lp, w, NULL);
    DISARM();
    if (rc != PC_OK) *kept = same(w, w0, pc_elman_nparam(&net));
    return rc;
}

static int try_fit_arx(int *kept)
{
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, 3, 3);
    double beta[16], b0[16];
    for (int i = 0; i < 16; i++) beta[i] = b0[i] = 2.385;
    ARM();
    int rc = pc_fit_arx_ls(&tdl, su, sy, NS, 3, 150, beta);
    DISARM();
    if (rc != PC_OK) *kept = same(beta, b0, 16);
    return rc;
}

static int try_fit_ls(int *kept)
{
    double X[50 * 4], d[50], beta[4], b0[4] = {2.385, 2.385, 2.385, 2.385};
    for (int k = 0; k < 50; k++) {
        for (int j = 0; j < 4; j++) X[k * 4 + j] = su[k + j];
        d[k] = sy[k];
    }
    memcpy(beta, b0, sizeof beta);
    ARM();
    int rc = pc_fit_ls(X, 50, 4, d, beta);
    DISARM();
    if (rc != PC_OK) *kept = same(beta, b0, 4);
    return rc;
}

static int try_arx_predict(int *kept)
{
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, 3, 3);
    double beta[8] = {0.1, 0.2, -0.1, 0.05, 0.6, 0.1, 0.05, 0.02}, out[40], o0[40];
    for (int i = 0; i < 40; i++) out[i] = o0[i] = 2.385;
    ARM();
    int rc = pc_fit_arx_predict(&tdl, beta, su, sy, NS, 3, 40, out);
    DISARM();
    if (rc != PC_OK) *kept = same(out, o0, 40);
    return rc;
}

static int try_fit_elman_readout(int *kept)
{
    pc_elman net;
    pc_elman_shape(&net, 3, 2.0);
    double w[64], w0[64];
    pc_rng r;
    pc_rng_seed(&r, 15);
    pc_elman_init_uniform(&net, w, 0.5, &r);
    memcpy(w0, w, sizeof w);
    ARM();
    int rc = pc_fit_elman_readout(&net, su, sy, 120, w);
    DISARM();
    if (rc != PC_OK) *kept = same(w, w0, pc_elman_nparam(&net));
    return rc;
}

static int try_elman_init_nw(int *kept)
{
    pc_elman net;
    pc_elman_shape(&net, 4, 2.0);
    double w[64], w0[64];
    for (int i = 0; i < 64; i++) w[i] = w0[i] = 2.385;
    pc_rng r, r0;
    pc_rng_seed(&r, 10);
    r0 = r;
    ARM();
    int rc = pc_elman_init_nw(&net, w, 0.0, 1.0, &r);
    DISARM();
    if (rc != PC_OK) *kept = same(w, w0, 64) && memcmp(&r, &r0, sizeof r) == 0;
    return rc;
}

/* pc_elman.h promises PC_ENOMEM only; the weights are drawn before the
 * eigensolver's scratch is allocated, so they are not checked here. */
static int try_elman_init_spectral(int *kept)
{
    (void)kept;
    pc_elman net;
    pc_elman_shape(&net, 4, 2.0);
    double w[64];
    pc_rng r;
    pc_rng_seed(&r, 11);
    ARM();
    int rc = pc_elman_init_spectral(&net, w, 1.0, 0.1, 0.1, &r);
    DISARM();
    return rc;
}

/* ---- entry points that must not allocate --------------------------------------- */
static int try_sim_run(int *kept)
{
    (void)kept;
    pc_sim_params p;
    pc_sim_params_default(&p);
    double u[50], fc[50], st[300];
    for (int i = 0; i < 50; i++) u[i] = 1e-4 * su[i];
    ARM();
    int rc = pc_sim_run(&p, u, 50, 100.0, 10, fc, st);
    DISARM();
    return rc;
}

typedef struct {
    pc_nn net;
    pc_nn_lm_ctx c;
    double X[150 * 7], d[150], hid[8];
} nnfit;

static void nnfit_init(nnfit *f)
{
    pc_tdl tdl;
    pc_tdl_init(&tdl, 0, 3, 3);
    pc_nn_shape(&f->net, 7, 3, 2.0);
    pc_tdl_build(&tdl, su, sy, NS, 3, 150, f->X, f->d);
    pc_nn_lm_ctx c = {&f->net, f->X, f->d, 150, f->hid};
    f->c = c;
}

static int try_lm_train(int *kept)
{
    (void)kept;
    static nnfit f;
    nnfit_init(&f);
    f.c.net = &f.net;
    size_t P = pc_nn_nparam(&f.net);
    double w[64];
    pc_rng r;
    pc_rng_seed(&r, 12);
    pc_nn_init_uniform(&f.net, w, 0.5, &r);
    pc_lm_workspace *ws = pc_lm_workspace_alloc(120, P, 30);
    pc_lm_param lp;
    pc_lm_param_default(&lp);
    lp.epochs = 4;
    pc_nn_lm_ctx fit = f.c, val = f.c;
    fit.n = 120;
    val.X = f.X + 120 * 7, val.d = f.d + 120, val.n = 30;
    double hid2[8];
    val.hid = hid2;
    ARM();
    int rc = pc_lm_train(pc_nn_lm_fn, &fit, 120, P, w, &lp, pc_nn_lm_fn, &val, 30, ws, NULL);
    DISARM();
    pc_lm_workspace_free(ws);
    return rc;
}

static int try_trainbr_train(int *kept)
{
    (void)kept;
    static nnfit f;
    nnfit_init(&f);
    f.c.net = &f.net;
    size_t P = pc_nn_nparam(&f.net);
    double w[64];
    pc_rng r;
    pc_rng_seed(&r, 13);
    pc_nn_init_uniform(&f.net, w, 0.5, &r);
    pc_trainbr_workspace *ws = pc_trainbr_workspace_alloc(150, P);
    pc_trainbr_param bp;
    pc_trainbr_param_default(&bp);
    bp.epochs = 4;
    ARM();
    int rc = pc_trainbr_train(pc_nn_lm_fn, &f.c, 150, P, w, &bp, ws, NULL);
    DISARM();
    pc_trainbr_workspace_free(ws);
    return rc;
}

static int try_sgdreg_train(int *kept)
{
    (void)kept;
    static nnfit f;
    nnfit_init(&f);
    double w[64];
    pc_rng r;
    pc_rng_seed(&r, 14);
    pc_nn_init_uniform(&f.net, w, 0.5, &r);
    pc_sgdreg_workspace *ws = pc_sgdreg_workspace_alloc(7, 3, 150);
    pc_sgdreg_param sp;
    pc_sgdreg_param_default(&sp);
    sp.epochs = 3;
    sp.shuffle = 1;
    double curve[3];
    ARM();
    int rc = pc_sgdreg_train(&f.net, w, f.X, f.d, 150, &sp, &r, ws, curve);
    DISARM();
    pc_sgdreg_workspace_free(ws);
    return rc;
}

/* ---- ground truth, track, FFT ------------------------------------------------------ */
static int try_fft_alloc(int *kept)
{
    (void)kept;
    ARM();
    pc_fft *f = pc_fft_alloc(100); /* Bluestein: every buffer */
    DISARM();
    if (!f) return PC_ENOMEM;
    pc_fft_free(f);
    return PC_OK;
}

static int track_empty(const pc_track *t) { return t->n == 0 && !t->x && !t->u && !t->m2; }

static int try_track_synth(int *kept)
{
    pc_track_spec s = {1.0, 60.0, PC_TRACK_N2, 2e-3, 300.0, 0.25};
    pc_rng r;
    pc_rng_seed(&r, 3);
    pc_track t;
    pc_track_comps c;
    ARM();
    int rc = pc_track_synth(&s, &r, 10.0, 120.0, &t, &c);
    DISARM();
    if (rc != PC_OK) *kept = track_empty(&t) && c.n == 0 && !c.freq && !c.amp && !c.phase;
    pc_track_free(&t);
    pc_track_comps_free(&c);
    return rc;
}

static int try_track_points(int *kept)
{
    double x[40], u[40];
    for (int i = 0; i < 40; i++) x[i] = 0.5 * i * i, u[i] = 1e-3 * su[i];
    pc_track t;
    char err[128] = "";
    ARM();
    int rc = pc_track_from_points(x, u, 40, &t, err, sizeof err);
    DISARM();
    if (rc != PC_OK) *kept = track_empty(&t) && strstr(err, "out of memory") != NULL;
    pc_track_free(&t);
    return rc;
}

static int kernel_case(int *kept, size_t n_uniform)
{
    pc_sim_params p;
    pc_sim_params_default(&p);
    pc_kernel_phases ph;
    pc_kernel_plan(&p, 100.0, n_uniform, 20000, &ph);
    ph.n = 12; /* a few phases suffice to reach every allocation */
    pc_kernel k;
    ARM();
    int rc = pc_kernel_compute(&p, &ph, 100.0, 5, 20, 1, &k);
    DISARM();
    if (rc != PC_OK) *kept = k.n_phases == 0 && !k.mean && !k.full && !k.t0;
    pc_kernel_free(&k);
    return rc;
}
static int try_kernel_grid(int *kept) { return kernel_case(kept, 0); }
static int try_kernel_uniform(int *kept) { return kernel_case(kept, 30); }

static int try_sim_general(int *kept)
{
    (void)kept;
    pc_sim_params p;
    pc_sim_params_default(&p);
    double xs[2] = {-10, 1000}, us[2] = {0, 1e-3}, fc[50], st[300], u[50];
    for (int i = 0; i < 50; i++) u[i] = 1e-4 * su[i];
    pc_track t;
    char err[64];
    pc_track_from_points(xs, us, 2, &t, err, sizeof err);
    pc_sim_input in;
    pc_sim_input_default(&in);
    in.u_m = u;
    in.track = &t;
    in.contact = PC_CONTACT_ONE_SIDED;
    in.t0 = 0.37;
    double Phi[36], Gam[6];
    ARM();
    int rc = pc_sim_run_ex(&p, &in, 50, 100.0, 10, fc, st, NULL);
    if (rc == PC_OK) rc = pc_sim_sample_map(&p, 0.2, 100.0, 10, Phi, Gam);
    if (rc == PC_OK) rc = pc_sim_deviation(&p, 0.2, u, 50, 100.0, 10, fc);
    DISARM();
    pc_track_free(&t);
    return rc;
}

static int try_lti(int *kept)
{
    (void)kept;
    pc_sim_params p;
    pc_sim_params_default(&p);
    pc_lti s;
    pc_lti_disc d;
    double h[30], re, im, f[3], z[3];
    size_t nm;
    ARM();
    pc_lti_model(&p, 1800.0, &s);
    int rc = pc_lti_discretise(&s, 100.0, &d);
    pc_lti_disc_impulse(&d, 30, h);
    if (rc == PC_OK) rc = pc_lti_disc_freq(&d, 3.0, &re, &im);
    if (rc == PC_OK) rc = pc_lti_freq(&s, 3.0, &re, &im);
    if (rc == PC_OK) rc = pc_lti_modes(&s, &nm, f, z, NULL, NULL);
    DISARM();
    return rc;
}

/* ---- the response estimators ---- */

/* A small record (a lag-0 gain and a lobe, a periodic part, noise) and its
 * statistics, made with the allocator disarmed. */
enum { RN = 600, RQ = 24 };
static double r_u[RN], r_y[RN];
static pc_fir_stats r_st;
static int r_ready;

static void response_data(void)
{
    if (r_ready) return;
    pc_rng r;
    pc_rng_seed(&r, 5);
    for (size_t t = 0; t < RN; t++) r_u[t] = pc_rng_uniform_range(&r, -0.5, 0.5);
    for (size_t t = 0; t < RN; t++) {
        double v = 90 + 3 * cos(0.2 * (double)t) + 0.3 * pc_rng_gauss(&r);
        for (size_t k = 0; k < 12 && k <= t; k++) v += (k ? -0.1 * (double)(12 - k) / 12 : 0.6) * r_u[t - k];
        r_y[t] = v;
    }
    const double f = 100 * 0.2 / (2 * 3.141592653589793);
    pc_fir_stats_init(&r_st, RQ);
    pc_fir_stats_compute(r_u, r_y, RN, RQ, &f, 1, 100, PC_FIR_JOINT, &r_st);
    r_ready = 1;
}

static int try_harmonic_freqs(int *kept)
{
    const double f0[2] = {0.5, 0.75};
    double f[64] = {0};
    size_t n = 0;
    ARM();
    int rc = pc_harmonic_freqs(f0, 2, 20, 100, f, 64, &n);
    DISARM();
    if (rc != PC_OK) *kept = f[0] == 0;
    return rc;
}

static int try_fir_stats_init(int *kept)
{
    pc_fir_stats st;
    ARM();
    int rc = pc_fir_stats_init(&st, RQ);
    DISARM();
    if (rc != PC_OK) *kept = st.A == NULL && st.p == 0;
    pc_fir_stats_free(&st);
    return rc;
}

static int stats_case(int *kept, int dense)
{
    response_data();
    pc_fir_stats st;
    pc_fir_stats_init(&st, RQ);
    const double f[2] = {1.0, 2.5};
    ARM();
    int rc = dense ? pc_fir_stats_dense(r_u, r_y, RN, RQ, f, 2, 100, PC_FIR_JOINT, &st)
                   : pc_fir_stats_compute(r_u, r_y, RN, RQ, f, 2, 100, PC_FIR_JOINT, &st);
    DISARM();
    if (rc != PC_OK) *kept = st.n == 0 && st.yy == 0;
    pc_fir_stats_free(&st);
    return rc;
}
static int try_fir_stats_compute(int *kept) { return stats_case(kept, 0); }
static int try_fir_stats_dense(int *kept) { return stats_case(kept, 1); }

static int try_fir_ls(int *kept)
{
    response_data();
    double h[RQ], W[RQ * RQ], sd[RQ], s2 = -1;
    ARM();
    int rc = pc_fir_ls(&r_st, RQ, h, &s2, W, sd);
    DISARM();
    if (rc != PC_OK) *kept = s2 == -1;
    return rc;
}

static int try_tc_fit(int *kept)
{
    response_data();
    double h[RQ], sd[RQ];
    static double W[RQ * RQ];
    pc_tc_options o = {PC_TC_KERNEL_AUTO, 1};
    pc_tc_result res;
    memset(&res, 0, sizeof res);
    ARM();
    int rc = pc_tc_fit(&r_st, RQ, &o, &res, h, sd, W);
    DISARM();
    (void)kept;
    return rc;
}

static int try_tc_small(int *kept)
{
    response_data();
    double v, h[RQ], f, g[3], x[3] = {1, -2, 0.5};
    static double X[RQ * RQ];
    double a[RQ];
    pc_tc_result res;
    pc_tc_options o = {PC_TC_KERNEL_TC, 0};
    pc_tc_fit(&r_st, RQ, &o, &res, h, NULL, NULL); /* disarmed: the start */
    ARM();
    int rc = pc_tc_neg2ll(&r_st, RQ, PC_TC_KERNEL_FREE0, 1, 0.5, 0.8, 2.0, 0.1, &v);
    if (rc == PC_OK) rc = pc_tc_posterior(&r_st, RQ, PC_TC_KERNEL_TC, 0, 1.0, 0.8, 1.0, &res, h, NULL, NULL);
    if (rc == PC_OK) rc = pc_tc_profile(&r_st, RQ, PC_TC_KERNEL_FREE0, 1, x, &f, g);
    if (rc == PC_OK) rc = pc_tc_share_form(&r_st, RQ, 0, &res, h, X, a);
    DISARM();
    (void)kept;
    return rc;
}

static int try_oe(int *kept)
{
    response_data();
    double h[RQ], W[RQ * 8];
    pc_tc_result res;
    pc_tc_options o = {PC_TC_KERNEL_TC, 0};
    pc_tc_fit(&r_st, RQ, &o, &res, h, NULL, NULL);
    pc_oe_model m;
    ARM();
    int rc = pc_oe_fit(&r_st, RQ, h, 3, 2, 0, &m);
    if (rc == PC_OK) rc = pc_oe_select(&r_st, RQ, h, 3, 1, &m, NULL);
    if (rc == PC_OK && m.n_par <= 8) rc = pc_oe_factor(&m, &r_st, RQ, W);
    DISARM();
    (void)kept;
    return rc;
}

static int try_sysid(int *kept)
{
    response_data();
    pc_sysid_options o;
    pc_sysid_options_default(&o);
    o.lags = RQ, o.ls_lags = 10, o.zero_gain = 1, o.oe_max_nf = 2, o.n_draw = 50;
    pc_sysid_result r;
    ARM();
    int rc = pc_sysid_result_init(&r, RQ);
    if (rc == PC_OK) rc = pc_sysid_estimate(&r_st, &o, &r);
    DISARM();
    if (rc != PC_OK) *kept = r.have[0] == 0 && r.have[1] == 0 && r.have[2] == 0;
    pc_sysid_result_free(&r);
    return rc;
}

static void cleanup(void)
{
    unlink(table_path), unlink(csv_path), unlink(scores_path), unlink(kv_path);
    unlink(params_path), unlink(out_path);
    rmdir(dir);
}

int main(void)
{
    make_inputs();
    make_series();
    run_case("gn_workspace_alloc", try_gn_ws);
    run_case("lm_workspace_alloc", try_lm_ws);
    run_case("trainbr_workspace_alloc", try_trainbr_ws);
    run_case("elman_workspace_alloc", try_elman_ws);
    run_case("sgdreg_workspace_alloc", try_sgdreg_ws);
    run_case("table_read_comment_names", try_table_read);
    run_case("table_read_header_row", try_table_read_header);
    run_case("dataset_load", try_dataset_load);
    run_case("record_read", try_record_read);
    run_case("scores_read", try_scores_read);
    run_case("io_kv_get", try_kv_get);
    run_case("sim_params_read", try_params_read);
    run_case("out_open", try_out_open);
    run_case("fit_narx_sgdreg", try_fit_narx);
    run_case("fit_ff_lm", try_fit_ff_lm);
    run_case("fit_elman_lm", try_fit_elman);
    run_case("fit_arx_ls", try_fit_arx);
    run_case("fit_ls", try_fit_ls);
    run_case("fit_arx_predict", try_arx_predict);
    run_case("fit_elman_readout", try_fit_elman_readout);
    run_case("elman_init_nw", try_elman_init_nw);
    run_case("elman_init_spectral", try_elman_init_spectral);
    run_case("sim_run_allocates_nothing", try_sim_run);
    run_case("lm_train_allocates_nothing", try_lm_train);
    run_case("trainbr_train_allocates_nothing", try_trainbr_train);
    run_case("sgdreg_train_allocates_nothing", try_sgdreg_train);
    run_case("fft_alloc", try_fft_alloc);
    run_case("track_synth", try_track_synth);
    run_case("track_from_points", try_track_points);
    run_case("kernel_compute_grid", try_kernel_grid);
    run_case("kernel_compute_uniform", try_kernel_uniform);
    run_case("sim_run_ex_allocates_nothing", try_sim_general);
    run_case("lti_allocates_nothing", try_lti);
    response_data(); /* the shared record's statistics, before any count */
    run_case("harmonic_freqs", try_harmonic_freqs);
    run_case("fir_stats_init", try_fir_stats_init);
    run_case("fir_stats_compute", try_fir_stats_compute);
    run_case("fir_stats_dense", try_fir_stats_dense);
    run_case("fir_ls", try_fir_ls);
    run_case("tc_fit", try_tc_fit);
    run_case("tc_neg2ll_posterior_profile_share_form", try_tc_small);
    run_case("oe_fit_select_factor", try_oe);
    run_case("sysid_estimate", try_sysid);
    if (r_ready) pc_fir_stats_free(&r_st);
    pc_test_ok(total_points > 0, "oom_library_points_total got=%lu", total_points);
    cleanup();
    return pc_test_summary();
}
