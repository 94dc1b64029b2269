/* pc_protocol.h -- the paper's data protocol (section 4.1) as one object: a
 * paired record (u, Fc) read from a table, min-max normalised to [0, 1] over the
 * whole record (eq. 13), split in time order into a training block (the first
 * n_train samples) and a testing block (the rest).  The metrics files are
 * pc_scores.h's, the seed's sub-streams pc_stream.h's. */
#ifndef PC_PROTOCOL_H
#define PC_PROTOCOL_H

#include <stddef.h>
#include <stdio.h>
#include "pc_data.h"
#include "pc_records.h"
#include "pc_paper.h"
#include "pc_scores.h"
#include "pc_stream.h"


/* The paper's split: samples 1..1300 train, 1301..2000 test. */
#define PC_PROTOCOL_NTRAIN PC_PAPER_NTRAIN

/* Where the paper is silent on validation (BP's early stopping, the
 * hyper-parameter selection), the first 80 % of the training targets are fitted
 * and the rest, the validation tail, is scored (MATLAB divides 70/15/15 at
 * random; a time-ordered tail keeps the paper's block structure). */
#define PC_PROTOCOL_FIT_FRACTION 0.8

/* A normalised, split record. */
typedef struct {
    size_t n;        /* number of samples */
    size_t n_train;  /* samples 0..n_train-1 are the training block */
    double *u;       /* normalised input, n values (in [0, 1] over the samples
                        the scaling was fitted on) */
    double *y;       /* normalised output (the measured, noisy force), n values */
    pc_minmax su;    /* scaling of the input (its raw unit, e.g. mm) */
    pc_minmax sy;    /* scaling of the output (its raw unit, e.g. N) */
    pc_record raw;   /* the record as read (pc_record_read): raw.u, raw.y in the
                        file's units, kept so that a re-fit scales the raw data */
} pc_dataset;

/* Read columns `ucol` and `ycol` (names or 1-based numbers, pc_table_find) of
 * the table `path` (pc_record_read), normalise each over the whole record and
 * split at n_train.  On failure
 * returns a negative code and writes one line to err: PC_EIO / PC_EPARSE from
 * the table, PC_EINVAL for a missing column, PC_ESHORT when n_train >= n or
 * n_train == 0, PC_ENUMERIC for a constant column. */
int pc_dataset_load(const char *path, const char *ucol, const char *ycol,
                    size_t n_train, pc_dataset *ds, char *err, size_t errlen);

/* Re-fit both scalings on the first n_fit samples only and scale the raw
 * record with them (never the scaled data: no inversion, no double rounding),
 * so that a procedure that must not see the testing block (hyper-parameter
 * selection) does not see even its range.  PC_EINVAL for n_fit < 2 or > n,
 * PC_ENUMERIC for a constant stretch (the dataset unchanged then). */
int pc_dataset_refit(pc_dataset *ds, size_t n_fit);

/* Release the dataset's memory; a zeroed one is fine. */
void pc_dataset_free(pc_dataset *ds);

#endif
