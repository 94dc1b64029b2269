/* pc_protocol.h -- the paper's data protocol (section 4.1) as one object: a
 * paired record (u, Fc) read from a table, min-max normalised to [0, 1] over the
 * whole record (eq. 13), split in time order into a training block (the first
 * n_train samples) and a testing block (the rest).  Also the per-model result
 * files every training experiment writes and Table 1 reads. */
#ifndef PC_PROTOCOL_H
#define PC_PROTOCOL_H

#include <stddef.h>
#include <stdio.h>
#include "pc_data.h"

/* Sub-streams of a seed (pc_rng_seed_stream), one per consumer, named once
 * here so that every program (the experiments, pcsim, pcfit) draws the same
 * numbers for the same seed: the record's irregularity and force noise, the
 * initial weights of each model, the input-ablation's replacement input, and
 * the sample order of a shuffled NARX-R training. */
enum {
    PC_STREAM_IRREGULARITY = 1,
    PC_STREAM_NOISE = 2,
    PC_STREAM_NARX_INIT = 3,
    PC_STREAM_ELMAN_INIT = 4,
    PC_STREAM_BP_INIT = 5,
    PC_STREAM_ABLATION_INPUT = 6,
    PC_STREAM_NARX_ORDER = 7 /* NARX-R's sample order when it is shuffled */
};

/* The paper's split: samples 1..1300 train, 1301..2000 test. */
#define PC_PROTOCOL_NTRAIN 1300

/* Where the paper is silent on validation (BP's early stopping, the
 * hyper-parameter selection), the first 80 % of the training targets are fitted
 * and the rest, the validation tail, is scored (MATLAB divides 70/15/15 at
 * random; a time-ordered tail keeps the paper's block structure). */
#define PC_PROTOCOL_FIT_FRACTION 0.8

/* A normalised, split record. */
typedef struct {
    size_t n;        /* number of samples */
    size_t n_train;  /* samples 0..n_train-1 are the training block */
    double *u;       /* normalised input, n values in [0, 1] */
    double *y;       /* normalised output (the measured, noisy force), n values */
    pc_minmax su;    /* scaling of the input (its raw unit, e.g. mm) */
    pc_minmax sy;    /* scaling of the output (its raw unit, e.g. N) */
} pc_dataset;

/* Read columns `ucol` and `ycol` (names or 1-based numbers, pc_table_find) of
 * the table `path` (pc_table_read),
 * normalise each over the whole record and split at n_train.  On failure
 * returns a negative code and writes one line to err: PC_EIO / PC_EPARSE from
 * the table, PC_EINVAL for a missing column, PC_ESHORT when n_train >= n or
 * n_train == 0, PC_ENUMERIC for a constant column. */
int pc_dataset_load(const char *path, const char *ucol, const char *ycol,
                    size_t n_train, pc_dataset *ds, char *err, size_t errlen);

/* Re-fit both scalings on the first n_fit samples only and re-apply them, so
 * that a procedure that must not see the testing block (hyper-parameter
 * selection) does not see even its range.  PC_EINVAL for n_fit < 2 or > n,
 * PC_ENUMERIC for a constant stretch. */
int pc_dataset_refit(pc_dataset *ds, size_t n_fit);

/* Release the dataset's memory; a zeroed one is fine. */
void pc_dataset_free(pc_dataset *ds);

/* The four Table 1 metrics plus the regression lines, on the normalised scale. */
typedef struct {
    double train_rmse, test_rmse; /* eq. (14) on the training / testing targets */
    double train_r, test_r;       /* eq. (15) */
    double train_a, train_b;      /* least-squares line output = a*target + b */
    double test_a, test_b;
    size_t n_train, n_test;       /* numbers of targets evaluated */
} pc_scores;

/* Scores of outputs `out` against targets `t` for the training targets
 * [0, n_tr) and the testing targets [n_tr, n_tr + n_te) of the two arrays.
 * Returns 0 or the first pc_metrics error. */
int pc_scores_compute(const double *t, const double *out, size_t n_tr, size_t n_te,
                      pc_scores *s);

/* Write scores as "metric<TAB>value" rows under a "# metric value" header. */
void pc_scores_write(FILE *fp, const pc_scores *s);

/* Read a metrics file written by pc_scores_write: '#' and blank lines are
 * skipped, every other line is "NAME VALUE" (blanks between; VALUE a finite
 * decimal as pc_parse_double takes it; lines of any length; names other than
 * the eight metrics are ignored; each of the eight exactly once).  *s is set
 * only on success (n_train and n_test to 0: the file does not hold them).
 * Returns 0; PC_EIO (cannot open or read), PC_EPARSE (a malformed line, a NUL
 * byte, nan, inf, trailing junk, a metric given twice), PC_EINVAL (a metric
 * missing) or PC_ENOMEM, with one line in err. */
int pc_scores_read(const char *path, pc_scores *s, char *err, size_t errlen);

/* pc_scores_read from the open stream `fp` (not closed), `path` standing for
 * it in messages. */
int pc_scores_read_fp(FILE *fp, const char *path, pc_scores *s, char *err, size_t errlen);

#endif
