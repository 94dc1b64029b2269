/* pc_scores.h -- the Table 1 metrics of a model (eqs. 14-15 and the
 * regression lines of Figs. 8-9) on a training and a testing block, and the
 * "metric value" files every training experiment writes and Table 1 reads. */
#ifndef PC_SCORES_H
#define PC_SCORES_H

#include <stddef.h>
#include <stdio.h>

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

/* Write scores as "metric<TAB>value" rows under a "# metric value" header
 * (%.10g in the C locale, whatever the program's LC_NUMERIC). */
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
