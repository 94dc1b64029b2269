/* pc_progress.c -- the progress line of pc_progress.h. */
#define _POSIX_C_SOURCE 200809L
#include "pc_progress.h"
#include "pc_cli.h"
#include "pc_io.h"
#include <math.h>
#include <stdlib.h>
#include <stdio.h>
#include <time.h>
#include <unistd.h>

/* A fit shorter than this shows nothing (seconds; the environment variable
 * PC_PROGRESS_DELAY overrides it, so that a test can see the line of a fit
 * however fast the machine); a shown line is refreshed at most this often. */
#define PC_PROGRESS_DELAY 1.0
#define PC_PROGRESS_PERIOD 0.2

static double delay(void)
{
    const char *s = getenv("PC_PROGRESS_DELAY");
    double d;
    if (s && pc_parse_double(s, &d) == 0 && d >= 0) return d;
    return PC_PROGRESS_DELAY;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void pc_progress_start(pc_progress *p, const char *what)
{
    p->what = what;
    p->tty = isatty(STDERR_FILENO);
    p->shown = 0;
    p->t_start = p->t_last = now();
    p->delay = delay();
}

void pc_progress_update(pc_progress *p, size_t epoch, double mse)
{
    if (!p->tty) return;
    double t = now();
    if (t - p->t_start < p->delay || (p->shown && t - p->t_last < PC_PROGRESS_PERIOD))
        return;
    if (isnan(mse))
        fprintf(stderr, "\r%s: %s: epoch %zu (%.0f s)\033[K", pc_cli_prog(), p->what, epoch,
                t - p->t_start);
    else
        fprintf(stderr, "\r%s: %s: epoch %zu, rmse %.6g (%.0f s)\033[K", pc_cli_prog(), p->what,
                epoch, sqrt(mse), t - p->t_start);
    fflush(stderr);
    p->shown = 1;
    p->t_last = t;
}

int pc_progress_lm_observe(void *ctx, size_t epoch, const double *w, double mse)
{
    (void)w;
    pc_progress_update(ctx, epoch, mse);
    return 0;
}

int pc_progress_sgd_observe(void *ctx, size_t epochs_done, const double *w)
{
    (void)w;
    pc_progress_update(ctx, epochs_done, NAN);
    return 0;
}

void pc_progress_end(pc_progress *p)
{
    if (p->shown) fputc('\n', stderr);
    p->shown = 0;
}
