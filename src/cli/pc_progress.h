/* pc_progress.h -- training progress on stderr for the command-line tools:
 * shown only when stderr is a terminal (quiet in Make, CI and pipes), and only
 * once a fit has run for a second (PC_PROGRESS_DELAY=S in the environment:
 * after S seconds; the tests use 0), as one line rewritten in place
 * ("PROG: WHAT: epoch E, rmse R") at most a few times a second.  The observers
 * fit pc_lm_record's and pc_sgdreg_param's `observe` slots, so every
 * Levenberg-Marquardt fit and NARX-R's gradient descent can report (the
 * latter its epoch only: its error is not computed for the progress line). */
#ifndef PC_PROGRESS_H
#define PC_PROGRESS_H

#include <stddef.h>

/* State of one progress line. */
typedef struct {
    const char *what;  /* what is being fitted, e.g. "free-run training" */
    int tty;           /* 1 if stderr is a terminal */
    int shown;         /* 1 once a line has been printed */
    double t_start;    /* monotonic seconds at pc_progress_start */
    double t_last;     /* when the line was last printed */
    double delay;      /* seconds before the first line (PC_PROGRESS_DELAY) */
} pc_progress;

/* Start a progress line for `what` (a string that must outlive p). */
void pc_progress_start(pc_progress *p, const char *what);

/* Report epoch `epoch` with mean squared error `mse` (printed as its root;
 * NAN: the epoch only). */
void pc_progress_update(pc_progress *p, size_t epoch, double mse);

/* pc_lm_record observe callback (ctx is a pc_progress *); always returns 0. */
int pc_progress_lm_observe(void *ctx, size_t epoch, const double *w, double mse);

/* pc_sgdreg_param observe callback (ctx is a pc_progress *): the epoch only;
 * always returns 0. */
int pc_progress_sgd_observe(void *ctx, size_t epochs_done, const double *w);

/* End the line (a newline if anything was shown). */
void pc_progress_end(pc_progress *p);

#endif
