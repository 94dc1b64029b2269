/* pc_trainbr.h -- Bayesian regularisation as MATLAB's trainbr (MacKay 1992;
 * Foresee & Hagan 1997), an extra trainer for comparison with the paper's fixed
 * gamma of eq. (6): Levenberg-Marquardt on F = beta*E_D + alpha*E_W with
 * E_D = SSE and E_W = sum of squares of all parameters (trainbr counts weights
 * and biases, unlike eq. 8 and pc_sgdreg), re-estimating after every accepted
 * step
 *   gamma_eff = P - alpha * tr((beta J'J + alpha I)^-1)   (Gauss-Newton Hessian/2
 *               at the epoch's starting weights, as trainbr),
 *   alpha = gamma_eff / (2 E_W),   beta = (N - gamma_eff) / (2 E_D).
 * It is the damped Gauss-Newton core of pc_gn.h, whose epoch hook performs the
 * updates: the trace comes from pc_gn_trace_inverse, as ||L^-1||_F^2 for the
 * Cholesky factor L of beta J'J + alpha I, or (not positive definite to working
 * precision) as sum_i 1 / (beta lambda_i + alpha) over J'J's eigenvalues.
 * Uses the pc_lm callback type for residuals r = y - d and Jacobian dr/dw. */
#ifndef PC_TRAINBR_H
#define PC_TRAINBR_H

#include <stddef.h>
#include "pc_lm.h"

/* Parameters (defaults are trainbr's). */
typedef struct {
    size_t epochs;   /* epoch limit (1000) */
    double mu0;      /* initial damping (trainbr: 0.005) */
    double mu_dec;   /* damping factor after an accepted step (0.1) */
    double mu_inc;   /* damping factor after a rejected step (10) */
    double mu_max;   /* stop when mu reaches this (1e10); finite */
    double mu_min;   /* floor after mu_dec (1e-20); > 0 */
    double min_grad; /* stop when ||beta J'r + alpha w|| <= min_grad (1e-7) */
} pc_trainbr_param;

/* Fill `p` with the defaults above. */
void pc_trainbr_param_default(pc_trainbr_param *p);

/* Per-epoch record; each pointer may be NULL or hold epochs+1 entries (entry 0:
 * the initial state, entry e: after epoch e). */
typedef struct {
    double *sse;       /* E_D = sum of squared residuals */
    double *ssw;       /* E_W = sum of squared parameters */
    double *gamma_eff; /* effective number of parameters (entry 0: P) */
    double *alpha;     /* weight-decay hyper-parameter after the epoch */
    double *beta;      /* data hyper-parameter after the epoch */
    double *mu;        /* damping after the epoch */
    size_t n_epochs;   /* output: epochs completed */
    int stop;          /* output: a PC_GN_STOP_* reason (PC_GN_STOP_HOOK never) */
} pc_trainbr_record;

/* Scratch for N residuals and P parameters. */
typedef struct pc_trainbr_workspace pc_trainbr_workspace;

/* Allocate a workspace; NULL if out of memory or a size is 0. */
pc_trainbr_workspace *pc_trainbr_workspace_alloc(size_t n, size_t p);

/* Release a workspace; NULL is a no-op. */
void pc_trainbr_workspace_free(pc_trainbr_workspace *ws);

/* Train w[p] in place.  Initial hyper-parameters as trainbr: gamma_eff = P,
 * alpha = P/(2 E_W) (1 if E_W = 0), beta = (N - P)/(2 E_D); a beta that is not
 * positive or not finite (N <= gamma_eff, or E_D = 0) is replaced by 1.  The
 * hyper-parameters are updated after every epoch whose step was accepted.  On
 * return w holds the last accepted weights and rec its stop reason, for every
 * stop and every error after the start.  PC_EINVAL on NULL required pointers,
 * zero sizes, a workspace too small or parameters out of range (nothing
 * changed); PC_ENUMERIC if the initial residuals are not finite (w unchanged);
 * callback errors (rec->stop = PC_GN_STOP_ERROR), PC_ENUMERIC when the trace
 * cannot be formed (rec->stop = PC_GN_STOP_ERROR). */
int pc_trainbr_train(pc_lm_fn fn, void *ctx, size_t n, size_t p, double *w,
                     const pc_trainbr_param *par, pc_trainbr_workspace *ws,
                     pc_trainbr_record *rec);

#endif
